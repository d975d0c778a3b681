// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "dtw_distance.h"
#include "dtw_input.h"
#include "evaluation.h"
#include "library_derivation.h"
#include "shared_data.h"
#include "synthetic_motion.h"
#include "take_loader.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace motiondex;

class tst_CoreEvaluation : public QObject
{
    Q_OBJECT

private slots:
    void auslanFullRecallWithPaperDelta_data();
    void auslanFullRecallWithPaperDelta();
    void smallerEpsilonPrunesMore();
    void syntheticGesturesAreRecognised();
    void heldOutQueriesMeetTheLibrary();
    void dtwWarpsWithinItsBand();
    void dtwInputPutsRatesBesideValues();
    void dtwRerankIsASecondOpinion();
    void queryFromFramesTakesTheSecondOpinion_data();
    void queryFromFramesTakesTheSecondOpinion();
    void longTakesAreJudgedByPsiAlone();
    void cliEvalWritesJson();
    void cliReportsSkippedFiles();
    void cliEvalCutsWalksIntoStrides();
    void cliQueryListsMatchesAndTrace();
    void cliInfoNamesTheBadPlace();
};

// The paper's configuration: raw values and the one-path tree search (the old defaults).
static IndexParams paperParams()
{
    IndexParams params;
    params.normalisation = Normalisation::None;
    params.search = SearchMode::Tree;
    return params;
}

static EvaluationOptions paperOptions()
{
    EvaluationOptions options;
    options.search = SearchMode::Tree;
    return options;
}

static LoadOptions auslanOptions()
{
    LoadOptions options;
    options.labelAliases["her"] = "his_hers"; // tctodd1 spells the sign differently
    return options;
}

void tst_CoreEvaluation::auslanFullRecallWithPaperDelta_data()
{
    QTest::addColumn<QString>("folder");
    QTest::addColumn<int>("takes");
    QTest::newRow("tctodd1") << "auslan-hq/tctodd1" << 285;
    QTest::newRow("all sessions") << "auslan-hq" << 1710;
}

void tst_CoreEvaluation::auslanFullRecallWithPaperDelta()
{
    QFETCH(QString, folder);
    QFETCH(int, takes);
    MOTIONDEX_REQUIRE_SHARED_DATA(folder);
    const LoadedLibrary library = loadTakes(sharedDataPath(folder).toStdString(), auslanOptions());
    QCOMPARE(int(library.takes.size()), takes);
    const Evaluation evaluation(library.takes);
    const IndexParams params = paperParams(); // ε = 1.0, δ = the largest same-label spread, as the paper
    const EvaluationRow row = evaluation.run(params, paperOptions());
    QCOMPARE(row.takes, std::size_t(takes));
    QCOMPARE(row.recall, 1.0);
    QCOMPARE(row.fullRecallShare, 1.0);
    QCOMPARE(row.fullScanTop1Kept, 1.0);
    QVERIFY(row.pruningRate >= 0.0 && row.pruningRate <= 1.0);
    QVERIFY(row.meanCandidates <= double(takes - 1));
}

void tst_CoreEvaluation::smallerEpsilonPrunesMore()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd3");
    const LoadedLibrary library = loadTakes(sharedDataPath("auslan-hq/tctodd3").toStdString(), auslanOptions());
    const Evaluation evaluation(library.takes);
    IndexParams params = paperParams();
    params.delta.estimator = DeltaEstimator::Quantile;
    params.delta.quantile = 0.9;
    double previousPruning = -1.0;
    double previousRecall = 2.0;
    for (double epsilon : {1.5, 1.0, 0.7, 0.5}) {
        params.epsilon = epsilon;
        const EvaluationRow row = evaluation.run(params, paperOptions());
        QVERIFY2(row.pruningRate >= previousPruning, qPrintable(QString::number(epsilon)));
        QVERIFY2(row.recall <= previousRecall + 1e-12, qPrintable(QString::number(epsilon)));
        previousPruning = row.pruningRate;
        previousRecall = row.recall;
    }
}

void tst_CoreEvaluation::syntheticGesturesAreRecognised()
{
    SyntheticGestureOptions options;
    options.classes = 10;
    options.takesPerClass = 4;
    const auto takes = makeSyntheticGestureLibrary(options);
    const Evaluation evaluation(takes);
    IndexParams params = paperParams();
    params.levels = 6;
    const EvaluationRow row = evaluation.run(params, paperOptions());
    QCOMPARE(row.recall, 1.0);
    QVERIFY2(row.top1FullScan >= 0.9, qPrintable(QString::number(row.top1FullScan)));
    QVERIFY2(row.pruningRate > 0.3, qPrintable(QString::number(row.pruningRate)));
    // The shipped exact search on the same library answers as a full scan does.
    EvaluationOptions exact;
    exact.search = SearchMode::Exact;
    const EvaluationRow exactRow = evaluation.run(params, exact);
    QCOMPARE(exactRow.search, SearchMode::Exact);
    QCOMPARE(exactRow.topkEqualFullScan, 1.0);
    QCOMPARE(exactRow.recall, row.recall); // the section-6 counts do not depend on the search mode
    QCOMPARE(exactRow.pruningRate, row.pruningRate);
}

