// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// The exact search (top-k identical to a full Ψ scan), its bound, the overlay,
// the input normalisations, the derivation's determinism, the verdict and the
// recall tuning, on real recordings (../shared/data) and on synthetic libraries.
#include "evaluation.h"
#include "input_normalisation.h"
#include "library_derivation.h"
#include "motion_index.h"
#include "motion_signature.h"
#include "psi_similarity.h"
#include "recall_tuning.h"
#include "shared_data.h"
#include "take_loader.h"
#include "take_moments.h"
#include "verdict.h"

#include <QElapsedTimer>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>

using namespace motiondex;

namespace {

using Slot = MotionIndex::Slot;

// ---- the recordings -----------------------------------------------------------

struct TakeSet
{
    std::vector<Take> takes;
    std::vector<TakeMoments> moments;
    std::vector<std::string> groups; // a session folder, a recording
};

std::string folderOf(const std::string &source)
{
    return std::filesystem::path(source).parent_path().filename().string();
}

// All six Auslan sessions (1,710 takes); a take's group is its session.
const TakeSet &auslan()
{
    static const TakeSet set = [] {
        LoadOptions options;
        options.labelAliases["her"] = "his_hers"; // tctodd1 spells the sign differently
        TakeSet s;
        s.takes = loadTakes(sharedDataPath("auslan-hq").toStdString(), options).takes;
        for (const Take &take : s.takes) {
            s.moments.push_back(TakeMoments::of(take.frames));
            s.groups.push_back(folderOf(take.source));
        }
        return s;
    }();
    return set;
}

// HuGaDB walks cut into windows of 128 frames every 64; a window's group is its recording.
const TakeSet &hugadbWindows()
{
    static const TakeSet set = [] {
        TakeSet s;
        for (const Take &walk : loadTakes(sharedDataPath("hugadb").toStdString()).takes) {
            for (Take &window : cutIntoWindows(walk, 128, 64)) {
                s.moments.push_back(TakeMoments::of(window.frames));
                s.groups.push_back(walk.source);
                s.takes.push_back(std::move(window));
            }
        }
        return s;
    }();
    return set;
}

// Bandai-Namco dataset 2: 70 classes × takes 001–005 (BVH joint positions).
const TakeSet &bandai()
{
    static const TakeSet set = [] {
        TakeSet s;
        s.takes = loadTakes(sharedDataPath("bandai-namco-ds2").toStdString()).takes;
        for (const Take &take : s.takes) {
            s.moments.push_back(TakeMoments::of(take.frames));
            s.groups.push_back({}); // every take its own
        }
        return s;
    }();
    return set;
}

// Auslan sessions 1–5 form the library, session 6 queries it. The library's
// order is shuffled (reproducibly), so that slot order and id order differ and
// a tie broken by slot instead of id shows.
struct Split
{
    std::vector<std::size_t> library;
    std::vector<std::size_t> queries;
};

const Split &auslanSplit()
{
    static const Split split = [] {
        Split s;
        const TakeSet &set = auslan();
        for (std::size_t t = 0; t < set.takes.size(); ++t)
            (set.groups[t] == "tctodd6" ? s.queries : s.library).push_back(t);
        std::shuffle(s.library.begin(), s.library.end(), std::mt19937(5));
        return s;
    }();
    return split;
}

// A library's index as the application derives it. Ids are the takes' positions in the set.
DerivationResult deriveFrom(const TakeSet &set, const std::vector<std::size_t> &members, const IndexParams &params,
                            unsigned threads = 1)
{
    DerivationInput input;
    input.count = members.size();
    input.moments = [&set, &members](std::size_t i) { return set.moments[members[i]]; };
    input.id = [&members](std::size_t i) { return std::int64_t(members[i]); };
    input.label = [&set, &members](std::size_t i) { return set.takes[members[i]].label; };
    input.group = [&set, &members](std::size_t i) { return set.groups[members[i]]; };
    return deriveIndex(input, params, threads);
}

// Auslan sessions 1–5 under default parameters but for the normalisation (built once per kind).
const MotionIndex &auslanIndex(Normalisation kind)
{
    static std::map<Normalisation, MotionIndex> cache;
    auto it = cache.find(kind);
    if (it == cache.end()) {
        IndexParams params;
        params.normalisation = kind;
        it = cache.emplace(kind, deriveFrom(auslan(), auslanSplit().library, params).index).first;
    }
    return it->second;
}

// ---- the reference: a full scan written out here ---------------------------------

QueryOptions plain(int topK, SearchMode mode)
{
    QueryOptions options;
    options.topK = topK;
    options.mode = mode;
    options.withTrace = false;
    options.withVerdict = false;
    return options;
}

bool visibleTo(const MotionIndex &index, Slot slot, const QueryOptions &options)
{
    if (!index.isAlive(slot))
        return false;
    if (options.excludeGroup >= 0 && index.groupOf(slot) == options.excludeGroup)
        return false;
    if (options.excludeId && index.idOf(slot) == *options.excludeId)
        return false;
    return std::find(options.excludeLabels.begin(), options.excludeLabels.end(), index.labelIdOf(slot))
           == options.excludeLabels.end();
}

// Ψ against every visible take, best first: Ψ descending, ties by take id ascending.
std::vector<Match> referenceTopK(const MotionIndex &index, const PsiProfile &query, const QueryOptions &options)
{
    std::vector<Match> all;
    for (Slot s = 0; s < Slot(index.slotCount()); ++s)
        if (visibleTo(index, s, options))
            all.push_back({index.idOf(s), index.labelOf(s), index.psi(query, s), {}});
    std::sort(all.begin(), all.end(),
              [](const Match &a, const Match &b) { return a.psi > b.psi || (a.psi == b.psi && a.id < b.id); });
    all.resize(std::min<std::size_t>(all.size(), std::size_t(std::max(options.topK, 0))));
    return all;
}

std::size_t visibleCount(const MotionIndex &index, const QueryOptions &options)
{
    std::size_t n = 0;
    for (Slot s = 0; s < Slot(index.slotCount()); ++s)
        n += visibleTo(index, s, options) ? 1 : 0;
    return n;
}

// Empty when equal (same ids in the same order, the same Ψ to the bit, the same labels).
QString difference(const std::vector<Match> &got, const std::vector<Match> &want)
{
    if (got.size() != want.size())
        return QStringLiteral("%1 matches instead of %2").arg(got.size()).arg(want.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
        if (got[i].id != want[i].id || got[i].psi != want[i].psi || got[i].label != want[i].label)
            return QStringLiteral("rank %1: id %2 (Ψ %3, %4) instead of id %5 (Ψ %6, %7)")
                .arg(i + 1)
                .arg(got[i].id)
                .arg(got[i].psi, 0, 'g', 17)
                .arg(QString::fromStdString(got[i].label))
                .arg(want[i].id)
                .arg(want[i].psi, 0, 'g', 17)
                .arg(QString::fromStdString(want[i].label));
    }
    return {};
}

// The exact search's own accounting must add up.
QString statsProblem(const QueryResult &r, std::size_t visible)
{
    const SearchStats &s = r.search;
    if (s.mode != SearchMode::Exact)
        return QStringLiteral("mode %1").arg(searchModeName(s.mode));
    if (s.considered != s.bounded + s.psiEvaluated)
        return QStringLiteral("considered %1 ≠ bounded %2 + Ψ-scored %3")
            .arg(s.considered)
            .arg(s.bounded)
            .arg(s.psiEvaluated);
    if (s.considered != s.libraryTakes)
        return QStringLiteral("bounds of %1 of the %2 takes").arg(s.considered).arg(s.libraryTakes);
    if (s.refined > s.considered || s.psiEvaluated > s.refined)
        return QStringLiteral("%1 bounds refined of %2, %3 Ψ-scored")
            .arg(s.refined)
            .arg(s.considered)
            .arg(s.psiEvaluated);
    if (s.psiEvaluated > visible)
        return QStringLiteral("Ψ-scored %1 of %2 visible takes").arg(s.psiEvaluated).arg(visible);
    if (r.candidateCount != s.psiEvaluated)
        return QStringLiteral("candidateCount %1 ≠ Ψ-scored %2").arg(r.candidateCount).arg(s.psiEvaluated);
    if (!r.matches.empty() && s.kthBest != r.matches.back().psi)
        return QStringLiteral("k-th best %1 ≠ last match %2").arg(s.kthBest).arg(r.matches.back().psi);
    if (s.stoppedByBound && !(s.stopBound < s.kthBest))
        return QStringLiteral("stopped at bound %1, not below the k-th best %2").arg(s.stopBound).arg(s.kthBest);
    return {};
}

// One query: exact = the reference = the index's own scan. Adds the share of
// visible takes the exact search Ψ-scored to `scored`; gives the exact matches in `matches`.
QString checkExact(const MotionIndex &index, const PsiProfile &profile, QueryOptions options, double *scored = nullptr,
                   std::vector<Match> *matches = nullptr)
{
    options.mode = SearchMode::Exact;
    const QueryResult exact = index.query(profile, options);
    if (matches)
        *matches = exact.matches;
    options.mode = SearchMode::Scan;
    const QueryResult scan = index.query(profile, options);
    const std::vector<Match> want = referenceTopK(index, profile, options);
    const std::size_t visible = visibleCount(index, options);
    if (QString d = difference(exact.matches, want); !d.isEmpty())
        return QStringLiteral("exact vs reference scan: ") + d;
    if (QString d = difference(scan.matches, want); !d.isEmpty())
        return QStringLiteral("scan mode vs reference scan: ") + d;
    if (scan.search.psiEvaluated != visible)
        return QStringLiteral("the scan Ψ-scored %1 of %2 visible takes").arg(scan.search.psiEvaluated).arg(visible);
    if (QString p = statsProblem(exact, visible); !p.isEmpty())
        return QStringLiteral("exact search stats: ") + p;
    if (scored)
        *scored += double(exact.search.psiEvaluated) / double(std::max<std::size_t>(visible, 1));
    return {};
}

bool bitEqual(const Eigen::VectorXd &a, const Eigen::VectorXd &b)
{
    return a.size() == b.size() && std::equal(a.data(), a.data() + a.size(), b.data());
}

bool bitEqual(const Eigen::MatrixXd &a, const Eigen::MatrixXd &b)
{
    return a.rows() == b.rows() && a.cols() == b.cols() && std::equal(a.data(), a.data() + a.size(), b.data());
}

double relativeDifference(const Eigen::VectorXd &a, const Eigen::VectorXd &b)
{
    double worst = 0.0;
    for (Eigen::Index i = 0; i < a.size(); ++i) {
        const double scale = std::max(std::abs(a(i)), std::abs(b(i)));
        if (scale > 0)
            worst = std::max(worst, std::abs(a(i) - b(i)) / scale);
    }
    return worst;
}

// A random glove-like take: smooth curves on n channels plus noise.
Eigen::MatrixXd randomTake(std::mt19937 &random, int frames, int channels)
{
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    std::normal_distribution<double> noise(0.0, 0.05);
    Eigen::MatrixXd m(frames, channels);
    for (int c = 0; c < channels; ++c) {
        const double amplitude = uniform(random), phase = 3.0 * uniform(random), speed = 2.0 + 2.0 * uniform(random);
        const double offset = uniform(random);
        for (int f = 0; f < frames; ++f)
            m(f, c) = offset + amplitude * std::sin(phase + speed * f / double(frames)) + noise(random);
    }
    return m;
}

PsiProfile rawProfile(const Eigen::MatrixXd &frames, int k = 6)
{
    return PsiProfile::fromSignature(computeSignature(frames), k);
}

} // namespace

