// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// Cutting attempts from a stream by motion: on made-up streams whose bounds are
// exact, and on Auslan session 6 (held out: the segmenter's speeds were chosen
// on sessions 1–5) joined into one stream with pauses; and cutting a walk
// into gait cycles, on a made-up walk whose strides are known and on HuGaDB.
#include "shared_data.h"

#include "gait_cycles.h"
#include "motion_segmenter.h"
#include "segmentation_study.h"
#include "take_loader.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace motiondex;

namespace {

constexpr double kRate = 100.0;

// Rest with a little noise, one smooth movement of `seconds` starting at `at`
// seconds, rest again until `total` seconds.
Eigen::MatrixXd movementAt(double at, double seconds, double total)
{
    std::mt19937 random(7);
    std::normal_distribution<double> noise(0.0, 0.001);
    const Eigen::Index frames = Eigen::Index(total * kRate);
    Eigen::MatrixXd m(frames, 3);
    for (Eigen::Index r = 0; r < frames; ++r) {
        const double t = double(r) / kRate;
        const double phase = std::clamp((t - at) / seconds, 0.0, 1.0);
        for (Eigen::Index c = 0; c < 3; ++c)
            m(r, c) = std::sin(2 * 3.141592653589793 * phase * double(c + 1)) + noise(random);
    }
    return m;
}

} // namespace

class TestCoreSegmenter : public QObject
{
    Q_OBJECT

private slots:
    void oneMovementIsOneAttempt();
    void shortAndLongMovements();
    void endOfStreamEndsTheAttempt();
    void badArgumentsAreRefused();
    void heldOutSessionIsCutIntoItsSigns();
    void walkIsCutIntoItsStrides();
    void noCyclesWhereNothingRepeats();
    void realWalksAreCutIntoStrides();
};

void TestCoreSegmenter::oneMovementIsOneAttempt()
{
    const Eigen::MatrixXd stream = movementAt(1.0, 1.0, 3.0);
    const SegmenterOptions options;
    const auto segments = segmentStream(stream, kRate, {}, options);
    QCOMPARE(int(segments.size()), 1);
    // It starts within the lead and the onset of the movement, and ends with the
    // tail kept from the quiet time after it (and the smoothing's lag).
    const auto [first, last] = segments.front();
    QVERIFY2(first >= 100 - 10 && first <= 100 + 10, qPrintable(QString::number(first)));
    QVERIFY2(last >= 199 + 25 && last <= 199 + 25 + 15, qPrintable(QString::number(last)));
    const SegmentationScore score = scoreSegments({{100, 199 + 25}}, segments);
    QCOMPARE(score.matched, 1);
    QCOMPARE(score.spurious, 0);
    QVERIFY(score.meanIoU > 0.8);
    // The frames it returns are the stream's.
    MotionSegmenter segmenter(3, kRate);
    for (Eigen::Index r = 0; r < stream.rows(); ++r) {
        const Eigen::RowVectorXd row = stream.row(r);
        if (const auto attempt = segmenter.push(row.data())) {
            QCOMPARE(segmenter.lastStart(), first);
            QCOMPARE(*attempt, Eigen::MatrixXd(stream.middleRows(first, attempt->rows())));
        }
    }
}

void TestCoreSegmenter::shortAndLongMovements()
{
    // A twitch shorter than the minimum is not an attempt, though its lead and tail would make it long enough.
    SegmenterOptions patient;
    patient.minimumSeconds = 0.3;
    QCOMPARE(int(segmentStream(movementAt(1.0, 0.1, 2.0), kRate, {}, patient).size()), 0);
    patient.minimumSeconds = 0.1;
    QCOMPARE(int(segmentStream(movementAt(1.0, 0.1, 2.0), kRate, {}, patient).size()), 1);
    // A movement longer than the maximum is cut there, and goes on as the next attempt.
    SegmenterOptions brief;
    brief.maximumSeconds = 1.0;
    const auto cut = segmentStream(movementAt(0.5, 2.5, 4.0), kRate, Eigen::Vector3d(3, 3, 3), brief);
    QVERIFY2(cut.size() >= 2, qPrintable(QString::number(cut.size())));
    QCOMPARE(cut.front().second - cut.front().first + 1, 100LL);
    // A channel weighted 0 does not count: the same movement on it alone is rest.
    Eigen::MatrixXd onlyFirst = movementAt(1.0, 1.0, 3.0);
    onlyFirst.col(1).setZero();
    onlyFirst.col(2).setZero();
    QCOMPARE(int(segmentStream(onlyFirst, kRate, Eigen::Vector3d(0, 3, 3), {}).size()), 0);
    QCOMPARE(int(segmentStream(onlyFirst, kRate, Eigen::Vector3d(3, 3, 3), {}).size()), 1);
}

