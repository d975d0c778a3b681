// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "motion_player.h"

#include "input_error.h"
#include "live_plot.h"
#include "motion_figure.h"
#include "motion_view.h"
#include "take_loader.h"
#include "widget_help.h"

#include <QComboBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <thread>

namespace motiondex {

namespace {

struct LoadedFigure
{
    MotionFigure figure;
    QString title;
    QString error;
};

// "hello · hello-1.tsd": what the views and the channel choice call a take.
QString titleOf(const Take &take)
{
    const QString file = QFileInfo(QString::fromStdString(take.source)).fileName();
    if (take.label.empty())
        return file;
    return file.isEmpty() ? QString::fromStdString(take.label)
                          : QStringLiteral("%1 · %2").arg(QString::fromStdString(take.label), file);
}

// On the read's thread: the file read again where it still exists, else the stored frames.
LoadedFigure loadFigure(const Take &take)
{
    LoadedFigure loaded;
    loaded.title = titleOf(take);
    try {
        std::error_code ignored;
        if (!take.source.empty() && std::filesystem::is_regular_file(take.source, ignored)) {
            LoadOptions options;
            options.read = figureReadOptions();
            loaded.figure = figureOf(loadTake(take.source, options));
        } else {
            loaded.figure = figureOf(take);
        }
    } catch (const std::exception &e) {
        loaded.error = QStringLiteral("%1: %2").arg(QString::fromStdString(take.source), QString::fromUtf8(e.what()));
    }
    return loaded;
}

constexpr int kSliderSteps = 1000; // per second

} // namespace

// One take's figure being read. Each read has a thread of its own rather than a
// pool's: the thread's start and join order the take handed to it and the figure
// handed back, so nothing passes through a lock ThreadSanitizer cannot see (a
// reused pool thread receives its task through Qt's futex-based queue).
struct FigureRead
{
    int generation = 0;
    MotionView *view = nullptr;
    LoadedFigure loaded; // written by the thread before done
    std::atomic<bool> done{false};
    std::thread thread;
};

MotionPlayer::MotionPlayer(QWidget *parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("motionPlayer"));
    setWindowTitle(tr("View in 3-D"));
    m_viewRow = new QHBoxLayout;
    m_play = new QPushButton(tr("&Play"));
    m_play->setObjectName(QStringLiteral("motionPlay"));
    describeControl(m_play, tr("Play or pause"), tr("Plays every take on one clock (Space)"));
    m_slider = new QSlider(Qt::Horizontal);
    m_slider->setObjectName(QStringLiteral("motionPosition"));
    describeControl(m_slider, tr("Position"), tr("Where in the takes the views are; drag to seek"));
    m_speed = new QComboBox;
    m_speed->setObjectName(QStringLiteral("motionSpeed"));
    for (const double speed : {0.25, 0.5, 1.0, 2.0})
        m_speed->addItem(tr("%1×").arg(speed), speed);
    m_speed->setCurrentIndex(2);
    describeControl(m_speed, tr("Speed"), tr("How fast the takes play against their frame rate"));
    m_time = new QLabel;
    auto *transport = new QHBoxLayout;
    transport->addWidget(m_play);
    transport->addWidget(m_slider, 1);
    transport->addWidget(m_time);
    transport->addWidget(m_speed);
    m_plot = new LivePlot;
    m_plot->setObjectName(QStringLiteral("motionChannels"));
    m_plot->describe(tr("take in 3-D"), tr("<p>The channels of the take chosen beside <i>Channels of</i>, as the "
                                           "library stores them; the red line is the moment the views show. Press "
                                           "or drag in the plot to move there.</p>"));
    m_plot->setMinimumHeight(160);
    m_plotTake = new QComboBox;
    m_plotTake->setObjectName(QStringLiteral("motionPlotTake"));
    describeControl(m_plotTake, tr("Channels of"), tr("Which take's channels the plot shows"));
    auto *plotRow = new QHBoxLayout;
    plotRow->addWidget(new QLabel(tr("Channels of")));
    plotRow->addWidget(m_plotTake, 1);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(m_viewRow, 3);
    layout->addLayout(transport);
    layout->addLayout(plotRow);
    layout->addWidget(m_plot, 1);
    resize(900, 720);
    connect(m_plotTake, &QComboBox::currentIndexChanged, this, &MotionPlayer::plotChannelsOf);
    connect(m_plot, &LivePlot::cursorPlaced, this, &MotionPlayer::seek);

    m_clock.setInterval(15); // a frame every 15 ms at most: smooth at 60 Hz
    connect(&m_clock, &QTimer::timeout, this, &MotionPlayer::tick);
    m_readPoll.setInterval(10); // a read's figure appears within 10 ms of its end
    connect(&m_readPoll, &QTimer::timeout, this, &MotionPlayer::collectReads);
    connect(m_play, &QPushButton::clicked, this, [this] { isPlaying() ? pause() : play(); });
    connect(new QShortcut(Qt::Key_Space, this), &QShortcut::activated, m_play, &QPushButton::click);
    connect(m_slider, &QSlider::sliderMoved, this, [this](int value) { seek(double(value) / kSliderSteps); });
    connect(m_speed, &QComboBox::currentIndexChanged, this, [this] {
        if (isPlaying())
            play(); // the clock restarts from here at the new speed
    });
    showPosition();
}

