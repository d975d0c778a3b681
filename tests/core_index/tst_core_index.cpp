// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "candidate_filter.h"
#include "delta_estimation.h"
#include "interval_tree.h"
#include "motion_index.h"
#include "psi_similarity.h"
#include "shared_data.h"
#include "slot_list.h"
#include "take_loader.h"

#include <QTest>

#include <algorithm>
#include <limits>
#include <random>
#include <set>

using namespace motiondex;

namespace {

// Figure 5: root [0.4, 0.8] in 4 entries, levels 2 and 3 in 3 entries of 0.2;
// δ₁ = 0.04, δᵢ = 0.08, ε = 1 (entries wider than εδ: the count is capped).
std::vector<LevelPartition> figureFivePartitions()
{
    auto level = [](double start, double width, int entries, double halfWidth) {
        LevelPartition p;
        p.start = start;
        p.width = width;
        p.entries = entries;
        p.halfWidth = halfWidth;
        return p;
    };
    return {level(0.4, 0.1, 4, 0.04), level(-0.2, 0.2, 3, 0.08), level(-0.4, 0.2, 3, 0.08)};
}

std::vector<IntervalTree::Slot> sorted(std::vector<IntervalTree::Slot> found)
{
    std::sort(found.begin(), found.end());
    return found;
}

// A take as the index receives it, with the paper's raw values (no normalisation).
IndexedTake indexedTake(std::int64_t id, const std::string &label, const Eigen::MatrixXd &frames, int k = 6)
{
    return IndexedTake{id, label, {}, PsiProfile::fromSignature(computeSignature(frames), k), {}};
}

// The paper's configuration: raw values, the one-path tree search.
IndexParams paperParams()
{
    IndexParams params;
    params.normalisation = Normalisation::None;
    params.search = SearchMode::Tree;
    return params;
}

QueryOptions treeQuery(int topK)
{
    QueryOptions options;
    options.topK = topK;
    options.mode = SearchMode::Tree;
    return options;
}

QueryOptions modeQuery(int topK, SearchMode mode)
{
    QueryOptions options;
    options.topK = topK;
    options.mode = mode;
    return options;
}

std::vector<LevelPartition> randomPartitions(std::mt19937 &random, int levels)
{
    std::uniform_real_distribution<double> delta(0.01, 0.2);
    std::uniform_int_distribution<int> cap(2, 40);
    std::vector<LevelPartition> partitions;
    for (int i = 0; i < levels; ++i)
        partitions.push_back(LevelPartition::make(-1.0, 1.0, 1.0, delta(random), cap(random)));
    return partitions;
}

} // namespace

class tst_CoreIndex : public QObject
{
    Q_OBJECT

private slots:
    void partitionFollowsThePaper();
    void partitionCapsEntryCount();
    void figureFiveInsertion();
    void multiInsertionReplicates();
    void searchOutOfRangeTakesEndEntry();
    void removeUndoesInsert();
    void slotListKeepsEverySlot();
    void everyTakeWithinEpsilonDeltaIsACandidate();
    void filterEqualsTreeOnRandomData();
    void filterEqualsTreeOnAuslan();
    void traceCountsMatchFilter();
    void deltaLargestSpreadAndQuantile();
    void deltaOverrides();
    void indexBuildQueryAndExplain();
    void indexOverBudgetGivesSameCandidates();
    void incrementalInsertKeepsFeatureSpace();
    void emptyIndexAnswersNothing();
};

void tst_CoreIndex::partitionFollowsThePaper()
{
    // ⌈(y−x)/(εδ)⌉ entries of width εδ from x.
    const LevelPartition p = LevelPartition::make(-0.5, 0.5, 1.0, 0.3, 100);
    QCOMPARE(p.entries, 4);
    QCOMPARE(p.width, 0.3);
    QCOMPARE(p.entryCovering(-0.5), 0);
    QCOMPARE(p.entryCovering(-0.21), 0);
    QCOMPARE(p.entryCovering(0.0), 1);
    QCOMPARE(p.entryCovering(0.5), 3);
    const LevelPartition half = LevelPartition::make(-0.5, 0.5, 0.5, 0.3, 100);
    QCOMPARE(half.entries, 7); // ⌈1/0.15⌉
}

