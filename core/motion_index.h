// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "delta_estimation.h"
#include "dtw_input.h"
#include "feature_space.h"
#include "input_normalisation.h"
#include "interval_tree.h"
#include "psi_similarity.h"
#include "verdict.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace motiondex {

// How a query finds its top-k.
// - Exact: the top-k of a full Ψ scan, found by visiting takes in order of an
//   upper bound of Ψ and stopping when the bound falls below the k-th best
//   (docs/exact-search.md proves the bound).
// - Tree: the paper's one root-to-leaf path through the interval tree, then Ψ
//   over the leaf's takes. May miss the true best match.
// - Scan: Ψ against every take.
enum class SearchMode { Exact, Tree, Scan };

const char *searchModeName(SearchMode mode); // "exact", "tree", "scan"
std::optional<SearchMode> parseSearchMode(std::string_view name);

struct IndexParams
{
    int levels = 9;              // r: feature components = tree levels (the paper's best is 9)
    double epsilon = 1.0;        // ε, the entry interval factor
    int maxEntriesPerNode = 256; // cap on ⌈(yᵢ−xᵢ)/(εδᵢ)⌉
    DeltaOptions delta;          // how δᵢ is estimated from the labels
    int psiK = 6;                // k of Psi
    // How takes are prepared before their SVDs (see input_normalisation.h).
    // The default was chosen by measurement on held-out data (docs/results.md).
    Normalisation normalisation = Normalisation::Centred;
    SearchMode search = SearchMode::Exact; // how queries search unless they say otherwise
    // The exact search bounds |uᵢ·vᵢ| of the first `boundVectors` singular
    // vectors (at most k) through their projections on `boundComponents`
    // components of the library's own SVD of those vectors
    // (docs/exact-search.md); the other terms of Ψ are bounded by their
    // weights. Every take gets the first vector's bound; only those it does
    // not rule out are refined with the others, so bounding all six of Ψ's
    // vectors costs little more than one and Ψ-scores far fewer takes. Chosen
    // on the Auslan and HuGaDB tuning splits (docs/exact-search.md).
    int boundVectors = 6;
    int boundComponents = 16;
    VerdictParams verdict;
    // A second opinion on the label: the query's `dtwRerank` best matches by Ψ
    // are reordered by DTW on the normalised frames (core/dtw_distance.h),
    // within a Sakoe–Chiba band of `dtwBand`; 0 leaves Ψ's order. It needs the
    // takes' frames (IndexedTake::frames) and a query given as frames. Five and
    // 10% were chosen on the Auslan tuning splits (docs/results.md, "A second
    // opinion by DTW"): held-out top-1 rises by about three points, at the cost
    // of five DTWs per query.
    int dtwRerank = 5;
    double dtwBand = 0.1;
    // With a weight above 0, DTW compares each channel's rate of change beside
    // its value, the rates scaled to the library's spread times the weight
    // (core/dtw_input.h). Off by default: on the Auslan tuning splits weight 1
    // gained 0.8 points of top-1 but cost the Practice tab's grades 22 of 285
    // cut attempts (docs/results.md, "DTW on values and rates").
    double dtwRateWeight = 0.0;
    // The limits of the two: one place for the index, the CLI, the library
    // file and the Tuning panel (the band is a share, so at most 1).
    static constexpr int kMaxDtwRerank = 100;
    static constexpr double kMaxDtwRateWeight = 100.0;
    // Reordering fewer than two matches changes nothing, so only then are frames kept.
    bool secondOpinionReadsFrames() const { return dtwRerank > 1; }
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

    bool operator==(const IndexParams &) const = default;
};

// Throws std::invalid_argument naming the first parameter out of range.
void checkIndexParams(const IndexParams &params);

struct Match
{
    std::int64_t id = 0;
    std::string label;
    double psi = 0.0;
    // The DTW distance to the query, for the matches the second opinion
    // reordered (IndexParams::dtwRerank); unset for the others.
    std::optional<double> dtw;
};