MotionPlayer::~MotionPlayer()
{
    for (const auto &read : m_reads)
        read->thread.join(); // a read is one file: it ends soon
}

void MotionPlayer::showTakes(const std::vector<Take> &takes)
{
    pause();
    for (MotionView *view : m_views)
        view->deleteLater();
    m_views.clear();
    m_takes = takes;
    {
        const QSignalBlocker quiet(m_plotTake);
        m_plotTake->clear();
        for (const Take &take : takes)
            m_plotTake->addItem(titleOf(take));
    }
    plotChannelsOf(0);
    const int generation = ++m_generation; // the reads still running for the old views are dropped when they end
    for (const Take &take : takes) {
        auto *view = new MotionView;
        view->setMessage(tr("Reading %1…").arg(QFileInfo(QString::fromStdString(take.source)).fileName()));
        m_viewRow->addWidget(view, 1);
        m_views.push_back(view);
        auto read = std::make_unique<FigureRead>();
        read->generation = generation;
        read->view = view;
        FigureRead *state = read.get();
        read->thread = std::thread([state, take] {
            state->loaded = loadFigure(take);
            state->done.store(true, std::memory_order_release);
        });
        m_reads.push_back(std::move(read));
    }
    if (!m_reads.empty())
        m_readPoll.start();
}

bool MotionPlayer::isLoading() const
{
    return std::any_of(m_reads.begin(), m_reads.end(),
                       [this](const auto &read) { return read->generation == m_generation; });
}

void MotionPlayer::collectReads()
{
    bool shown = false;
    for (auto it = m_reads.begin(); it != m_reads.end();) {
        FigureRead &read = **it;
        if (!read.done.load(std::memory_order_acquire)) {
            ++it;
            continue;
        }
        read.thread.join(); // already at its end
        if (read.generation == m_generation) {
            if (read.loaded.error.isEmpty())
                read.view->setFigure(std::move(read.loaded.figure), read.loaded.title);
            else
                read.view->setMessage(tr("Cannot be shown in 3-D: %1").arg(read.loaded.error));
            shown = true;
        }
        it = m_reads.erase(it);
    }
    if (m_reads.empty())
        m_readPoll.stop();
    if (shown && !isLoading()) {
        seek(0.0);
        emit figuresLoaded();
    }
}

void MotionPlayer::plotChannelsOf(int take)
{
    if (take < 0 || take >= int(m_takes.size())) {
        m_plot->setChannels({}, 0.0);
        return;
    }
    const Take &shown = m_takes[std::size_t(take)];
    QStringList names;
    for (const std::string &name : shown.channelNames)
        names << QString::fromStdString(name);
    m_plot->setChannels(names, shown.frameRate);
    m_plot->showTake(shown.frames, shown.frameRate);
    m_plot->setCursorSeconds(m_seconds);
}

double MotionPlayer::duration() const
{
    double longest = 0.0;
    for (const MotionView *view : m_views)
        longest = std::max(longest, view->duration());
    return longest;
}

void MotionPlayer::play()
{
    if (m_seconds >= duration())
        m_seconds = 0.0; // from the start again
    m_playedFrom = m_seconds;
    m_elapsed.start();
    m_clock.start();
    m_play->setText(tr("&Pause"));
}

void MotionPlayer::pause()
{
    m_clock.stop();
    m_play->setText(tr("&Play"));
}

void MotionPlayer::seek(double seconds)
{
    m_seconds = std::clamp(seconds, 0.0, duration());
    if (isPlaying()) {
        m_playedFrom = m_seconds;
        m_elapsed.restart();
    }
    showPosition();
}

void MotionPlayer::tick()
{
    // The time comes from the clock, not from counting ticks: a late tick skips frames instead of slowing the take.
    const double speed = m_speed->currentData().toDouble();
    m_seconds = std::min(m_playedFrom + speed * double(m_elapsed.elapsed()) / 1000.0, duration());
    showPosition();
    if (m_seconds >= duration())
        pause();
}

void MotionPlayer::showPosition()
{
    for (MotionView *view : m_views)
        view->setTime(m_seconds);
    m_plot->setCursorSeconds(m_seconds);
    const QSignalBlocker quiet(m_slider);
    m_slider->setRange(0, int(std::lround(duration() * kSliderSteps)));
    m_slider->setValue(int(std::lround(m_seconds * kSliderSteps)));
    m_time->setText(tr("%1 / %2 s").arg(m_seconds, 0, 'f', 2).arg(duration(), 0, 'f', 2));
}

} // namespace motiondex