void tst_CoreIndex::partitionCapsEntryCount()
{
    const LevelPartition p = LevelPartition::make(0.0, 1.0, 1.0, 0.001, 16);
    QCOMPARE(p.entries, 16);
    QCOMPARE(p.width, 1.0 / 16);
    QCOMPARE(p.halfWidth, 0.001); // insertion still spreads by εδ, not by the wider entry
    const LevelPartition flat = LevelPartition::make(0.3, 0.3, 1.0, 0.1, 16);
    QCOMPARE(flat.entries, 1);
    const LevelPartition noDelta = LevelPartition::make(0.0, 1.0, 1.0, 0.0, 8);
    QCOMPARE(noDelta.entries, 8);
}

void tst_CoreIndex::figureFiveInsertion()
{
    IntervalTree tree(figureFivePartitions());
    Eigen::Vector3d f(0.65, 0.15, -0.1);
    // Root: [0.61, 0.69] meets only the third entry; level 2: [0.07, 0.23] the
    // second and third; level 3: [-0.18, -0.02] only the second of each.
    const auto &p = tree.partitions();
    QCOMPARE(p[0].insertionRange(0.65), std::make_pair(2, 2));
    QCOMPARE(p[1].insertionRange(0.15), std::make_pair(1, 2));
    QCOMPARE(p[2].insertionRange(-0.1), std::make_pair(1, 1));
    QCOMPARE(tree.replicationOf(f), std::uint64_t(2));
    tree.insert(7, f);
    QCOMPARE(tree.bucketCount(), std::size_t(2));
    QCOMPARE(tree.nodeCount(), std::size_t(1 + 1 + 2)); // root, n3, n5, n6
    QCOMPARE(sorted(tree.search(f)), std::vector<IntervalTree::Slot>{7});
    // A query in the third entry of level 2 reaches the other copy.
    QCOMPARE(sorted(tree.search(Eigen::Vector3d(0.62, 0.21, -0.05))), std::vector<IntervalTree::Slot>{7});
    // One that leaves the third root entry does not.
    QVERIFY(tree.search(Eigen::Vector3d(0.75, 0.15, -0.1)).empty());
}

void tst_CoreIndex::multiInsertionReplicates()
{
    // Width = εδ, so the range 2εδ meets two or three entries per level.
    std::vector<LevelPartition> levels(3, LevelPartition::make(0.0, 1.0, 1.0, 0.1, 100));
    IntervalTree tree(levels);
    const Eigen::Vector3d middle(0.55, 0.55, 0.55); // [0.45,0.65] meets entries 4,5,6
    QCOMPARE(tree.replicationOf(middle), std::uint64_t(27));
    tree.insert(0, middle);
    QCOMPARE(tree.bucketSlotCount(), std::size_t(27));
    // Near the ends the range is clipped: [-0.08,0.12] meets entries 0,1 and
    // [0.88,1.08] entries 8,9 (no entry lies beyond y), so 2·3·2.
    const Eigen::Vector3d edge(0.02, 0.55, 0.98);
    QCOMPARE(tree.replicationOf(edge), std::uint64_t(12));
}

void tst_CoreIndex::searchOutOfRangeTakesEndEntry()
{
    std::vector<LevelPartition> levels(2, LevelPartition::make(0.0, 1.0, 1.0, 0.1, 100));
    IntervalTree tree(levels);
    tree.insert(1, Eigen::Vector2d(0.01, 0.99));
    tree.insert(2, Eigen::Vector2d(0.99, 0.01));
    QCOMPARE(sorted(tree.search(Eigen::Vector2d(-3.0, 5.0))), std::vector<IntervalTree::Slot>{1});
    QCOMPARE(sorted(tree.search(Eigen::Vector2d(2.0, -0.5))), std::vector<IntervalTree::Slot>{2});
    const auto steps = tree.trace(Eigen::Vector2d(-3.0, 5.0));
    QCOMPARE(steps.size(), std::size_t(2));
    QCOMPARE(steps[0].entry, 0);
    QCOMPARE(steps[1].entry, 9);
}

void tst_CoreIndex::removeUndoesInsert()
{
    std::vector<LevelPartition> levels(3, LevelPartition::make(0.0, 1.0, 1.0, 0.1, 100));
    IntervalTree tree(levels);
    const Eigen::Vector3d a(0.3, 0.3, 0.3), b(0.32, 0.31, 0.29);
    tree.insert(0, a);
    tree.insert(1, b);
    tree.remove(0, a);
    QCOMPARE(sorted(tree.search(a)), std::vector<IntervalTree::Slot>{1});
    QCOMPARE(tree.bucketSlotCount(), std::size_t(tree.replicationOf(b)));
    tree.remove(1, b);
    QVERIFY(tree.search(a).empty());
    QCOMPARE(tree.bucketSlotCount(), std::size_t(0));
}