using TraceStep = IntervalTree::TraceStep;

// What one search did, for the trace panel and the benchmarks.
struct SearchStats
{
    SearchMode mode = SearchMode::Exact;
    std::size_t libraryTakes = 0; // live takes in the index
    std::size_t considered = 0;   // exact: takes whose bound was computed (every live take)
    std::size_t refined = 0;      // exact: of those, takes whose bound was refined with the later bounded vectors
    std::size_t bounded = 0;      // exact: of those, never Ψ-scored: their bound was below the k-th best
    std::size_t psiEvaluated = 0; // takes Ψ-scored
    bool stoppedByBound = false;  // exact: the highest bound left fell below the k-th best Ψ
    double stopBound = 0.0;       // exact: that bound
    double kthBest = 0.0;         // the k-th best Ψ at the end
};

struct QueryOptions
{
    int topK = 10;
    std::optional<SearchMode> mode; // unset: the index's IndexParams::search
    bool withTrace = true;          // the tree path (shown for every mode)
    bool withVerdict = true;
    int excludeGroup = -1;                 // takes of this group id are invisible (evaluation, calibration)
    std::vector<int> excludeLabels;        // takes of these label ids are invisible (leave-label-out calibration)
    std::optional<std::int64_t> excludeId; // this take is invisible (a library take querying the rest)
    // Teacher's question: "was this an attempt at this label?" The verdict then
    // compares with this label's references (see verdict.h).
    std::optional<std::string> targetLabel;
    // How many best matches the DTW second opinion reorders (unset: IndexParams::dtwRerank).
    std::optional<int> dtwRerank;
    // false: the verdict does not read DTW's ratio (VerdictParams::Score::RatioDtw)
    // and judges Ψ's alone, as for a window of a live stream, which is not
    // aligned with the start of a motion: DTW's distance then mostly measures
    // the misalignment, where Ψ compares the window's directions of motion.
    bool dtwInVerdict = true;
};

struct QueryResult
{
    Eigen::VectorXd feature; // the query's feature vector
    // Best first: Ψ descending, ties by take id ascending; when the DTW second
    // opinion ran (dtwReordered > 0), its first dtwReordered matches are in
    // order of their DTW distance instead (ties keep Ψ's order).
    std::vector<Match> matches;
    std::size_t candidateCount = 0; // tree: takes the tree kept; exact and scan: takes Ψ-scored
    SearchStats search;
    std::vector<TraceStep> trace; // the tree path, one step per level (shorter if it ends early)
    Verdict verdict;
    std::size_t dtwReordered = 0; // matches the DTW second opinion reordered (0: it did not run)
    std::string psiTopLabel;      // when it ran: the label Ψ put first

    // The second opinion put another label first than Ψ did.
    bool dtwChangedFirst() const
    {
        return dtwReordered > 0 && !matches.empty() && matches.front().label != psiTopLabel;
    }
};

// Why one library take was or was not a candidate of a query.
struct PruneExplanation
{
    int level = 0;          // 1-based level where it was pruned; 0 = it survived
    double takeValue = 0.0; // its component at that level
    double takeLower = 0.0; // its insertion range [c − εδ, c + εδ]
    double takeUpper = 0.0;
    int takeFirstEntry = 0; // the entries that range reached
    int takeLastEntry = 0;
    double queryValue = 0.0;
    int queryEntry = 0; // the entry the query took, and its interval
    double queryLower = 0.0;
    double queryUpper = 0.0;
    // The exact search's view of the same take.
    double featureDistance = 0.0; // the exact search's (weighted) distance between the two
    double psiBound = 0.0;        // the upper bound of Ψ the exact search used for it
    double psi = 0.0;             // its Ψ
};

