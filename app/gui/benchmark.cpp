// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "benchmark.h"

#include "capture_controller.h"
#include "library_session.h"
#include "main_window.h"
#include "motion_player.h"
#include "motion_view.h"
#include "practice_panel.h"
#include "segmentation_study.h"
#include "synthetic_motion.h"
#include "take_loader.h"

#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QEventLoop>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtConcurrent>
#include <QTemporaryDir>
#include <QTextStream>
#include <QTimer>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <numbers>

namespace motiondex {

namespace {

qint64 threadCpuNs()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return qint64(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

// The longest time the GUI thread did not get back to its event loop, measured
// by a 1 ms timer: every gap beyond its interval is time the loop was blocked.
class GapMeter : public QObject
{
public:
    GapMeter()
    {
        m_timer.setTimerType(Qt::PreciseTimer);
        m_timer.setInterval(1);
        connect(&m_timer, &QTimer::timeout, this, [this] {
            const qint64 now = m_clock.nsecsElapsed();
            const qint64 cpu = threadCpuNs();
            if (m_last > 0 && (now - m_last) / 1e6 > m_maxGapMs) {
                m_maxGapMs = (now - m_last) / 1e6;
                m_maxGapCpuMs = (cpu - m_lastCpu) / 1e6;
            }
            if (m_last > 0 && qEnvironmentVariableIsSet("MOTIONDEX_BENCH_TRACE") && (now - m_last) > 8000000) {
                timespec mono{};
                clock_gettime(CLOCK_MONOTONIC, &mono);
                std::fprintf(
                    stderr, "gap %.2f ms (GUI thread on CPU %.2f ms) at %.1f ms, ends at monotonic %ld.%09ld\n",
                    (now - m_last) / 1e6, (cpu - m_lastCpu) / 1e6, now / 1e6, long(mono.tv_sec), long(mono.tv_nsec));
            }
            m_last = now;
            m_lastCpu = cpu;
        });
    }
    void start(const char *phase)
    {
        if (qEnvironmentVariableIsSet("MOTIONDEX_BENCH_TRACE"))
            std::fprintf(stderr, "-- %s\n", phase);
        m_maxGapMs = 0;
        m_clock.start();
        m_last = 1; // the phase's start counts as a tick: work done before the first tick is a gap too
        m_lastCpu = threadCpuNs();
        m_timer.start();
    }
    double stop()
    {
        // So is the work after the last tick: a phase whose work runs before the
        // loop gets back to its timer would otherwise measure nothing.
        m_maxGapMs = std::max(m_maxGapMs, (m_clock.nsecsElapsed() - m_last) / 1e6);
        m_timer.stop();
        return m_maxGapMs;
    }

private:
    QTimer m_timer;
    QElapsedTimer m_clock;
    qint64 m_last = 0;
    qint64 m_lastCpu = 0;
    double m_maxGapMs = 0;
    double m_maxGapCpuMs = 0;
};

// Waits as QApplication::exec() does: asleep in the event loop until an event
// arrives (the gap meter's 1 ms timer, or at the latest this 2 ms poll timer).
// It used to spin in processEvents(AllEvents, 5), which returns at once when
// nothing is pending: the GUI thread then used a whole core, took it from the
// worker and the query thread on a 2-core machine, and was preempted by the
// scheduler like any CPU hog, which the gap meter counted as GUI stalls. The
// meter itself is unchanged.
bool waitFor(const std::function<bool()> &done, int timeoutMs)
{
    QElapsedTimer t;
    t.start();
    QTimer poll;
    poll.start(2);
    while (!done()) {
        if (t.elapsed() > timeoutMs)
            return false;
        QApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents);
    }
    return true;
}

} // namespace

int runBenchmark(const QElapsedTimer &sinceProcessStart, const QString &jsonFile, int takeCount,
                 const QString &playFile)
{
    QTemporaryDir dir;
    MainWindowOptions options;
    options.libraryPath = dir.filePath(QStringLiteral("benchmark.motiondex"));
    options.seedDemoLibrary = false;
    options.useSettings = false;
    MainWindow window(options);
    window.show();
    waitFor([&] { return window.isLibraryReady(); }, 10000);
    LibrarySession *session = window.session();
    auto indexed = [session] { return session->summary().stats.takes; };
    auto upToDate = [session] { return session->summary().state == IndexSummary::State::UpToDate; };
    QApplication::processEvents();
    const double startupMs = sinceProcessStart.nsecsElapsed() / 1e6;

    // Generated off the GUI thread: making the takes is not what is measured.
    SyntheticGestureOptions synth;
    synth.classes = std::max(1, takeCount / 100);
    synth.takesPerClass = std::max(1, takeCount / synth.classes);
    auto future = QtConcurrent::run([synth] { return makeSyntheticGestureLibrary(synth); });
    waitFor([&] { return future.isFinished(); }, 600000);
    // Moved out, not copied: a copy would put gigabytes of frames into the GUI thread's heap.
    std::vector<Take> takes = future.takeResult();
    const std::size_t takeTotal = takes.size();

    GapMeter gaps;

    // Bulk enroll of the whole library (store + signatures + first build).
    QElapsedTimer t;
    t.start();
    gaps.start("bulk enroll");
    window.enrollTakes(std::move(takes), QStringLiteral("benchmark")); // as an import does: the frames go to the worker
    waitFor([&] { return indexed() >= takeTotal && upToDate(); }, 900000);
    const double enrollGap = gaps.stop();
    const double enrollMs = t.nsecsElapsed() / 1e6;

    // Single enrolls into the big index (the recording workflow).
    std::vector<Take> singles; // made before the phase: making them is not what is measured
    for (int i = 0; i < 20; ++i)
        singles.push_back(makeSyntheticGesture(i % synth.classes, 500 + i, synth));
    t.restart();
    gaps.start("single enrolls");
    const std::size_t before = indexed();
    // One after another, as recordings are enrolled: each is in the index before the next.
    for (std::size_t i = 0; i < singles.size(); ++i) {
        window.enrollTakes({std::move(singles[i])}, QStringLiteral("benchmark"));
        waitFor([&] { return indexed() >= before + i + 1; }, 120000);
    }
    const double singleGap = gaps.stop();
    const double singleMs = t.nsecsElapsed() / 1e6 / 20;

    // Re-parameterise: a full rebuild in the worker. Twenty takes into a large
    // library stay in the overlay (Pending: the library re-derives after 10%
    // new takes), so this waits for no derivation to run, not for UpToDate.
    waitFor([session] { return session->summary().state != IndexSummary::State::Rebuilding; }, 600000);
    IndexParams params = session->params();
    params.epsilon = params.epsilon * 0.8;
    const quint64 generation = session->summary().generation;
    t.restart();
    gaps.start("rebuild");
    session->applyParams(params);
    waitFor([&] { return session->summary().generation > generation && upToDate(); }, 600000);
    const double rebuildGap = gaps.stop();
    const double rebuildMs = session->summary().buildMs;

    // Live matching of a 100 Hz, 22-channel replay.
    Take stream = makeSyntheticGesture(3, 900, synth);
    window.showTab(MainWindow::RecordTab);
    window.startReplay(stream, true);
    waitFor([&] { return window.rankingUpdates() > 0; }, 5000);
    const quint64 rankingsBefore = window.rankingUpdates();
    double worstLatency = 0, sumLatency = 0;
    int latencySamples = 0;
    QObject::connect(&window, &MainWindow::matchesUpdated, &window, [&] {
        worstLatency = std::max(worstLatency, window.lastLatencyMs());
        sumLatency += window.lastLatencyMs();
        ++latencySamples;
    });
    gaps.start("streaming");
    t.restart();
    const int streamMs = 4000;
    waitFor([&] { return t.elapsed() >= streamMs; }, streamMs + 1000);
    const double streamGap = gaps.stop();
    const double rankingsPerSecond = (window.rankingUpdates() - rankingsBefore) / (t.nsecsElapsed() / 1e9);
    window.stopSource();
    const double meanLatency = latencySamples ? sumLatency / latencySamples : 0;

    struct Row
    {
        std::string name;
        double value;
        const char *unit;
        const char *goal;
        bool ok;
    };
    std::vector<Row> rows = {
        {"start-up to usable window", startupMs, "ms", "< 1000", startupMs < 1000},
        {"bulk enroll (store+index) wall time", enrollMs, "ms", "-", true},
        {"longest GUI gap during bulk enroll", enrollGap, "ms", "< 16", enrollGap < 16},
        {"single enroll into index", singleMs, "ms", "-", true},
        {"longest GUI gap during single enrolls", singleGap, "ms", "< 16", singleGap < 16},
        {"rebuild (background derivation time)", rebuildMs, "ms", "-", true},
        {"longest GUI gap during rebuild", rebuildGap, "ms", "< 16", rebuildGap < 16},
        {"ranking updates per second", rankingsPerSecond, "/s", ">= 20", rankingsPerSecond >= 20},
        {"last sample -> ranking, mean", meanLatency, "ms", "< 50", meanLatency < 50},
        {"last sample -> ranking, worst", worstLatency, "ms", "< 50", worstLatency < 50},
        {"longest GUI gap while streaming", streamGap, "ms", "< 16", streamGap < 16},
    };

    // Practice: three attempts at one gesture with pauses, replayed live on the
    // Practice tab and cut by motion; from the cut (the attempt's end as the
    // segmenter knows it: 0.25 s of stillness after the motion) to the verdict shown.
    {
        window.showTab(MainWindow::PracticeTab);
        PracticePanel *practice = window.practicePanel();
        practice->setTarget(QString::fromStdString(syntheticGestureName(3)));
        practice->findChild<QCheckBox *>(QStringLiteral("practiceCutByMotion"))->setChecked(true);
        std::vector<Take> performed;
        for (int i = 0; i < 3; ++i) {
            // From rest and back to it, as a performed sign is: the gesture's
            // course about its first frame, faded in and out by a raised cosine.
            Take gesture = makeSyntheticGesture(3, 950 + i, synth);
            const Eigen::RowVectorXd rest = gesture.frames.row(0);
            const Eigen::Index n = gesture.frames.rows();
            for (Eigen::Index r = 0; r < n; ++r) {
                const double fade = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * double(r) / double(n - 1));
                gesture.frames.row(r) = rest + fade * (gesture.frames.row(r) - rest);
            }
            performed.push_back(std::move(gesture));
        }
        Take joined = performed.front();
        joined.frames = joinWithPauses(performed, synth.frameRate, 1.0).frames;
        std::vector<qint64> cutAt;
        std::vector<double> latencies;
        QElapsedTimer clock;
        clock.start();
        const auto cut = QObject::connect(window.capture(), &CaptureController::recordingFinished, &window,
                                          [&](const Take &) { cutAt.push_back(clock.nsecsElapsed()); });
        const auto shown = QObject::connect(practice, &PracticePanel::attemptGraded, &window, [&] {
            const std::size_t n = latencies.size();
            if (n < cutAt.size())
                latencies.push_back((clock.nsecsElapsed() - cutAt[n]) / 1e6);
        });
        const std::size_t before = practice->attempts().size();
        window.startReplay(joined, false);
        waitFor([&] { return !window.capture()->isRunning() && practice->attempts().size() >= before + cutAt.size(); },
                60000);
        QObject::disconnect(cut);
        QObject::disconnect(shown);
        const double worst = latencies.empty() ? 0.0 : *std::max_element(latencies.begin(), latencies.end());
        rows.push_back({"practice attempts cut by motion (of 3)", double(cutAt.size()), "", "3", cutAt.size() == 3});
        rows.push_back(
            {"attempt cut -> verdict shown, worst", worst, "ms", "< 100", !latencies.empty() && worst < 100});
        window.showTab(MainWindow::RecordTab);
    }