void tst_CoreIndex::slotListKeepsEverySlot()
{
    // Gaps of every encoded length (1 to 5 bytes), across block boundaries.
    std::mt19937 random(3);
    std::vector<SlotList::Slot> expected;
    SlotList list;
    SlotList::Slot slot = 0;
    for (int i = 0; i < 1000; ++i) {
        const int bits = i % 100 == 50 ? 28 : int(random() % 17); // 2²⁸ and more needs five bytes
        const SlotList::Slot gap = 1 + SlotList::Slot(random() % (std::uint64_t(1) << bits));
        if (slot > std::numeric_limits<SlotList::Slot>::max() - gap)
            break;
        slot += gap;
        list.append(slot);
        expected.push_back(slot);
    }
    QVERIFY(expected.size() > 3 * SlotList::kBlock);
    QCOMPARE(list.toVector(), expected);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, list.append(expected.back()));
    for (std::size_t i = 0; i < expected.size(); i += 13) {
        QCOMPARE(list.find(expected[i]), i);
        QCOMPARE(list.find(expected[i] + 1),
                 i + 1 < expected.size() && expected[i + 1] == expected[i] + 1 ? i + 1 : list.size());
    }
    QCOMPARE(list.find(0), list.size());
    std::vector<SlotList::Slot> positions{0, 1, 63, 64, 65, 200, SlotList::Slot(expected.size() - 1)};
    list.mapPositions(positions);
    QCOMPARE(positions, (std::vector<SlotList::Slot>{expected[0], expected[1], expected[63], expected[64], expected[65],
                                                     expected[200], expected.back()}));
    for (std::size_t position : {std::size_t(130), std::size_t(64), std::size_t(0), std::size_t(990)}) {
        list.erase(position);
        expected.erase(expected.begin() + std::ptrdiff_t(position));
        QCOMPARE(list.toVector(), expected);
    }
    list.append(expected.back() + 1); // appending goes on from the last slot left
    expected.push_back(expected.back() + 1);
    list.shrinkToFit();
    QCOMPARE(list.toVector(), expected);
    QVERIFY(list.memoryBytes() < expected.size() * sizeof(SlotList::Slot));
}

void tst_CoreIndex::everyTakeWithinEpsilonDeltaIsACandidate()
{
    std::mt19937 random(11);
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    for (int trial = 0; trial < 30; ++trial) {
        const int levels = 1 + trial % 6;
        const auto partitions = randomPartitions(random, levels);
        IntervalTree tree(partitions);
        std::vector<Eigen::VectorXd> stored;
        for (int t = 0; t < 120; ++t) {
            Eigen::VectorXd f(levels);
            for (int i = 0; i < levels; ++i)
                f(i) = value(random);
            stored.push_back(f);
            tree.insert(IntervalTree::Slot(t), f);
        }
        for (int q = 0; q < 200; ++q) {
            Eigen::VectorXd query(levels);
            for (int i = 0; i < levels; ++i)
                query(i) = value(random) * 1.2; // some outside the range
            const auto candidates = sorted(tree.search(query));
            for (std::size_t t = 0; t < stored.size(); ++t) {
                bool within = true;
                for (int i = 0; i < levels; ++i)
                    within = within && std::abs(stored[t](i) - query(i)) <= partitions[std::size_t(i)].halfWidth;
                if (within)
                    QVERIFY2(std::binary_search(candidates.begin(), candidates.end(), IntervalTree::Slot(t)),
                             qPrintable(QStringLiteral("trial %1 query %2 take %3").arg(trial).arg(q).arg(t)));
            }
        }
    }
}