void TestCoreSegmenter::endOfStreamEndsTheAttempt()
{
    // The stream stops while the hand still moves: flush() gives the attempt so far.
    const Eigen::MatrixXd stream = movementAt(0.5, 2.0, 1.5);
    MotionSegmenter segmenter(3, kRate, Eigen::Vector3d(3, 3, 3));
    for (Eigen::Index r = 0; r < stream.rows(); ++r) {
        const Eigen::RowVectorXd row = stream.row(r);
        QVERIFY(!segmenter.push(row.data()));
    }
    QVERIFY(segmenter.inAttempt());
    const auto attempt = segmenter.flush();
    QVERIFY(attempt);
    QCOMPARE(segmenter.lastStart() + attempt->rows(), stream.rows()); // to the last frame
    QVERIFY(!segmenter.inAttempt());
    QVERIFY(!segmenter.flush());
}

void TestCoreSegmenter::badArgumentsAreRefused()
{
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MotionSegmenter(0, kRate));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MotionSegmenter(3, 0.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MotionSegmenter(3, std::nan("")));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MotionSegmenter(3, kRate, Eigen::Vector2d(1, 1)));
    // A dropped sample (NaN) is no motion, not a NaN speed.
    MotionSegmenter segmenter(3, kRate);
    const double values[3] = {0, 0, 0}, lost[3] = {std::nan(""), 0, 0};
    segmenter.push(values);
    segmenter.push(lost);
    QVERIFY(std::isfinite(segmenter.speed()));
}

// The teacher's stream: session 6's 285 signs one after another with 1 s
// pauses, speeds weighted by the spread of sessions 1–5 (the library's).
// Measured: 285 of 285 found, none spurious, mean IoU 0.82 (with the spread
// of the library file itself, `motiondex-cli segment --library`, the same).
void TestCoreSegmenter::heldOutSessionIsCutIntoItsSigns()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/tctodd6"));
    std::vector<Take> library;
    for (int session = 1; session <= 5; ++session)
        for (Take &t : loadTakes(sharedDataPath(QStringLiteral("auslan-hq/tctodd%1").arg(session)).toStdString()).takes)
            library.push_back(std::move(t));
    QCOMPARE(int(library.size()), 1425);
    std::vector<Take> attempts = loadTakes(sharedDataPath(QStringLiteral("auslan-hq/tctodd6")).toStdString()).takes;
    QCOMPARE(int(attempts.size()), 285);
    const JoinedStream stream = joinWithPauses(attempts, kRate, 1.0);
    const auto segments = segmentStream(stream.frames, kRate, withinTakeWeights(library), {});
    const SegmentationScore s = scoreSegments(stream.attempts, segments);
    qInfo("%d attempts: %d segments, %d matched, %d spurious, mean IoU %.3f", s.attempts, s.found, s.matched,
          s.spurious, s.meanIoU);
    QVERIFY(s.recall() >= 0.95);
    QVERIFY(s.spurious <= s.attempts / 30);
    QVERIFY(s.meanIoU >= 0.7);
}

QTEST_MAIN(TestCoreSegmenter)
// A made-up walk: strides of 100 frames (1 s) on four channels of different
// phases and harmonics, noise, and a 3-second pause in the middle.
void TestCoreSegmenter::walkIsCutIntoItsStrides()
{
    std::mt19937 random(11);
    std::normal_distribution<double> noise(0.0, 0.05);
    const Eigen::Index frames = 2300, pauseFrom = 1000, pauseTo = 1300;
    Eigen::MatrixXd walk(frames, 4);
    for (Eigen::Index r = 0; r < frames; ++r) {
        const double phase = 2 * 3.141592653589793 * double(r) / 100.0;
        const bool paused = r >= pauseFrom && r < pauseTo;
        for (Eigen::Index c = 0; c < 4; ++c) {
            const double swing = std::sin(phase + double(c)) + 0.6 * std::sin(2 * phase + 0.5 * double(c));
            walk(r, c) = (paused ? 0.0 : swing) + noise(random);
        }
    }
    const GaitCycles g = findGaitCycles(walk, kRate);
    QVERIFY2(g.failure.empty(), g.failure.c_str());
    QVERIFY2(std::abs(g.stride - 100) <= 2, qPrintable(QString::number(g.stride)));
    QVERIFY(g.periodicity > 0.5);
    QVERIFY(g.eventChannel >= 0 && g.eventChannel < 4);
    // 10 strides before the pause, 10 after; a cycle on either side of the pause
    // may be lost to it, none spans it, and each is one stride long.
    QVERIFY2(g.cycles.size() >= 17 && g.cycles.size() <= 19, qPrintable(QString::number(g.cycles.size())));
    Eigen::Index end = 0;
    for (const FrameSpan &c : g.cycles) {
        QVERIFY(c.first >= end); // in time order, not overlapping
        end = c.first + c.count;
        QVERIFY2(std::abs(c.count - 100) <= 5, qPrintable(QString::number(c.count)));
        QVERIFY(end <= pauseFrom + 5 || c.first >= pauseTo - 5);
    }
    QVERIFY(end <= frames);

    // The same walk sampled at 1 kHz: the stride is searched at 100 Hz, then cut at the full rate.
    Eigen::MatrixXd fast(8000, 4);
    for (Eigen::Index r = 0; r < fast.rows(); ++r)
        for (Eigen::Index c = 0; c < 4; ++c) {
            const double phase = 2 * 3.141592653589793 * double(r) / 1000.0;
            fast(r, c) = std::sin(phase + double(c)) + 0.6 * std::sin(2 * phase + 0.5 * double(c)) + noise(random);
        }
    const GaitCycles f = findGaitCycles(fast, 1000.0);
    QVERIFY2(f.failure.empty(), f.failure.c_str());
    QVERIFY2(std::abs(f.stride - 1000) <= 10, qPrintable(QString::number(f.stride)));
    QVERIFY2(f.cycles.size() >= 6 && f.cycles.size() <= 7, qPrintable(QString::number(f.cycles.size())));
    for (const FrameSpan &c : f.cycles)
        QVERIFY2(std::abs(c.count - 1000) <= 20, qPrintable(QString::number(c.count)));
}