void tst_CoreEvaluation::heldOutQueriesMeetTheLibrary()
{
    SyntheticGestureOptions options;
    options.classes = 8;
    options.takesPerClass = 6;
    std::vector<Take> takes = makeSyntheticGestureLibrary(options);
    std::vector<char> heldOut;
    for (std::size_t t = 0; t < takes.size(); ++t)
        heldOut.push_back(t % 6 == 5); // the sixth repetition of each class only queries
    const Evaluation evaluation(takes, {}, heldOut);
    QCOMPARE(evaluation.queryCount(), std::size_t(8));
    IndexParams params = paperParams();
    params.levels = 6;
    const EvaluationRow row = evaluation.run(params, paperOptions());
    QCOMPARE(row.takes, std::size_t(40));
    QCOMPARE(row.queries, std::size_t(8));
    QVERIFY(row.meanCandidates <= 40.0);
    QVERIFY2(row.top1FullScan >= 7.0 / 8.0, qPrintable(QString::number(row.top1FullScan)));
    QVERIFY(row.recall > 0.0);
    // Every take held out leaves no library.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Evaluation(takes, {}, std::vector<char>(takes.size(), 1)));
}

// The textbook recurrence over the whole cost matrix, without a band.
static double fullDtw(const Eigen::MatrixXd &a, const Eigen::MatrixXd &b)
{
    const Eigen::Index n = a.rows(), m = b.rows();
    Eigen::MatrixXd d = Eigen::MatrixXd::Constant(n + 1, m + 1, std::numeric_limits<double>::infinity());
    d(0, 0) = 0.0;
    for (Eigen::Index i = 1; i <= n; ++i)
        for (Eigen::Index j = 1; j <= m; ++j)
            d(i, j) = (a.row(i - 1) - b.row(j - 1)).squaredNorm()
                      + std::min({d(i - 1, j - 1), d(i - 1, j), d(i, j - 1)});
    return d(n, m) / double(n + m);
}

