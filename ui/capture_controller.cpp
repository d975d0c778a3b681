// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "capture_controller.h"

#include "demo_library.h"
#include "device_monitor.h"
#include "hid_glove_source.h"
#include "replay_source.h"

#include <QtConcurrent>

namespace motiondex {

CaptureController::CaptureController(QObject *parent)
    : QObject(parent)
{
    m_synthesis.setMaxThreadCount(1);
    m_synthesis.setObjectName(QStringLiteral("demo synthesis"));
    connect(&m_demo, &QFutureWatcherBase::finished, this, [this] {
        m_starting = false;
        if (m_demo.future().resultCount() > 0)
            startReplay(m_demo.result(), true);
    });
    rebuildSources({});
    // Every HID device, on the monitor's thread; plugged-in gloves appear as they come.
    m_devices = new DeviceMonitor(this);
    connect(m_devices, &DeviceMonitor::devicesChanged, this, &CaptureController::rebuildSources);
    connect(m_devices, &DeviceMonitor::enumerationFailed, this,
            [this](const QString &error) { emit message(tr("HID devices cannot be listed: %1").arg(error)); });
    m_devices->start();
}

CaptureController::~CaptureController()
{
    m_demo.waitForFinished();
    if (m_source)
        m_source->stop();
}

void CaptureController::rebuildSources(const QList<HidDeviceInfo> &devices)
{
    m_sources.clear();
    for (int c = 0; c < demoClassCount(); ++c)
        m_sources.append({QStringLiteral("demo:%1").arg(c),
                          tr("Demo replay: %1").arg(QString::fromStdString(syntheticGestureName(c)))});
    m_sources.append({QStringLiteral("file"), tr("Replay a take file…")});
    for (const HidDeviceInfo &info : devices)
        m_sources.append({QStringLiteral("hid:") + HidDeviceAddress::fromInfo(info).toString(),
                          tr("HID: %1").arg(info.displayName())});
    if (devices.isEmpty())
        m_sources.append({QString(), tr("HID glove: none connected (plug one in; it appears here)")});
    emit sourcesChanged();
}

bool CaptureController::isRunning() const
{
    return m_source && m_source->state() == MotionSource::State::Running;
}

bool CaptureController::start(const QString &key)
{
    if (key.startsWith(QLatin1String("demo:"))) {
        stop();
        m_starting = true;
        const int cls = key.mid(5).toInt();
        m_demo.setFuture(QtConcurrent::run(&m_synthesis, [cls] { return demoReplayTake(cls); }));
        emit stateChanged(false, tr("Preparing the demo replay…"));
        return true;
    }
    if (key.startsWith(QLatin1String("hid:"))) {
        const auto address = HidDeviceAddress::parse(key.mid(4));
        if (!address) {
            emit message(tr("%1 is not a device address.").arg(key.mid(4)));
            return false;
        }
        stop();
        auto hid = std::make_unique<HidGloveSource>(*address);
        if (!hid->open()) {
            emit stateChanged(false, hid->errorString());
            emit message(hid->errorString());
            return false;
        }
        const QString title = hid->name();
        adopt(std::move(hid), title);
        return true;
    }
    if (key.isEmpty())
        emit message(tr("No HID glove is connected. Plug one in, or choose a demo replay."));
    return false;
}

void CaptureController::startFile(const QString &file, const ReadOptions &options)
{
    stop();
    auto replay = std::make_unique<ReplaySource>(file, options);
    ReplaySource *raw = replay.get();
    // The file is read on the replay's own thread; channels are known once it has loaded.
    connect(raw, &ReplaySource::loaded, this, [this, raw] {
        m_channels = raw->channelNames();
        m_rate = raw->nominalRate() > 0 ? raw->nominalRate() : 100.0;
        restartSegmenter(); // for these channels, now that they are known
        emit sourceStarted(m_channels, m_rate, m_title);
    });
    adopt(std::move(replay), tr("replay of %1").arg(QFileInfo(file).fileName()));
}

void CaptureController::startReplay(const Take &take, bool loop)
{
    stop();
    auto replay = std::make_unique<ReplaySource>(take);
    replay->setLooping(loop);
    adopt(std::move(replay), tr("replay of \"%1\"").arg(QString::fromStdString(take.label)));
}

void CaptureController::adopt(std::unique_ptr<MotionSource> source, const QString &title)
{
    m_source = std::move(source);
    m_title = title;
    m_channels = m_source->channelNames();
    m_rate = m_source->nominalRate() > 0 ? m_source->nominalRate() : 100.0;
    m_window.clear();
    restartSegmenter();
    connect(m_source.get(), &MotionSource::framesAvailable, this, &CaptureController::onFramesAvailable);
    connect(m_source.get(), &MotionSource::stateChanged, this, &CaptureController::onSourceState);
    connect(m_source.get(), &MotionSource::errorOccurred, this, [this](const QString &m) { emit message(m); });
    emit sourceStarted(m_channels, m_rate, m_title);
    m_source->start();
    onSourceState();
}

void CaptureController::stop()
{
    if (!m_source)
        return;
    m_source->stop();
    onFramesAvailable(); // what was produced before the stop
    if (m_recording)
        setRecording(false);
    m_source.reset();
    restartSegmenter();
    emit stateChanged(false, tr("Source stopped."));
}

void CaptureController::onSourceState()
{
    if (!m_source)
        return;
    const auto state = m_source->state();
    const bool running = state == MotionSource::State::Running;
    QString status;
    switch (state) {
    case MotionSource::State::Running:
        status = tr("%1 — %2 channels at %3 Hz").arg(m_source->name()).arg(m_channels.size()).arg(m_rate);
        break;
    case MotionSource::State::Stopped: status = tr("%1 ended.").arg(m_source->name()); break;
    case MotionSource::State::Disconnected:
        status = tr("%1 disconnected; the recording so far is kept.").arg(m_source->name());
        break;
    case MotionSource::State::Error: status = m_source->errorString(); break;
    }
    emit stateChanged(running, status);
    // A source that ends or drops out mid-recording: keep the take so far.
    if (!running && m_recording) {
        onFramesAvailable();
        setRecording(false);
    }
    // And an attempt under way when the stream ends is an attempt (a replayed session's last sign).
    if (!running && m_segmenter && m_segmenter->inAttempt()) {
        onFramesAvailable();
        if (const auto attempt = m_segmenter->flush())
            emit recordingFinished(takeOf(*attempt, tr("attempt %1 cut by motion").arg(++m_attemptsCut)));
        emit motionChanged(false);
    }
}

void CaptureController::setWindowFrames(int frames)
{
    m_windowFrames = std::max(kMinimumWindow, frames);
}

void CaptureController::onFramesAvailable()
{
    if (!m_source)
        return;
    const std::vector<TimedFrame> frames = m_source->drain();
    if (frames.empty())
        return;
    for (const TimedFrame &f : frames) {
        m_window.push_back(f.values);
        if (m_recording)
            m_recorded.push_back(f.values);
        if (m_segmenter && int(f.values.size()) == int(m_channels.size())) {
            const bool wasMoving = m_segmenter->inAttempt();
            const auto attempt = m_segmenter->push(f.values.data());
            if (attempt)
                emit recordingFinished(takeOf(*attempt, tr("attempt %1 cut by motion").arg(++m_attemptsCut)));
            if (m_segmenter->inAttempt() != wasMoving)
                emit motionChanged(m_segmenter->inAttempt());
        }
    }
    while (int(m_window.size()) > m_windowFrames)
        m_window.pop_front();
    emit framesArrived(frames);
    const int needed = std::min(m_windowFrames, kMinimumWindow);
    if (int(m_window.size()) < needed) {
        emit windowTooShort(int(m_window.size()), needed);
        return;
    }
    const Eigen::Index cols = Eigen::Index(m_window.front().size());
    Eigen::MatrixXd w(Eigen::Index(m_window.size()), cols);
    for (std::size_t r = 0; r < m_window.size(); ++r)
        for (Eigen::Index c = 0; c < cols; ++c)
            w(Eigen::Index(r), c) = c < Eigen::Index(m_window[r].size()) ? m_window[r][std::size_t(c)] : 0.0;
    emit windowReady(w, frames.back().timestampNs);
}

void CaptureController::setRecording(bool on)
{
    if (on == m_recording)
        return;
    if (on) {
        if (!m_source && !m_starting) {
            emit message(tr("Start a source before recording."));
            emit recordingChanged(false);
            return;
        }
        m_recorded.clear();
        m_recording = true;
        emit recordingChanged(true);
        return;
    }
    m_recording = false;
    emit recordingChanged(false);
    finishRecording();
}

void CaptureController::finishRecording()
{
    if (m_recorded.empty()) {
        emit message(tr("Nothing was recorded."));
        return;
    }
    const Eigen::Index cols = Eigen::Index(m_recorded.front().size());
    Eigen::MatrixXd frames(Eigen::Index(m_recorded.size()), cols);
    for (std::size_t r = 0; r < m_recorded.size(); ++r)
        for (Eigen::Index c = 0; c < cols; ++c)
            frames(Eigen::Index(r), c) = c < Eigen::Index(m_recorded[r].size()) ? m_recorded[r][std::size_t(c)] : 0.0;
    m_recorded.clear();
    emit recordingFinished(takeOf(frames, QString()));
}

Take CaptureController::takeOf(const Eigen::MatrixXd &frames, const QString &how) const
{
    Take take;
    take.frames = frames;
    for (const QString &n : m_channels)
        take.channelNames.push_back(n.toStdString());
    take.frameRate = m_rate;
    take.source = m_source ? m_source->name().toStdString() : std::string("recording");
    if (!how.isEmpty())
        take.source += " (" + how.toStdString() + ")";
    return take;
}

void CaptureController::setCuttingByMotion(bool on, const Eigen::VectorXd &weights, const SegmenterOptions &options)
{
    if (on == m_cutByMotion && weights.size() == m_motionWeights.size() && weights == m_motionWeights
        && options == m_segmenterOptions)
        return;
    m_cutByMotion = on;
    m_motionWeights = weights;
    m_segmenterOptions = options;
    restartSegmenter();
}

void CaptureController::restartSegmenter()
{
    const bool wasMoving = m_segmenter && m_segmenter->inAttempt();
    m_segmenter.reset();
    if (m_cutByMotion && m_source && !m_channels.isEmpty()) {
        const bool fits = m_motionWeights.size() == m_channels.size();
        m_segmenter.emplace(int(m_channels.size()), m_rate, fits ? m_motionWeights : Eigen::VectorXd(),
                            m_segmenterOptions);
    }
    if (wasMoving)
        emit motionChanged(false); // an attempt under way is dropped
}

} // namespace motiondex