struct IndexStats
{
    std::size_t takes = 0;
    std::size_t takesSinceBuild = 0; // enrolled or removed after the build (projected with its Z)
    int levels = 0;
    std::vector<int> entriesPerLevel;
    std::vector<double> delta;
    int materialisedLevels = 0;    // tree levels built as nodes (= levels: the paper's tree exactly)
    bool treeMaterialised = false; // materialisedLevels == levels
    std::size_t treeNodes = 0;
    std::size_t treeLeaves = 0;    // buckets (the paper's leaves when fully materialised)
    std::size_t treeLeafSlots = 0; // Σ replication over the materialised levels
    std::size_t treeBytes = 0;
    std::size_t exactIndexBytes = 0; // the exact search's projections
    std::size_t signatureBytes = 0;  // what Psi keeps per take
    std::size_t framesBytes = 0;     // the takes' frames the DTW second opinion reads
    double meanReplication = 0.0;
    std::uint64_t maxReplication = 0; // most leaves one take has in the fully materialised tree
    double featureSpaceMs = 0.0;      // the library SVD
    double insertMs = 0.0;            // inserting every take into the tree
    double exactIndexMs = 0.0;        // the exact search's SVDs and projections
    double calibrationMs = 0.0;       // the verdict's leave-one-out calibration
};

// One library take as the index receives it: its Ψ profile (the first k
// right singular vectors of the normalised take and their weights; column 0
// is the u₁ the feature space projects).
struct IndexedTake
{
    std::int64_t id = 0;
    std::string label;
    // Takes of one group (a recording's windows, a session) never calibrate or
    // evaluate each other; an empty group is a take's own.
    std::string group;
    PsiProfile profile;
    // The take's frames as recorded (before normalisation), for the DTW second
    // opinion; may be null (then the second opinion leaves Ψ's order whenever
    // this take is among the matches it would reorder). Shared, not copied.
    std::shared_ptr<const Eigen::MatrixXf> frames;
};

// A take's frames as the index keeps them for the second opinion: in single precision.
std::shared_ptr<const Eigen::MatrixXf> framesForIndex(const Eigen::MatrixXd &frames);

// Many takes in the layout the index keeps (one flat array per field), so a
// large library is handed over without a second copy of its Ψ profiles.
struct IndexedTakes
{
    Eigen::Index attributes = 0; // n
    int k = 0;                   // Ψ vectors per take
    std::vector<std::int64_t> ids;
    std::vector<std::string> labels;
    std::vector<std::string> groups;
    std::vector<double> firstVectors; // n per take: each take's first vector as computed (Z and the features)
    std::vector<float> psiVectors;    // n·k per take, column-major, as the index keeps them (single precision)
    std::vector<double> psiWeights;   // k per take
    std::vector<std::shared_ptr<const Eigen::MatrixXf>> frames; // one per take, or none (IndexedTake::frames)

    std::size_t size() const { return ids.size(); }
    // Appends a take; its profile must have n rows and at least k columns (the rest are dropped).
    // The first take sets n and k (k = min(wanted k, its columns)). Throws std::invalid_argument.
    void add(const IndexedTake &take, int wantedK);
};

// The whole engine: normalisation, feature space, δ, partitions, the tree,
// the exact search's projections, Psi and the verdict's calibration.
//
// A value type that is cheap to copy: what build() derives is immutable and
// shared; insert(), remove() and relabel() only change a small overlay
// (takes enrolled since, takes removed since), projected with the build's Z
// and normalisation. The session publishes copies as snapshots while queries
// run on earlier ones, and re-derives from the whole library in the background.
class MotionIndex
{
public:
    using Slot = std::uint32_t;

    MotionIndex() = default;

    // Slots follow the input order: the same takes in the same order give a
    // bit-identical index. Throws std::invalid_argument when takes have
    // different channel counts or the parameters are out of range. The
    // verdict's calibration runs on up to `threads` threads (0: one per core;
    // the application's worker passes 1, leaving the GUI thread a core).
    static MotionIndex build(std::vector<IndexedTake> takes, const IndexParams &params,
                             InputNormalisation normalisation = {}, unsigned threads = 0);
    static MotionIndex build(IndexedTakes takes, const IndexParams &params, InputNormalisation normalisation = {},
                             unsigned threads = 0);

