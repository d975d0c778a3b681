// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// Cutting attempts from a stream by motion: on made-up streams whose bounds are
// exact, and on Auslan session 6 (held out: the segmenter's speeds were chosen
// on sessions 1–5) joined into one stream with pauses.
#include "shared_data.h"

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
#include "tst_core_segmenter.moc"