void tst_CoreIndex::filterEqualsTreeOnRandomData()
{
    std::mt19937 random(5);
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
        const int levels = 1 + trial % 7;
        const auto partitions = randomPartitions(random, levels);
        // The paper's tree (all levels materialised) against every shallower
        // tree with bucket filters, and against the flat filter.
        std::vector<IntervalTree> trees;
        for (int depth = levels; depth >= 0; --depth)
            trees.emplace_back(partitions, depth);
        CandidateFilter filter(partitions);
        std::vector<Eigen::VectorXd> stored;
        for (int t = 0; t < 300; ++t) {
            Eigen::VectorXd f(levels);
            for (int i = 0; i < levels; ++i)
                f(i) = value(random);
            stored.push_back(f);
            for (auto &tree : trees)
                tree.insert(IntervalTree::Slot(t), f);
            filter.insert(CandidateFilter::Slot(t), f);
        }
        for (int t = 0; t < 300; t += 7) { // removals must agree too
            for (auto &tree : trees)
                tree.remove(IntervalTree::Slot(t), stored[std::size_t(t)]);
            filter.remove(CandidateFilter::Slot(t), stored[std::size_t(t)]);
        }
        QCOMPARE(trees.front().materialisedLevels(), levels);
        for (int q = 0; q < 300; ++q) {
            Eigen::VectorXd query(levels);
            for (int i = 0; i < levels; ++i)
                query(i) = value(random) * 1.1;
            const auto expected = trees.front().search(query);
            QCOMPARE(filter.candidates(query), expected);
            const auto expectedTrace = trees.front().trace(query);
            for (std::size_t d = 1; d < trees.size(); ++d) {
                QCOMPARE(trees[d].search(query), expected);
                const auto trace = trees[d].trace(query);
                QCOMPARE(trace.size(), expectedTrace.size());
                for (std::size_t i = 0; i < trace.size(); ++i)
                    QCOMPARE(trace[i].reachable, expectedTrace[i].reachable);
            }
        }
    }
}

void tst_CoreIndex::filterEqualsTreeOnAuslan()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd2");
    const LoadedLibrary library = loadTakes(sharedDataPath("auslan-hq/tctodd2").toStdString());
    QVERIFY(library.failures.empty());
    std::vector<IndexedTake> inputs;
    for (std::size_t t = 0; t < library.takes.size(); ++t)
        inputs.push_back(indexedTake(std::int64_t(t), library.takes[t].label, library.takes[t].frames));
    for (double epsilon : {1.0, 0.6}) {
        IndexParams params = paperParams();
        params.epsilon = epsilon;
        params.delta.estimator = DeltaEstimator::Quantile; // finer partitions: more entries to disagree on
        params.delta.quantile = 0.5;
        params.memoryBudgetPerTake = std::size_t(1) << 30;
        params.maxMeanReplication = 1e18; // the paper's tree, fully materialised
        const MotionIndex withTree = MotionIndex::build(inputs, params);
        params.memoryBudgetPerTake = 0;
        params.memoryBudgetBase = 0;
        const MotionIndex compact = MotionIndex::build(inputs, params);
        QVERIFY(withTree.stats().treeMaterialised);
        QCOMPARE(compact.stats().materialisedLevels, 0);
        for (std::size_t t = 0; t < inputs.size(); ++t) {
            const Eigen::VectorXd f = withTree.featureOfSlot(MotionIndex::Slot(t));
            QCOMPARE(compact.candidateSlots(f), withTree.candidateSlots(f));
        }
    }
}

void tst_CoreIndex::traceCountsMatchFilter()
{
    std::mt19937 random(3);
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    const auto partitions = randomPartitions(random, 5);
    IntervalTree tree(partitions);
    CandidateFilter filter(partitions);
    for (int t = 0; t < 500; ++t) {
        Eigen::VectorXd f(5);
        for (int i = 0; i < 5; ++i)
            f(i) = value(random);
        tree.insert(IntervalTree::Slot(t), f);
        filter.insert(CandidateFilter::Slot(t), f);
    }
    for (int q = 0; q < 100; ++q) {
        Eigen::VectorXd query(5);
        for (int i = 0; i < 5; ++i)
            query(i) = value(random);
        const auto steps = tree.trace(query);
        const auto counts = filter.reachablePerLevel(query);
        for (std::size_t i = 0; i < steps.size(); ++i) {
            QCOMPARE(steps[i].reachable, counts[i]);
            QVERIFY(steps[i].lower <= steps[i].value || steps[i].entry == 0);
        }
        if (steps.size() == 5)
            QCOMPARE(steps.back().reachable, tree.search(query).size());
    }
}

