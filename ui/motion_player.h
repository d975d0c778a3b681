// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "take.h"

#include <QDialog>
#include <QElapsedTimer>
#include <QTimer>

#include <memory>
#include <vector>

class QComboBox;
class QHBoxLayout;
class QLabel;
class QPushButton;
class QSlider;

namespace motiondex {

class LivePlot;
class MotionView;
struct FigureRead;

// Plays takes in 3-D, side by side and in step (one clock for all: a query and
// the take it matched, two attempts at one sign): play and pause (Space), seek,
// speed. The figures are read off the GUI thread.
class MotionPlayer : public QDialog
{
    Q_OBJECT

public:
    explicit MotionPlayer(QWidget *parent = nullptr);
    ~MotionPlayer() override; // waits for reads still running

    // One view per take. A take whose source file still exists is read again
    // from it, in place and with its bones (a library stores normalised
    // positions); otherwise its stored frames are drawn.
    void showTakes(const std::vector<Take> &takes);
    const std::vector<MotionView *> &views() const { return m_views; }
    // The channels of one of the takes (chosen under the views), with a cursor at the position.
    LivePlot *channelPlot() const { return m_plot; }
    void plotChannelsOf(int take);
    bool isLoading() const;

    void play();
    void pause();
    bool isPlaying() const { return m_clock.isActive(); }
    void seek(double seconds);
    double position() const { return m_seconds; }
    double duration() const; // of the longest take

signals:
    void figuresLoaded();

private:
    void tick();
    void showPosition();
    void collectReads();

    QHBoxLayout *m_viewRow = nullptr;
    std::vector<MotionView *> m_views;
    std::vector<Take> m_takes; // as given: their stored channels are plotted
    LivePlot *m_plot = nullptr;
    QComboBox *m_plotTake = nullptr;
    QPushButton *m_play = nullptr;
    QSlider *m_slider = nullptr;
    QComboBox *m_speed = nullptr;
    QLabel *m_time = nullptr;
    QTimer m_clock;
    QTimer m_readPoll;                                // collects the reads that have finished
    std::vector<std::unique_ptr<FigureRead>> m_reads; // running, or finished and not yet collected
    QElapsedTimer m_elapsed;
    double m_playedFrom = 0.0; // the position when play() started
    double m_seconds = 0.0;
    int m_generation = 0; // of the takes shown; an older read's answer is dropped
};

} // namespace motiondex
