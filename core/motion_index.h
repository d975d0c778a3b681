#pragma once

#include "delta_estimation.h"
#include "feature_space.h"
#include "interval_tree.h"
#include "motion_signature.h"
#include "psi_similarity.h"

#include <cstdint>
#include <unordered_map>
#include <optional>
#include <string>
#include <vector>

namespace motiondex {

struct IndexParams
{
    int levels = 9;               // r: feature components = tree levels (the paper's best is 9)
    double epsilon = 1.0;         // ε, the entry interval factor
    int maxEntriesPerNode = 256;  // cap on ⌈(yᵢ−xᵢ)/(εδᵢ)⌉
    DeltaOptions delta;           // how δᵢ is estimated from the labels
    int psiK = 6;                 // k of Psi
    // The paper's tree replicates a take into up to 3ʳ leaves. The index
    // materialises as many levels as fit in this many bytes per take and
    // filters the rest inside the buckets (same candidates, see IntervalTree),
    // so its memory stays linear in the number of takes.
    // A small library also gets a fixed allowance, so that up to a few thousand
    // takes keep the paper's fully materialised tree.
    std::size_t memoryBudgetPerTake = 8192;
    std::size_t memoryBudgetBase = 32u << 20;
    // Levels stop being materialised once a take would be copied into more
    // than this many buckets on average: past that, nodes cost insertion time
    // and memory while the bucket filters already answer in a few words.
    // Set it huge to get the paper's fully materialised tree whenever it fits.
    double maxMeanReplication = 256.0;
};

struct Match
{
    std::int64_t id = 0;
    std::string label;
    double psi = 0.0;
};

using TraceStep = IntervalTree::TraceStep;

struct QueryResult
{
    Eigen::VectorXd feature;            // the query's feature vector
    std::vector<Match> matches;         // best first
    std::size_t candidateCount = 0;     // takes the tree kept
    std::vector<TraceStep> trace;       // one step per level (shorter if the path ends early)
};

// Why one library take was or was not a candidate of a query.
struct PruneExplanation
{
    int level = 0;               // 1-based level where it was pruned; 0 = it survived
    double takeValue = 0.0;      // its component at that level
    double takeLower = 0.0;      // its insertion range [c − εδ, c + εδ]
    double takeUpper = 0.0;
    int takeFirstEntry = 0;      // the entries that range reached
    int takeLastEntry = 0;
    double queryValue = 0.0;
    int queryEntry = 0;          // the entry the query took, and its interval
    double queryLower = 0.0;
    double queryUpper = 0.0;
};

struct IndexStats
{
    std::size_t takes = 0;
    int levels = 0;
    std::vector<int> entriesPerLevel;
    std::vector<double> delta;
    int materialisedLevels = 0;     // tree levels built as nodes (= levels: the paper's tree exactly)
    bool treeMaterialised = false;  // materialisedLevels == levels
    std::size_t treeNodes = 0;
    std::size_t treeLeaves = 0;     // buckets (the paper's leaves when fully materialised)
    std::size_t treeLeafSlots = 0;  // Σ replication over the materialised levels
    std::size_t treeBytes = 0;
    std::size_t signatureBytes = 0; // what Psi keeps per take
    double meanReplication = 0.0;
    std::uint64_t maxReplication = 0; // most leaves one take has in the fully materialised tree
    double featureSpaceMs = 0.0;    // the library SVD
    double insertMs = 0.0;          // inserting every take
};

// The whole engine: feature space, δ, partitions, the tree (or its compact
// equivalent), and Psi over the candidates. A value type: the GUI's worker
// builds a new one while queries run on the previous snapshot.
class MotionIndex
{
public:
    using Slot = IntervalTree::Slot;

    struct Input
    {
        std::int64_t id = 0;
        std::string label;
        MotionSignature signature;
    };

    MotionIndex() = default;

    // Throws std::invalid_argument when takes have different attribute counts
    // or the parameters are out of range.
    static MotionIndex build(const std::vector<Input> &takes, const IndexParams &params);

    // Incremental: projected with the current Z into the current partitions
    // (a component outside [xᵢ, yᵢ] goes to the nearest end entry). An empty
    // index has no Z yet, so the first insert builds it. Replaces an existing id.
    void insert(const Input &take);
    bool remove(std::int64_t id);

    bool isEmpty() const { return m_alive == 0; }
    std::size_t size() const { return m_alive; }
    const IndexParams &params() const { return m_params; }
    const FeatureSpace &featureSpace() const { return m_space; }
    const std::vector<LevelPartition> &partitions() const { return m_partitions; }
    Eigen::Index attributes() const { return m_attributes; }

    Eigen::VectorXd featureOf(const MotionSignature &signature) const;
    // Slots the tree keeps for a feature vector (ascending; dead slots never appear).
    std::vector<Slot> candidateSlots(const Eigen::VectorXd &feature) const;
    // A tree search alone (what the paper times): the number of candidates.
    std::size_t treeSearch(const Eigen::VectorXd &feature) const;
    const IntervalTree &tree() const { return m_tree; }

    QueryResult query(const MotionSignature &signature, int topK, bool withTrace = true) const;
    std::vector<Match> fullScan(const MotionSignature &signature, int topK) const;
    std::optional<PruneExplanation> explain(std::int64_t id, const Eigen::VectorXd &queryFeature) const;
    std::vector<TraceStep> trace(const Eigen::VectorXd &feature) const;

    // Per-slot access (evaluation, UI).
    std::size_t slotCount() const { return m_ids.size(); }
    bool isAlive(Slot slot) const { return m_aliveFlags[slot]; }
    std::int64_t idOf(Slot slot) const { return m_ids[slot]; }
    const std::string &labelOf(Slot slot) const { return m_labels[slot]; }
    const Eigen::VectorXd &featureOfSlot(Slot slot) const { return m_features[slot]; }
    std::optional<Slot> slotOf(std::int64_t id) const;
    double psi(const PsiProfile &query, Slot slot) const;
    PsiProfile psiProfile(const MotionSignature &signature) const;

    IndexStats stats() const;

private:
    void configure(const std::vector<Eigen::VectorXd> &features, const std::vector<std::string> &labels);
    Slot appendSlot(const Input &take, Eigen::VectorXd feature);
    int levelsWithinBudget(const std::vector<Eigen::VectorXd> &features) const;
    std::vector<Match> rankSlots(const PsiProfile &query, const std::vector<Slot> &slots, int topK) const;

    IndexParams m_params;
    FeatureSpace m_space;
    std::vector<LevelPartition> m_partitions;
    std::vector<double> m_delta;
    IntervalTree m_tree;
    Eigen::Index m_attributes = 0;
    int m_k = 0;

    std::vector<std::int64_t> m_ids;
    std::vector<std::string> m_labels;
    std::vector<Eigen::VectorXd> m_features;
    std::vector<char> m_aliveFlags;
    std::unordered_map<std::int64_t, Slot> m_slotById;
    std::vector<double> m_psiVectors; // per slot n·k, column-major
    std::vector<double> m_psiWeights; // per slot k
    std::size_t m_alive = 0;
    std::uint64_t m_maxReplication = 0;
    double m_featureSpaceMs = 0.0;
    double m_insertMs = 0.0;
};

} // namespace motiondex