void tst_CoreIndex::deltaLargestSpreadAndQuantile()
{
    std::vector<Eigen::VectorXd> features;
    std::vector<std::string> labels;
    auto add = [&](const char *label, double a, double b) {
        features.push_back(Eigen::Vector2d(a, b));
        labels.emplace_back(label);
    };
    add("a", 0.10, 0.0);
    add("a", 0.14, 0.5); // spread a: 0.04, 0.5
    add("b", 0.50, 0.1);
    add("b", 0.70, 0.2);
    add("b", 0.55, 0.3); // spread b: 0.20, 0.2
    add("c", 0.90, 0.9); // a single take has no spread
    DeltaOptions largest;
    const DeltaEstimate e = estimateDelta(features, labels, 2, largest);
    QCOMPARE(e.labelsWithSpread, 2);
    QVERIFY(std::abs(e.delta[0] - 0.20) < 1e-12);
    QVERIFY(std::abs(e.delta[1] - 0.50) < 1e-12);
    DeltaOptions median;
    median.estimator = DeltaEstimator::Quantile;
    median.quantile = 0.5;
    const DeltaEstimate m = estimateDelta(features, labels, 2, median);
    QVERIFY(std::abs(m.delta[0] - 0.12) < 1e-12); // halfway between 0.04 and 0.20
    QVERIFY(std::abs(m.delta[1] - 0.35) < 1e-12);
}

void tst_CoreIndex::deltaOverrides()
{
    std::vector<Eigen::VectorXd> features{Eigen::Vector2d(0, 0), Eigen::Vector2d(0.1, 0.2)};
    std::vector<std::string> labels{"x", "x"};
    DeltaOptions options;
    options.overrides[1] = 0.05;
    const DeltaEstimate e = estimateDelta(features, labels, 2, options);
    QVERIFY(std::abs(e.delta[0] - 0.1) < 1e-12);
    QCOMPARE(e.delta[1], 0.05);
}

void tst_CoreIndex::indexBuildQueryAndExplain()
{
    std::mt19937 random(9);
    std::normal_distribution<double> noise(0.0, 0.02);
    std::vector<IndexedTake> inputs;
    std::vector<Eigen::MatrixXd> prototypes;
    for (int c = 0; c < 6; ++c)
        prototypes.push_back(Eigen::MatrixXd::Random(60, 10));
    for (int c = 0; c < 6; ++c) {
        for (int r = 0; r < 4; ++r) {
            Eigen::MatrixXd m = prototypes[std::size_t(c)];
            for (Eigen::Index i = 0; i < m.size(); ++i)
                m.data()[i] += noise(random);
            inputs.push_back(indexedTake(c * 10 + r, "class" + std::to_string(c), m));
        }
    }
    IndexParams params = paperParams();
    params.levels = 4;
    const MotionIndex index = MotionIndex::build(inputs, params);
    QCOMPARE(index.size(), inputs.size());
    for (const auto &input : inputs) {
        const QueryResult r = index.query(input.profile, treeQuery(3));
        QVERIFY(!r.matches.empty());
        QCOMPARE(r.matches.front().id, input.id); // itself, Ψ ≈ share of its first k values
        QCOMPARE(r.trace.size(), std::size_t(4));
        QCOMPARE(r.trace.back().reachable, r.candidateCount);
        // Every same-class take survives (δ is their largest spread, ε = 1).
        for (const auto &other : inputs) {
            if (other.label != input.label)
                continue;
            const auto why = index.explain(other.id, input.profile);
            QVERIFY(why.has_value());
            QCOMPARE(why->level, 0);
            // The exact search's view of the same pair: Ψ never exceeds its bound
            // (but for the stored vectors' rounding).
            QVERIFY(why->psi <= why->psiBound + MotionIndex::kStoredVectorExcess);
        }
    }
    // A pruned take says where and why.
    const QueryResult r = index.query(inputs.front().profile, treeQuery(3));
    for (const auto &other : inputs) {
        const auto why = index.explain(other.id, inputs.front().profile);
        QVERIFY(why.has_value());
        if (why->level > 0) {
            QVERIFY(why->queryEntry < why->takeFirstEntry || why->queryEntry > why->takeLastEntry);
            QVERIFY(why->takeLower < why->takeUpper);
        }
    }
    QVERIFY(!index.explain(12345, inputs.front().profile).has_value());
}