void tst_CoreEvaluation::dtwWarpsWithinItsBand()
{
    const Eigen::MatrixXd a = Eigen::MatrixXd::Random(40, 3);
    const Eigen::MatrixXd b = Eigen::MatrixXd::Random(40, 3);
    QCOMPARE(dtwDistance(a, a), 0.0);
    // No room to warp: frame against frame.
    QVERIFY(std::abs(dtwDistance(a, b, 0.0) - (a - b).squaredNorm() / 80.0) < 1e-12);
    // The whole matrix allowed: the textbook recurrence, also between takes of different lengths.
    const Eigen::MatrixXd c = Eigen::MatrixXd::Random(27, 3);
    QVERIFY(std::abs(dtwDistance(a, b, 1.0) - fullDtw(a, b)) < 1e-12);
    QVERIFY(std::abs(dtwDistance(a, c, 1.0) - fullDtw(a, c)) < 1e-12);
    QVERIFY(dtwDistance(a, b, 1.0) <= dtwDistance(a, b, 0.1) && dtwDistance(a, b, 0.1) <= dtwDistance(a, b, 0.0));
    // The same motion at half the speed costs nothing: every frame twice.
    Eigen::MatrixXd slow(80, 3);
    for (Eigen::Index i = 0; i < 40; ++i)
        slow.row(2 * i) = slow.row(2 * i + 1) = a.row(i);
    QCOMPARE(dtwDistance(a, slow), 0.0);
    // A pulse 30 frames late is free to a path that may wander that far, not to one held to 10%.
    Eigen::MatrixXd early = Eigen::MatrixXd::Zero(50, 1), late = Eigen::MatrixXd::Zero(50, 1);
    early(10, 0) = late(40, 0) = 1.0;
    QCOMPARE(dtwDistance(early, late, 1.0), 0.0);
    QVERIFY(dtwDistance(early, late, 0.1) > 0.0);
    // Abandoning: a distance above the limit is +∞, one at or below it is exact.
    const double ab = dtwDistance(a, b);
    QCOMPARE(dtwDistance(a, b, 0.1, ab), ab);
    QCOMPARE(dtwDistance(a, b, 0.1, 2.0 * ab), ab);
    QVERIFY(std::isinf(dtwDistance(a, b, 0.1, 0.999 * ab)));
    QVERIFY(std::isinf(dtwDistance(a, b, 0.1, 0.01 * ab)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, dtwDistance(a, Eigen::MatrixXd::Zero(40, 4)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, dtwDistance(a, Eigen::MatrixXd(0, 3)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, dtwDistance(a, b, 1.5));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, dtwDistance(a, b, std::nan("")));
}

void tst_CoreEvaluation::dtwInputPutsRatesBesideValues()
{
    // A ramp of slope 2 and a parabola: central differences inside, one-sided at the ends.
    Eigen::MatrixXd x(5, 2);
    x << 0, 0, 2, 1, 4, 4, 6, 9, 8, 16;
    Eigen::MatrixXd rate(5, 2);
    rate << 2, 1, 2, 2, 2, 4, 2, 6, 2, 7;
    QCOMPARE(rateOfChange(x), rate);
    QCOMPARE(rateOfChange(x.topRows(1)), Eigen::MatrixXd::Zero(1, 2));
    QCOMPARE(rateOfChange(x.topRows(2)), (Eigen::MatrixXd(2, 2) << 2, 1, 2, 1).finished());

    DtwInput::Accumulator rates;
    rates.add(x);
    // The ramp's rate never changes: its spread stays 1. The parabola's rates 1, 2, 4, 6, 7: mean 4, spread √5.2.
    const DtwInput input = rates.finish(2.0);
    QCOMPARE(input.rateSpread()(0), 1.0);
    QVERIFY(std::abs(input.rateSpread()(1) - std::sqrt(5.2)) < 1e-12);
    const Eigen::MatrixXd both = input.apply(x);
    QCOMPARE(both.cols(), Eigen::Index(4));
    QCOMPARE(Eigen::MatrixXd(both.leftCols(2)), x);
    QVERIFY((both.col(2) - 2.0 * rate.col(0)).norm() < 1e-12);
    QVERIFY((both.col(3) - 2.0 / std::sqrt(5.2) * rate.col(1)).norm() < 1e-12);
    // Weight 0, or nothing fitted: the values alone.
    QCOMPARE(rates.finish(0.0).apply(x), x);
    QCOMPARE(DtwInput().apply(x), x);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, rates.finish(-1.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, rates.finish(std::nan("")));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, rates.add(Eigen::MatrixXd::Zero(4, 3)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, input.apply(Eigen::MatrixXd::Zero(4, 3)));
}

void tst_CoreEvaluation::dtwRerankIsASecondOpinion()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd4");
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd5");
    LoadedLibrary library = loadTakes(sharedDataPath("auslan-hq/tctodd4").toStdString(), auslanOptions());
    const LoadedLibrary attempts = loadTakes(sharedDataPath("auslan-hq/tctodd5").toStdString(), auslanOptions());
    std::vector<char> heldOut(library.takes.size(), 0);
    library.takes.insert(library.takes.end(), attempts.takes.begin(), attempts.takes.end());
    heldOut.resize(library.takes.size(), 1);
    IndexParams params;
    params.normalisation = Normalisation::Centred;
    EvaluationOptions options;
    options.dtwRerank = 5;
    // Without the frames there is nothing to warp.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Evaluation(library.takes, {}, heldOut).run(params, options));
    const Evaluation evaluation(library.takes, {}, heldOut, true);
    const EvaluationRow five = evaluation.run(params, options);
    options.dtwRateWeight = 1.0;
    const EvaluationRow fiveWithRates = evaluation.run(params, options);
    options.dtwRateWeight = 0.0;
    QCOMPARE(five.dtwRerank, 5);
    QVERIFY2(five.top1DtwRerank > 0.5 && five.top1DtwRerank <= 1.0, qPrintable(QString::number(five.top1DtwRerank)));
    QVERIFY(five.dtwRerankUs > 0.0);
    // Reordering one match changes nothing; reordering five does change some answers here.
    options.dtwRerank = 1;
    const EvaluationRow one = evaluation.run(params, options);
    QCOMPARE(one.top1DtwRerank, one.top1LabelAccuracy);
    QCOMPARE(one.dtwVerdictAcceptedCorrect, one.verdictAcceptedCorrect);
    QCOMPARE(one.dtwVerdictAcceptedWrong, one.verdictAcceptedWrong);
    // A label DTW picks over Ψ's is judged by Ψ's ratio for it, at most 1: below this library's match threshold.
    QVERIFY(five.dtwVerdictAcceptedCorrect <= five.verdictAcceptedCorrect);
    QVERIFY(five.dtwVerdictAcceptedWrong <= five.verdictAcceptedWrong);
    QCOMPARE(five.top1LabelAccuracy, one.top1LabelAccuracy); // the search itself is untouched
    QVERIFY(five.top1DtwRerank != five.top1LabelAccuracy);
    // With the rates beside the values (IndexParams::dtwRateWeight), DTW changes it otherwise.
    QVERIFY(fiveWithRates.top1DtwRerank != five.top1DtwRerank);
    options.dtwRerank = options.topK + 1;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, evaluation.run(params, options));

    // The CLI reports it beside Ψ's top-1, and refuses more matches than it keeps.
    QTemporaryDir dir;
    const QString json = dir.filePath("rerank.json");
    const QStringList split{"eval",        sharedDataPath("auslan-hq"),
                            "--alias",     "her=his_hers",
                            "--subset",    "tctodd[45]/",
                            "--holdout",   "tctodd5",
                            "--normalise", "centred"};
    QProcess cli;
    cli.start(MOTIONDEX_CLI, split + QStringList{"--dtw-rerank", "5", "--json", json});
    QVERIFY(cli.waitForFinished(120000));
    QCOMPARE(cli.exitCode(), 0);
    QVERIFY(QString::fromUtf8(cli.readAllStandardOutput()).contains("the best 5 reordered by DTW"));
    QFile file(json);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonObject row = QJsonDocument::fromJson(file.readAll()).array().at(0).toObject();
    QCOMPARE(row["dtw_rerank"].toInt(), 5);
    QCOMPARE(row["top1_label_accuracy_dtw_rerank"].toDouble(-1), five.top1DtwRerank);
    QCOMPARE(row["verdict_accepted_correct_dtw_rerank"].toDouble(-1), five.dtwVerdictAcceptedCorrect);
    QCOMPARE(row["top1_label_accuracy"].toDouble(-1), five.top1LabelAccuracy);
    cli.start(MOTIONDEX_CLI, split + QStringList{"--dtw-rerank", "11"});
    QVERIFY(cli.waitForFinished(120000));
    QCOMPARE(cli.exitCode(), 1);
    QVERIFY(QString::fromUtf8(cli.readAllStandardError()).contains("top-k (10)"));
}

