<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>About</name>
    <message>
        <source>&lt;h3&gt;MotionDex %1&lt;/h3&gt;&lt;p&gt;Capture, label and search motion: data-glove gestures and body motion capture.&lt;/p&gt;&lt;p&gt;Indexing and similarity follow C. Li and B. Prabhakaran, &lt;i&gt;A Novel Indexing Approach for Efficient and Fast Similarity Search of Captured Motions&lt;/i&gt; (interval-tree index over SVD feature vectors), and the Ψ (Psi) similarity measure of Li &amp;amp; Prabhakaran (2005).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Licence:&lt;/b&gt; MotionDex is free software under the MIT licence (&lt;a href=&apos;https://opensource.org/license/mit&apos;&gt;opensource.org/license/mit&lt;/a&gt;; the full text is the file LICENSE of the sources). Copyright 2026 MotionDex developers.&lt;/p&gt;&lt;p&gt;Built with:&lt;/p&gt;&lt;ul&gt;&lt;li&gt;Qt %2 — GNU LGPL version 3 — widgets, Qt Charts, Qt SQL, Qt Concurrent&lt;/li&gt;&lt;li&gt;Eigen %3.%4.%5 — Mozilla Public License 2.0 — linear algebra&lt;/li&gt;&lt;li&gt;hidapi — BSD-style licence (one of its three licence options) — HID data gloves&lt;/li&gt;&lt;li&gt;SQLite — public domain — the take library&lt;/li&gt;&lt;/ul&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About MotionDex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close the About box (Esc)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Help</name>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Ψ (Psi)&lt;/b&gt; measures how alike two motions are, from 0 to 1. Each take is summarised by the directions in which its channels move together (the singular vectors of its SVD) and by how much of the motion each direction carries. Ψ compares these directions, weighted by their share of the motion: &lt;b&gt;1&lt;/b&gt; is the same motion, values near 0 are unrelated motions. The bar in the Ψ column shows it.&lt;/p&gt;&lt;p&gt;Ψ alone does not say &quot;match&quot;: a library of similar signs gives every take a high Ψ. The verdict compares the best label with the next best one against thresholds calibrated on the library itself.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;The &lt;b&gt;verdict&lt;/b&gt; answers &quot;which sign was this?&quot; (or, with an expected label, &quot;was this that sign?&quot;): &lt;font color=&apos;#15803d&apos;&gt;&lt;b&gt;match&lt;/b&gt;&lt;/font&gt;, &lt;font color=&apos;#a16207&apos;&gt;&lt;b&gt;uncertain&lt;/b&gt;&lt;/font&gt; or &lt;font color=&apos;#b91c1c&apos;&gt;&lt;b&gt;no match&lt;/b&gt;&lt;/font&gt;.&lt;/p&gt;&lt;p&gt;Its &lt;i&gt;score&lt;/i&gt; is by default how many times closer the best label is than the best other label: (1 − Ψ of the best other label) ÷ (1 − Ψ of the best match). The thresholds are calibrated on the library by leaving each take (with its session) out: &lt;i&gt;match needs&lt;/i&gt; the score that at most the chosen false-accept rate (Tuning tab, 5% by default) of the library&apos;s wrong answers reach; below the uncertain threshold (30% of the wrong answers) it is no match. The percentage shown is the share of wrong answers that scored this high: the lower, the safer.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ImportReport</name>
    <message numerus="yes">
        <source>%n take(s) imported</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n refused</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n not stored</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source> (cancelled)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>IndexSummary</name>
    <message>
        <source>library empty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>index up to date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rebuilding the index…</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n take(s) changed since the last rebuild</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>LibraryLayout</name>
    <message numerus="yes">
        <source>%n channel(s) (%1)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;br&gt;No take is indexed yet: import or record takes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;b&gt;%1&lt;/b&gt; takes indexed</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>, &lt;font color=&apos;#9a3412&apos;&gt;%n not indexable&lt;/font&gt; (see the Indexed column)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>&lt;br&gt;Normalisation: %1 · search: %2&lt;br&gt;%3 levels, ε = %4&lt;br&gt;Entries per level: %5&lt;br&gt;Tree: %6 of %7 levels as nodes, %8 leaves; a take is in %9 leaves on average</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;br&gt;Memory: %1 (tree %2, exact search %3, Ψ %4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;br&gt;Last rebuild: %1 ms for %2 takes (insert %3 µs per take, calibration %4 ms)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> at %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;font color=&apos;#b00&apos;&gt;Last rebuild failed: %1&lt;/font&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motion takes (%1);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 µs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;font color=&apos;#15803d&apos;&gt;&lt;b&gt;Match: %1&lt;/b&gt;&lt;/font&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;font color=&apos;#15803d&apos;&gt;&lt;b&gt;Yes, this was %1&lt;/b&gt;&lt;/font&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;font color=&apos;#a16207&apos;&gt;&lt;b&gt;Uncertain&lt;/b&gt;&lt;/font&gt;: it looks most like %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;font color=&apos;#b91c1c&apos;&gt;&lt;b&gt;No match&lt;/b&gt;&lt;/font&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;font color=&apos;#b91c1c&apos;&gt;&lt;b&gt;Not %1&lt;/b&gt;&lt;/font&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;br&gt;score %1 (match needs %2; %3% of the library&apos;s wrong answers score this high)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No take of this layout: the motion has %1 channels, the library&apos;s takes have %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No ranking for this motion: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pruning rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>applied (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>takes</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Undo</name>
    <message>
        <source>Relabel &quot;%1&quot; as &quot;%2&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Relabel %n take(s) as &quot;%1&quot;</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Delete %n take(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>motiondex::CaptureController</name>
    <message>
        <source>HID devices cannot be listed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Demo replay: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay a take file…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>HID: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>HID glove: none connected (plug one in; it appears here)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preparing the demo replay…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is not a device address.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No HID glove is connected. Plug one in, or choose a demo replay.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>replay of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>replay of &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source stopped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — %2 channels at %3 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ended.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 disconnected; the recording so far is kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start a source before recording.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing was recorded.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>motiondex::HelpBrowser</name>
    <message>
        <source>MotionDex user guide</source>
        <translation>MotionDex-Benutzerhandbuch</translation>
    </message>
    <message>
        <source>User guide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The MotionDex user guide: links jump to sections; Alt+Left goes back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close the user guide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close the user guide (Esc); F1 opens it again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back to the previous place in the guide (Alt+Left)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Contents</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Contents</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back to the top of the guide and its contents</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>motiondex::ImportOptionsDialog</name>
    <message>
        <source>Import options</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File name without its take number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parent folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label from</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where an imported take&apos;s label comes from: its file name without the take number (wave-3.csv is &quot;wave&quot;) or the folder it is in (wave/3.csv is &quot;wave&quot;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint positions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint angles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skeletal takes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What a skeleton file (BVH, ASF/AMC) becomes: the joints&apos; positions, or their angles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Positions relative to the root (C3D: to the markers&apos; centre)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Positions relative to the root</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint positions relative to the body&apos;s root (C3D: to the markers&apos; centre), so that where in the room the motion happened does not count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turn the first frame&apos;s heading to zero</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turn each take so that the body faces the same way in its first frame, so that the walking direction does not count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Divide positions by the body&apos;s height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Divide positions by the body&apos;s height, so that a tall and a short performer compare</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interpolate missing markers (C3D)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interpolate missing markers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fill the frames where a C3D marker was not seen by interpolating between its neighbours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3D points (markers)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Analog channels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>C3D content: points or analog channels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What a C3D file gives: its markers&apos; positions, or its analog channels (force plates, EMG) at their own sample rate. A file with only analog channels needs &quot;Analog channels&quot;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>keep the file&apos;s rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resample to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resample every imported take to this frame rate; 0 keeps each file&apos;s own rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rate of delimited text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The frame rate of CSV and other delimited text files that have no time column</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>all but a label column, or e.g. 0,1,5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Columns of delimited text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Which columns of a delimited text file are channels, counted from 0 (e.g. 0,1,5); empty takes every numeric column but a label column</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skeletal takes (BVH, ASF/AMC)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>C3D</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OK</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use these options for the next imports</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep the previous options</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>motiondex::LibraryPanel</name>
    <message>
        <source>Search label, performer, source…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search the library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show only the takes whose label, performer or source contains this text (Ctrl+F)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Takes of the library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The takes of the library: double-click a label to rename it, Enter or a double-click elsewhere matches the take; select several with Ctrl or Shift</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;Every take of the open library, one per row: its label (what it shows, e.g. a sign), performer, source file, when it was added, its frames and whether it is in the index.&lt;/p&gt;&lt;p&gt;Double-click a &lt;b&gt;label&lt;/b&gt; to change it. Enter or a double-click on another column &lt;b&gt;matches&lt;/b&gt; the take against the rest of the library (Ctrl+M). Select several rows with Ctrl or Shift to relabel (F2), export (Ctrl+E) or delete (Del) them together; Edit ▸ Undo takes it back. Click a column header to sort.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The state of the library&apos;s index and what it holds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;The library&apos;s &lt;b&gt;index&lt;/b&gt;: an interval tree over the takes&apos; SVD feature vectors, rebuilt in the background after every change. ε and the levels are set in the Tuning tab.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Index</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No library is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No library open: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Library: &lt;b&gt;%1&lt;/b&gt; — %n take(s)%2</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source> (read-only: it can be searched, not changed)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>motiondex::LibrarySession</name>
    <message>
        <source>The library is still opening.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No library is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The library is empty: enroll or import takes to match against.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The index is being built; matches appear when it is ready.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None of the library&apos;s takes can be indexed (see the Indexed column).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The index is empty.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>motiondex::LibraryWorker</name>
    <message>
        <source>The library&apos;s index parameters are unreadable (%1); the defaults are used.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>take %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n take(s) of %1 are damaged and left out of the index; the others opened.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>damaged: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>its channels, %1, are not the library&apos;s, %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no longer in the library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>waiting for the index to be rebuilt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No library is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>These takes are body capture: the library&apos;s input normalisation is set to &quot;%1&quot;, which measured best for body capture (docs/results.md). Change it on the Tuning tab.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not stored: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not imported: the import stopped because the library could not be written (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>refused: it has %1; the library&apos;s takes have %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Take %1 cannot come back: %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The index could not be rebuilt: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The index statistics stored in the library did not match its takes (%1); they were derived again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The index&apos;s statistics could not be saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 could not be written: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Exported %n take(s) to %1</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>the derivation stored in the library did not match its takes when it was opened (%1); it has been derived again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no derivation (the library has no indexable take)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no derivation stored yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the stored derivation is unreadable: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the stored derivation is out of date (it covers %1 takes; %2 are indexable now); it is re-derived when the library is next opened or changed</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>the stored derivation matches the takes (%n take(s))</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>the stored derivation does not match the takes: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the index cannot be derived: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>motiondex::LivePlot</name>
    <message>
        <source>seconds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Channels shown in the plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plot of the %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The channels of the %1 over time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Channels of the %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Channels of the %1: untick a channel to hide it in the plot; each name has its line&apos;s colour</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>motiondex::MainWindow</name>
    <message>
        <source>MotionDex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Library</source>
        <translation>&amp;Bibliothek</translation>
    </message>
    <message>
        <source>&amp;Record &amp;&amp; match</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Traversal trace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>T&amp;uning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The takes of the open library: import, label, select, match and replay them (Alt+L)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A live source (a glove or a replay), the live match list and verdict; record, trim and enroll takes (Alt+R)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How the last query went down the index tree: candidates per level and why a take was pruned (Alt+T)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The index parameters of this library (ε, δ, levels, verdict false-accept rate) and the sweeps that chart their effect (Alt+U)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Views</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The four views of MotionDex; Ctrl+Tab moves to the next</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enroll &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters stored in the library; rebuilding its index.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trying δ and ε on the library for %1% recall…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>■ Stop recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>● Record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Messages</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What MotionDex did and what went wrong, newest last (View ▸ Messages, Ctrl+Shift+M)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show or hide the message log (Ctrl+Shift+M)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show or hide the message log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New library…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create an empty library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open library…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open another library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import files…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import take files into the library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import folder…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import every take file in a folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import &amp;options…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reader options of the next imports</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export the selected takes as CSV or JSON</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>Quit MotionDex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Relabel…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Give the selected takes one label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename a &amp;label…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Give every take of a label another one (merge two spellings)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete the selected takes (undoable)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Find</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search the library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start or stop the source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start or stop recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Match</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Match the selected take against the library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay the selected take as a live source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Rebuild</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Derive the index again from every take</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run &amp;sweep…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Chart pruning and recall against ε and levels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;User guide</source>
        <translation>&amp;Benutzerhandbuch</translation>
    </message>
    <message>
        <source>Open the user guide: a first session, step by step, and what Ψ and the verdict mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click a control to see what it does (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click a control to see what it does</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Welcome</source>
        <translation>&amp;Willkommen</translation>
    </message>
    <message>
        <source>Show the first-start welcome again: the demo library and your own</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About MotionDex</source>
        <translation>Über &amp;MotionDex</translation>
    </message>
    <message>
        <source>Version, method, licence (MIT) and the libraries MotionDex uses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>The version and licence of Qt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open one of the libraries opened last</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo the last change to the library (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo the last change to the library: an import, an enroll, a relabel or a delete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo the change just undone (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo the change just undone</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Capture</source>
        <translation>&amp;Aufnahme</translation>
    </message>
    <message>
        <source>&amp;Index</source>
        <translation>&amp;Index</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source> — the library is read-only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — MotionDex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opening…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>index rebuild failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Storing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>take &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Opened %1 (%n take(s))</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>First start: creating the demo library of synthetic glove gestures.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Library cannot be opened</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open another…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create new…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use default library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MotionDex libraries (*.motiondex *.sqlite *.db);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the library %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import takes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The library is read-only: nothing can be imported into it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No library is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Importing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No writable library is open: the take was not enrolled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Import %n take(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Import report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select the takes to export first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export takes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV (*.csv);;JSON (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Deleted %n take(s); Edit ▸ Undo brings them back.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Relabel</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Label for %n take(s):</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Rename a label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every take of &quot;%1&quot; becomes:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename &quot;%1&quot; to &quot;%2&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay a take</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sweep needs a library of at least two takes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rebuilding the index for each ε and level count…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sweep</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>motiondex::MatchModel</name>
    <message>
        <source>Rank: 1 is the take most like the motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The label of the matching take</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ψ (Psi), 0 to 1: how alike the two motions are. 1 is the same motion; values near 0 are unrelated. The verdict does not read Ψ alone: it compares the best label&apos;s Ψ with the best other label&apos;s, against thresholds calibrated on this library.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The take&apos;s number in the library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Psi</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Take</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>motiondex::RecordPanel</name>
    <message>
        <source>Source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where live frames come from: a demo replay, a take file, or a connected HID glove; F5 starts and stops it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;The &lt;b&gt;source&lt;/b&gt; of live frames. A &lt;i&gt;demo replay&lt;/i&gt; plays a synthetic glove gesture in a loop, as if a glove were moving; &lt;i&gt;Replay a take file…&lt;/i&gt; asks for a file; a connected HID glove appears here by itself when plugged in.&lt;/p&gt;&lt;p&gt;Start source (F5) starts it; each new window of frames is matched against the library.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source stopped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live channels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>live source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;The newest seconds of the live source, one line per channel. Untick a channel in the list to hide it.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Window shorter than %1 frames (%2 so far): no ranking yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live matching window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How many of the newest frames each live query uses; by default the library&apos;s typical take length.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Matches shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How many of the best matches the list shows (top k)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How the library is searched: Exact gives the full scan&apos;s answer faster, Tree follows the paper&apos;s single path (fastest, may miss), Full scan scores every take</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exact (the full scan&apos;s answer)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tree (the paper&apos;s one-path search)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Full scan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Expected sign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ask &quot;was this an attempt at this label?&quot;: the verdict then compares with that label&apos;s references.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Expected&lt;/b&gt;: with &lt;i&gt;any label&lt;/i&gt; the verdict says which label the motion is most like. Choose a label (the sign a student was asked to perform) and the verdict answers &quot;was this that sign?&quot;: &lt;i&gt;Yes, this was …&lt;/i&gt;, &lt;i&gt;Uncertain&lt;/i&gt; or &lt;i&gt;Not …&lt;/i&gt;.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>any label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Best matches</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The library&apos;s takes most like the motion, best first. Ψ (0 to 1) compares the directions in which two takes move (their singular vectors), weighted by how much of the motion each direction carries: 1 is the same motion, lower is less alike.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No query yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Match, uncertain or no match: the score compares the best label&apos;s Ψ with the best other label&apos;s; &quot;match needs&quot; is the threshold calibrated on this library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start a source or choose Match on a take.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live matching</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Top k</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Expected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recorded take: drag the dashed lines to trim it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recorded take</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;The last recording, whole. Drag the two dashed lines (or set the &lt;i&gt;Trim from&lt;/i&gt; and &lt;i&gt;to&lt;/i&gt; frames) to cut off what is not the motion before you enroll it.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trim from frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The first frame of the recording that is kept; the left dashed line in the plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trim to frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The last frame of the recording that is kept; the right dashed line in the plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>label, e.g. wave</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label of the recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The label the recording is enrolled under, e.g. the sign it shows; the library&apos;s labels are offered as you type</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>performer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Performer of the recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Who performed it (optional): a student&apos;s or patient&apos;s name or code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enroll</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Store the trimmed recording in the library under its label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Store the trimmed recording in the library under its label (Edit ▸ Undo takes it back)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Enroll&lt;/b&gt; stores the trimmed recording in the library as a reference take of its label; the index is rebuilt in the background and the take is found by the next queries.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Match</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Match the recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Match the trimmed recording against the library; the verdict and the list on the right show the answer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record a take to review it here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trim from</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Matching %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;No ranking&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Updated %1 · %2 of %3 takes Ψ-scored (%4 search) · query %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recorded %1 frames (%2 s). Trim, label and enroll it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Give the take a label before enrolling it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enrolled &quot;%1&quot; (%2 frames).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>motiondex::TakeTableModel</name>
    <message>
        <source>Not searchable: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Performer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Channels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Indexed</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>motiondex::TraceModel</name>
    <message>
        <source>Level</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Query value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Entry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Entry interval</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Entries in node</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Occupied</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Candidates left</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>motiondex::TracePanel</name>
    <message>
        <source>Candidates remaining per level</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tree path of the last query</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One row per tree level: the query&apos;s feature value there, the entry it fell in, and how many candidates were left; the level where the selected take was pruned is highlighted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Candidates per level</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How many library takes were still reachable at each level of the index tree for the last query</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No query yet: start a source or choose Match on a take.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a take in the library to see where this query pruned it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Query at %1 (%2 search, ε = %3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exact search: the bound of each of the %1 takes, then Ψ in decreasing order of bound: %2 takes Ψ-scored (%3%). %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>It stopped when the highest bound left (%1) fell below the k-th best Ψ (%2): no unscored take could enter the top-k; %3 were never scored.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>It looked at every take.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tree search: %1 of %2 takes survived the path below and were Ψ-scored.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Full scan: all %1 takes Ψ-scored.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>candidates</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>level</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>takes reachable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Take %1 (&quot;%2&quot;) is not in the index this query used.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;br&gt;Exact search: feature distance %1, so Ψ ≤ %2; its Ψ is %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Take %1 (&quot;%2&quot;) &lt;b&gt;survived&lt;/b&gt; every level of the tree: it is a candidate of this query.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Take %1 (&quot;%2&quot;) was &lt;b&gt;pruned at level %3&lt;/b&gt;: its component %4 was inserted into entries %5–%6 (range [%7, %8]), but the query&apos;s value %9 took entry %10 [%11, %12].</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>motiondex::TuningPanel</name>
    <message>
        <source>Index parameters of this library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Centred on each take, library scale (default for gloves and sensors)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Channels standardised over the library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None: raw values (the paper; default for body capture)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Input normalisation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How takes are prepared before their SVD; the same for the library and every query. A new library takes the default of its first import: none for BVH, ASF/AMC and C3D, centred otherwise.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exact (the full scan&apos;s answer)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tree (the paper&apos;s one path)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Full scan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Default search mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How the library&apos;s queries search: Exact returns the full scan&apos;s top-k using a proven bound of Ψ; Tree follows the paper&apos;s single path (fastest, may miss takes); Full scan scores every take</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verdict false-accept rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A &quot;match&quot; needs a score that at most this share of the library&apos;s wrong answers reach (calibrated leaving each take and its session out).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;Lower: fewer wrong labels called a match, more right ones only &quot;uncertain&quot;. Higher: the reverse.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ε scales the interval each take is inserted into at every level (its value ± εδ): larger keeps more candidates (higher recall, less pruning), smaller prunes more</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ε, entry interval factor (slider)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ε, entry interval factor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ε (entry interval factor)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tree levels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How many feature components the interval tree uses, one level each; more levels prune more but a take that strays at any level is lost to the tree search</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max entries per node</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The most intervals one tree node is cut into; caps the memory of a small δ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>k for Psi</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How many singular vectors of each take Ψ compares; the first ones carry most of the motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest spread (paper)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quantile of label spreads</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>δ estimator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>δ of a level is how far takes of one label spread there. Largest spread (the paper) takes the widest label; a quantile of the labels&apos; spreads ignores a few outliers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>δ quantile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Which quantile of the labels&apos; spreads is δ (with the quantile estimator): 1 is the largest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>q</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Level</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimated δ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Override δ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per-level δ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type a value in Override δ to replace the estimate for that level; clear it to use the estimate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply and rebuild</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Store these parameters in the library and rebuild its index</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Revert</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo the edits above: show the parameters the library applies</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run sweep…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run sweep</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rebuild the index for a range of ε and of levels and chart pruning and recall (the library itself is not changed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> % recall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target recall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The share of the true best matches the tree search must keep when δ and ε are chosen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose δ and ε</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Try δ estimators and ε on the library itself (each take left out with its session) and fill in the setting that prunes most while keeping this recall; Apply to use it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tune for</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pruning and recall against ε (Fig. 7)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pruning and recall against levels (Fig. 6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Share of the first singular value (Fig. 2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feature components (Fig. 4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After a sweep: the share of takes pruned and the recall of the tree search for each ε; the dashed line is the applied ε</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After a sweep: pruning and recall for each number of tree levels; the dashed line is the applied count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After a sweep: how much of each take&apos;s motion its first singular vector carries</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After a sweep: how the takes&apos; feature components spread, one line per component</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;font color=&apos;#a16207&apos;&gt;&lt;b&gt;Edited, not applied&lt;/b&gt;&lt;/font&gt;: the index still uses the library&apos;s parameters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Applied&lt;/b&gt;: the library&apos;s index uses these parameters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>For %1% recall: δ %2, ε = %3 prunes %4% (recall %5%) on this library. Apply to use it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>quantile %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>largest spread</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>–</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The last rebuild failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ε</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>levels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>σ₁/Σσ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sweep cancelled: the charts show what was measured.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>motiondex::WelcomeDialog</name>
    <message>
        <source>Welcome to MotionDex</source>
        <translation>Willkommen bei MotionDex</translation>
    </message>
    <message>
        <source>Welcome</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the demo library is and how to make your own</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the &amp;user guide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the user guide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the user guide, which walks through a first session (F1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New library…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New library</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create an empty library of your own (Ctrl+N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Import takes…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import takes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import take files into the open library (Ctrl+I)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Start with the demo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start with the demo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close this welcome and try the demo library; Help ▸ Welcome shows it again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h2&gt;Welcome to MotionDex&lt;/h2&gt;&lt;p&gt;MotionDex keeps &lt;b&gt;takes&lt;/b&gt; (recordings of a data glove or of body motion capture) in a &lt;b&gt;library&lt;/b&gt;, each with a label such as the sign it shows, and tells you which enrolled motion a new attempt is most like.&lt;/p&gt;&lt;p&gt;&lt;b&gt;The demo library&lt;/b&gt;, the default library at the first start, holds 48 synthetic glove gestures (six takes each of wave, point, fist, pinch, thumbs-up, ok, open and grab), made on this computer at the first start. Try it: on the &lt;i&gt;Record &amp;amp; match&lt;/i&gt; tab press &lt;b&gt;F5&lt;/b&gt; to replay a demo gesture as if a glove were moving, and watch the match list and the verdict. In the &lt;i&gt;Library&lt;/i&gt; tab, select a take and press &lt;b&gt;Ctrl+M&lt;/b&gt; to match it.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Your own library&lt;/b&gt;: &lt;i&gt;File ▸ New library…&lt;/i&gt; (Ctrl+N) creates an empty one. Import your recordings with &lt;i&gt;File ▸ Import files…&lt;/i&gt; (Ctrl+I) or &lt;i&gt;Import folder…&lt;/i&gt;: the label comes from the file name (or the folder, see &lt;i&gt;File ▸ Import options…&lt;/i&gt;). Or record with a glove on the &lt;i&gt;Record &amp;amp; match&lt;/i&gt; tab, trim, label and &lt;b&gt;Enroll&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;The &lt;b&gt;user guide&lt;/b&gt; (F1) walks through a first session. &lt;b&gt;Shift+F1&lt;/b&gt; and a click on any control explains it.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