    // The 3-D view playing a take at 1x, its channel plot's cursor moving with it.
    if (!playFile.isEmpty()) {
        auto read = QtConcurrent::run([file = playFile.toStdString()] { return loadTake(file); });
        waitFor([&] { return read.isFinished(); }, 60000);
        Take take;
        try {
            take = read.takeResult();
        } catch (const std::exception &e) {
            std::fprintf(stderr, "--play %s: %s\n", qPrintable(playFile), e.what());
            return 1;
        }
        MotionPlayer player(&window);
        player.showTakes({take});
        player.show();
        waitFor([&] { return !player.isLoading(); }, 60000);
        const MotionFigure &figure = player.views().front()->figure();
        if (figure.frameCount() < 2) {
            std::fprintf(stderr, "--play %s: no figure to play\n", qPrintable(playFile));
            return 1;
        }
        quint64 updates = 0;
        Eigen::Index lastFrame = -1;
        QTimer frameWatch; // counts the frames the view moved to, as a viewer sees them
        QObject::connect(&frameWatch, &QTimer::timeout, &player, [&] {
            const Eigen::Index now = player.views().front()->frame();
            updates += now != lastFrame ? 1 : 0;
            lastFrame = now;
        });
        gaps.start("3-D playback");
        t.restart();
        player.play();
        frameWatch.start(1);
        waitFor([&] { return !player.isPlaying(); }, int(1000 * player.duration()) + 10000);
        frameWatch.stop();
        const double playGap = gaps.stop();
        const double wallSeconds = t.nsecsElapsed() / 1e9;
        const double speed = player.duration() / wallSeconds;
        const double shownPerSecond = updates / wallSeconds;
        const double wanted = std::min(figure.frameRate, 60.0); // a screen shows at most ~60 a second
        const std::string what =
            QStringLiteral("%1 points, %2 Hz").arg(figure.pointCount()).arg(figure.frameRate).toStdString();
        rows.push_back({"3-D playback speed (" + what + ")", speed, "x", "0.95-1.05", std::abs(speed - 1.0) <= 0.05});
        rows.push_back({"3-D frames shown per second", shownPerSecond, "/s", ">= 0.9 min(rate,60)",
                        shownPerSecond >= 0.9 * wanted});
        rows.push_back({"longest GUI gap during 3-D playback", playGap, "ms", "< 16", playGap < 16});
    }
    std::printf("MotionDex GUI benchmark: %zu takes, %d channels, stream %.0f Hz\n", indexed(), synth.attributes,
                synth.frameRate);
    std::printf("%-40s %12s %-4s %-8s %s\n", "measure", "value", "", "goal", "");
    QJsonObject object;
    object[QStringLiteral("takes")] = qint64(indexed());
    bool allOk = true;
    for (const Row &r : rows) {
        std::printf("%-40s %12.2f %-4s %-8s %s\n", r.name.c_str(), r.value, r.unit, r.goal, r.ok ? "ok" : "MISSED");
        object[QString::fromStdString(r.name)] = r.value;
        allOk = allOk && r.ok;
    }
    object[QStringLiteral("allGoalsMet")] = allOk;
    const QByteArray json = QJsonDocument(object).toJson(QJsonDocument::Indented);
    std::printf("%s\n", json.constData());
    if (!jsonFile.isEmpty()) {
        QFile out(jsonFile);
        if (out.open(QIODevice::WriteOnly))
            out.write(json);
    }
    std::fflush(stdout);
    return 0;
}

} // namespace motiondex
