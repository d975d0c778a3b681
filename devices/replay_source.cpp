// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "replay_source.h"

#include <input_error.h>
#include <reader_registry.h>

#include <QFileInfo>
#include <QtConcurrent/QtConcurrentRun>
#include <QThread>

#include <chrono>
#include <thread>

namespace motiondex {

ReplaySource::ReplaySource(const QString &file, const ReadOptions &options, QObject *parent)
    : MotionSource(parent)
    , m_file(file)
    , m_options(options)
{
    m_fallbackRate = options.defaultFrameRate > 0 ? options.defaultFrameRate : 100.0;
}

ReplaySource::ReplaySource(Take take, QObject *parent)
    : MotionSource(parent)
    , m_take(std::make_shared<const Take>(std::move(take)))
{}

ReplaySource::~ReplaySource()
{
    stop();
    if (m_watcher)
        m_watcher->waitForFinished();
}

QString ReplaySource::name() const
{
    if (!m_file.isEmpty())
        return QFileInfo(m_file).fileName();
    if (m_take && !m_take->label.empty())
        return QString::fromStdString(m_take->label);
    return QStringLiteral("Replay");
}

QStringList ReplaySource::channelNames() const
{
    QStringList names;
    if (!m_take)
        return names;
    for (Eigen::Index c = 0; c < m_take->attributeCount(); ++c) {
        names << (std::size_t(c) < m_take->channelNames.size() && !m_take->channelNames[c].empty()
                      ? QString::fromStdString(m_take->channelNames[c])
                      : QStringLiteral("Channel %1").arg(c + 1));
    }
    return names;
}

double ReplaySource::nominalRate() const
{
    return m_take && m_take->frameRate > 0 ? m_take->frameRate : m_fallbackRate;
}

void ReplaySource::load()
{
    if (m_take || m_watcher)
        return;
    m_watcher = std::make_unique<QFutureWatcher<ReplayLoadResult>>();
    connect(m_watcher.get(), &QFutureWatcherBase::finished, this, &ReplaySource::onLoadFinished);
    const QString file = m_file;
    const ReadOptions options = m_options;
    // Errors travel in the result: QFuture's exception transport would need
    // InputError to derive from QException.
    m_watcher->setFuture(QtConcurrent::run([file, options] {
        ReplayLoadResult result;
        try {
            result.take = std::make_shared<const Take>(ReaderRegistry::instance().read(file.toStdString(), options));
        } catch (const std::exception &e) {
            result.error = QString::fromStdString(e.what());
        }
        return result;
    }));
}

void ReplaySource::onLoadFinished()
{
    const ReplayLoadResult result = m_watcher->result();
    m_watcher.reset();
    std::shared_ptr<const Take> take = result.take;
    if (!take || take->frameCount() == 0) {
        reportError(take ? QStringLiteral("%1: the take has no frames").arg(m_file) : result.error);
        setState(State::Error);
        m_startWhenLoaded = false;
        return;
    }
    m_take = std::move(take);
    emit loaded();
    if (m_startWhenLoaded) {
        m_startWhenLoaded = false;
        startThread();
    }
}

bool ReplaySource::start()
{
    if (m_thread)
        return true;
    if (!m_take) {
        if (m_file.isEmpty())
            return false;
        m_startWhenLoaded = true;
        load();
        return true;
    }
    if (m_take->frameCount() == 0) {
        reportError(QStringLiteral("the take has no frames"));
        setState(State::Error);
        return false;
    }
    startThread();
    return true;
}

void ReplaySource::startThread()
{
    m_stopRequested = false;
    resetRate();
    const quint64 generation = ++m_generation;
    m_thread = QThread::create([this, generation] { play(generation); });
    m_thread->setObjectName(QStringLiteral("replay"));
    m_thread->start();
    setState(State::Running);
}

void ReplaySource::stop()
{
    m_startWhenLoaded = false;
    if (!m_thread)
        return;
    m_stopRequested = true;
    m_thread->wait();
    delete m_thread;
    m_thread = nullptr;
    setState(State::Stopped);
}

void ReplaySource::onPlaybackEnded(quint64 generation)
{
    // A stop() and start() may have come between the end and this call.
    if (!m_thread || generation != m_generation)
        return;
    m_thread->wait();
    delete m_thread;
    m_thread = nullptr;
    setState(State::Stopped);
    emit endOfTake();
}

void ReplaySource::play(quint64 generation)
{
    using Clock = std::chrono::steady_clock;
    const std::shared_ptr<const Take> take = m_take;
    const double rate = nominalRate();
    const auto period = std::chrono::duration<double>(1.0 / rate);
    const Eigen::Index frames = take->frameCount();
    const Eigen::Index columns = take->attributeCount();
    std::vector<double> values(static_cast<std::size_t>(columns));
    int loops = 0;

    auto start = Clock::now();
    Eigen::Index frame = 0;
    quint64 due = 0; // frames since `start`
    while (!m_stopRequested.load(std::memory_order_relaxed)) {
        const auto when = start + std::chrono::duration_cast<Clock::duration>(period * double(due));
        // Sleep in short slices so that stop() never waits a whole period of
        // a slow take.
        for (auto now = Clock::now(); now < when && !m_stopRequested; now = Clock::now())
            std::this_thread::sleep_for(std::min<Clock::duration>(when - now, std::chrono::milliseconds(20)));
        if (m_stopRequested)
            break;
        // After a long stall (suspend, debugger) restart the schedule rather
        // than bursting the backlog out at once.
        if (Clock::now() - when > std::chrono::seconds(1)) {
            start = Clock::now();
            due = 0;
        }
        for (Eigen::Index c = 0; c < columns; ++c)
            values[std::size_t(c)] = take->frames(frame, c);
        pushFrame(monotonicNowNs(), values.data(), values.size());
        ++m_framesPlayed;
        ++due;
        if (++frame == frames) {
            if (!m_looping) {
                post([this, generation] { onPlaybackEnded(generation); });
                return;
            }
            frame = 0;
            ++loops;
            post([this, loops] { emit looped(loops); });
        }
    }
}

} // namespace motiondex