class tst_CoreSearch : public QObject
{
    Q_OBJECT

private slots:
    void init();
    void cleanup();

    // The exact search against a full scan.
    void exactEqualsScanOnAuslan_data();
    void exactEqualsScanOnAuslan();
    void exactEqualsScanOnHuGaDBWindows_data();
    void exactEqualsScanOnHuGaDBWindows();
    void exactEqualsScanOnBandaiNamco_data();
    void exactEqualsScanOnBandaiNamco();
    void exactBreaksTiesLikeTheScan();
    void exactOnIdenticalTakes();
    void exactStopsOnlyWhenNothingBetterRemains();
    void storedVectorsMovePsiByLessThanTheirRounding();
    void boundHoldsOnEveryPair_data();
    void boundHoldsOnEveryPair();
    void overlayAnswersLikeAScan();

    // The input normalisations.
    void gramEqualsNormalisedFrames_data();
    void gramEqualsNormalisedFrames();
    void accumulatorStatistics();
    void fromPartsRejectsMalformedParts();
    void stillTakeHasNoCentredSignature();

    // The derivation.
    void derivationIsIndependentOfThreads();

    // The verdict.
    void verdictEvidenceIsTheFullScans();
    void calibrationIsWhatSearchesSay();
    void noiseIsNeverAMatch();
    void removedLabelsAreRarelyMatched();
    void otherChannelLayoutIsRefused();
    void calibrationThresholdsFollowTheFalseAcceptRate();
    void calibrationPerLabelAndRatio();

    // Recall tuning.
    void recallTuningMeetsTarget();

private:
    QElapsedTimer m_timer;
};

void tst_CoreSearch::init()
{
    m_timer.start();
}

void tst_CoreSearch::cleanup()
{
    qInfo("%s: %lld ms", QTest::currentTestFunction(), qint64(m_timer.elapsed()));
}

// ---- the exact search -----------------------------------------------------------

void tst_CoreSearch::exactEqualsScanOnAuslan_data()
{
    QTest::addColumn<int>("normalisation");
    QTest::addColumn<int>("k");
    for (Normalisation kind : {Normalisation::Centred, Normalisation::None})
        for (int k : {1, 5, 10})
            QTest::addRow("%s k=%d", normalisationName(kind), k) << int(kind) << k;
}

void tst_CoreSearch::exactEqualsScanOnAuslan()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd6");
    QFETCH(int, normalisation);
    QFETCH(int, k);
    const TakeSet &set = auslan();
    QCOMPARE(set.takes.size(), std::size_t(1710));
    const MotionIndex &index = auslanIndex(Normalisation(normalisation));
    QCOMPARE(index.size(), std::size_t(1425));
    QCOMPARE(index.normalisation().kind(), Normalisation(normalisation));
    double scored = 0.0;
    for (std::size_t q : auslanSplit().queries) {
        const PsiProfile profile = index.describe(set.moments[q]);
        const QString problem = checkExact(index, profile, plain(k, SearchMode::Exact), &scored);
        QVERIFY2(problem.isEmpty(), qPrintable(QString::fromStdString(set.takes[q].source) + ": " + problem));
    }
    scored /= double(auslanSplit().queries.size());
    qInfo("exact search Ψ-scored %.1f%% of the library on average", 100 * scored);
    QVERIFY2(scored < 1.0, "the bound never pruned anything");
}

// Each depth of the bound: one vector (the first bounds alone), two, and every
// Ψ vector (the first bound refined with five more).
void tst_CoreSearch::exactEqualsScanOnHuGaDBWindows_data()
{
    QTest::addColumn<int>("boundVectors");
    for (int m : {1, 2, 6})
        QTest::addRow("bound vectors %d", m) << m;
}

void tst_CoreSearch::exactEqualsScanOnHuGaDBWindows()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("hugadb");
    QFETCH(int, boundVectors);
    const TakeSet &set = hugadbWindows();
    QVERIFY2(set.takes.size() > 3000, qPrintable(QString::number(set.takes.size())));
    std::vector<std::size_t> members(set.takes.size());
    std::iota(members.begin(), members.end(), std::size_t(0));
    IndexParams params;                        // centred, exact
    params.verdict.maxCalibrationQueries = 50; // the verdict is not under test here; keep the build short
    params.boundVectors = boundVectors;
    const MotionIndex index = deriveFrom(set, members, params).index;
    QCOMPARE(index.size(), set.takes.size());
    // Every 17th window queries the others, its own recording left out (its
    // overlapping neighbours would otherwise be found trivially).
    double scored = 0.0;
    std::size_t queries = 0;
    for (std::size_t q = 0; q < set.takes.size(); q += 17, ++queries) {
        const PsiProfile profile = index.describe(set.moments[q]);
        for (int k : {1, 10}) {
            QueryOptions options = plain(k, SearchMode::Exact);
            options.excludeGroup = index.groupId(set.groups[q]);
            options.excludeId = std::int64_t(q);
            QVERIFY(options.excludeGroup >= 0);
            std::vector<Match> matches;
            const QString problem = checkExact(index, profile, options, k == 10 ? &scored : nullptr, &matches);
            QVERIFY2(problem.isEmpty(), qPrintable(QString::fromStdString(set.takes[q].source) + ": " + problem));
            QCOMPARE(matches.size(), std::size_t(k));
            for (const Match &m : matches)
                QVERIFY(set.groups[std::size_t(m.id)] != set.groups[q]);
        }
    }
    qInfo("%zu windows, %zu queries; exact top-10 Ψ-scored %.1f%% of the visible takes", set.takes.size(), queries,
          100 * scored / double(queries));
    QVERIFY2(scored < 0.5 * double(queries), "the bound pruned less than half of the library");
}

void tst_CoreSearch::exactEqualsScanOnBandaiNamco_data()
{
    QTest::addColumn<int>("normalisation");
    QTest::newRow("centred") << int(Normalisation::Centred);
    QTest::newRow("none") << int(Normalisation::None);
}

void tst_CoreSearch::exactEqualsScanOnBandaiNamco()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("bandai-namco-ds2");
    QFETCH(int, normalisation);
    const TakeSet &set = bandai();
    QCOMPARE(set.takes.size(), std::size_t(350));
    std::vector<std::size_t> library, queries;
    for (std::size_t t = 0; t < set.takes.size(); ++t)
        (set.takes[t].source.ends_with("_005.bvh") ? queries : library).push_back(t);
    QCOMPARE(queries.size(), std::size_t(70));
    std::shuffle(library.begin(), library.end(), std::mt19937(8));
    IndexParams params;
    params.normalisation = Normalisation(normalisation);
    const MotionIndex index = deriveFrom(set, library, params).index;
    QCOMPARE(index.size(), std::size_t(280));
    for (std::size_t q : queries) {
        const PsiProfile profile = index.describe(set.moments[q]);
        for (int k : {1, 5, 10}) {
            const QString problem = checkExact(index, profile, plain(k, SearchMode::Exact));
            QVERIFY2(problem.isEmpty(), qPrintable(QString::fromStdString(set.takes[q].source) + ": " + problem));
        }
    }
}