// DTW's ratio for a label among (label, distance) pairs, as docs/verdict.md
// defines it: the nearest other label over the label's nearest, infinite when
// either is missing.
static double dtwRatioAmong(const std::vector<std::pair<std::string, double>> &measured, const std::string &label)
{
    double own = HUGE_VAL, other = HUGE_VAL;
    for (const auto &[l, d] : measured) {
        double &nearest = l == label ? own : other;
        nearest = std::min(nearest, d);
    }
    return own == HUGE_VAL || other == HUGE_VAL ? HUGE_VAL : other / std::max(own, 1e-6);
}

void tst_CoreEvaluation::queryFromFramesTakesTheSecondOpinion_data()
{
    QTest::addColumn<double>("rateWeight");
    QTest::newRow("values (the default)") << 0.0;
    QTest::newRow("values and rates") << 1.0;
}

// The application's query, from frames: Ψ's search, then its five best
// reordered by DTW, and the verdict judged on the label that comes first.
void tst_CoreEvaluation::queryFromFramesTakesTheSecondOpinion()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd4");
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd5");
    const LoadedLibrary library = loadTakes(sharedDataPath("auslan-hq/tctodd4").toStdString(), auslanOptions());
    const LoadedLibrary attempts = loadTakes(sharedDataPath("auslan-hq/tctodd5").toStdString(), auslanOptions());
    const std::vector<Take> &takes = library.takes;
    QVERIFY(takes.size() > 100 && attempts.takes.size() > 100);
    auto framesOf = [&](std::size_t i) { return framesForIndex(takes[i].frames); };
    auto build = [&](std::size_t count, bool withFrames, IndexParams params = {}) {
        DerivationInput input;
        input.count = count;
        input.moments = [&](std::size_t i) { return TakeMoments::of(takes[i].frames); };
        input.id = [](std::size_t i) { return std::int64_t(i); };
        input.label = [&](std::size_t i) { return takes[i].label; };
        if (withFrames)
            input.frames = framesOf;
        return deriveIndex(input, params).index;
    };
    QCOMPARE(IndexParams{}.dtwRerank, 5); // the application's defaults
    QCOMPARE(int(IndexParams{}.verdict.score), int(VerdictParams::Score::RatioDtw));
    QCOMPARE(IndexParams{}.dtwRateWeight, 0.0);
    QFETCH(double, rateWeight);
    IndexParams defaults;
    defaults.dtwRateWeight = rateWeight;
    const MotionIndex index = build(takes.size(), true, defaults);
    IndexParams ratio = defaults;
    ratio.verdict.score = VerdictParams::Score::Ratio;
    const MotionIndex ratioOnly = build(takes.size(), true, ratio);
    const MotionIndex withoutFrames = build(takes.size(), false, defaults);
    QVERIFY(index.stats().framesBytes > 0);
    QCOMPARE(withoutFrames.stats().framesBytes, std::size_t(0));
    // DTW's input, computed here: the normalised values and, with a rate weight,
    // each channel's rate of change (central differences, one-sided at the ends)
    // beside them, over the library's spread of that rate, times the weight.
    const InputNormalisation &normalisation = index.normalisation();
    const auto ratesOf = [](const Eigen::MatrixXd &x) {
        Eigen::MatrixXd r(x.rows(), x.cols());
        for (Eigen::Index t = 0; t < x.rows(); ++t) {
            const Eigen::Index before = std::max<Eigen::Index>(t - 1, 0), after = std::min(t + 1, x.rows() - 1);
            r.row(t) = (x.row(after) - x.row(before)) / double(after - before);
        }
        return r;
    };
    Eigen::VectorXd rateSum = Eigen::VectorXd::Zero(normalisation.channels());
    double libraryFrames = 0.0;
    for (std::size_t i = 0; i < takes.size(); ++i) {
        rateSum += ratesOf(normalisation.apply(framesOf(i)->cast<double>())).colwise().sum().transpose();
        libraryFrames += double(takes[i].frames.rows());
    }
    Eigen::VectorXd rateSquares = Eigen::VectorXd::Zero(normalisation.channels());
    for (std::size_t i = 0; i < takes.size(); ++i)
        rateSquares += (ratesOf(normalisation.apply(framesOf(i)->cast<double>())).rowwise()
                        - (rateSum / libraryFrames).transpose())
                           .colwise()
                           .squaredNorm()
                           .transpose();
    const Eigen::VectorXd rateSpread = (rateSquares / libraryFrames).cwiseSqrt();
    QCOMPARE(index.dtwInput().weight(), rateWeight);
    if (rateWeight > 0.0)
        QVERIFY(((index.dtwInput().rateSpread() - rateSpread).array().abs() <= 1e-9 * rateSpread.array()).all());
    // The index's own spread from here on, so that the calibration's scores
    // below can be compared exactly (they sum in another order).
    const Eigen::VectorXd &spread = index.dtwInput().rateSpread();
    const auto input = [&](const Eigen::MatrixXd &frames) {
        const Eigen::MatrixXd values = normalisation.apply(frames);
        if (rateWeight == 0.0)
            return values;
        Eigen::MatrixXd both(values.rows(), 2 * values.cols());
        both << values, ratesOf(values) * (rateWeight * spread.cwiseInverse()).asDiagonal();
        return both;
    };

    int changedFirst = 0;
    int dtwDoubted = 0;         // verdicts whose score is DTW's ratio, not Ψ's
    int psiThresholdHigher = 0; // Ψ's ratio alone needs more than the lesser of the two
    for (const Take &attempt : attempts.takes) {
        const QueryOptions options; // the top 10
        PsiProfile profile;
        const QueryResult answer = index.query(attempt.frames, options, &profile);
        const QueryResult psi = index.query(profile, options);
        QCOMPARE(answer.matches.size(), psi.matches.size());
        QCOMPARE(answer.dtwReordered, std::size_t(5));
        QCOMPARE(answer.psiTopLabel, psi.matches.front().label);
        // Ψ's five best, in order of their DTW distance computed here; the rest as Ψ ranked them.
        const Eigen::MatrixXd query = input(attempt.frames);
        std::vector<std::pair<double, std::size_t>> expected;
        for (std::size_t i = 0; i < 5; ++i)
            expected.emplace_back(dtwDistance(query, input(framesOf(std::size_t(psi.matches[i].id))->cast<double>())),
                                  i);
        std::stable_sort(expected.begin(), expected.end(),
                         [](const auto &a, const auto &b) { return a.first < b.first; });
        for (std::size_t i = 0; i < answer.matches.size(); ++i) {
            const Match &m = answer.matches[i];
            if (i < 5) {
                QCOMPARE(m.id, psi.matches[expected[i].second].id);
                QVERIFY(m.dtw.has_value());
                QCOMPARE(*m.dtw, expected[i].first);
            } else {
                QCOMPARE(m.id, psi.matches[i].id);
                QVERIFY(!m.dtw);
            }
        }
        // The verdict: on Ψ's first label, or on DTW's when it put another first
        // (Ψ's evidence for it, as a targeted question gets), scored by the lesser
        // of Ψ's ratio and DTW's over Ψ's ten best, all computed here.
        std::vector<std::pair<std::string, double>> ten;
        for (std::size_t i = 0; i < std::min<std::size_t>(10, psi.matches.size()); ++i)
            ten.emplace_back(psi.matches[i].label,
                             dtwDistance(query, input(framesOf(std::size_t(psi.matches[i].id))->cast<double>())));
        const auto dtwRatio = [&](const std::string &label) { return dtwRatioAmong(ten, label); };
        const auto expectedScore = [&](const VerdictEvidence &e) {
            return std::min((1.0 - e.otherPsi) / std::max(1.0 - e.psi, 1e-6), dtwRatio(e.label));
        };
        QueryOptions judged = options;
        if (answer.matches.front().label != psi.matches.front().label) {
            ++changedFirst;
            judged.targetLabel = answer.matches.front().label;
        }
        VerdictEvidence evidence = index.evidence(profile, judged);
        QCOMPARE(answer.verdict.label, evidence.label);
        QCOMPARE(answer.verdict.score, expectedScore(evidence));
        dtwDoubted += dtwRatio(evidence.label) < (1.0 - evidence.otherPsi) / std::max(1.0 - evidence.psi, 1e-6);
        evidence.dtwMeasured = true;
        evidence.dtwRatio = dtwRatio(evidence.label);
        QCOMPARE(int(answer.verdict.kind), int(index.calibration().judge(evidence).kind));
        // Without DTW's ratio (a live window), Ψ's ratio alone against the thresholds
        // calibrated for it, not the lower ones of the lesser of the two.
        QueryOptions live = options;
        live.dtwInVerdict = false;
        const Verdict psiAlone = index.query(attempt.frames, live).verdict;
        evidence.dtwMeasured = false;
        QCOMPARE(psiAlone.score, (1.0 - evidence.otherPsi) / std::max(1.0 - evidence.psi, 1e-6));
        QVERIFY(!std::isfinite(psiAlone.dtwRatio));
        QCOMPARE(psiAlone.matchThreshold, index.calibration().judge(evidence).matchThreshold);
        psiThresholdHigher += psiAlone.matchThreshold > answer.verdict.matchThreshold;
        // A targeted question is judged on its target, whatever comes first.
        QueryOptions targeted = options;
        targeted.targetLabel = attempt.label;
        QCOMPARE(index.query(attempt.frames, targeted).verdict.score, expectedScore(index.evidence(profile, targeted)));
        // Scored by Ψ's ratio alone, the verdict does not read DTW.
        QCOMPARE(ratioOnly.query(attempt.frames, options).verdict.score,
                 ratioOnly.calibration().score(index.evidence(profile, judged)));
        // Asking for one match gives the same first match: the second opinion still looks at five.
        QueryOptions one = options;
        one.topK = 1;
        const QueryResult first = index.query(attempt.frames, one);
        QCOMPARE(first.matches.size(), std::size_t(1));
        QCOMPARE(first.matches.front().id, answer.matches.front().id);
        // Switched off, or without frames in the index: Ψ's order.
        QueryOptions off = options;
        off.dtwRerank = 0;
        for (const QueryResult &r : {index.query(attempt.frames, off), withoutFrames.query(attempt.frames, options)}) {
            QCOMPARE(r.dtwReordered, std::size_t(0));
            QCOMPARE(r.matches.front().id, psi.matches.front().id);
            QVERIFY(!r.matches.front().dtw);
        }
    }
    QVERIFY2(changedFirst > 0, "the second opinion never changed an answer on this split");
    QVERIFY2(dtwDoubted > 0, "DTW's ratio never lowered a verdict's score on this split");
    QVERIFY2(psiThresholdHigher > 0, "Ψ's ratio alone was never held to its own, higher threshold");

    // The calibration asks each library take what a query of its frames asks:
    // Ψ's ten best without it, DTW's first of the five best, and the evidence
    // for that label with DTW's ratio; and again with its label left out.
    std::vector<VerdictSample> samples;
    int picked = 0;
    for (MotionIndex::Slot s = 0; s < MotionIndex::Slot(index.slotCount()); ++s) {
        const PsiProfile profile = index.storedProfile(s); // the calibration's queries are the takes as stored
        const auto id = std::size_t(index.idOf(s));
        const Eigen::MatrixXd query = input(framesOf(id)->cast<double>());
        QueryOptions options;
        options.topK = 10;
        options.withTrace = false;
        options.withVerdict = false;
        options.excludeId = index.idOf(s);
        VerdictSample sample;
        sample.trueLabel = index.labelOf(s);
        for (VerdictEvidence *e : {&sample.evidence, &sample.unknown}) {
            if (e == &sample.unknown)
                options.excludeLabels.push_back(index.labelIdOf(s));
            const QueryResult psi = index.query(profile, options);
            std::vector<std::pair<std::string, double>> ten;
            std::size_t first = 0;
            for (std::size_t i = 0; i < psi.matches.size(); ++i) {
                const Match &m = psi.matches[i];
                ten.emplace_back(m.label, dtwDistance(query, input(framesOf(std::size_t(m.id))->cast<double>())));
                if (i < 5 && ten[i].second < ten[first].second)
                    first = i;
            }
            QueryOptions asked = options;
            if (psi.matches[first].label != psi.matches.front().label) {
                asked.targetLabel = psi.matches[first].label;
                ++picked;
            }
            *e = index.evidence(profile, asked);
            e->dtwMeasured = true;
            e->dtwRatio = dtwRatioAmong(ten, e->label);
        }
        samples.push_back(sample);
    }
    QVERIFY2(picked > 0, "DTW never picked another label for a calibration sample");
    const VerdictCalibration want = VerdictCalibration::fit(samples, index.params().verdict);
    QCOMPARE(index.calibration().samples(), want.samples());
    QCOMPARE(index.calibration().pooled().wrong, want.pooled().wrong);
    QCOMPARE(index.calibration().pooled().match, want.pooled().match);
    QCOMPARE(index.calibration().perLabel().size(), want.perLabel().size());

    // Takes enrolled after the build bring their frames into the overlay: a
    // late take finds itself first at distance 0.
    MotionIndex grown = build(takes.size() - 20, true, defaults);
    for (std::size_t i = takes.size() - 20; i < takes.size(); ++i)
        grown.insert(
            {std::int64_t(i), takes[i].label, {}, grown.describe(TakeMoments::of(takes[i].frames)), framesOf(i)});
    const QueryResult late = grown.query(takes.back().frames, QueryOptions{});
    QCOMPARE(late.dtwReordered, std::size_t(5));
    QCOMPARE(late.matches.front().id, std::int64_t(takes.size() - 1));
    QVERIFY(*late.matches.front().dtw < 1e-9); // the index keeps frames in single precision
}

