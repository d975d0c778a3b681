// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "hid_device_info.h"
#include "library_types.h" // declares Take as a metatype, for the signals
#include "motion_segmenter.h"
#include "motion_source.h"
#include "take.h"
#include "timed_frame.h"

#include <QFutureWatcher>
#include <QObject>
#include <QThreadPool>

#include <deque>
#include <memory>
#include <optional>

namespace motiondex {

class DeviceMonitor;
struct ReadOptions;

// The capture side of the application, apart from any library (model:
// PlotJuggler's streamers): which sources exist (demo replays, a file or take
// replay, every HID device the DeviceMonitor sees, hot-plugged ones
// included), the running source, the window of recent frames live matching
// queries, and a recording. Widgets show it; they hold no capture state.
class CaptureController : public QObject
{
    Q_OBJECT

public:
    struct SourceItem
    {
        QString key; // "demo:N", "file", "hid:ADDRESS", or "" for an entry that cannot start
        QString title;
    };

    explicit CaptureController(QObject *parent = nullptr);
    ~CaptureController() override;

    QList<SourceItem> sources() const { return m_sources; }
    // Starts the source a key names; a demo replay is synthesised off the GUI
    // thread first. False (with message()) when it cannot start.
    bool start(const QString &key);
    void startFile(const QString &file, const ReadOptions &options);
    void startReplay(const Take &take, bool loop);
    void stop();
    bool isRunning() const;
    bool isStarting() const { return m_starting; }
    MotionSource *source() const { return m_source.get(); }
    QStringList channelNames() const { return m_channels; }
    double rate() const { return m_rate; }

    void setRecording(bool on);
    bool isRecording() const { return m_recording; }
    // Cutting attempts by motion: while on, every attempt the segmenter finds in
    // the running source ends as a recording does (recordingFinished). `weights`
    // weigh each channel's change (the library's centred scale); empty, or of
    // another channel count, counts every channel alike. `options` are the
    // segmenter's speeds and durations (the Practice tab's settings).
    void setCuttingByMotion(bool on, const Eigen::VectorXd &weights = {}, const SegmenterOptions &options = {});
    bool isCuttingByMotion() const { return m_cutByMotion; }
    int windowFrames() const { return m_windowFrames; }
    void setWindowFrames(int frames);
    // Live windows shorter than this are not queried (their SVD says little).
    static constexpr int kMinimumWindow = 10;

signals:
    void sourcesChanged();
    void sourceStarted(const QStringList &channels, double rate, const QString &title);
    // Running, stopped, ended, disconnected or failed, in words.
    void stateChanged(bool running, const QString &status);
    void framesArrived(const std::vector<motiondex::TimedFrame> &frames);
    // A window of the newest frames to match, or why there is none yet.
    void windowReady(const Eigen::MatrixXd &window, qint64 newestSampleNs);
    void windowTooShort(int frames, int needed);
    void recordingChanged(bool on);
    void recordingFinished(const motiondex::Take &take);
    // Cutting by motion: an attempt began (true) or ended or was dropped (false).
    void motionChanged(bool moving);
    void message(const QString &text);

private:
    void adopt(std::unique_ptr<MotionSource> source, const QString &title);
    void onFramesAvailable();
    void onSourceState();
    void finishRecording();
    void restartSegmenter();
    Take takeOf(const Eigen::MatrixXd &frames, const QString &how) const;
    void rebuildSources(const QList<HidDeviceInfo> &devices);

    QList<SourceItem> m_sources;
    DeviceMonitor *m_devices = nullptr;
    std::unique_ptr<MotionSource> m_source;
    QString m_title;
    QStringList m_channels;
    double m_rate = 100.0;
    int m_windowFrames = 100;
    std::deque<std::vector<double>> m_window;
    std::vector<std::vector<double>> m_recorded;
    bool m_recording = false;
    bool m_cutByMotion = false;
    Eigen::VectorXd m_motionWeights;
    SegmenterOptions m_segmenterOptions;
    std::optional<MotionSegmenter> m_segmenter; // while cutting by motion with a source
    int m_attemptsCut = 0;
    bool m_starting = false;
    QThreadPool m_synthesis; // demo takes are made here, never on the GUI thread
    QFutureWatcher<Take> m_demo;
};

} // namespace motiondex
