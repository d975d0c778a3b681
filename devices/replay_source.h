// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "motion_source.h"

#include <take.h>
#include <take_reader.h>

#include <QFutureWatcher>

#include <atomic>
#include <memory>
#include <optional>

class QThread;

namespace motiondex {

struct ReplayLoadResult
{
    std::shared_ptr<const Take> take;
    QString error;
};

// Plays a take at its frame rate, optionally looping: the source for demos,
// tests and the embedded default. A file is read off the GUI thread
// (QtConcurrent, through ReaderRegistry, so any format the core reads); frames
// are emitted from a worker thread paced by the steady clock (frame i is due
// at start + i / rate, so timer jitter never accumulates into drift).
class ReplaySource final : public MotionSource
{
    Q_OBJECT

public:
    // From a take file; call load() (or start(), which loads first).
    explicit ReplaySource(const QString &file, const ReadOptions &options = {}, QObject *parent = nullptr);
    // From a take in memory (synthetic demo takes); ready at once.
    explicit ReplaySource(Take take, QObject *parent = nullptr);
    ~ReplaySource() override;

    // Starts loading in the background; loaded() or errorOccurred() follows.
    void load();
    bool isLoaded() const { return m_take != nullptr; }
    const Take *take() const { return m_take.get(); }

    void setLooping(bool looping) { m_looping = looping; }
    bool isLooping() const { return m_looping; }
    // Used when the take does not carry a rate.
    void setFallbackRate(double framesPerSecond) { m_fallbackRate = framesPerSecond; }

    QString name() const override;
    QStringList channelNames() const override;
    double nominalRate() const override;
    // Before the take is loaded, start() loads it and starts when it is ready.
    bool start() override;
    void stop() override;

    quint64 framesPlayed() const { return m_framesPlayed.load(); }

signals:
    void loaded();
    // The last frame was played and looping is off; the state becomes Stopped.
    void endOfTake();
    // Looping: playback went back to the first frame.
    void looped(int count);

private:
    void onLoadFinished();
    void play(quint64 generation);
    void onPlaybackEnded(quint64 generation);
    void startThread();

    QString m_file;
    ReadOptions m_options;
    std::shared_ptr<const Take> m_take;
    std::unique_ptr<QFutureWatcher<ReplayLoadResult>> m_watcher;
    bool m_startWhenLoaded = false;
    std::atomic<bool> m_looping{false};
    double m_fallbackRate = 100.0;

    QThread *m_thread = nullptr;
    std::atomic<bool> m_stopRequested{false};
    std::atomic<quint64> m_framesPlayed{0};
    quint64 m_generation = 0;
};

} // namespace motiondex