// Takes over kVerdictDtwMaxFrames: the verdict does not read DTW's ratio, in
// the calibration or in a query, so it is exactly the ratio's verdict; shorter
// takes of the same gestures do read it.
void tst_CoreEvaluation::longTakesAreJudgedByPsiAlone()
{
    for (const int frames : {int(kVerdictDtwMaxFrames) + 20, 120}) {
        SyntheticGestureOptions gestures;
        gestures.classes = 6;
        gestures.takesPerClass = 6;
        gestures.minFrames = frames;
        gestures.maxFrames = frames + 40;
        const bool isLong = frames > kVerdictDtwMaxFrames;
        const std::vector<Take> takes = makeSyntheticGestureLibrary(gestures);
        auto build = [&](VerdictParams::Score score) {
            DerivationInput input;
            input.count = takes.size();
            input.moments = [&](std::size_t i) { return TakeMoments::of(takes[i].frames); };
            input.id = [](std::size_t i) { return std::int64_t(i); };
            input.label = [&](std::size_t i) { return takes[i].label; };
            input.frames = [&](std::size_t i) { return framesForIndex(takes[i].frames); };
            IndexParams params;
            params.verdict.score = score;
            return deriveIndex(input, params).index;
        };
        const MotionIndex withDtw = build(VerdictParams::Score::RatioDtw);
        const MotionIndex ratio = build(VerdictParams::Score::Ratio);
        QVERIFY(withDtw.verdictReadsDtw());
        QCOMPARE(withDtw.calibration().pooled().wrong == ratio.calibration().pooled().wrong, isLong);
        int measured = 0;
        for (int repetition = 6; repetition < 9; ++repetition) {
            const Take attempt = makeSyntheticGesture(repetition % gestures.classes, repetition, gestures);
            const Verdict v = withDtw.query(attempt.frames, QueryOptions{}).verdict;
            measured += std::isfinite(v.dtwRatio);
            if (isLong) {
                const Verdict psiAlone = ratio.query(attempt.frames, QueryOptions{}).verdict;
                QCOMPARE(v.score, psiAlone.score);
                QCOMPARE(v.matchThreshold, psiAlone.matchThreshold);
                QCOMPARE(int(v.kind), int(psiAlone.kind));
            }
        }
        QCOMPARE(measured > 0, !isLong);
    }
}