void tst_CoreSearch::exactBreaksTiesLikeTheScan()
{
    // 25 distinct takes, each enrolled three times: as itself, with every
    // vector's sign flipped and with two vectors' signs flipped. Ψ ignores the
    // signs, so each triple ties to the bit, and their features coincide (after
    // the sign rule) or are each other's negation: their bounds are equal too.
    // Ids are shuffled so that slot order says nothing about id order.
    std::mt19937 random(17);
    const int distinct = 25;
    std::vector<int> ids(3 * distinct);
    std::iota(ids.begin(), ids.end(), 0);
    std::shuffle(ids.begin(), ids.end(), random);
    std::vector<IndexedTake> takes;
    std::vector<PsiProfile> originals;
    for (int d = 0; d < distinct; ++d) {
        const PsiProfile p = rawProfile(randomTake(random, 40, 8));
        originals.push_back(p);
        PsiProfile flipped = p;
        flipped.vectors *= -1.0;
        PsiProfile partly = p;
        partly.vectors.col(0) *= -1.0;
        partly.vectors.col(2) *= -1.0;
        const std::string label = "c" + std::to_string(d % 8);
        for (const PsiProfile &copy : {p, flipped, partly})
            takes.push_back({ids[takes.size()], label, {}, copy, {}});
    }
    IndexParams params;
    params.levels = 5;
    params.normalisation = Normalisation::None;
    MotionIndex index = MotionIndex::build(takes, params);
    QCOMPARE(index.size(), std::size_t(75));

    std::vector<PsiProfile> queries = originals;
    for (int i = 0; i < 25; ++i)
        queries.push_back(rawProfile(randomTake(random, 50, 8)));
    std::size_t tiesAtTheCut = 0;
    auto checkAll = [&](const char *what) {
        for (std::size_t q = 0; q < queries.size(); ++q) {
            for (int k : {1, 2, 3, 4, 5, 7, 11, 100}) {
                const QString problem = checkExact(index, queries[q], plain(k, SearchMode::Exact));
                if (!problem.isEmpty())
                    return QStringLiteral("%1, query %2, k=%3: %4").arg(what).arg(q).arg(k).arg(problem);
                const auto ref = referenceTopK(index, queries[q], plain(k + 1, SearchMode::Scan));
                if (std::size_t(k) < ref.size() && ref[std::size_t(k)].psi == ref[std::size_t(k) - 1].psi)
                    ++tiesAtTheCut; // the k-th and (k+1)-th tie: only the id decides
            }
        }
        return QString();
    };
    QString problem = checkAll("built");
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    QVERIFY2(tiesAtTheCut > 20, qPrintable(QString::number(tiesAtTheCut)));

    // Copies enrolled later (the overlay, scanned before the built takes) with
    // ids below and above the built ones must interleave by id just the same.
    for (int d = 0; d < distinct; d += 3) {
        index.insert({-1 - d, "late", {}, originals[std::size_t(d)], {}});
        PsiProfile flipped = originals[std::size_t(d)];
        flipped.vectors.col(1) *= -1.0;
        index.insert({1000 + d, "late", {}, flipped, {}});
    }
    index.remove(ids[4]);
    index.remove(ids[30]);
    QCOMPARE(index.size(), std::size_t(75 + 18 - 2));
    tiesAtTheCut = 0;
    problem = checkAll("with the overlay");
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    QVERIFY2(tiesAtTheCut > 20, qPrintable(QString::number(tiesAtTheCut)));
    // Spelled out for one query: its four copies tie, the lowest ids first.
    const auto top = index.query(originals[0], plain(4, SearchMode::Exact)).matches;
    QCOMPARE(top.size(), std::size_t(4));
    std::vector<std::int64_t> expected{-1, ids[0], ids[1], ids[2]};
    std::sort(expected.begin(), expected.end());
    for (std::size_t i = 0; i < 4; ++i) {
        QCOMPARE(top[i].id, expected[i]);
        QVERIFY(top[i].psi == top[0].psi);
    }
}

void tst_CoreSearch::exactOnIdenticalTakes()
{
    // Twelve copies of one take: every Ψ ties, every feature is the same point.
    std::mt19937 random(23);
    const PsiProfile p = rawProfile(randomTake(random, 60, 10));
    const std::vector<std::int64_t> ids{40, 3, 17, 8, 25, 11, 2, 30, 19, 5, 14, 22};
    std::vector<IndexedTake> takes;
    for (std::int64_t id : ids)
        takes.push_back({id, "same", {}, p, {}});
    IndexParams params;
    params.levels = 4;
    params.normalisation = Normalisation::None;
    MotionIndex index = MotionIndex::build(takes, params);
    std::vector<std::int64_t> ascending = ids;
    std::sort(ascending.begin(), ascending.end());
    for (int k : {1, 5, 12, 20}) {
        const auto got = index.query(p, plain(k, SearchMode::Exact)).matches;
        QCOMPARE(got.size(), std::size_t(std::min(k, 12)));
        for (std::size_t i = 0; i < got.size(); ++i)
            QCOMPARE(got[i].id, ascending[i]);
        const QString problem = checkExact(index, p, plain(k, SearchMode::Exact));
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }
    index.insert({1, "same", {}, p, {}});
    index.insert({100, "same", {}, p, {}});
    QVERIFY(index.remove(2));
    const auto got = index.query(p, plain(3, SearchMode::Exact)).matches;
    QCOMPARE(got.size(), std::size_t(3));
    QCOMPARE(got[0].id, std::int64_t(1));
    QCOMPARE(got[1].id, std::int64_t(3));
    QCOMPARE(got[2].id, std::int64_t(5));
    QueryOptions without = plain(3, SearchMode::Exact);
    without.excludeId = 3;
    const auto rest = index.query(p, without).matches;
    QCOMPARE(rest[1].id, std::int64_t(5));
    QCOMPARE(rest[2].id, std::int64_t(8));
}

void tst_CoreSearch::exactStopsOnlyWhenNothingBetterRemains()
{
    // With k = 1 and as many feature components as channels (r = n), the bound
    // is tight: the feature distance is ‖u₁ ∓ v₁‖ itself, so |u₁·v₁| = 1 − d²/2
    // and Ψ equals its bound. A take far from the query can still win through
    // its weight. The search must not stop before reaching it: its stopping
    // bound over the takes not yet seen may not be any lower than theirs.
    auto profile = [](Eigen::Vector3d v, double weight) {
        PsiProfile p;
        p.vectors = v.normalized();
        p.weights = Eigen::VectorXd::Constant(1, weight);
        return p;
    };
    IndexParams params;
    params.levels = 3;
    params.psiK = 1;
    params.normalisation = Normalisation::None;
    std::vector<IndexedTake> takes;
    // Near the query e₁ with little weight: Ψ = ½(0.5 + 0.1)·0.95 = 0.285 …
    for (int i = 0; i < 6; ++i) {
        const double c = 0.95 - 0.01 * i, s = std::sqrt(1 - c * c);
        takes.push_back({i, "near", {}, profile({c, s * std::cos(i), s * std::sin(i)}, 0.1), {}});
    }
    // … far from it (|u·v| = 0.6) with much: Ψ = ½(0.5 + 0.6)·0.6 = 0.33, the best.
    takes.push_back({100, "far", {}, profile({0.6, 0.0, 0.8}, 0.6), {}});
    takes.push_back({101, "far", {}, profile({-0.6, 0.8, 0.0}, 0.6), {}}); // the same through the sign
    const MotionIndex index = MotionIndex::build(takes, params);
    const PsiProfile query = profile({1.0, 0.0, 0.0}, 0.5);
    const auto top = index.query(query, plain(2, SearchMode::Exact)).matches;
    QCOMPARE(top.size(), std::size_t(2));
    QCOMPARE(top[0].id, std::int64_t(100));
    QCOMPARE(top[1].id, std::int64_t(101));
    QVERIFY(std::abs(top[0].psi - 0.33) < 1e-7); // the index keeps the vectors in single precision
    QCOMPARE(index.query(query, plain(1, SearchMode::Exact)).matches.front().id, std::int64_t(100));
    for (int k : {1, 2, 3, 8}) {
        const QString problem = checkExact(index, query, plain(k, SearchMode::Exact));
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }

    // The same on random libraries: random directions and weights, so the
    // distance order and the Ψ order disagree everywhere.
    std::mt19937 random(29);
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> weight(0.02, 0.98);
    for (int library = 0; library < 4; ++library) {
        std::vector<IndexedTake> many;
        for (int t = 0; t < 300; ++t)
            many.push_back({t,
                            "l" + std::to_string(t % 30),
                            {},
                            profile({normal(random), normal(random), normal(random)}, weight(random)),
                            {}});
        const MotionIndex randomIndex = MotionIndex::build(many, params);
        std::size_t stopped = 0;
        for (int q = 0; q < 100; ++q) {
            const PsiProfile p = profile({normal(random), normal(random), normal(random)}, weight(random));
            for (int k : {1, 3, 10}) {
                const QString problem = checkExact(randomIndex, p, plain(k, SearchMode::Exact));
                QVERIFY2(problem.isEmpty(),
                         qPrintable(
                             QStringLiteral("library %1, query %2, k=%3: %4").arg(library).arg(q).arg(k).arg(problem)));
                stopped += randomIndex.query(p, plain(k, SearchMode::Exact)).search.stoppedByBound ? 1 : 0;
            }
        }
        QVERIFY2(stopped > 100, qPrintable(QString::number(stopped))); // the stopping rule was exercised
    }
}