void tst_CoreIndex::indexOverBudgetGivesSameCandidates()
{
    std::vector<IndexedTake> inputs;
    for (int t = 0; t < 200; ++t)
        inputs.push_back(indexedTake(t, "l" + std::to_string(t % 20), Eigen::MatrixXd::Random(30, 12)));
    IndexParams params = paperParams();
    params.levels = 6;
    params.epsilon = 0.5;
    params.memoryBudgetPerTake = std::size_t(1) << 30;
    params.maxMeanReplication = 1e18; // the paper's tree, fully materialised
    const MotionIndex full = MotionIndex::build(inputs, params);
    params.memoryBudgetPerTake = 64;
    params.memoryBudgetBase = 0;
    const MotionIndex compact = MotionIndex::build(inputs, params);
    QVERIFY(full.stats().treeMaterialised);
    QVERIFY(compact.stats().materialisedLevels < 6);
    QVERIFY2(compact.stats().treeBytes < 200 * 64 * 4, qPrintable(QString::number(compact.stats().treeBytes)));
    for (const auto &input : inputs) {
        const QueryResult a = full.query(input.profile, treeQuery(5));
        const QueryResult b = compact.query(input.profile, treeQuery(5));
        QCOMPARE(a.candidateCount, b.candidateCount);
        QCOMPARE(a.matches.size(), b.matches.size());
        for (std::size_t i = 0; i < a.matches.size(); ++i)
            QCOMPARE(a.matches[i].id, b.matches[i].id);
        QCOMPARE(a.trace.size(), b.trace.size());
        for (std::size_t i = 0; i < a.trace.size(); ++i)
            QCOMPARE(a.trace[i].reachable, b.trace[i].reachable);
    }
}

void tst_CoreIndex::incrementalInsertKeepsFeatureSpace()
{
    std::vector<IndexedTake> inputs;
    for (int t = 0; t < 40; ++t)
        inputs.push_back(indexedTake(t, "l" + std::to_string(t % 5), Eigen::MatrixXd::Random(30, 8)));
    IndexParams params = paperParams();
    params.levels = 5;
    MotionIndex index = MotionIndex::build(inputs, params);
    const Eigen::MatrixXd basis = index.featureSpace().basis();
    const IndexedTake extra = indexedTake(100, "new", Eigen::MatrixXd::Random(25, 8));
    index.insert(extra);
    QCOMPARE(index.size(), std::size_t(41));
    QVERIFY((index.featureSpace().basis() - basis).norm() == 0.0);
    const QueryResult r = index.query(extra.profile, treeQuery(1));
    QCOMPARE(r.matches.front().id, std::int64_t(100));
    // Re-enrolling an id replaces it; removing it takes it out of every result.
    IndexedTake renamed = extra;
    renamed.label = "renamed";
    index.insert(renamed);
    QCOMPARE(index.size(), std::size_t(41));
    QCOMPARE(index.query(extra.profile, treeQuery(1)).matches.front().label, std::string("renamed"));
    QVERIFY(index.remove(100));
    QVERIFY(!index.remove(100));
    for (SearchMode mode : {SearchMode::Tree, SearchMode::Exact, SearchMode::Scan}) {
        const QueryResult all = index.query(extra.profile, modeQuery(50, mode));
        QVERIFY(!all.matches.empty());
        for (const Match &m : all.matches)
            QVERIFY(m.id != 100);
    }
    QCOMPARE(index.query(extra.profile, modeQuery(50, SearchMode::Scan)).matches.size(), std::size_t(40));
    // Attribute counts must agree.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             index.insert(indexedTake(200, "wide", Eigen::MatrixXd::Random(20, 9))));
}

void tst_CoreIndex::emptyIndexAnswersNothing()
{
    MotionIndex index = MotionIndex::build(std::vector<IndexedTake>{}, paperParams());
    QVERIFY(index.isEmpty());
    const IndexedTake first = indexedTake(1, "first", Eigen::MatrixXd::Random(20, 4));
    QVERIFY(index.query(first.profile, treeQuery(5)).matches.empty());
    QVERIFY(index.query(first.profile, modeQuery(5, SearchMode::Scan)).matches.empty());
    QVERIFY(index.query(first.profile, modeQuery(5, SearchMode::Exact)).matches.empty());
    index.insert(first);
    QCOMPARE(index.query(first.profile, treeQuery(5)).matches.size(), std::size_t(1));
    QCOMPARE(index.query(first.profile, modeQuery(5, SearchMode::Exact)).matches.size(), std::size_t(1));
}

QTEST_APPLESS_MAIN(tst_CoreIndex)
#include "tst_core_index.moc"