void tst_CoreEvaluation::cliEvalWritesJson()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd4");
    QTemporaryDir dir;
    const QString json = dir.filePath("rows.json");
    QProcess cli;
    // The paper's configuration, explicitly: raw values and the one-path tree search.
    cli.start(MOTIONDEX_CLI, {"eval", sharedDataPath("auslan-hq/tctodd4"), "--levels", "5,9", "--epsilon", "1.0,0.8",
                              "--normalise", "none", "--search", "tree", "--json", json});
    QVERIFY(cli.waitForFinished(120000));
    QCOMPARE(cli.exitCode(), 0);
    const QString stdOut = QString::fromUtf8(cli.readAllStandardOutput());
    QVERIFY(stdOut.contains("prune%"));
    QVERIFY2(stdOut.contains("normalise: none") && stdOut.contains("search: tree"), qPrintable(stdOut));
    QFile file(json);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonArray rows = QJsonDocument::fromJson(file.readAll()).array();
    QCOMPARE(rows.size(), 4);
    for (const char *key : {"levels", "epsilon", "takes", "pruning_rate", "recall", "mean_candidates", "top1_indexed",
                            "top1_full_scan", "full_scan_top1_kept", "search_us", "insert_us", "search", "normalise",
                            "topk_equal_full_scan", "psi_evaluated_fraction", "entries_per_level"})
        QVERIFY2(rows[0].toObject().contains(key), key);
    QCOMPARE(rows[0].toObject()["levels"].toInt(), 5);
    QCOMPARE(rows[3].toObject()["epsilon"].toDouble(), 0.8);
    QCOMPARE(rows[0].toObject()["takes"].toInt(), 285);
    for (const auto &row : rows) {
        const QJsonObject o = row.toObject();
        QCOMPARE(o["search"].toString(), QStringLiteral("tree"));
        QCOMPARE(o["normalise"].toString(), QStringLiteral("none"));
        const double p = o["pruning_rate"].toDouble(-1);
        QVERIFY(p >= 0 && p <= 1);
        // The paper's δ with ε = 1 keeps every same-label take.
        if (o["epsilon"].toDouble() == 1.0)
            QCOMPARE(o["recall"].toDouble(-1), 1.0);
    }

    // The table: levels ε prune% recall% full-rec% cands top1-idx% top1-all% kept% search-µs insert-µs | top1%
    // =scan% psi% q-µs scan-µs | match% wrong% unsure% FA% entries/level. One data row per JSON row, in order,
    // printing the same numbers.
    const QRegularExpression dataRow(QStringLiteral("^\\s+\\d+\\s+\\d\\.\\d\\d\\s"));
    QStringList table;
    for (const QString &line : stdOut.split('\n'))
        if (dataRow.match(line).hasMatch())
            table << line;
    QCOMPARE(table.size(), rows.size());
    for (int i = 0; i < rows.size(); ++i) {
        const QJsonObject o = rows[i].toObject();
        const QStringList fields = table[i].split(QRegularExpression("\\s+"), Qt::SkipEmptyParts);
        QCOMPARE(fields.size(), 23); // 21 columns and two separators
        QCOMPARE(fields[11], QStringLiteral("|"));
        QCOMPARE(fields[17], QStringLiteral("|"));
        auto number = [&](int column) {
            bool ok = false;
            const double value = fields[column].toDouble(&ok);
            if (!ok)
                qWarning() << "column" << column << "of" << table[i] << "is not a number";
            return ok ? value : std::nan("");
        };
        QCOMPARE(int(number(0)), o["levels"].toInt());
        QVERIFY(std::abs(number(1) - o["epsilon"].toDouble()) < 0.005);
        QVERIFY2(std::abs(number(2) - 100 * o["pruning_rate"].toDouble()) <= 0.005 + 1e-9, qPrintable(table[i]));
        QVERIFY2(std::abs(number(3) - 100 * o["recall"].toDouble()) <= 0.005 + 1e-9, qPrintable(table[i]));
        QVERIFY2(std::abs(number(5) - o["mean_candidates"].toDouble()) <= 0.05 + 1e-9, qPrintable(table[i]));
        QVERIFY2(std::abs(number(8) - 100 * o["full_scan_top1_kept"].toDouble()) <= 0.05 + 1e-9, qPrintable(table[i]));
        QVERIFY2(std::abs(number(13) - 100 * o["topk_equal_full_scan"].toDouble()) <= 0.05 + 1e-9,
                 qPrintable(table[i]));
        QVERIFY2(std::abs(number(14) - 100 * o["psi_evaluated_fraction"].toDouble()) <= 0.005 + 1e-9,
                 qPrintable(table[i]));
        // The tree's one path Ψ-scores only its candidates: fewer than the library.
        QVERIFY(o["psi_evaluated_fraction"].toDouble() < 1.0);
        QCOMPARE(fields[22].split(',').size(), o["levels"].toInt());
        QCOMPARE(fields[22].split(',').size(), o["entries_per_level"].toArray().size());
    }
}