// The index keeps the singular vectors in single precision. Its Ψ must be
// Ψ of those stored vectors, summed in double precision, and within 2⁻²⁴ of
// Ψ of the vectors as computed (docs/exact-search.md section 5).
void tst_CoreSearch::storedVectorsMovePsiByLessThanTheirRounding()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd6");
    const TakeSet &set = auslan();
    const MotionIndex &index = auslanIndex(Normalisation::Centred);
    const auto &queries = auslanSplit().queries;
    double largestMove = 0.0;
    for (std::size_t i = 0; i < queries.size(); i += 15) {
        const PsiProfile query = index.describe(set.moments[queries[i]]);
        for (Slot s = 0; s < Slot(index.slotCount()); ++s) {
            const double stored = index.psi(query, s);
            QVERIFY(std::abs(stored - psiSimilarity(query, index.storedProfile(s))) <= 1e-14);
            const PsiProfile computed = index.describe(set.moments[std::size_t(index.idOf(s))]);
            largestMove = std::max(largestMove, std::abs(stored - psiSimilarity(query, computed)));
        }
    }
    QVERIFY2(largestMove <= std::ldexp(1.0, -24), qPrintable(QString::number(largestMove, 'g', 3)));
    QVERIFY(largestMove > 0.0); // they are rounded
}

void tst_CoreSearch::boundHoldsOnEveryPair_data()
{
    QTest::addColumn<int>("normalisation");
    QTest::newRow("centred") << int(Normalisation::Centred);
    QTest::newRow("none") << int(Normalisation::None);
}

void tst_CoreSearch::boundHoldsOnEveryPair()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd6");
    QFETCH(int, normalisation);
    const TakeSet &set = auslan();
    const MotionIndex &index = auslanIndex(Normalisation(normalisation));
    const auto &queries = auslanSplit().queries;
    QCOMPARE(queries.size(), std::size_t(285));
    QCOMPARE(index.slotCount(), std::size_t(1425));
    std::size_t pairs = 0;
    double worstExcess = -std::numeric_limits<double>::infinity();
    double meanGap = 0.0;
    for (std::size_t q : queries) {
        const PsiProfile profile = index.describe(set.moments[q]);
        const Eigen::VectorXd feature = index.featureOf(profile);
        for (Slot s = 0; s < Slot(index.slotCount()); ++s) {
            const double psi = index.psi(profile, s);
            const double bound = index.psiBound(profile, s);
            ++pairs;
            worstExcess = std::max(worstExcess, psi - bound);
            meanGap += bound - psi;
            if (!(psi <= bound + MotionIndex::kStoredVectorExcess) || !(bound <= 1.0 + 1e-12))
                QFAIL(qPrintable(QStringLiteral("%1 against take %2: Ψ %3, bound %4")
                                     .arg(QString::fromStdString(set.takes[q].source))
                                     .arg(index.idOf(s))
                                     .arg(psi, 0, 'g', 17)
                                     .arg(bound, 0, 'g', 17)));
        }
    }
    QCOMPARE(pairs, std::size_t(285 * 1425));
    // The bound is tight where it must be: a library take against itself
    // (feature distance 0) has Ψ equal to its bound, but for the rounding of
    // the stored vectors.
    for (Slot s = 0; s < Slot(index.slotCount()); ++s) {
        const PsiProfile own = index.describe(set.moments[std::size_t(index.idOf(s))]);
        const double psi = index.psi(own, s);
        QVERIFY2(std::abs(index.psiBound(own, s) - psi) <= MotionIndex::kStoredVectorExcess,
                 qPrintable(QString::number(s)));
    }
    qInfo("%zu pairs: largest Ψ − bound %.3g, mean bound − Ψ %.3f", pairs, worstExcess, meanGap / double(pairs));
}

void tst_CoreSearch::overlayAnswersLikeAScan()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd6");
    const TakeSet &set = auslan();
    const Split &split = auslanSplit();
    // One normalisation for both indexes (fitted on all five sessions), so that
    // every take has the same profile in both and Ψ values compare to the bit.
    InputNormalisation::Accumulator accumulator;
    for (std::size_t t : split.library)
        accumulator.add(set.moments[t]);
    const InputNormalisation normalisation = accumulator.finish(Normalisation::Centred);
    IndexParams params;
    params.verdict.maxCalibrationQueries = 200; // the verdict is not under test here
    std::vector<IndexedTake> early, late, all;
    for (std::size_t t : split.library) {
        IndexedTake take{std::int64_t(t),
                         set.takes[t].label,
                         set.groups[t],
                         PsiProfile::fromSignature(normalisation.signature(set.moments[t]), params.psiK),
                         {}};
        const bool isLate = set.groups[t] == "tctodd4" || set.groups[t] == "tctodd5";
        (isLate ? late : early).push_back(take);
        all.push_back(take);
    }
    QCOMPARE(early.size(), std::size_t(855));
    QCOMPARE(late.size(), std::size_t(570));
    MotionIndex partial = MotionIndex::build(early, params, normalisation);
    const Eigen::MatrixXd basis = partial.featureSpace().basis();
    for (const IndexedTake &take : late)
        partial.insert(take);
    const MotionIndex full = MotionIndex::build(all, params, normalisation);
    QCOMPARE(partial.size(), full.size());
    QCOMPARE(partial.stats().takesSinceBuild, late.size());
    QVERIFY(bitEqual(partial.featureSpace().basis(), basis)); // Z is fixed until a rebuild

    for (std::size_t q : split.queries) {
        const PsiProfile profile = full.describe(set.moments[q]);
        QVERIFY(bitEqual(partial.describe(set.moments[q]).vectors, profile.vectors));
        for (int k : {1, 5, 10}) {
            const QString problem = checkExact(partial, profile, plain(k, SearchMode::Exact));
            QVERIFY2(problem.isEmpty(), qPrintable(QString::fromStdString(set.takes[q].source) + ": " + problem));
            const auto fromPartial = partial.query(profile, plain(k, SearchMode::Exact)).matches;
            const auto fromFull = full.query(profile, plain(k, SearchMode::Scan)).matches;
            const QString d = difference(fromPartial, fromFull);
            QVERIFY2(d.isEmpty(),
                     qPrintable(QString::fromStdString(set.takes[q].source) + ": overlay vs full index: " + d));
        }
        // The bound holds on the overlay's takes too.
        const Eigen::VectorXd feature = partial.featureOf(profile);
        for (Slot s = Slot(early.size()); s < Slot(partial.slotCount()); ++s)
            QVERIFY(partial.psi(profile, s) <= partial.psiBound(profile, s) + 1e-12);
    }

    // Removals and relabels of built and of enrolled takes.
    std::set<std::int64_t> removed;
    for (std::size_t i = 0; i < 20; ++i) {
        removed.insert(early[i * 37].id);
        removed.insert(late[i * 23].id);
    }
    for (std::int64_t id : removed)
        QVERIFY(partial.remove(id));
    QCOMPARE(partial.size(), full.size() - removed.size());
    std::map<std::int64_t, std::string> relabelled;
    for (std::size_t i = 0; i < 10; ++i) {
        // A removed take cannot be relabelled (relabel() says so); those are skipped here.
        if (!removed.count(early[i * 41 + 1].id))
            relabelled[early[i * 41 + 1].id] = i % 2 ? "renamed" : set.takes[std::size_t(late[0].id)].label;
        if (!removed.count(late[i * 29 + 1].id))
            relabelled[late[i * 29 + 1].id] = "renamed-late";
    }
    QVERIFY(relabelled.size() >= 15);
    QVERIFY(!partial.relabel(*removed.begin(), "gone"));
    for (const auto &[id, label] : relabelled)
        QVERIFY(partial.relabel(id, label));
    for (std::size_t q : split.queries) {
        const PsiProfile profile = partial.describe(set.moments[q]);
        for (int k : {1, 10, 50}) {
            const QString problem = checkExact(partial, profile, plain(k, SearchMode::Exact));
            QVERIFY2(problem.isEmpty(), qPrintable(QString::fromStdString(set.takes[q].source) + ": " + problem));
        }
        for (const Match &m : partial.query(profile, plain(50, SearchMode::Exact)).matches) {
            QVERIFY(!removed.count(m.id));
            const auto it = relabelled.find(m.id);
            QCOMPARE(m.label, it != relabelled.end() ? it->second : set.takes[std::size_t(m.id)].label);
        }
    }
}

// ---- the input normalisations -------------------------------------------------------

void tst_CoreSearch::gramEqualsNormalisedFrames_data()
{
    QTest::addColumn<QString>("dataset");
    QTest::newRow("auslan") << "auslan-hq/tctodd1";
    QTest::newRow("hugadb") << "hugadb";
    QTest::newRow("bandai-namco") << "bandai-namco-ds2";
}