void TestCoreSegmenter::noCyclesWhereNothingRepeats()
{
    std::mt19937 random(5);
    std::normal_distribution<double> step(0.0, 1.0);
    Eigen::MatrixXd wander(2000, 3); // a random walk of the hand, not of the feet
    wander.row(0).setZero();
    for (Eigen::Index r = 1; r < wander.rows(); ++r)
        for (Eigen::Index c = 0; c < 3; ++c)
            wander(r, c) = wander(r - 1, c) + step(random);
    const GaitCycles g = findGaitCycles(wander, kRate);
    QVERIFY(g.cycles.empty());
    QVERIFY2(g.failure.find("does not repeat like a walk") != std::string::npos, g.failure.c_str());
    const GaitCycles still = findGaitCycles(Eigen::MatrixXd::Constant(500, 3, 2.0), kRate);
    QVERIFY(still.cycles.empty());
    QCOMPARE(still.failure, std::string("no channel moves"));
    // A drift recorded at 1 kHz: searched at 100 Hz, told in the recording's own frames.
    Eigen::MatrixXd ramp(8000, 2);
    for (Eigen::Index r = 0; r < ramp.rows(); ++r)
        ramp.row(r) << double(r), std::sqrt(double(r));
    const GaitCycles drift = findGaitCycles(ramp, 1000.0);
    QCOMPARE(drift.failure, std::string("does not repeat like a walk: nothing recurs between 400 and 3000 frames"));
    const GaitCycles sign = findGaitCycles(Eigen::MatrixXd::Random(60, 22), kRate); // an Auslan sign's length
    QVERIFY(sign.cycles.empty());
    QVERIFY2(sign.failure.find("too short to find a stride") != std::string::npos, sign.failure.c_str());
}

// HuGaDB's walks, read as the application reads them (the rate unknown: 100 Hz
// assumed; HuGaDB's sensors run at about 56 Hz): a stride of about a second,
// cut at a gyroscope's peaks (on the shin or thigh, which swing once a stride),
// covering nearly the whole walk.
void TestCoreSegmenter::realWalksAreCutIntoStrides()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("hugadb/HuGaDB_v1_walking_01_00.txt"));
    for (const char *name : {"01_00", "04_04", "08_00", "10_01", "12_06"}) {
        const QString file = sharedDataPath(QStringLiteral("hugadb/HuGaDB_v1_walking_%1.txt").arg(QLatin1String(name)));
        const Take take = loadTake(file.toStdString());
        const GaitCycles g = findGaitCycles(take.frames, take.frameRate);
        const QString what = QStringLiteral("%1: stride %2, %3 cycles, channel %4 %5")
                                 .arg(QLatin1String(name))
                                 .arg(g.stride)
                                 .arg(g.cycles.size())
                                 .arg(g.eventChannel)
                                 .arg(QString::fromStdString(g.failure));
        QVERIFY2(g.failure.empty(), qPrintable(what));
        QVERIFY2(g.stride >= 40 && g.stride <= 75, qPrintable(what)); // 0.7–1.3 s at 56 Hz
        const std::string channel = take.channelNames.at(std::size_t(g.eventChannel));
        QVERIFY2(channel.rfind("gyro_", 0) == 0 && (channel[6] == 's' || channel[6] == 't'), qPrintable(what));
        Eigen::Index covered = 0;
        for (const FrameSpan &c : g.cycles)
            covered += c.count;
        // Standing at either end, and a turn, are not strides: at most a tenth of a
        // walk, or three strides of a short one, is left out (measured: 90–100%).
        const Eigen::Index left = take.frameCount() - covered;
        QVERIFY2(double(left) <= std::max(0.1 * double(take.frameCount()), 3.0 * g.stride), qPrintable(what));
    }
}

#include "tst_core_segmenter.moc"