void tst_CoreEvaluation::cliReportsSkippedFiles()
{
    QTemporaryDir dir;
    QFile(dir.filePath("a-1.tsd")).open(QIODevice::WriteOnly);
    {
        QFile f(dir.filePath("b-1.tsd"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("1 2\n3 nan\n");
    }
    for (int i = 1; i <= 3; ++i) {
        QFile f(dir.filePath(QStringLiteral("c-%1.tsd").arg(i)));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QStringLiteral("1 2 1\n%1 4 1\n5 %1 1\n").arg(i).toUtf8());
    }
    QProcess cli;
    cli.start(MOTIONDEX_CLI, {"eval", dir.path(), "--levels", "2"});
    QVERIFY(cli.waitForFinished(60000));
    QCOMPARE(cli.exitCode(), 0);
    const QString errors = QString::fromUtf8(cli.readAllStandardError());
    QVERIFY2(errors.contains("skipped 2 file(s)"), qPrintable(errors));
    QVERIFY2(errors.contains("a-1.tsd: the file is empty"), qPrintable(errors));
    QVERIFY2(errors.contains("b-1.tsd: line 2, column 2: value is not finite"), qPrintable(errors));
    QVERIFY(QString::fromUtf8(cli.readAllStandardOutput()).contains("takes: 3"));
}

// eval --cycles: each HuGaDB walk cut into its strides, one take per stride, a
// participant's first walk querying the others (participants 08 and 09).
void tst_CoreEvaluation::cliEvalCutsWalksIntoStrides()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("hugadb/HuGaDB_v1_walking_08_00.txt");
    QTemporaryDir dir;
    const QString json = dir.filePath("strides.json");
    QProcess cli;
    cli.start(MOTIONDEX_CLI, {"eval", sharedDataPath("hugadb"), "--cycles", "--subset", "walking_0[89]_",
                              "--holdout-match", "_00\\.txt$", "--json", json});
    QVERIFY(cli.waitForFinished(120000));
    const QString stdOut = QString::fromUtf8(cli.readAllStandardOutput());
    QVERIFY2(cli.exitCode() == 0, qPrintable(stdOut + cli.readAllStandardError()));
    // 8 walks of 595 to 7,322 frames, a stride about 52 frames: measured 329 strides.
    const QRegularExpression cut(QStringLiteral("gait cycles: (\\d+) strides from 8 recordings"));
    const QRegularExpressionMatch m = cut.match(stdOut);
    QVERIFY2(m.hasMatch(), qPrintable(stdOut));
    QVERIFY2(m.captured(1).toInt() >= 300 && m.captured(1).toInt() <= 360, qPrintable(m.captured(1)));
    QFile file(json);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonObject row = QJsonDocument::fromJson(file.readAll()).array().at(0).toObject();
    QCOMPARE(row["queries"].toInt(), 11 + 44); // the strides of 08_00 and 09_00
    // The participant of every stride of a first walk is found among the other walks' strides.
    QVERIFY2(row["top1_label_accuracy"].toDouble() >= 0.95,
             qPrintable(QString::number(row["top1_label_accuracy"].toDouble())));

    QProcess both;
    both.start(MOTIONDEX_CLI, {"eval", sharedDataPath("hugadb"), "--cycles", "--window", "128"});
    QVERIFY(both.waitForFinished(60000));
    QCOMPARE(both.exitCode(), 2);
    QVERIFY(QString::fromUtf8(both.readAllStandardError()).contains("--cycles and --window"));
}