    // The profile of a take (library take or query) in this index's space.
    // Throws std::invalid_argument when it has no signature or another channel count.
    PsiProfile describe(const TakeMoments &take) const;

    // Into the overlay: projected with the current Z into the current
    // partitions (a component outside [xᵢ, yᵢ] goes to the nearest end entry).
    // An empty index has no Z yet, so the first insert builds it. Replaces an existing id.
    void insert(IndexedTake take);
    bool remove(std::int64_t id);
    bool relabel(std::int64_t id, const std::string &label);

    bool isEmpty() const { return size() == 0; }
    std::size_t size() const { return m_alive; }
    const IndexParams &params() const;
    const InputNormalisation &normalisation() const;
    // What the DTW second opinion compares (values and rates), fitted on the frames at build.
    const DtwInput &dtwInput() const;
    const FeatureSpace &featureSpace() const;
    const std::vector<LevelPartition> &partitions() const;
    Eigen::Index attributes() const;
    int psiK() const;
    const VerdictCalibration &calibration() const;

    Eigen::VectorXd featureOf(const PsiProfile &profile) const;
    // Slots the tree keeps for a feature vector (ascending; dead slots never appear).
    std::vector<Slot> candidateSlots(const Eigen::VectorXd &feature) const;
    // A tree search alone (what the paper times): the number of candidates.
    std::size_t treeSearch(const Eigen::VectorXd &feature) const;

    QueryResult query(const TakeMoments &take, const QueryOptions &options) const;
    QueryResult query(const PsiProfile &profile, const QueryOptions &options) const;
    // A query given as its frames (as recorded): the search on its profile
    // (for at least as many matches as the second opinion reorders), then the
    // DTW second opinion (reorderByDtw), then the top-k. What the application
    // asks. `profile`, when given, receives the query's profile.
    QueryResult query(const Eigen::MatrixXd &frames, const QueryOptions &options, PsiProfile *profile = nullptr) const;
    // The DTW second opinion on a result of query(profile, …) for the same
    // frames, and the verdict after it. DTW measures the first
    // secondOpinionMatches() matches; the first N (QueryOptions::dtwRerank, else
    // IndexParams::dtwRerank) are reordered by their distance, nearest first.
    // When that puts another label first and the question was not targeted,
    // the verdict is judged on that label as a targeted question would be
    // (docs/verdict.md). With the RatioDtw score it reads DTW's ratio over the
    // first kVerdictDtwMatches. Reorders nothing when N < 2 or when one of the
    // first N has no frames in the index; DTW's ratio needs all of its matches'.
    void reorderByDtw(QueryResult &result, const PsiProfile &profile, const Eigen::MatrixXd &frames,
                      const QueryOptions &options) const;
    // How many of the best matches a query given as frames needs for its second opinion and verdict.
    std::size_t secondOpinionMatches(const QueryOptions &options) const;
    // The verdict's score reads DTW (VerdictParams::Score::RatioDtw) and the index keeps frames.
    bool verdictReadsDtw() const;
    std::optional<PruneExplanation> explain(std::int64_t id, const PsiProfile &query) const;
    // What the verdict of query(profile, options) scores: the best label and
    // the best of the others, or with options.targetLabel the target's best
    // take against the best of every other label. The exact answer, whatever
    // the search mode; the options' exclusions apply.
    VerdictEvidence evidence(const PsiProfile &profile, const QueryOptions &options) const;
    std::vector<TraceStep> trace(const Eigen::VectorXd &feature) const;

