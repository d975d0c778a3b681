# SPDX-FileCopyrightText: 2026 MotionDex developers
# SPDX-License-Identifier: MIT

# Plots for docs/results.md; run by docs/make-results.sh with dir='docs/results'.
set terminal pngcairo size 900,600 font "DejaVu Sans,11"
set grid
set key outside below maxrows 4
set style data linespoints

set output dir."/fig6-pruning-vs-levels.png"
set title "Pruning rate at full recall against tree levels (cf. paper Fig. 6)"
set xlabel "tree levels (feature components)"
set ylabel "irrelevant takes pruned (%)"
set yrange [0:100]
plot dir."/fig6.dat" using 1:2 title "Auslan, 1,710 takes", \
     "" using 1:3 title "Auslan, one session (mean)", \
     "" using 1:4 title "HDM05", "" using 1:5 title "Bandai-Namco", "" using 1:6 title "HuGaDB windows", \
     95.7 with lines dt 2 lc rgb "gray" title "paper, CyberGlove (95.7%)", \
     91 with lines dt 3 lc rgb "black" title "paper, MoCap (91%)"

set output dir."/fig7-epsilon-auslan.png"
set title "Auslan at 7 levels: pruning and recall against ε (cf. paper Fig. 7)"
set xlabel "ε"
set ylabel "%"
set yrange [0:105]
plot dir."/sessions-epsilon.dat" using 1:2 title "one session, δ max: pruning", \
     "" using 1:3 title "one session, δ max: recall", \
     "" using 1:4 title "one session, δ q0.9: pruning", "" using 1:5 title "one session, δ q0.9: recall", \
     dir."/auslan-epsilon-q50.dat" using 1:2 title "all, δ q0.5: pruning", "" using 1:3 title "all, δ q0.5: recall"

set output dir."/fig7-epsilon-mocap.png"
set title "Motion capture at 7 levels: pruning and recall against ε (cf. paper Fig. 7)"
plot dir."/bandai-epsilon.dat" using 1:2 title "Bandai δ max: pruning", "" using 1:3 title "Bandai δ max: recall", \
     dir."/bandai-epsilon-q90.dat" using 1:2 title "Bandai δ q0.9: pruning", "" using 1:3 title "Bandai δ q0.9: recall", \
     dir."/hdm05-epsilon.dat" using 1:2 title "HDM05 δ max: pruning", "" using 1:3 title "HDM05 δ max: recall"