void tst_CoreSearch::gramEqualsNormalisedFrames()
{
    QFETCH(QString, dataset);
    MOTIONDEX_REQUIRE_SHARED_DATA(dataset);
    // A few takes of each set: glove values with resting offsets, raw IMU
    // integers in the thousands, body positions.
    std::vector<const Take *> takes;
    if (dataset == "hugadb") {
        for (std::size_t t = 0; t < hugadbWindows().takes.size() && takes.size() < 12; t += 300)
            takes.push_back(&hugadbWindows().takes[t]);
    } else if (dataset == "bandai-namco") {
        for (std::size_t t = 0; t < bandai().takes.size() && takes.size() < 12; t += 29)
            takes.push_back(&bandai().takes[t]);
    } else {
        for (std::size_t t = 0; t < auslan().takes.size() && takes.size() < 12; ++t)
            if (auslan().groups[t] == "tctodd1" && t % 23 == 0)
                takes.push_back(&auslan().takes[t]);
    }
    QCOMPARE(takes.size(), std::size_t(12));
    InputNormalisation::Accumulator accumulator;
    for (const Take *take : takes)
        accumulator.add(TakeMoments::of(take->frames));
    for (Normalisation kind :
         {Normalisation::None, Normalisation::Channels, Normalisation::Centred, Normalisation::CentredScaled}) {
        const InputNormalisation normalisation = accumulator.finish(kind);
        QCOMPARE(normalisation.kind(), kind);
        for (const Take *take : takes) {
            const QString where = QStringLiteral("%1, %2").arg(normalisationName(kind),
                                                               QString::fromStdString(take->source));
            const TakeMoments moments = TakeMoments::of(take->frames);
            const Eigen::MatrixXd applied = normalisation.apply(take->frames);
            QCOMPARE(applied.rows(), take->frames.rows());
            const Eigen::MatrixXd direct = applied.transpose() * applied;
            const Eigen::MatrixXd gram = normalisation.gram(moments);
            QVERIFY2((gram - direct).norm() <= 1e-9 * direct.norm(), qPrintable(where));
            // Entry by entry too, against the scale of its two channels, so that a
            // quiet channel's error is not hidden by a loud one.
            const double floor = 1e-12 * direct.diagonal().maxCoeff();
            for (Eigen::Index i = 0; i < gram.rows(); ++i)
                for (Eigen::Index j = 0; j < gram.cols(); ++j)
                    QVERIFY2(std::abs(gram(i, j) - direct(i, j))
                                 <= 1e-9 * std::sqrt(direct(i, i) * direct(j, j)) + floor,
                             qPrintable(where + QStringLiteral(" (%1, %2)").arg(i).arg(j)));
            // The signature is that of the normalised frames.
            const MotionSignature fromMoments = normalisation.signature(moments);
            const MotionSignature fromFrames = computeSignature(applied);
            QVERIFY2((fromMoments.eigenvalues - fromFrames.eigenvalues).cwiseAbs().maxCoeff()
                         <= 1e-9 * fromFrames.eigenvalues(0),
                     qPrintable(where));
            if (fromFrames.eigenvalues(0) > 1.01 * fromFrames.eigenvalues(1))
                QVERIFY2(std::abs(std::abs(fromMoments.firstVector().dot(fromFrames.firstVector())) - 1.0) < 1e-9,
                         qPrintable(where));
        }
        // Centred takes have zero channel means, and only they (Channels has zero library means).
        QCOMPARE(normalisation.apply(takes.front()->frames).colwise().mean().cwiseAbs().maxCoeff() < 1e-9,
                 normalisation.centresEachTake());
        // CentredScaled: each channel is Centred's times √((1 + f²)/(s² + f²)), s its spread in Centred's take.
        if (kind == Normalisation::CentredScaled) {
            const InputNormalisation centred = accumulator.finish(Normalisation::Centred);
            for (const Take *take : takes) {
                const Eigen::MatrixXd plain = centred.apply(take->frames);
                const Eigen::MatrixXd scaled = normalisation.apply(take->frames);
                for (Eigen::Index c = 0; c < plain.cols(); ++c) {
                    const double s2 = plain.col(c).squaredNorm() / double(plain.rows());
                    const double f2 = kTakeScaleFloor * kTakeScaleFloor;
                    QVERIFY((scaled.col(c) - plain.col(c) * std::sqrt((1 + f2) / (s2 + f2))).norm()
                            <= 1e-12 * (1.0 + plain.col(c).norm()));
                }
            }
        }
    }
}

void tst_CoreSearch::accumulatorStatistics()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1");
    MOTIONDEX_REQUIRE_SHARED_DATA("hugadb");
    // Auslan session 1 and 200 HuGaDB windows (offsets of thousands).
    for (int set = 0; set < 2; ++set) {
        std::vector<const Take *> takes;
        if (set == 0) {
            for (std::size_t t = 0; t < auslan().takes.size(); ++t)
                if (auslan().groups[t] == "tctodd1")
                    takes.push_back(&auslan().takes[t]);
            QCOMPARE(takes.size(), std::size_t(285));
        } else {
            for (std::size_t t = 0; t < hugadbWindows().takes.size() && takes.size() < 200; t += 7)
                takes.push_back(&hugadbWindows().takes[t]);
        }
        std::vector<TakeMoments> moments;
        for (const Take *take : takes)
            moments.push_back(TakeMoments::of(take->frames));
        InputNormalisation::Accumulator once, again, firstHalf, secondHalf, blocks, block;
        for (std::size_t t = 0; t < moments.size(); ++t) {
            once.add(moments[t]);
            again.add(moments[t]);
            (t < moments.size() / 2 ? firstHalf : secondHalf).add(moments[t]);
            block.add(moments[t]);
            if (t % 50 == 49 || t + 1 == moments.size()) {
                blocks.merge(block);
                block = {};
            }
        }
        InputNormalisation::Accumulator merged = firstHalf;
        merged.merge(secondHalf);
        QCOMPARE(merged.takes(), moments.size());
        QCOMPARE(blocks.takes(), moments.size());
        InputNormalisation::Accumulator fromEmpty;
        fromEmpty.merge(once);
        InputNormalisation::Accumulator withEmpty = once;
        withEmpty.merge(InputNormalisation::Accumulator());

        // Direct statistics from the frames: mean and spread over all frames,
        // pooled spread about each take's own mean (two passes, long double).
        const Eigen::Index n = takes.front()->frames.cols();
        std::vector<long double> sum(std::size_t(n), 0.0L), squares(std::size_t(n), 0.0L), within(std::size_t(n), 0.0L);
        long double frames = 0;
        for (const Take *take : takes) {
            frames += take->frames.rows();
            for (Eigen::Index c = 0; c < n; ++c) {
                long double own = 0;
                for (Eigen::Index f = 0; f < take->frames.rows(); ++f)
                    own += take->frames(f, c);
                sum[std::size_t(c)] += own;
                own /= take->frames.rows();
                for (Eigen::Index f = 0; f < take->frames.rows(); ++f)
                    within[std::size_t(c)] += (take->frames(f, c) - own) * (take->frames(f, c) - own);
            }
        }
        Eigen::VectorXd mean(n), channelScale(n), centredScale(n);
        for (Eigen::Index c = 0; c < n; ++c)
            mean(c) = double(sum[std::size_t(c)] / frames);
        for (const Take *take : takes)
            for (Eigen::Index c = 0; c < n; ++c)
                for (Eigen::Index f = 0; f < take->frames.rows(); ++f)
                    squares[std::size_t(c)] += (take->frames(f, c) - (long double)mean(c))
                                               * (take->frames(f, c) - (long double)mean(c));
        for (Eigen::Index c = 0; c < n; ++c) {
            channelScale(c) = double(1.0L / std::sqrt(squares[std::size_t(c)] / frames));
            centredScale(c) = double(1.0L / std::sqrt(within[std::size_t(c)] / frames));
        }

        for (Normalisation kind : {Normalisation::Channels, Normalisation::Centred, Normalisation::CentredScaled}) {
            const InputNormalisation a = once.finish(kind);
            QVERIFY(a == again.finish(kind)); // the same takes in the same order: bit-identical
            QVERIFY(a == fromEmpty.finish(kind));
            QVERIFY(a == withEmpty.finish(kind));
            for (const InputNormalisation &b : {merged.finish(kind), blocks.finish(kind)}) {
                QCOMPARE(b.kind(), kind);
                QCOMPARE(b.offset().size(), a.offset().size());
                QCOMPARE(b.scale().size(), n);
                QVERIFY2(relativeDifference(a.scale(), b.scale()) <= 1e-12,
                         qPrintable(QString::number(relativeDifference(a.scale(), b.scale()))));
                if (kind == Normalisation::Channels)
                    QVERIFY2(relativeDifference(a.offset(), b.offset()) <= 1e-12,
                             qPrintable(QString::number(relativeDifference(a.offset(), b.offset()))));
            }
            if (kind == Normalisation::Channels) {
                QVERIFY2(relativeDifference(a.offset(), mean) <= 1e-12,
                         qPrintable(QString::number(relativeDifference(a.offset(), mean))));
                QVERIFY2(relativeDifference(a.scale(), channelScale) <= 1e-10,
                         qPrintable(QString::number(relativeDifference(a.scale(), channelScale))));
            } else {
                QCOMPARE(a.offset().size(), Eigen::Index(0));
                QVERIFY2(relativeDifference(a.scale(), centredScale) <= 1e-10,
                         qPrintable(QString::number(relativeDifference(a.scale(), centredScale))));
            }
        }
        QCOMPARE(once.finish(Normalisation::None), InputNormalisation());
    }
    // Nothing added: only None can be finished.
    const InputNormalisation::Accumulator empty;
    QCOMPARE(empty.finish(Normalisation::None).kind(), Normalisation::None);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, empty.finish(Normalisation::Centred));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, empty.finish(Normalisation::Channels));
    // Takes of different widths cannot share statistics.
    InputNormalisation::Accumulator narrow;
    narrow.add(TakeMoments::of(Eigen::MatrixXd::Random(20, 4)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, narrow.add(TakeMoments::of(Eigen::MatrixXd::Random(20, 5))));
    InputNormalisation::Accumulator wide;
    wide.add(TakeMoments::of(Eigen::MatrixXd::Random(20, 5)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, narrow.merge(wide));
}

void tst_CoreSearch::fromPartsRejectsMalformedParts()
{
    InputNormalisation::Accumulator accumulator;
    std::mt19937 random(3);
    for (int t = 0; t < 10; ++t)
        accumulator.add(TakeMoments::of(randomTake(random, 30, 5)));
    // Every kind round-trips through its parts.
    for (Normalisation kind :
         {Normalisation::None, Normalisation::Channels, Normalisation::Centred, Normalisation::CentredScaled}) {
        const InputNormalisation n = accumulator.finish(kind);
        QCOMPARE(InputNormalisation::fromParts(kind, n.offset(), n.scale()), n);
    }
    const Eigen::VectorXd good = Eigen::VectorXd::Constant(5, 0.5);
    const Eigen::VectorXd none;
    Eigen::VectorXd zero = good, negative = good, nan = good, inf = good;
    zero(2) = 0.0;
    negative(1) = -0.5;
    nan(3) = std::numeric_limits<double>::quiet_NaN();
    inf(0) = std::numeric_limits<double>::infinity();
    using N = Normalisation;
    // None takes no statistics at all.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, InputNormalisation::fromParts(N::None, good, none));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, InputNormalisation::fromParts(N::None, none, good));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, InputNormalisation::fromParts(N::None, good, good));
    // Channels needs an offset and a scale of one length.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, InputNormalisation::fromParts(N::Channels, none, good));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, InputNormalisation::fromParts(N::Channels, good, none));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             InputNormalisation::fromParts(N::Channels, good, Eigen::VectorXd::Ones(4)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, InputNormalisation::fromParts(N::Channels, nan, good));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, InputNormalisation::fromParts(N::Channels, inf, good));
    // Centred needs a scale and no offset.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, InputNormalisation::fromParts(N::Centred, none, none));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, InputNormalisation::fromParts(N::Centred, good, good));
    // A scale must be positive and finite.
    for (const Eigen::VectorXd &bad : {zero, negative, nan, inf}) {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, InputNormalisation::fromParts(N::Centred, none, bad));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, InputNormalisation::fromParts(N::Channels, good, bad));
    }
    // Well-formed parts are taken as they are.
    const InputNormalisation channels = InputNormalisation::fromParts(N::Channels, good, good);
    QCOMPARE(channels.channels(), Eigen::Index(5));
    QVERIFY(bitEqual(channels.offset(), good));
    const InputNormalisation centred = InputNormalisation::fromParts(N::Centred, none, good);
    QCOMPARE(centred.kind(), N::Centred);
    QCOMPARE(InputNormalisation::fromParts(N::None, none, none), InputNormalisation());
    // A take of another width is refused by a fitted normalisation.
    const TakeMoments six = TakeMoments::of(Eigen::MatrixXd::Random(10, 6));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, centred.gram(six));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, channels.signature(six));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, centred.apply(Eigen::MatrixXd::Random(10, 6)));
    QVERIFY(InputNormalisation().gram(six).allFinite()); // None has no width of its own
}