    // Per-slot access (evaluation, UI).
    std::size_t slotCount() const;
    bool isAlive(Slot slot) const;
    std::int64_t idOf(Slot slot) const;
    const std::string &labelOf(Slot slot) const;
    int labelIdOf(Slot slot) const;
    int groupOf(Slot slot) const;
    Eigen::VectorXd featureOfSlot(Slot slot) const;
    std::optional<Slot> slotOf(std::int64_t id) const;
    // Label and group ids as queries name them (-1 when unknown or empty).
    int labelId(const std::string &label) const;
    int groupId(const std::string &group) const;
    double psi(const PsiProfile &query, Slot slot) const;
    // A take's Ψ profile as the index keeps it: its vectors rounded to single
    // precision (what psi() and the calibration read).
    PsiProfile storedProfile(Slot slot) const;
    // The upper bound (3) of Ψ(query, slot) the exact search uses (docs/exact-search.md).
    double psiBound(const PsiProfile &query, Slot slot) const;
    // How far psi() can exceed psiBound(): the stored vectors are within 2⁻²⁴
    // of unit length, the bound assumes unit (docs/exact-search.md section 5).
    static constexpr double kStoredVectorExcess = 0x1p-23;

    IndexStats stats() const;

private:
    struct Core;
    struct Extra;

    int levelsWithinBudget() const;
    Extra &mutableExtra();
    int labelIdCreating(Extra &extra, const std::string &label) const;
    const double *featureData(Slot slot) const;
    struct BoundQuery;
    BoundQuery boundQuery(const PsiProfile &query) const;
    const float *boundPoint(Slot slot) const;
    // A take's Ψ vectors (k columns of `attributes`, single precision) and weights, where they are kept.
    const float *storedVectors(Slot slot) const;
    const double *storedWeights(Slot slot) const;
    const Eigen::MatrixXf *framesOf(Slot slot) const; // null when the index has none for it
    double takeBound(const BoundQuery &q, Slot slot, double *distance = nullptr) const;
    double boundFromDots(const BoundQuery &q, Slot slot, const double *dots, double *distance = nullptr) const;
    Eigen::ArrayXd firstBounds(const BoundQuery &q) const;
    double refinedBound(const BoundQuery &q, Slot slot, double first, double enough) const;
    std::vector<double> boundPointOf(const PsiProfile &profile) const;
    std::vector<Slot> slotsOfLabel(int labelId) const;
    std::vector<Match> rankSlots(const PsiProfile &query, const std::vector<Slot> &slots, const QueryOptions &options,
                                 SearchStats &stats) const;
    std::vector<Match> exactSearch(const PsiProfile &query, const QueryOptions &options, SearchStats &stats) const;
    template<class Collector>
    void boundOrderedWalk(const PsiProfile &query, const QueryOptions &options, SearchStats &stats,
                          Collector &best) const;
    // The best label's best Ψ and the best Ψ of any other label, in one walk.
    VerdictEvidence bestTwoLabels(const PsiProfile &query, const QueryOptions &options) const;
    bool visible(Slot slot, const QueryOptions &options) const;
    // DTW from the query to the first `measure` matches (a prefix: up to the first
    // without frames), reordering the first `reorder` when it measured them all.
    // Returns (label, distance) of every match measured, or nothing when it could
    // not measure all `measure`.
    std::vector<std::pair<std::string, double>> secondOpinion(std::vector<Match> &matches,
                                                              const Eigen::MatrixXd &frames, std::size_t reorder,
                                                              std::size_t measure) const;
    // How many matches DTW's ratio reads for this query's verdict: kVerdictDtwMatches, or 0 when
    // the verdict does not read DTW (another score, no frames, no verdict, or a live window).
    std::size_t dtwRatioMatches(const QueryOptions &options) const;
    void calibrate(unsigned threads);
    // The calibration's samples as the application's queries see them: DTW's label and ratio.
    void addSecondOpinion(std::vector<VerdictSample> &samples, const std::vector<Slot> &queries,
                          const std::vector<QueryOptions> &options, unsigned threads) const;

    std::shared_ptr<const Core> m_core;
    // The overlay since the build. Shared until changed (copy on write).
    std::shared_ptr<const Extra> m_extra;
    std::size_t m_alive = 0;
};

} // namespace motiondex