void tst_CoreEvaluation::cliQueryListsMatchesAndTrace()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd5");
    QProcess cli;
    // The query file lies inside the library folder: it must be left out of the library.
    cli.start(MOTIONDEX_CLI,
              {"query", sharedDataPath("auslan-hq/tctodd5/hello-1.tsd"), sharedDataPath("auslan-hq/tctodd5"), "--top",
               "3", "--levels", "6", "--normalise", "none", "--search", "tree"});
    QVERIFY(cli.waitForFinished(60000));
    QCOMPARE(cli.exitCode(), 0);
    const QStringList lines = QString::fromUtf8(cli.readAllStandardOutput()).split('\n');
    QVERIFY(lines.filter("library: 284 takes").size() == 1);
    QVERIFY(lines.filter("normalise none, search tree").size() == 1);
    QCOMPARE(lines.filter(QRegularExpression("^verdict: (match|uncertain|no-match)")).size(), 1);
    // rank, Ψ, the DTW distance of the second opinion, label, file.
    QCOMPARE(
        lines.filter(QRegularExpression("^\\s+[1-3]\\s+0\\.\\d{5}\\s+\\d+\\.\\d{4}\\s+\\S+\\s+\\S+\\.tsd$")).size(), 3);
    QCOMPARE(lines.filter(QRegularExpression("^second opinion: DTW reordered the 5 best matches; ")).size(), 1);
    QVERIFY(lines.filter("hello-1.tsd").size() == 1); // named once, as the query, never as a match
    // One trace row per level: level, value, entry, interval, entries, reachable.
    QCOMPARE(lines.filter(QRegularExpression("^\\s+[1-6]\\s+-?\\d\\.\\d{5}\\s+\\d+\\s+\\[")).size(), 6);
}

void tst_CoreEvaluation::cliInfoNamesTheBadPlace()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("c3d/c3d.org/sample18/bad_parameter_section.c3d");
    QProcess cli;
    cli.start(MOTIONDEX_CLI, {"info", sharedDataPath("c3d/c3d.org/sample18/bad_parameter_section.c3d")});
    QVERIFY(cli.waitForFinished(30000));
    QCOMPARE(cli.exitCode(), 1);
    const QString error = QString::fromUtf8(cli.readAllStandardError());
    QVERIFY2(error.contains("bad_parameter_section.c3d: byte "), qPrintable(error));
}

QTEST_GUILESS_MAIN(tst_CoreEvaluation)
#include "tst_core_evaluation.moc"