void tst_CoreSearch::stillTakeHasNoCentredSignature()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd6");
    const TakeSet &set = auslan();
    const MotionIndex &centred = auslanIndex(Normalisation::Centred);
    const MotionIndex &raw = auslanIndex(Normalisation::None);
    // A hand held still: one posture repeated, every channel constant. A real
    // posture and random ones (whose channel means do not come out exact from
    // the rounded sum/m, so only an exact zero, not rounding noise, may be left).
    std::vector<Eigen::RowVectorXd> postures{set.takes.front().frames.row(10), set.takes[900].frames.row(3)};
    std::srand(7);
    for (int i = 0; i < 8; ++i)
        postures.push_back(Eigen::RowVectorXd::Random(22) * 3.0);
    for (const Eigen::RowVectorXd &posture : postures) {
        for (int frames : {1, 2, 80, 333}) {
            const TakeMoments moments = TakeMoments::of(posture.replicate(frames, 1));
            const Eigen::MatrixXd gram = moments.fullCentredGram();
            QVERIFY2(gram.cwiseAbs().maxCoeff() == 0.0, qPrintable(QString::number(gram.cwiseAbs().maxCoeff())));
            QVERIFY(bitEqual(Eigen::VectorXd(moments.mean), Eigen::VectorXd(posture.transpose())));
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument, centred.normalisation().signature(moments));
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument, centred.describe(moments));
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument, centred.query(moments, QueryOptions()));
            // Raw values still have a direction (where the hand rests).
            QVERIFY(raw.normalisation().signature(moments).eigenvalues(0) > 0);
            QVERIFY(!raw.query(moments, plain(3, SearchMode::Exact)).matches.empty());
        }
    }
    // All zeros have no signature under any normalisation.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             InputNormalisation().signature(TakeMoments::of(Eigen::MatrixXd::Zero(30, 22))));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, computeSignature(Eigen::MatrixXd::Zero(30, 22)));

    // The derivation leaves a still take out of the index and says why; the
    // evaluation counts it as skipped.
    const TakeMoments still = TakeMoments::of(postures[2].replicate(80, 1));
    std::vector<TakeMoments> moments6;
    std::vector<std::string> labels;
    for (std::size_t q : auslanSplit().queries) {
        moments6.push_back(set.moments[q]);
        labels.push_back(set.takes[q].label);
    }
    moments6.insert(moments6.begin() + 7, still);
    labels.insert(labels.begin() + 7, "still");
    DerivationInput input;
    input.count = moments6.size();
    input.moments = [&](std::size_t i) { return moments6[i]; };
    input.id = [](std::size_t i) { return std::int64_t(i); };
    input.label = [&](std::size_t i) { return labels[i]; };
    IndexParams params;
    params.normalisation = Normalisation::Centred;
    params.verdict.maxCalibrationQueries = 50;
    const DerivationResult result = deriveIndex(input, params, 1);
    QCOMPARE(result.unindexed.size(), std::size_t(1));
    QCOMPARE(result.unindexed.front().first, std::size_t(7));
    QVERIFY(!result.unindexed.front().second.empty());
    QCOMPARE(result.index.size(), std::size_t(285));
    QVERIFY(!result.index.slotOf(7).has_value());
    QCOMPARE(result.index.labelId("still"), -1);
    const Evaluation evaluation(moments6, labels);
    EvaluationOptions sectionSix;
    sectionSix.sectionSixOnly = true;
    sectionSix.timeTreeSearch = false;
    const EvaluationRow row = evaluation.run(params, sectionSix);
    QCOMPARE(row.skipped, std::size_t(1));
    QCOMPARE(row.takes, std::size_t(285));
    params.normalisation = Normalisation::None; // raw values: nothing to skip
    QCOMPARE(evaluation.run(params, sectionSix).skipped, std::size_t(0));
}

// ---- the derivation -------------------------------------------------------------------

void tst_CoreSearch::derivationIsIndependentOfThreads()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd6");
    const TakeSet &set = auslan();
    const Split &split = auslanSplit();
    IndexParams params; // default: centred, exact
    const DerivationResult one = deriveFrom(set, split.library, params, 1);
    const DerivationResult two = deriveFrom(set, split.library, params, 2);
    const DerivationResult twoAgain = deriveFrom(set, split.library, params, 2);
    for (const DerivationResult *other : {&two, &twoAgain}) {
        const MotionIndex &a = one.index, &b = other->index;
        QVERIFY(other->unindexed.empty());
        QCOMPARE(b.slotCount(), a.slotCount());
        QVERIFY(b.normalisation() == a.normalisation());
        QVERIFY(bitEqual(b.featureSpace().basis(), a.featureSpace().basis()));
        QVERIFY(bitEqual(b.featureSpace().singularValues(), a.featureSpace().singularValues()));
        QCOMPARE(b.stats().delta, a.stats().delta);
        QCOMPARE(b.stats().entriesPerLevel, a.stats().entriesPerLevel);
        for (Slot s = 0; s < Slot(a.slotCount()); ++s) {
            QCOMPARE(b.idOf(s), a.idOf(s));
            QCOMPARE(b.idOf(s), std::int64_t(split.library[s])); // slots follow the input order
            QCOMPARE(b.labelOf(s), a.labelOf(s));
            QCOMPARE(b.groupOf(s), a.groupOf(s));
            QVERIFY2(bitEqual(b.featureOfSlot(s), a.featureOfSlot(s)), qPrintable(QString::number(s)));
        }
        QCOMPARE(b.calibration().pooled().wrong, a.calibration().pooled().wrong);
        QVERIFY(b.calibration().pooledMatchThreshold() == a.calibration().pooledMatchThreshold());
        for (std::size_t q : split.queries) {
            const PsiProfile pa = a.describe(set.moments[q]);
            const PsiProfile pb = b.describe(set.moments[q]);
            QVERIFY(bitEqual(pa.vectors, pb.vectors));
            QueryOptions options = plain(10, SearchMode::Exact);
            options.withVerdict = true;
            const QueryResult ra = a.query(pa, options);
            const QueryResult rb = b.query(pb, options);
            const QString d = difference(rb.matches, ra.matches);
            QVERIFY2(d.isEmpty(), qPrintable(d));
            QCOMPARE(rb.search.psiEvaluated, ra.search.psiEvaluated);
            QCOMPARE(rb.verdict.kind, ra.verdict.kind);
            QVERIFY(rb.verdict.score == ra.verdict.score);
        }
    }
    // The statistics are those of the whole library, in whatever blocks they were gathered.
    InputNormalisation::Accumulator whole;
    for (std::size_t t : split.library)
        whole.add(set.moments[t]);
    const InputNormalisation direct = whole.finish(Normalisation::Centred);
    QVERIFY2(relativeDifference(direct.scale(), one.index.normalisation().scale()) <= 1e-12,
             qPrintable(QString::number(relativeDifference(direct.scale(), one.index.normalisation().scale()))));
    // And the index is what MotionIndex::build makes of the same profiles.
    std::vector<IndexedTake> takes;
    for (std::size_t t : split.library)
        takes.push_back({std::int64_t(t),
                         set.takes[t].label,
                         set.groups[t],
                         PsiProfile::fromSignature(one.index.normalisation().signature(set.moments[t]), params.psiK),
                         {}});
    const MotionIndex built = MotionIndex::build(takes, params, one.index.normalisation());
    for (Slot s = 0; s < Slot(built.slotCount()); ++s)
        QVERIFY2(bitEqual(built.featureOfSlot(s), one.index.featureOfSlot(s)), qPrintable(QString::number(s)));
}

// ---- the verdict -----------------------------------------------------------------------

// The verdict's evidence (the best label's Ψ and the best Ψ of any other
// label) comes from one bound-ordered walk; it must be what a full scan says.
void tst_CoreSearch::verdictEvidenceIsTheFullScans()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd6");
    const TakeSet &set = auslan();
    const MotionIndex &index = auslanIndex(Normalisation::Centred);
    for (std::size_t q : auslanSplit().queries) {
        const PsiProfile profile = index.describe(set.moments[q]);
        for (bool unknown : {false, true}) {
            QueryOptions options = plain(int(index.size()), SearchMode::Scan);
            if (unknown) // as the calibration asks for an unknown motion: its own label left out
                options.excludeLabels.push_back(index.labelId(set.takes[q].label));
            const auto scan = index.query(profile, options).matches;
            QVERIFY(!scan.empty());
            double other = 0.0;
            for (const Match &m : scan)
                if (m.label != scan.front().label) {
                    other = m.psi;
                    break;
                }
            options.topK = 1;
            options.mode = SearchMode::Exact;
            options.withVerdict = true;
            const Verdict v = index.query(profile, options).verdict;
            const QString where = QString::fromStdString(set.takes[q].source) + (unknown ? " (own label out)" : "");
            QVERIFY2(v.psi == scan.front().psi, qPrintable(where));
            const double expected = index.calibration().score(
                VerdictEvidence{scan.front().label, scan.front().psi, other, true});
            QVERIFY2(v.score == expected,
                     qPrintable(where + QStringLiteral(": score %1, scan says %2").arg(v.score).arg(expected)));
        }
    }
}

// The calibration scores its samples in batches of matrix products rather
// than through searches; its samples, and so its thresholds, must be exactly
// what the exact search says of each take with its session left out.
void tst_CoreSearch::calibrationIsWhatSearchesSay()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd6");
    const MotionIndex &index = auslanIndex(Normalisation::Centred);
    QVERIFY(index.size() <= std::size_t(index.params().verdict.maxCalibrationQueries)); // every take a sample
    std::vector<VerdictSample> samples;
    for (Slot s = 0; s < Slot(index.slotCount()); ++s) {
        QueryOptions options = plain(1, SearchMode::Exact);
        options.excludeId = index.idOf(s);
        bool otherSession = false;
        for (Slot t = 0; t < Slot(index.slotCount()); ++t)
            otherSession |= index.labelIdOf(t) == index.labelIdOf(s) && index.groupOf(t) != index.groupOf(s);
        if (otherSession)
            options.excludeGroup = index.groupOf(s);
        const PsiProfile profile = index.storedProfile(s); // the calibration's queries are the takes as stored
        VerdictSample sample;
        sample.trueLabel = index.labelOf(s);
        sample.evidence = index.evidence(profile, options);
        options.excludeLabels.push_back(index.labelIdOf(s));
        sample.unknown = index.evidence(profile, options);
        samples.push_back(sample);
    }
    const VerdictCalibration want = VerdictCalibration::fit(samples, index.params().verdict);
    const VerdictCalibration &got = index.calibration();
    QCOMPARE(got.samples(), want.samples());
    QCOMPARE(got.leaveOneOutAccuracy(), want.leaveOneOutAccuracy());
    QCOMPARE(got.pooled().wrong, want.pooled().wrong);
    QCOMPARE(got.pooled().match, want.pooled().match);
    QCOMPARE(got.perLabel().size(), want.perLabel().size());
    for (std::size_t i = 0; i < want.perLabel().size(); ++i) {
        QCOMPARE(got.perLabel()[i].label, want.perLabel()[i].label);
        QCOMPARE(got.perLabel()[i].wrong, want.perLabel()[i].wrong);
    }
}

void tst_CoreSearch::noiseIsNeverAMatch()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd6");
    const MotionIndex &index = auslanIndex(Normalisation::Centred); // default IndexParams, sessions 1–5
    QVERIFY(index.calibration().isCalibrated());
    std::srand(20260101);
    std::map<VerdictKind, int> kinds;
    for (int i = 0; i < 60; ++i) {
        const Eigen::MatrixXd noise = Eigen::MatrixXd::Random(100, 22);
        QueryOptions options;
        options.topK = 5;
        const QueryResult r = index.query(TakeMoments::of(noise), options);
        ++kinds[r.verdict.kind];
        QVERIFY2(r.verdict.kind != VerdictKind::Match,
                 qPrintable(QStringLiteral("noise %1 matched \"%2\" (score %3, threshold %4)")
                                .arg(i)
                                .arg(QString::fromStdString(r.verdict.label))
                                .arg(r.verdict.score)
                                .arg(r.verdict.matchThreshold)));
    }
    qInfo("60 noise takes: %d no-match, %d uncertain", kinds[VerdictKind::NoMatch], kinds[VerdictKind::Uncertain]);
}

void tst_CoreSearch::removedLabelsAreRarelyMatched()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd6");
    const TakeSet &set = auslan();
    const Split &split = auslanSplit();
    std::set<std::string> labelSet;
    for (std::size_t t : split.library)
        labelSet.insert(set.takes[t].label);
    QCOMPARE(labelSet.size(), std::size_t(95));
    const std::vector<std::string> allLabels(labelSet.begin(), labelSet.end());
    // Ten libraries, each without 9–10 labels (every tenth in name order, so
    // that together they leave out every label once); the tctodd6 takes of the
    // labels left out query them as unknown motions. One set of ten labels has
    // only 30 such takes, too few to measure a 10% rate (one set gives anywhere
    // between 0% and 33%), so the rate is asserted over all 285.
    int unknown = 0, unknownMatched = 0, enrolled = 0, enrolledRight = 0, enrolledWrong = 0;
    QStringList perSet;
    for (std::size_t part = 0; part < 10; ++part) {
        std::set<std::string> removedLabels;
        for (std::size_t i = part; i < allLabels.size(); i += 10)
            removedLabels.insert(allLabels[i]);
        std::vector<std::size_t> library;
        for (std::size_t t : split.library)
            if (!removedLabels.count(set.takes[t].label))
                library.push_back(t);
        QCOMPARE(library.size(), split.library.size() - 15 * removedLabels.size());
        const MotionIndex index = deriveFrom(set, library, IndexParams(), 0).index; // default parameters
        int matched = 0, queried = 0;
        for (std::size_t q : split.queries) {
            QueryOptions options;
            options.topK = 5;
            options.withTrace = false;
            const QueryResult r = index.query(set.moments[q], options);
            if (removedLabels.count(set.takes[q].label)) {
                ++queried;
                matched += r.verdict.kind == VerdictKind::Match ? 1 : 0;
                QVERIFY(r.verdict.label != set.takes[q].label); // the library cannot know it
            } else {
                ++enrolled;
                if (r.verdict.kind == VerdictKind::Match)
                    ++(r.verdict.label == set.takes[q].label ? enrolledRight : enrolledWrong);
            }
        }
        QCOMPARE(queried, 3 * int(removedLabels.size()));
        unknown += queried;
        unknownMatched += matched;
        perSet << QStringLiteral("%1/%2").arg(matched).arg(queried);
    }
    QCOMPARE(unknown, 285);
    const double falseAccept = double(unknownMatched) / unknown;
    qInfo(
        "takes of labels left out of the library, matched: %d of %d (%.1f%%; per library %s); enrolled takes: "
        "%.1f%% matched right, %.2f%% matched wrong",
        unknownMatched, unknown, 100 * falseAccept, qPrintable(perSet.join(' ')), 100.0 * enrolledRight / enrolled,
        100.0 * enrolledWrong / enrolled);
    // The verdict is calibrated to accept 10% of wrong answers (VerdictParams::falseAcceptRate).
    // Over 285 unknown takes a true rate of 10% measures above 14.1% with probability < 1%
    // (one-sided binomial, 2.33 σ), so that is the limit; a verdict that accepts
    // unknown motions more often than it promises fails it.
    QVERIFY2(falseAccept <= 0.141, qPrintable(QString::number(falseAccept)));
    // Not vacuous: the same verdicts accept takes of enrolled labels, and rarely a wrong label.
    QVERIFY2(enrolledRight >= enrolled / 2, qPrintable(QString::number(double(enrolledRight) / enrolled)));
    QVERIFY2(enrolledWrong <= enrolled / 50, qPrintable(QString::number(double(enrolledWrong) / enrolled)));
}

void tst_CoreSearch::otherChannelLayoutIsRefused()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd6");
    std::mt19937 random(31);
    for (Normalisation kind : {Normalisation::Centred, Normalisation::None}) {
        const MotionIndex &index = auslanIndex(kind);
        for (int channels : {21, 23, 11, 44}) {
            const Eigen::MatrixXd frames = randomTake(random, 90, channels);
            const QString where = QStringLiteral("%1, %2 channels").arg(normalisationName(kind)).arg(channels);
            auto refused = [&](auto &&run) {
                try {
                    const QueryResult r = run();
                    return r.verdict.kind != VerdictKind::Match
                           && (r.matches.empty() || r.verdict.kind == VerdictKind::NoMatch);
                } catch (const std::invalid_argument &) {
                    return true;
                }
            };
            QVERIFY2(refused([&] { return index.query(TakeMoments::of(frames), QueryOptions()); }), qPrintable(where));
            QVERIFY2(refused([&] { return index.query(rawProfile(frames), QueryOptions()); }), qPrintable(where));
            QueryOptions targeted;
            targeted.targetLabel = "hello";
            QVERIFY2(refused([&] { return index.query(rawProfile(frames), targeted); }), qPrintable(where));
        }
    }
}

void tst_CoreSearch::calibrationThresholdsFollowTheFalseAcceptRate()
{
    // Scored by Ψ itself, so that the thresholds can be read off the samples.
    VerdictParams params;
    params.score = VerdictParams::Score::Psi;
    params.falseAcceptRate = 0.10;
    params.uncertainRate = 0.30;
    params.minLabelSamples = 1000; // pooled thresholds only
    std::vector<VerdictSample> samples;
    // 100 calibration queries: each finds its own label (Ψ 0.95) and, with its
    // label left out, a wrong one with Ψ 0.01·i, i = 1…100.
    for (int i = 1; i <= 100; ++i) {
        VerdictSample s;
        s.trueLabel = "l" + std::to_string(i % 7);
        s.evidence = {s.trueLabel, 0.95, 0.5, true};
        s.unknown = {"other" + std::to_string(i % 5), 0.01 * i, 0.0, true};
        samples.push_back(s);
    }
    const VerdictCalibration c = VerdictCalibration::fit(samples, params);
    QVERIFY(c.isCalibrated());
    QCOMPARE(c.samples(), std::size_t(100));
    QCOMPARE(c.leaveOneOutAccuracy(), 1.0);
    QCOMPARE(c.pooled().wrongSamples, std::size_t(100));
    // At most 10% of the 100 wrong answers may be accepted: the 10 highest
    // (0.91…1.00) are, 0.90 is not. 30% for "uncertain": above 0.70.
    QVERIFY(c.pooledMatchThreshold() > 0.90 && c.pooledMatchThreshold() <= 0.91);
    QVERIFY(c.pooledUncertainThreshold() > 0.70 && c.pooledUncertainThreshold() <= 0.71);
    // In general: the share of wrong scores at or above the threshold is at most
    // the rate, and the highest wrong score below it would exceed the rate.
    auto checkThreshold = [](const std::vector<double> &wrong, double threshold, double rate) {
        const auto accepted = std::count_if(wrong.begin(), wrong.end(), [&](double w) { return w >= threshold; });
        if (double(accepted) > rate * double(wrong.size()))
            return false;
        double below = -std::numeric_limits<double>::infinity();
        for (double w : wrong)
            if (w < threshold)
                below = std::max(below, w);
        if (std::isinf(below))
            return true;
        const auto acceptedBelow = std::count_if(wrong.begin(), wrong.end(), [&](double w) { return w >= below; });
        return double(acceptedBelow) > rate * double(wrong.size());
    };
    QVERIFY(checkThreshold(c.pooled().wrong, c.pooledMatchThreshold(), 0.10));
    QVERIFY(checkThreshold(c.pooled().wrong, c.pooledUncertainThreshold(), 0.30));

    auto judge = [&](double psi) { return c.judge(VerdictEvidence{"l1", psi, 0.2, true}); };
    QCOMPARE(judge(0.905).kind, VerdictKind::Match);
    QCOMPARE(judge(0.90).kind, VerdictKind::Uncertain);
    QCOMPARE(judge(0.705).kind, VerdictKind::Uncertain);
    QCOMPARE(judge(0.70).kind, VerdictKind::NoMatch);
    // The verdict reports the share of wrong answers at or above its score.
    QVERIFY(std::abs(judge(0.955).falseAcceptRate - 0.05) < 1e-12); // 0.96…1.00
    QVERIFY(std::abs(judge(0.905).falseAcceptRate - 0.10) < 1e-12);
    QVERIFY(std::abs(judge(0.5).falseAcceptRate - 0.51) < 1e-12); // 0.50…1.00
    QCOMPARE(judge(0.905).matchThreshold, c.pooledMatchThreshold());
    QCOMPARE(c.judge(VerdictEvidence{}).kind, VerdictKind::NoMatch); // nothing to compare with

    // Random wrong scores with ties, for a range of rates.
    std::mt19937 random(41);
    std::uniform_int_distribution<int> level(0, 40);
    for (double rate : {0.0, 0.01, 0.05, 0.10, 0.25, 0.5, 0.99, 1.0}) {
        VerdictParams p = params;
        p.falseAcceptRate = rate;
        p.uncertainRate = std::max(rate, 0.3);
        std::vector<VerdictSample> tied;
        for (int i = 0; i < 333; ++i) {
            VerdictSample s;
            s.trueLabel = "a";
            s.evidence = {i % 3 ? "a" : "b", 0.025 * level(random), 0.0, true}; // every third one wrong
            s.unknown = {"c", 0.025 * level(random), 0.0, true};
            tied.push_back(s);
        }
        const VerdictCalibration t = VerdictCalibration::fit(tied, p);
        QCOMPARE(t.pooled().wrongSamples, std::size_t(333 + 111));
        QVERIFY(std::abs(t.leaveOneOutAccuracy() - 222.0 / 333.0) < 1e-12);
        QVERIFY2(checkThreshold(t.pooled().wrong, t.pooledMatchThreshold(), rate), qPrintable(QString::number(rate)));
        QVERIFY2(checkThreshold(t.pooled().wrong, t.pooledUncertainThreshold(), p.uncertainRate),
                 qPrintable(QString::number(rate)));
        QVERIFY(t.pooledUncertainThreshold() <= t.pooledMatchThreshold());
        const Verdict v = t.judge(VerdictEvidence{"a", t.pooledMatchThreshold(), 0.0, true});
        QCOMPARE(v.kind, VerdictKind::Match);
        QVERIFY(v.falseAcceptRate <= rate + 1e-12);
    }
}

void tst_CoreSearch::calibrationPerLabelAndRatio()
{
    VerdictParams params; // Ratio, 10% / 30%
    params.minLabelSamples = 12;
    std::vector<VerdictSample> samples;
    // Label "close" is confused often and with high scores; "far" seldom.
    for (int i = 0; i < 40; ++i) {
        VerdictSample s;
        s.trueLabel = "x";
        s.evidence = {"x", 0.9, 0.5, true};
        s.unknown = {i < 30 ? "close" : "far", i < 30 ? 0.9 : 0.5, i < 30 ? 0.6 + 0.005 * i : 0.45, true};
        samples.push_back(s);
    }
    const VerdictCalibration c = VerdictCalibration::fit(samples, params);
    // Ratio = (1 − other Ψ) / (1 − own Ψ).
    QVERIFY(std::abs(c.score({"x", 0.9, 0.6, true}) - 4.0) < 1e-12);
    QVERIFY(std::abs(c.score({"x", 0.5, 0.45, true}) - 1.1) < 1e-12);
    QCOMPARE(c.perLabel().size(), std::size_t(1)); // "far" has fewer than 12 wrong samples
    QCOMPARE(c.perLabel().front().label, std::string("close"));
    QCOMPARE(c.perLabel().front().wrongSamples, std::size_t(30));
    QVERIFY(c.perLabel().front().match >= c.pooledMatchThreshold()); // a label's own thresholds are never looser
    const Verdict close = c.judge({"close", 0.9, 0.6, true});
    QVERIFY(close.labelThresholds);
    QCOMPARE(close.matchThreshold, c.perLabel().front().match);
    QVERIFY(!c.judge({"far", 0.9, 0.6, true}).labelThresholds);
}

// ---- recall tuning --------------------------------------------------------------------------

void tst_CoreSearch::recallTuningMeetsTarget()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd2");
    std::vector<Take> session;
    for (std::size_t t = 0; t < auslan().takes.size(); ++t)
        if (auslan().groups[t] == "tctodd2")
            session.push_back(auslan().takes[t]);
    QCOMPARE(session.size(), std::size_t(285));
    const Evaluation evaluation(session);
    IndexParams base;                        // default: centred
    base.verdict.maxCalibrationQueries = 50; // the verdict does not enter the section-6 counts
    const RecallChoice choice = chooseForRecall(evaluation, base, 0.99);
    QCOMPARE(choice.tried.size(), std::size_t(4 * 11));
    QVERIFY2(choice.recall >= 0.99, qPrintable(QString::number(choice.recall)));

    EvaluationOptions options;
    options.sectionSixOnly = true;
    options.timeTreeSearch = false;
    options.maxQueries = 300;
    IndexParams paper = base;
    paper.delta = DeltaOptions();
    paper.epsilon = 1.0;
    const EvaluationRow paperRow = evaluation.run(paper, options);
    QCOMPARE(paperRow.recall, 1.0); // the paper's δ with ε = 1 keeps every same-label take
    QVERIFY2(choice.pruningRate >= paperRow.pruningRate,
             qPrintable(QStringLiteral("%1 < %2").arg(choice.pruningRate).arg(paperRow.pruningRate)));
    // What the choice reports is what it measures.
    const EvaluationRow chosenRow = evaluation.run(choice.params, options);
    QVERIFY(chosenRow.recall == choice.recall);
    QVERIFY(chosenRow.pruningRate == choice.pruningRate);
    // And no candidate that reached the target pruned more.
    for (const auto &c : choice.tried)
        if (c.recall >= 0.99)
            QVERIFY(c.pruningRate <= choice.pruningRate);
    qInfo("chosen: %s δ (q %.2f), ε %.2f: recall %.4f, pruning %.4f (paper δ, ε 1: %.4f)",
          choice.params.delta.estimator == DeltaEstimator::LargestSpread ? "largest-spread" : "quantile",
          choice.params.delta.quantile, choice.params.epsilon, choice.recall, choice.pruningRate, paperRow.pruningRate);
}

QTEST_APPLESS_MAIN(tst_CoreSearch)
#include "tst_core_search.moc"
