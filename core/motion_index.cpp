// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "motion_index.h"

#include "dtw_distance.h"
#include "mixed_dot.h"
#include "parallel_for.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <random>
#include <stdexcept>
#include <unordered_set>
#include <utility>

namespace motiondex {

namespace {

// Rounding slack of the exact search: a take is skipped only when its bound
// is below the k-th best by more than Ψ can exceed it (the stored vectors'
// length, MotionIndex::kStoredVectorExcess) and a few ulps of double
// arithmetic; twice that (docs/exact-search.md section 5).
constexpr double kBoundSlack = 2.0 * (MotionIndex::kStoredVectorExcess + 1e-9);

// The takes' projections are stored in single precision (half the memory, and
// half the bytes every query reads). A stored projection is within 2⁻²⁴ of the
// exact one, and the first bounds' dot products of r' components are summed
// in single precision; together they can make a computed dᵢ² exceed the true
// one by at most (2r' + 6)·2⁻²⁴ (2.3·10⁻⁶ at the default 16;
// docs/exact-search.md, section 5), so every dᵢ² is lowered by at least twice
// that before it bounds anything: the bound stays an upper bound of Ψ.
double projectionSlack(int components)
{
    return std::max(1e-5, (4.0 * components + 12.0) * std::ldexp(1.0, -24));
}

// dᵢ² = ‖gᵢ‖² + ‖fᵢ‖² − 2|gᵢ·fᵢ|, the squared distance of two projections
// under the nearer sign, less the projections' rounding slack; never negative.
double nearerSquaredDistance(double queryNorm, double takeNorm, double dot, double slack)
{
    return std::max(0.0, queryNorm + takeNorm - 2.0 * std::abs(dot) - slack);
}

double millisecondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The SVD of the library's vectors (the first, or the i-th for a bound), one
// per take: from Σ vvᵀ (n×n) without holding them, or from the N×n rows on
// their small side when the library has fewer takes than attributes (a
// library of four takes of 2,000 channels would otherwise eigen-solve a
// 2,000×2,000 matrix per space).
template<typename VectorOf>
FeatureSpace librarySpace(std::size_t count, Eigen::Index n, int components, const VectorOf &vectorOf)
{
    if (Eigen::Index(count) < n) {
        Eigen::MatrixXd rows(Eigen::Index(count), n);
        for (std::size_t t = 0; t < count; ++t)
            rows.row(Eigen::Index(t)) = vectorOf(t).transpose();
        return FeatureSpace::fromRows(rows, components);
    }
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t t = 0; t < count; ++t)
        gram.selfadjointView<Eigen::Lower>().rankUpdate(vectorOf(t));
    gram = gram.selfadjointView<Eigen::Lower>();
    return FeatureSpace::fromGram(gram, components);
}

// The order of every answer: Ψ descending, ties by take id ascending.
template<class Entry> bool better(const Entry &a, const Entry &b)
{
    return a.psi > b.psi || (a.psi == b.psi && a.id < b.id);
}

// Best k by Ψ descending, ties by id ascending; the worst of them on top.
class TopK
{
public:
    struct Entry
    {
        double psi;
        std::int64_t id;
        MotionIndex::Slot slot;
    };

    explicit TopK(std::size_t k)
        : m_k(k)
    {}

    std::size_t capacity() const { return m_k; }
    void offer(double psi, std::int64_t id, MotionIndex::Slot slot, int /*label*/) { offer(psi, id, slot); }
    bool skips(double /*bound*/, int /*label*/) const { return false; }
    bool full() const { return m_k > 0 && m_heap.size() >= m_k; }
    // The score a newcomer must beat; −∞ while there is room.
    double threshold() const { return full() ? m_heap.top().psi : -std::numeric_limits<double>::infinity(); }
    void offer(double psi, std::int64_t id, MotionIndex::Slot slot)
    {
        if (m_k == 0)
            return;
        const Entry e{psi, id, slot};
        if (m_heap.size() < m_k) {
            m_heap.push(e);
        } else if (better(e, m_heap.top())) {
            m_heap.pop();
            m_heap.push(e);
        }
    }
    std::vector<Entry> takeSorted()
    {
        std::vector<Entry> out(m_heap.size());
        for (std::size_t i = out.size(); i-- > 0;) {
            out[i] = m_heap.top();
            m_heap.pop();
        }
        return out;
    }

private:
    struct Worse
    {
        bool operator()(const Entry &a, const Entry &b) const { return better(a, b); }
    };
    std::size_t m_k;
    std::priority_queue<Entry, std::vector<Entry>, Worse> m_heap;
};

// The best take of each of the n best labels, best first. With n = 2 it is
// what the verdict scores (the best match and the best of any other label);
// the calibration keeps three, so that the same pass also answers "and with
// the take's own label left out?". Full once n labels are seen; a take below
// the n-th can then change none of them.
class BestLabels
{
public:
    struct Entry
    {
        double psi;
        std::int64_t id;
        MotionIndex::Slot slot;
        int label;
    };

    explicit BestLabels(std::size_t n)
        : m_n(n)
    {}

    std::size_t capacity() const { return m_n; }
    bool full() const { return m_entries.size() >= m_n; }
    // A take of a kept label whose bound is below that label's best cannot
    // change any entry, whatever comes later.
    bool skips(double bound, int label) const
    {
        const Entry *kept = find(label);
        return kept && bound < kept->psi - kBoundSlack;
    }
    double threshold() const { return full() ? m_entries.back().psi : -std::numeric_limits<double>::infinity(); }
    void offer(double psi, std::int64_t id, MotionIndex::Slot slot, int label)
    {
        const Entry e{psi, id, slot, label};
        if (Entry *kept = find(label)) {
            if (!better(e, *kept))
                return;
            *kept = e;
        } else if (!full()) {
            m_entries.push_back(e);
        } else if (better(e, m_entries.back())) {
            m_entries.back() = e;
        } else {
            return;
        }
        std::sort(m_entries.begin(), m_entries.end(), better<Entry>);
    }
    // What the verdict needs from the best labels other than `excluded` (-1: none).
    VerdictEvidence evidence(const MotionIndex &index, int excluded = -1) const
    {
        VerdictEvidence e;
        for (const Entry &entry : m_entries) {
            if (entry.label == excluded)
                continue;
            if (e.found) {
                e.otherPsi = entry.psi;
                break;
            }
            e.found = true;
            e.label = index.labelOf(entry.slot);
            e.psi = entry.psi;
        }
        return e;
    }

private:
    const Entry *find(int label) const
    {
        const auto it = std::find_if(m_entries.begin(), m_entries.end(),
                                     [&](const Entry &e) { return e.label == label; });
        return it == m_entries.end() ? nullptr : &*it;
    }
    Entry *find(int label) { return const_cast<Entry *>(std::as_const(*this).find(label)); }
    std::size_t m_n;
    std::vector<Entry> m_entries; // at most n, best first, one per label
};

} // namespace

const char *searchModeName(SearchMode mode)
{
    switch (mode) {
    case SearchMode::Exact: return "exact";
    case SearchMode::Tree: return "tree";
    case SearchMode::Scan: return "scan";
    }
    return "exact";
}

std::optional<SearchMode> parseSearchMode(std::string_view name)
{
    for (SearchMode mode : {SearchMode::Exact, SearchMode::Tree, SearchMode::Scan})
        if (name == searchModeName(mode))
            return mode;
    return std::nullopt;
}

void checkIndexParams(const IndexParams &params)
{
    if (params.levels < 1)
        throw std::invalid_argument("the tree needs at least one level");
    if (!std::isfinite(params.epsilon) || params.epsilon <= 0)
        throw std::invalid_argument("ε must be a positive number");
    if (params.maxEntriesPerNode < 1 || params.maxEntriesPerNode > 65535)
        throw std::invalid_argument("the maximum number of entries per node must be between 1 and 65535");
    if (params.psiK < 1)
        throw std::invalid_argument("k of Psi must be at least 1");
    if (params.delta.estimator == DeltaEstimator::Quantile
        && !(params.delta.quantile >= 0.0 && params.delta.quantile <= 1.0))
        throw std::invalid_argument("the δ quantile must lie in [0, 1]");
    if (!(params.verdict.falseAcceptRate >= 0.0 && params.verdict.falseAcceptRate <= 1.0)
        || !(params.verdict.uncertainRate >= params.verdict.falseAcceptRate && params.verdict.uncertainRate <= 1.0))
        throw std::invalid_argument(
            "the verdict's false-accept rates must satisfy 0 ≤ match rate ≤ uncertain rate ≤ 1");
    if (!(params.maxMeanReplication >= 1.0))
        throw std::invalid_argument("the replication cap must be at least 1");
    if (params.boundVectors < 1 || params.boundVectors > 8)
        throw std::invalid_argument("the exact search bounds 1 to 8 singular vectors");
    if (params.boundComponents < 1)
        throw std::invalid_argument("the exact search needs at least one component per bounded vector");
    if (params.dtwRerank < 0 || params.dtwRerank > IndexParams::kMaxDtwRerank)
        throw std::invalid_argument("the DTW second opinion reorders 0 to " + std::to_string(IndexParams::kMaxDtwRerank)
                                    + " matches");
    if (!(params.dtwBand >= 0.0 && params.dtwBand <= 1.0))
        throw std::invalid_argument("the DTW band must lie in [0, 1]");
    if (!(params.dtwRateWeight >= 0.0 && params.dtwRateWeight <= IndexParams::kMaxDtwRateWeight))
        throw std::invalid_argument("the weight of DTW's rates must lie in [0, "
                                    + std::to_string(int(IndexParams::kMaxDtwRateWeight)) + "]");
}

// What build() derives: immutable once built, shared by every copy.
struct MotionIndex::Core
{
    IndexParams params;
    InputNormalisation normalisation;
    FeatureSpace space;
    std::vector<LevelPartition> partitions;
    std::vector<double> delta;
    IntervalTree tree;
    // The exact search: the library's SVD of each of the first bm singular
    // vectors, cut to br components; every take's projections, concatenated.
    std::vector<FeatureSpace> boundSpaces;
    int bm = 0;
    int br = 0;
    std::vector<float> boundPoints; // bm·br per slot (single precision: projectionSlack)
    double projectionSlack = 0.0;   // of br components
    // Per bounded vector i, one value per slot (column i): ‖fᵢ‖² and bᵢ, so
    // that the bounds of all built takes are a few vector operations.
    Eigen::MatrixXd boundNorms;
    Eigen::MatrixXd boundWeights;
    Eigen::Index attributes = 0;
    int k = 0; // Ψ's k, ≤ attributes
    int r = 0; // feature components

    std::vector<std::int64_t> ids;
    std::vector<int> labelIds;
    std::vector<int> groupIds;
    std::vector<double> features; // r per slot
    // attributes·k per slot, column-major, in single precision: the largest
    // part of the index, and Ψ needs no more (docs/exact-search.md section 5).
    std::vector<float> psiVectors;
    std::vector<double> psiWeights;                             // k per slot
    std::vector<double> weightSum;                              // Σᵢ≤k bᵢ per slot
    std::vector<std::shared_ptr<const Eigen::MatrixXf>> frames; // per slot, or none
    DtwInput dtwInput;                                          // fitted on `frames` when there are any
    std::vector<std::string> labels;
    std::unordered_map<std::string, int> labelIndex;
    std::vector<std::vector<Slot>> slotsByLabel;
    std::vector<std::string> groups;
    std::unordered_map<std::string, int> groupIndex;
    std::unordered_map<std::int64_t, Slot> slotById;

    VerdictCalibration calibration;
    std::uint64_t maxReplication = 0;
    double featureSpaceMs = 0.0;
    double insertMs = 0.0;
    double exactMs = 0.0;
    double calibrationMs = 0.0;

    std::size_t size() const { return ids.size(); }
};

// The overlay since the build: takes enrolled (slots after the core's),
// removed and relabelled. Small by design: the session re-derives the index
// once it has grown by a tenth.
struct MotionIndex::Extra
{
    std::vector<char> removed;                // per core slot
    std::unordered_map<Slot, int> relabelled; // core slot -> label id
    std::vector<std::int64_t> ids;            // tail slot i = core size + i
    std::vector<int> labelIds;
    std::vector<int> groupIds;
    std::vector<char> alive;
    std::vector<double> features;
    std::vector<float> psiVectors; // as the core's
    std::vector<double> psiWeights;
    std::vector<double> weightSum;
    std::vector<std::shared_ptr<const Eigen::MatrixXf>> frames; // per tail slot (entries may be null)
    std::vector<float> boundPoints;                             // bm·br per tail slot, as the core's
    std::vector<double> boundNorms;                             // bm per tail slot
    std::vector<std::string> labels;                            // label ids from the core's count on
    std::vector<std::string> groups;
    std::unordered_map<std::int64_t, Slot> slotById; // tail takes only
};

namespace {

// ‖fᵢ‖² of each block of `components` values of a bound point (in double
// precision: a stored point's norms are exactly its own).
template<typename Value> void appendNorms(const std::vector<Value> &point, int components, std::vector<double> &norms)
{
    using Vector = Eigen::Matrix<Value, Eigen::Dynamic, 1>;
    for (std::size_t offset = 0; offset + std::size_t(components) <= point.size(); offset += std::size_t(components))
        norms.push_back(
            Eigen::Map<const Vector>(point.data() + offset, components).template cast<double>().squaredNorm());
}

// A take's bound point as the index stores it.
std::vector<float> storedPoint(const std::vector<double> &point)
{
    return {point.begin(), point.end()};
}

const IndexParams &defaultParams()
{
    static const IndexParams params;
    return params;
}

} // namespace

// ---- construction -----------------------------------------------------------

void IndexedTakes::add(const IndexedTake &take, int wantedK)
{
    const auto &v = take.profile.vectors;
    if (ids.empty()) {
        attributes = v.rows();
        k = int(std::min<Eigen::Index>({Eigen::Index(std::max(wantedK, 1)), v.rows(), v.cols()}));
    }
    if (v.rows() != attributes)
        throw std::invalid_argument("take " + std::to_string(take.id) + " has " + std::to_string(v.rows())
                                    + " attributes; the library has " + std::to_string(attributes));
    if (v.cols() < k || take.profile.weights.size() < k || k < 1)
        throw std::invalid_argument("take " + std::to_string(take.id) + " has no Ψ profile of " + std::to_string(k)
                                    + " vectors");
    if (take.frames && frames.size() != ids.size())
        throw std::invalid_argument("take " + std::to_string(take.id)
                                    + " has frames; the takes before it had none (all or none have)");
    if (!take.frames && !frames.empty())
        throw std::invalid_argument("take " + std::to_string(take.id)
                                    + " has no frames; the takes before it had (all or none have)");
    if (take.frames)
        frames.push_back(take.frames);
    ids.push_back(take.id);
    labels.push_back(take.label);
    groups.push_back(take.group);
    firstVectors.insert(firstVectors.end(), v.data(), v.data() + attributes);
    psiVectors.insert(psiVectors.end(), v.data(), v.data() + std::size_t(attributes) * std::size_t(k));
    psiWeights.insert(psiWeights.end(), take.profile.weights.data(), take.profile.weights.data() + k);
}

MotionIndex MotionIndex::build(std::vector<IndexedTake> takes, const IndexParams &params,
                               InputNormalisation normalisation, unsigned threads)
{
    IndexedTakes flat;
    // k is the smallest profile's, so that every take contributes the same number of vectors.
    int k = params.psiK;
    for (const IndexedTake &take : takes)
        k = int(std::min<Eigen::Index>(k, take.profile.vectors.cols()));
    for (const IndexedTake &take : takes)
        flat.add(take, k);
    takes.clear();
    return build(std::move(flat), params, std::move(normalisation), threads);
}

MotionIndex MotionIndex::build(IndexedTakes takes, const IndexParams &params, InputNormalisation normalisation,
                               unsigned threads)
{
    checkIndexParams(params);
    auto core = std::make_shared<Core>();
    core->params = params;
    core->normalisation = std::move(normalisation);
    // The parameters say what the index does: the normalisation is the one its statistics are for.
    core->params.normalisation = core->normalisation.kind();
    MotionIndex index;
    index.m_extra = std::make_shared<Extra>();
    if (takes.size() == 0) {
        index.m_core = std::move(core);
        return index;
    }
    const Eigen::Index n = takes.attributes;
    const std::size_t count = takes.size();
    if (takes.k < 1 || takes.psiVectors.size() != count * std::size_t(n) * std::size_t(takes.k)
        || takes.firstVectors.size() != count * std::size_t(n)
        || takes.psiWeights.size() != count * std::size_t(takes.k) || takes.labels.size() != count
        || takes.groups.size() != count || (!takes.frames.empty() && takes.frames.size() != count))
        throw std::invalid_argument("the takes' Ψ profiles do not match their count");
    // Frames the second opinion would never read are not kept.
    if (params.secondOpinionReadsFrames())
        core->frames = std::move(takes.frames);
    if (!core->frames.empty() && params.dtwRateWeight > 0.0) {
        DtwInput::Accumulator rates;
        for (const auto &f : core->frames)
            rates.add(core->normalisation.apply(f->cast<double>()));
        core->dtwInput = rates.finish(params.dtwRateWeight);
    }
    core->attributes = n;
    core->k = int(std::min<Eigen::Index>(takes.k, std::max(1, params.psiK)));
    if (core->k < takes.k) { // keep only the first k vectors of each take
        const std::size_t from = std::size_t(n) * std::size_t(takes.k), to = std::size_t(n) * std::size_t(core->k);
        for (std::size_t t = 0; t < count; ++t) {
            std::copy_n(takes.psiVectors.begin() + std::ptrdiff_t(t * from), to,
                        takes.psiVectors.begin() + std::ptrdiff_t(t * to));
            std::copy_n(takes.psiWeights.begin() + std::ptrdiff_t(t * std::size_t(takes.k)), core->k,
                        takes.psiWeights.begin() + std::ptrdiff_t(t * std::size_t(core->k)));
        }
        takes.psiVectors.resize(count * to);
        takes.psiWeights.resize(count * std::size_t(core->k));
    }
    const std::size_t k = std::size_t(core->k);
    core->psiVectors = std::move(takes.psiVectors);
    core->psiWeights = std::move(takes.psiWeights);
    const std::size_t stride = std::size_t(n) * k;
    // Z and the features (so the paper's tree) from the first vectors as
    // computed; everything after them, the exact search's projections and Ψ,
    // from the vectors as stored.
    auto firstVector = [&](std::size_t t) {
        return Eigen::Map<const Eigen::VectorXd>(takes.firstVectors.data() + t * std::size_t(n), n);
    };

    // The library SVD from Σ u₁u₁ᵀ, without holding the N×n matrix A.
    const auto svdStart = std::chrono::steady_clock::now();
    core->space = librarySpace(count, n, params.levels, firstVector);
    core->r = core->space.components();
    const int r = core->r;
    core->features.resize(count * std::size_t(r));
    for (std::size_t t = 0; t < count; ++t)
        Eigen::Map<Eigen::VectorXd>(core->features.data() + t * std::size_t(r),
                                    r) = core->space.project(firstVector(t));
    core->featureSpaceMs = millisecondsSince(svdStart);

    core->ids = std::move(takes.ids);
    core->labelIds.reserve(count);
    core->groupIds.reserve(count);
    core->weightSum.reserve(count);
    for (std::size_t t = 0; t < count; ++t) {
        if (!core->slotById.emplace(core->ids[t], Slot(t)).second)
            throw std::invalid_argument("take " + std::to_string(core->ids[t]) + " appears twice");
        const std::string &label = takes.labels[t];
        core->labelIds.push_back(core->labelIndex.try_emplace(label, int(core->labels.size())).first->second);
        if (core->labelIds.back() == int(core->labels.size()))
            core->labels.push_back(label);
        if (core->labelIds.back() == int(core->slotsByLabel.size()))
            core->slotsByLabel.emplace_back();
        core->slotsByLabel[std::size_t(core->labelIds.back())].push_back(Slot(t));
        const std::string &group = takes.groups[t];
        if (group.empty()) {
            core->groupIds.push_back(-1);
        } else {
            core->groupIds.push_back(core->groupIndex.try_emplace(group, int(core->groups.size())).first->second);
            if (core->groupIds.back() == int(core->groups.size()))
                core->groups.push_back(group);
        }
        const double *w = core->psiWeights.data() + t * k;
        const double sum = std::accumulate(w, w + k, 0.0);
        core->weightSum.push_back(sum);
    }
    takes = IndexedTakes{};

    // δ and the partitions (section 5), then the tree.
    const Eigen::Map<const Eigen::MatrixXd> featureMatrix(core->features.data(), r, Eigen::Index(count));
    core->delta = estimateDelta(featureMatrix, core->labelIds, r, params.delta).delta;
    for (int i = 0; i < r; ++i) {
        const double low = featureMatrix.row(i).minCoeff();
        const double high = featureMatrix.row(i).maxCoeff();
        core->partitions.push_back(
            LevelPartition::make(low, high, params.epsilon, core->delta[std::size_t(i)], params.maxEntriesPerNode));
    }
    index.m_core = core;
    const int materialised = index.levelsWithinBudget();
    core->tree = IntervalTree(core->partitions, materialised);
    const auto insertStart = std::chrono::steady_clock::now();
    Eigen::VectorXd feature(r);
    for (std::size_t t = 0; t < count; ++t) {
        feature = featureMatrix.col(Eigen::Index(t));
        core->maxReplication = std::max(core->maxReplication, core->tree.replicationOf(feature, r));
        core->tree.insert(Slot(t), feature);
    }
    core->tree.shrinkToFit();
    core->insertMs = millisecondsSince(insertStart);

    // The exact search: one SVD per bounded vector over the library, then every take's projections.
    const auto exactStart = std::chrono::steady_clock::now();
    core->bm = int(std::min<Eigen::Index>({Eigen::Index(params.boundVectors), Eigen::Index(core->k), n}));
    core->br = int(std::min<Eigen::Index>(params.boundComponents, n));
    core->projectionSlack = projectionSlack(core->br);
    for (int i = 0; i < core->bm; ++i) {
        core->boundSpaces.push_back(librarySpace(count, n, core->br, [&](std::size_t t) {
            return Eigen::Map<const Eigen::VectorXf>(
                       core->psiVectors.data() + t * stride + std::size_t(i) * std::size_t(n), n)
                .cast<double>();
        }));
    }
    const std::size_t dims = std::size_t(core->bm) * std::size_t(core->br);
    core->boundPoints.resize(count * dims);
    core->boundNorms.resize(Eigen::Index(count), core->bm);
    core->boundWeights.resize(Eigen::Index(count), core->bm);
    for (std::size_t t = 0; t < count; ++t) {
        const std::vector<float> point = storedPoint(index.boundPointOf(index.storedProfile(Slot(t))));
        std::copy(point.begin(), point.end(), core->boundPoints.begin() + std::ptrdiff_t(t * dims));
        std::vector<double> norms;
        appendNorms(point, core->br, norms);
        for (int i = 0; i < core->bm; ++i) {
            core->boundNorms(Eigen::Index(t), i) = norms[std::size_t(i)];
            core->boundWeights(Eigen::Index(t), i) = core->psiWeights[t * k + std::size_t(i)];
        }
    }
    core->exactMs = millisecondsSince(exactStart);

    index.m_alive = count;
    index.m_extra = std::make_shared<Extra>();
    std::const_pointer_cast<Extra>(index.m_extra)->removed.assign(count, 0);
    index.calibrate(threads);
    return index;
}

int MotionIndex::levelsWithinBudget() const
{
    // An upper estimate of the tree's bytes with L materialised levels: nodes
    // (one per replicated path prefix at worst), buckets (a bitset row per entry
    // of every remaining level), and per bucket slot its index and its bits.
    const Core &core = *m_core;
    const int levels = int(core.partitions.size());
    const std::size_t count = core.size();
    std::vector<double> slotsAtDepth(std::size_t(levels) + 1, 0.0); // Σ replication over the first d levels
    for (std::size_t t = 0; t < count; ++t) {
        const double *f = core.features.data() + t * std::size_t(core.r);
        double copies = 1.0;
        slotsAtDepth[0] += 1.0;
        for (int i = 0; i < levels; ++i) {
            const auto [lo, hi] = core.partitions[std::size_t(i)].insertionRange(f[i]);
            copies *= double(hi - lo + 1);
            slotsAtDepth[std::size_t(i) + 1] += copies;
        }
    }
    const double takes = double(std::max<std::size_t>(count, 1));
    const double budget = double(core.params.memoryBudgetBase) + double(core.params.memoryBudgetPerTake) * takes;
    double nodeBytes = 0.0;
    double entryProduct = 1.0;
    for (int depth = 0; depth <= levels; ++depth) {
        double remainingEntries = 0.0;
        for (int i = depth; i < levels; ++i)
            remainingEntries += core.partitions[std::size_t(i)].entries;
        const double buckets = std::min(slotsAtDepth[std::size_t(depth)], entryProduct);
        const double bytes = nodeBytes + buckets * (96.0 + 8.0 * remainingEntries)
                             + slotsAtDepth[std::size_t(depth)] * (4.0 + remainingEntries / 4.0);
        const double meanReplication = slotsAtDepth[std::size_t(depth)] / takes;
        if (bytes > budget || meanReplication > core.params.maxMeanReplication)
            return std::max(0, depth - 1);
        if (depth < levels) {
            nodeBytes += std::min(slotsAtDepth[std::size_t(depth)], entryProduct) * 48.0
                         + slotsAtDepth[std::size_t(depth) + 1] * 8.0;
            entryProduct *= core.partitions[std::size_t(depth)].entries;
        }
    }
    return levels;
}

PsiProfile MotionIndex::describe(const TakeMoments &take) const
{
    const int k = m_core && m_core->k > 0 ? m_core->k : params().psiK;
    return PsiProfile::fromSignature(normalisation().signature(take), k);
}

// ---- the overlay ------------------------------------------------------------

MotionIndex::Extra &MotionIndex::mutableExtra()
{
    if (!m_extra)
        m_extra = std::make_shared<Extra>();
    else if (m_extra.use_count() > 1)
        m_extra = std::make_shared<Extra>(*m_extra);
    return const_cast<Extra &>(*m_extra);
}

void MotionIndex::insert(IndexedTake take)
{
    if (!m_core || m_core->size() == 0 || m_core->space.isEmpty()) {
        // Nothing to project with yet: start a library from this take.
        const IndexParams p = params();
        const InputNormalisation stats = normalisation();
        *this = build({std::move(take)}, p, stats);
        return;
    }
    const Core &core = *m_core;
    if (take.profile.vectors.rows() != core.attributes)
        throw std::invalid_argument("take " + std::to_string(take.id) + " has "
                                    + std::to_string(take.profile.vectors.rows()) + " attributes; the library has "
                                    + std::to_string(core.attributes));
    if (take.profile.vectors.cols() < core.k || take.profile.weights.size() < core.k)
        throw std::invalid_argument("take " + std::to_string(take.id) + " has a Ψ profile of "
                                    + std::to_string(take.profile.vectors.cols()) + " vectors; the index uses "
                                    + std::to_string(core.k));
    remove(take.id);
    Extra &extra = mutableExtra();
    const Eigen::VectorXd feature = core.space.project(take.profile.vectors.col(0));
    const Slot slot = Slot(core.size() + extra.ids.size());
    extra.ids.push_back(take.id);
    extra.labelIds.push_back(labelIdCreating(extra, take.label));
    int group = groupId(take.group);
    if (group < 0 && !take.group.empty()) {
        group = int(core.groups.size() + extra.groups.size());
        extra.groups.push_back(take.group);
    }
    extra.groupIds.push_back(group);
    extra.alive.push_back(1);
    extra.features.insert(extra.features.end(), feature.data(), feature.data() + feature.size());
    const std::size_t k = std::size_t(core.k);
    // As build() does: the feature from the vectors as computed, the rest from them as stored.
    extra.psiVectors.insert(extra.psiVectors.end(), take.profile.vectors.data(),
                            take.profile.vectors.data() + std::size_t(core.attributes) * k);
    extra.psiWeights.insert(extra.psiWeights.end(), take.profile.weights.data(), take.profile.weights.data() + k);
    extra.weightSum.push_back(take.profile.weights.head(Eigen::Index(k)).sum());
    extra.frames.push_back(core.params.secondOpinionReadsFrames() ? std::move(take.frames) : nullptr);
    const std::vector<float> point = storedPoint(boundPointOf(storedProfile(slot)));
    extra.boundPoints.insert(extra.boundPoints.end(), point.begin(), point.end());
    appendNorms(point, m_core->br, extra.boundNorms);
    extra.slotById[take.id] = slot;
    ++m_alive;
}

int MotionIndex::labelIdCreating(Extra &extra, const std::string &label) const
{
    const int known = labelId(label);
    if (known >= 0)
        return known;
    extra.labels.push_back(label);
    return int(m_core->labels.size() + extra.labels.size() - 1);
}

bool MotionIndex::remove(std::int64_t id)
{
    const auto slot = slotOf(id);
    if (!slot)
        return false;
    Extra &extra = mutableExtra();
    if (*slot < m_core->size()) {
        extra.removed[*slot] = 1;
        extra.relabelled.erase(*slot);
    } else {
        extra.alive[*slot - m_core->size()] = 0;
        extra.slotById.erase(id);
    }
    --m_alive;
    return true;
}

bool MotionIndex::relabel(std::int64_t id, const std::string &label)
{
    const auto slot = slotOf(id);
    if (!slot)
        return false;
    Extra &extra = mutableExtra();
    const int label_ = labelIdCreating(extra, label);
    if (*slot < m_core->size())
        extra.relabelled[*slot] = label_;
    else
        extra.labelIds[*slot - m_core->size()] = label_;
    return true;
}

// ---- accessors --------------------------------------------------------------

const IndexParams &MotionIndex::params() const
{
    return m_core ? m_core->params : defaultParams();
}

const InputNormalisation &MotionIndex::normalisation() const
{
    static const InputNormalisation none;
    return m_core ? m_core->normalisation : none;
}

const DtwInput &MotionIndex::dtwInput() const
{
    static const DtwInput valuesAlone;
    return m_core ? m_core->dtwInput : valuesAlone;
}

const FeatureSpace &MotionIndex::featureSpace() const
{
    static const FeatureSpace empty;
    return m_core ? m_core->space : empty;
}

const std::vector<LevelPartition> &MotionIndex::partitions() const
{
    static const std::vector<LevelPartition> none;
    return m_core ? m_core->partitions : none;
}

Eigen::Index MotionIndex::attributes() const
{
    return m_core ? m_core->attributes : 0;
}

int MotionIndex::psiK() const
{
    return m_core ? m_core->k : 0;
}

const VerdictCalibration &MotionIndex::calibration() const
{
    static const VerdictCalibration none;
    return m_core ? m_core->calibration : none;
}

std::size_t MotionIndex::slotCount() const
{
    return m_core ? m_core->size() + m_extra->ids.size() : 0;
}

bool MotionIndex::isAlive(Slot slot) const
{
    if (!m_core)
        return false;
    if (slot < m_core->size())
        return !m_extra->removed[slot];
    return slot - m_core->size() < m_extra->alive.size() && m_extra->alive[slot - m_core->size()];
}

std::int64_t MotionIndex::idOf(Slot slot) const
{
    return slot < m_core->size() ? m_core->ids[slot] : m_extra->ids[slot - m_core->size()];
}

int MotionIndex::labelIdOf(Slot slot) const
{
    if (slot < m_core->size()) {
        const auto it = m_extra->relabelled.find(slot);
        return it != m_extra->relabelled.end() ? it->second : m_core->labelIds[slot];
    }
    return m_extra->labelIds[slot - m_core->size()];
}

const std::string &MotionIndex::labelOf(Slot slot) const
{
    const int id = labelIdOf(slot);
    return std::size_t(id) < m_core->labels.size() ? m_core->labels[std::size_t(id)]
                                                   : m_extra->labels[std::size_t(id) - m_core->labels.size()];
}

int MotionIndex::groupOf(Slot slot) const
{
    return slot < m_core->size() ? m_core->groupIds[slot] : m_extra->groupIds[slot - m_core->size()];
}

int MotionIndex::labelId(const std::string &label) const
{
    if (!m_core)
        return -1;
    if (const auto it = m_core->labelIndex.find(label); it != m_core->labelIndex.end())
        return it->second;
    for (std::size_t i = 0; i < m_extra->labels.size(); ++i)
        if (m_extra->labels[i] == label)
            return int(m_core->labels.size() + i);
    return -1;
}

int MotionIndex::groupId(const std::string &group) const
{
    if (!m_core || group.empty())
        return -1;
    if (const auto it = m_core->groupIndex.find(group); it != m_core->groupIndex.end())
        return it->second;
    for (std::size_t i = 0; i < m_extra->groups.size(); ++i)
        if (m_extra->groups[i] == group)
            return int(m_core->groups.size() + i);
    return -1;
}

const double *MotionIndex::featureData(Slot slot) const
{
    const std::size_t r = std::size_t(m_core->r);
    return slot < m_core->size() ? m_core->features.data() + std::size_t(slot) * r
                                 : m_extra->features.data() + std::size_t(slot - m_core->size()) * r;
}

Eigen::VectorXd MotionIndex::featureOfSlot(Slot slot) const
{
    return Eigen::Map<const Eigen::VectorXd>(featureData(slot), m_core->r);
}

std::optional<MotionIndex::Slot> MotionIndex::slotOf(std::int64_t id) const
{
    if (!m_core)
        return std::nullopt;
    if (const auto it = m_extra->slotById.find(id); it != m_extra->slotById.end())
        return it->second;
    if (const auto it = m_core->slotById.find(id); it != m_core->slotById.end() && !m_extra->removed[it->second])
        return it->second;
    return std::nullopt;
}

Eigen::VectorXd MotionIndex::featureOf(const PsiProfile &profile) const
{
    if (!m_core || m_core->space.isEmpty())
        throw std::invalid_argument("the index is empty");
    return m_core->space.project(profile.vectors.col(0));
}

// ---- Ψ and its bound ----------------------------------------------------------

double MotionIndex::psi(const PsiProfile &query, Slot slot) const
{
    const Core &core = *m_core;
    const Eigen::Index n = core.attributes;
    const float *vectors = storedVectors(slot);
    const double *weights = storedWeights(slot);
    double sum = 0.0;
    const Eigen::Index k = std::min<Eigen::Index>(core.k, query.weights.size());
    if (query.vectors.rows() != n || query.vectors.cols() < k) // mixedDot reads n values of each
        throw std::invalid_argument("the query's Ψ profile does not have the library's channels");
    for (Eigen::Index i = 0; i < k; ++i)
        sum += (query.weights(i) + weights[i]) * std::abs(mixedDot(query.vectors.col(i).data(), vectors + i * n, n));
    return 0.5 * sum;
}

// The query's side of the bound: its weights and its projections.
struct MotionIndex::BoundQuery
{
    double weightSum = 0.0;      // A = Σᵢ≤k aᵢ
    std::vector<double> weights; // aᵢ, i < bm
    std::vector<double> point;   // the query's projections, laid out as the takes' bound points
    std::vector<double> norms;   // ‖gᵢ‖²
};

std::vector<double> MotionIndex::boundPointOf(const PsiProfile &profile) const
{
    const Core &core = *m_core;
    std::vector<double> point;
    point.reserve(std::size_t(core.bm) * std::size_t(core.br));
    for (int i = 0; i < core.bm; ++i) {
        const Eigen::VectorXd f = core.boundSpaces[std::size_t(i)].project(profile.vectors.col(i));
        point.insert(point.end(), f.data(), f.data() + f.size());
    }
    return point;
}

MotionIndex::BoundQuery MotionIndex::boundQuery(const PsiProfile &query) const
{
    const Core &core = *m_core;
    BoundQuery q;
    const Eigen::Index used = std::min<Eigen::Index>(core.k, query.weights.size());
    q.weightSum = query.weights.head(used).sum();
    q.point = boundPointOf(query);
    appendNorms(q.point, core.br, q.norms);
    for (int i = 0; i < core.bm; ++i)
        q.weights.push_back(i < query.weights.size() ? query.weights(i) : 0.0);
    return q;
}

const float *MotionIndex::boundPoint(Slot slot) const
{
    const std::size_t dims = std::size_t(m_core->bm) * std::size_t(m_core->br);
    return slot < m_core->size() ? m_core->boundPoints.data() + std::size_t(slot) * dims
                                 : m_extra->boundPoints.data() + std::size_t(slot - m_core->size()) * dims;
}

// Ψ(q,x) ≤ ½[A + B − Σᵢ<bm (aᵢ + bᵢ)·min(1, dᵢ²/2)], dᵢ the distance of the i-th
// projections under the nearer sign (docs/exact-search.md, (3)).
double MotionIndex::takeBound(const BoundQuery &q, Slot slot, double *distance) const
{
    const float *p = boundPoint(slot);
    double dots[8]; // boundVectors ≤ 8 (checked by IndexParams)
    for (int i = 0; i < m_core->bm; ++i) {
        const std::size_t offset = std::size_t(i) * std::size_t(m_core->br);
        dots[i] = Eigen::Map<const Eigen::VectorXd>(q.point.data() + offset, m_core->br)
                      .dot(Eigen::Map<const Eigen::VectorXf>(p + offset, m_core->br).cast<double>());
    }
    return boundFromDots(q, slot, dots, distance);
}

// The bound (3) from the dot products gᵢ·fᵢ of the bounded vectors.
double MotionIndex::boundFromDots(const BoundQuery &q, Slot slot, const double *dots, double *distance) const
{
    const Core &core = *m_core;
    const bool inCore = slot < core.size();
    const std::size_t local = inCore ? slot : slot - core.size();
    const double *weights = storedWeights(slot);
    const double takeSum = inCore ? core.weightSum[local] : m_extra->weightSum[local];
    double loss = 0.0, squared = 0.0;
    for (int i = 0; i < core.bm; ++i) {
        const double norm = inCore ? core.boundNorms(Eigen::Index(local), i)
                                   : m_extra->boundNorms[local * std::size_t(core.bm) + std::size_t(i)];
        const double nearer = nearerSquaredDistance(q.norms[std::size_t(i)], norm, dots[i], core.projectionSlack);
        squared += nearer;
        loss += (q.weights[std::size_t(i)] + weights[i]) * std::min(1.0, 0.5 * nearer);
    }
    if (distance)
        *distance = std::sqrt(squared);
    return 0.5 * (q.weightSum + takeSum - loss);
}

const float *MotionIndex::storedVectors(Slot slot) const
{
    const Core &core = *m_core;
    const std::size_t stride = std::size_t(core.attributes) * std::size_t(core.k);
    return slot < core.size() ? core.psiVectors.data() + std::size_t(slot) * stride
                              : m_extra->psiVectors.data() + std::size_t(slot - core.size()) * stride;
}

const double *MotionIndex::storedWeights(Slot slot) const
{
    const Core &core = *m_core;
    const std::size_t k = std::size_t(core.k);
    return slot < core.size() ? core.psiWeights.data() + std::size_t(slot) * k
                              : m_extra->psiWeights.data() + std::size_t(slot - core.size()) * k;
}

std::shared_ptr<const Eigen::MatrixXf> framesForIndex(const Eigen::MatrixXd &frames)
{
    return std::make_shared<const Eigen::MatrixXf>(frames.cast<float>());
}

const Eigen::MatrixXf *MotionIndex::framesOf(Slot slot) const
{
    const Core &core = *m_core;
    if (slot < core.size())
        return slot < core.frames.size() ? core.frames[slot].get() : nullptr;
    const std::size_t tail = slot - core.size();
    return tail < m_extra->frames.size() ? m_extra->frames[tail].get() : nullptr;
}

PsiProfile MotionIndex::storedProfile(Slot slot) const
{
    const Core &core = *m_core;
    PsiProfile profile;
    profile.vectors = Eigen::Map<const Eigen::MatrixXf>(storedVectors(slot), core.attributes, core.k).cast<double>();
    profile.weights = Eigen::Map<const Eigen::VectorXd>(storedWeights(slot), core.k);
    return profile;
}

double MotionIndex::psiBound(const PsiProfile &query, Slot slot) const
{
    return takeBound(boundQuery(query), slot);
}

// ---- search -----------------------------------------------------------------

bool MotionIndex::visible(Slot slot, const QueryOptions &options) const
{
    if (!isAlive(slot))
        return false;
    if (options.excludeGroup >= 0 && groupOf(slot) == options.excludeGroup)
        return false;
    if (!options.excludeLabels.empty()
        && std::find(options.excludeLabels.begin(), options.excludeLabels.end(), labelIdOf(slot))
               != options.excludeLabels.end())
        return false;
    if (options.excludeId && idOf(slot) == *options.excludeId)
        return false;
    return true;
}

std::vector<MotionIndex::Slot> MotionIndex::slotsOfLabel(int labelId) const
{
    std::vector<Slot> slots;
    if (!m_core || labelId < 0)
        return slots;
    if (std::size_t(labelId) < m_core->slotsByLabel.size())
        for (Slot s : m_core->slotsByLabel[std::size_t(labelId)])
            if (labelIdOf(s) == labelId)
                slots.push_back(s);
    for (const auto &[slot, label] : m_extra->relabelled)
        if (label == labelId && m_core->labelIds[slot] != labelId)
            slots.push_back(slot);
    for (std::size_t i = 0; i < m_extra->ids.size(); ++i)
        if (m_extra->labelIds[i] == labelId)
            slots.push_back(Slot(m_core->size() + i));
    return slots;
}

std::vector<Match> MotionIndex::rankSlots(const PsiProfile &query, const std::vector<Slot> &slots,
                                          const QueryOptions &options, SearchStats &stats) const
{
    TopK best(std::size_t(std::max(options.topK, 0)));
    for (Slot slot : slots) {
        if (!visible(slot, options))
            continue;
        ++stats.psiEvaluated;
        best.offer(psi(query, slot), idOf(slot), slot);
    }
    std::vector<Match> matches;
    for (const auto &e : best.takeSorted())
        matches.push_back(Match{e.id, labelOf(e.slot), e.psi, {}});
    stats.kthBest = matches.empty() ? 0.0 : matches.back().psi;
    return matches;
}

// A first bound of every take: for the built takes the bound (3) with the
// first vector alone (one matrix-vector product gives the dot products g₁·f₁,
// the rest is element-wise), which is at least (3) with all bounded vectors;
// the few overlay takes get the whole bound (3) one by one.
Eigen::ArrayXd MotionIndex::firstBounds(const BoundQuery &q) const
{
    const Core &core = *m_core;
    const Eigen::Index built = Eigen::Index(core.size());
    const Eigen::Map<const Eigen::MatrixXf> points(core.boundPoints.data(), Eigen::Index(core.bm) * core.br, built);
    Eigen::ArrayXd bounds(static_cast<Eigen::Index>(slotCount()));
    auto head = bounds.head(built);
    head = Eigen::Map<const Eigen::ArrayXd>(core.weightSum.data(), built) + q.weightSum;
    // The dot products in single precision, as the points are stored: the
    // pass reads half the bytes (projectionSlack covers the rounding).
    Eigen::VectorXf dots(built);
    const Eigen::VectorXf g = Eigen::Map<const Eigen::VectorXd>(q.point.data(), core.br).cast<float>();
    dots.noalias() = points.topRows(core.br).transpose() * g;
    // d₁² under the nearer sign, less the slack, then (a₁ + b₁)·min(1, d₁²/2).
    head -= (q.weights[0] + core.boundWeights.col(0).array())
            * (0.5
               * (q.norms[0] + core.boundNorms.col(0).array() - 2.0 * dots.cast<double>().array().abs()
                  - core.projectionSlack)
                     .max(0.0))
                  .min(1.0);
    head *= 0.5;
    for (Eigen::Index slot = built; slot < bounds.size(); ++slot)
        bounds(slot) = takeBound(q, Slot(slot));
    return bounds;
}

// The bound (3) of a built take with every bounded vector, from its first
// bound: each further vector only lowers it, so it stops once it is below
// `enough` (the search's τ: the take is out). Overlay takes have it already.
double MotionIndex::refinedBound(const BoundQuery &q, Slot slot, double first, double enough) const
{
    const Core &core = *m_core;
    if (slot >= core.size() || core.bm < 2)
        return first;
    const float *p = boundPoint(slot);
    double loss = 0.0;
    for (int i = 1; i < core.bm; ++i) {
        const float *f = p + std::size_t(i) * std::size_t(core.br);
        const double *g = q.point.data() + std::size_t(i) * std::size_t(core.br);
        double dot = 0.0;
        for (int j = 0; j < core.br; ++j)
            dot += g[j] * f[j];
        const double nearer = nearerSquaredDistance(q.norms[std::size_t(i)], core.boundNorms(Eigen::Index(slot), i),
                                                    dot, core.projectionSlack);
        loss += (q.weights[std::size_t(i)] + core.boundWeights(Eigen::Index(slot), i)) * std::min(1.0, 0.5 * nearer);
        if (first - 0.5 * loss < enough)
            break;
    }
    return first - 0.5 * loss;
}

namespace {

// The takes in decreasing order of their first bound, coarsely: a counting
// sort into equal bins between the lowest and the highest bound (two tight
// passes; a full sort or a heap of a large library cost more than the rest of
// the search). A take in a lower bin has a lower bound than every take in a
// higher one; `highest` is each bin's highest bound.
struct BoundBins
{
    std::vector<std::uint32_t> start; // bins + 1 offsets into slots, lowest bin first
    std::vector<double> highest;
    std::vector<MotionIndex::Slot> slots;

    explicit BoundBins(const Eigen::ArrayXd &bounds)
    {
        constexpr int bins = 512;
        const Eigen::Index n = bounds.size();
        const double lo = n ? bounds.minCoeff() : 0.0, hi = n ? bounds.maxCoeff() : 0.0;
        const double scale = hi > lo ? bins / (hi - lo) : 0.0; // all equal (or not finite): one bin
        auto binOf = [&](double b) {
            const double x = (b - lo) * scale; // a NaN counts in the lowest bin
            return x > 0 ? std::size_t(std::min(x, bins - 1.0)) : 0;
        };
        start.assign(bins + 1, 0);
        highest.assign(bins, -std::numeric_limits<double>::infinity());
        for (const double b : bounds) {
            const std::size_t bin = binOf(b);
            ++start[bin + 1];
            highest[bin] = std::max(highest[bin], b);
        }
        for (int bin = 0; bin < bins; ++bin)
            start[std::size_t(bin) + 1] += start[std::size_t(bin)];
        std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
        slots.resize(std::size_t(n));
        for (Eigen::Index slot = 0; slot < n; ++slot)
            slots[next[binOf(bounds(slot))]++] = MotionIndex::Slot(slot);
    }
    int count() const { return int(highest.size()); }
};

} // namespace

// Ψ into `best` (a TopK or a BestTwoLabels) until no take left can change what
// it keeps: every take not scored has a bound below its threshold τ
// (docs/exact-search.md, sections 3 and 4).
template<class Collector>
void MotionIndex::boundOrderedWalk(const PsiProfile &query, const QueryOptions &options, SearchStats &stats,
                                   Collector &best) const
{
    // The first bound of every take, then bin by bin from the highest: a take's
    // bound is refined with its other bounded vectors unless its first bound
    // already rules it out, and the takes that survive are Ψ-scored in
    // decreasing order of refined bound. Once a bin's highest first bound is
    // below τ, so is every take left.
    const BoundQuery q = boundQuery(query);
    const Eigen::ArrayXd bounds = firstBounds(q);
    const BoundBins bins(bounds);
    stats.considered = m_alive;
    stats.refined = 0;
    stats.stoppedByBound = false;
    // τ less the rounding slack (−∞ while the collector has room); below it now
    // is below it for good: τ only grows.
    auto floor = [&] {
        return best.full() ? best.threshold() - kBoundSlack : -std::numeric_limits<double>::infinity();
    };
    auto belowThreshold = [&](double bound) { return bound < floor(); };
    auto noteBounded = [&](double bound) {
        stats.stopBound = stats.stoppedByBound ? std::max(stats.stopBound, bound) : bound;
        stats.stoppedByBound = true;
    };
    // Highest bound first (ties: the smaller slot, so the order is reproducible).
    auto higher = [](const std::pair<double, Slot> &a, const std::pair<double, Slot> &b) {
        return a.first > b.first || (a.first == b.first && a.second < b.second);
    };
    std::vector<std::pair<double, Slot>> candidates;
    for (int bin = bins.count() - 1; bin >= 0; --bin) {
        const std::uint32_t first = bins.start[std::size_t(bin)], last = bins.start[std::size_t(bin) + 1];
        if (first == last)
            continue;
        if (belowThreshold(bins.highest[std::size_t(bin)])) {
            noteBounded(bins.highest[std::size_t(bin)]);
            break;
        }
        candidates.clear();
        for (std::uint32_t i = first; i < last; ++i) {
            const Slot slot = bins.slots[i];
            if (belowThreshold(bounds(slot))) {
                noteBounded(bounds(slot));
                continue;
            }
            if (!visible(slot, options) || best.skips(bounds(slot), labelIdOf(slot)))
                continue;
            ++stats.refined;
            const double bound = refinedBound(q, slot, bounds(slot), floor());
            if (belowThreshold(bound))
                noteBounded(bound);
            else
                candidates.emplace_back(bound, slot);
        }
        std::sort(candidates.begin(), candidates.end(), higher);
        for (const auto &[bound, slot] : candidates) {
            if (belowThreshold(bound)) {
                noteBounded(bound);
                continue;
            }
            const int label = labelIdOf(slot);
            if (best.skips(bound, label))
                continue;
            ++stats.psiEvaluated;
            best.offer(psi(query, slot), idOf(slot), slot, label);
        }
    }
    stats.bounded = stats.considered - stats.psiEvaluated;
}

std::vector<Match> MotionIndex::exactSearch(const PsiProfile &query, const QueryOptions &options,
                                            SearchStats &stats) const
{
    if (options.topK <= 0)
        return {};
    TopK best(std::size_t(options.topK));
    boundOrderedWalk(query, options, stats, best);
    std::vector<Match> matches;
    for (const auto &e : best.takeSorted())
        matches.push_back(Match{e.id, labelOf(e.slot), e.psi, {}});
    stats.kthBest = matches.empty() ? 0.0 : matches.back().psi;
    return matches;
}

VerdictEvidence MotionIndex::bestTwoLabels(const PsiProfile &query, const QueryOptions &options) const
{
    BestLabels best(2);
    SearchStats ignored;
    boundOrderedWalk(query, options, ignored, best);
    return best.evidence(*this);
}

std::vector<MotionIndex::Slot> MotionIndex::candidateSlots(const Eigen::VectorXd &feature) const
{
    if (!m_core || m_core->space.isEmpty())
        return {};
    std::vector<Slot> slots;
    for (Slot slot : m_core->tree.search(feature))
        if (!m_extra->removed[slot])
            slots.push_back(slot);
    // Overlay takes are candidates exactly when the tree would have kept them:
    // every level's query entry lies in their insertion range.
    for (std::size_t i = 0; i < m_extra->ids.size(); ++i) {
        if (!m_extra->alive[i])
            continue;
        const double *f = m_extra->features.data() + i * std::size_t(m_core->r);
        bool kept = true;
        for (std::size_t level = 0; level < m_core->partitions.size() && kept; ++level) {
            const auto [first, last] = m_core->partitions[level].insertionRange(f[level]);
            const int entry = m_core->partitions[level].entryCovering(feature(Eigen::Index(level)));
            kept = entry >= first && entry <= last;
        }
        if (kept)
            slots.push_back(Slot(m_core->size() + i));
    }
    return slots;
}

std::size_t MotionIndex::treeSearch(const Eigen::VectorXd &feature) const
{
    return !m_core || m_core->space.isEmpty() ? 0 : m_core->tree.candidateCount(feature);
}

QueryResult MotionIndex::query(const TakeMoments &take, const QueryOptions &options) const
{
    return query(describe(take), options);
}

QueryResult MotionIndex::query(const PsiProfile &profile, const QueryOptions &options) const
{
    QueryResult result;
    const SearchMode mode = options.mode.value_or(params().search);
    result.search.mode = mode;
    if (!m_core || m_core->space.isEmpty() || m_alive == 0) {
        result.verdict.reason = "the library is empty";
        return result;
    }
    if (profile.vectors.rows() != m_core->attributes)
        throw std::invalid_argument("the motion has " + std::to_string(profile.vectors.rows())
                                    + " channels; the library's takes have " + std::to_string(m_core->attributes));
    result.feature = featureOf(profile);
    result.search.libraryTakes = m_alive;
    switch (mode) {
    case SearchMode::Exact: result.matches = exactSearch(profile, options, result.search); break;
    case SearchMode::Tree: {
        const std::vector<Slot> slots = candidateSlots(result.feature);
        result.matches = rankSlots(profile, slots, options, result.search);
        break;
    }
    case SearchMode::Scan: {
        std::vector<Slot> all(slotCount());
        for (Slot s = 0; s < Slot(all.size()); ++s)
            all[s] = s;
        result.matches = rankSlots(profile, all, options, result.search);
        break;
    }
    }
    result.candidateCount = result.search.psiEvaluated;
    if (options.withTrace)
        result.trace = trace(result.feature);
    if (options.withVerdict)
        result.verdict = calibration().judge(evidence(profile, options), options.targetLabel.value_or(std::string()));
    return result;
}

bool MotionIndex::verdictReadsDtw() const
{
    return params().verdict.score == VerdictParams::Score::RatioDtw && params().secondOpinionReadsFrames();
}

std::size_t MotionIndex::dtwRatioMatches(const QueryOptions &options) const
{
    return verdictReadsDtw() && options.withVerdict && options.dtwInVerdict ? std::size_t(kVerdictDtwMatches) : 0;
}

std::size_t MotionIndex::secondOpinionMatches(const QueryOptions &options) const
{
    return std::max(std::size_t(std::max(options.dtwRerank.value_or(params().dtwRerank), 0)), dtwRatioMatches(options));
}

QueryResult MotionIndex::query(const Eigen::MatrixXd &frames, const QueryOptions &options, PsiProfile *profileOut) const
{
    const PsiProfile profile = describe(TakeMoments::of(frames));
    QueryOptions wider = options;
    wider.topK = std::max(options.topK, int(secondOpinionMatches(options)));
    wider.withVerdict = false; // judged once, after the second opinion
    QueryResult result = query(profile, wider);
    wider.withVerdict = options.withVerdict;
    reorderByDtw(result, profile, frames, wider);
    if (result.matches.size() > std::size_t(std::max(options.topK, 0)))
        result.matches.resize(std::size_t(std::max(options.topK, 0)));
    if (profileOut)
        *profileOut = profile;
    return result;
}

std::vector<std::pair<std::string, double>> MotionIndex::secondOpinion(std::vector<Match> &matches,
                                                                       const Eigen::MatrixXd &frames,
                                                                       std::size_t reorder, std::size_t measure) const
{
    // The matches measured are a prefix of the list: up to the first without
    // frames. DTW's ratio needs all `measure` of them, each short enough.
    const std::size_t wanted = std::min(measure, matches.size());
    bool forRatio = frames.rows() <= kVerdictDtwMaxFrames;
    const std::size_t limit = frames.cols() == attributes()
                                  ? std::min(matches.size(), std::max(reorder, forRatio ? wanted : 0))
                                  : 0;
    std::vector<const Eigen::MatrixXf *> takes;
    for (std::size_t i = 0; i < limit; ++i) {
        const auto slot = slotOf(matches[i].id);
        const Eigen::MatrixXf *take = slot ? framesOf(*slot) : nullptr;
        forRatio = forRatio && take && take->rows() <= kVerdictDtwMaxFrames;
        if (!take || (i >= reorder && !forRatio))
            break;
        takes.push_back(take);
    }
    if (takes.empty())
        return {};
    const InputNormalisation &input = normalisation();
    const DtwInput &dtwInput = m_core->dtwInput;
    const Eigen::MatrixXd query = dtwInput.apply(input.apply(frames));
    std::vector<std::pair<std::string, double>> measured;
    for (std::size_t i = 0; i < takes.size(); ++i)
        measured.emplace_back(
            matches[i].label,
            dtwDistance(query, dtwInput.apply(input.apply(takes[i]->cast<double>())), params().dtwBand));
    if (reorder >= 2 && takes.size() >= reorder) {
        for (std::size_t i = 0; i < reorder; ++i)
            matches[i].dtw = measured[i].second;
        std::stable_sort(matches.begin(), matches.begin() + std::ptrdiff_t(reorder),
                         [](const Match &a, const Match &b) { return *a.dtw < *b.dtw; });
    }
    if (!forRatio || takes.size() < wanted)
        measured.clear();
    return measured;
}

void MotionIndex::reorderByDtw(QueryResult &result, const PsiProfile &profile, const Eigen::MatrixXd &frames,
                               const QueryOptions &options) const
{
    const int wanted = options.dtwRerank.value_or(params().dtwRerank);
    const std::size_t reorder = std::min(result.matches.size(), std::size_t(std::max(wanted, 0)));
    const std::string psiTop = result.matches.empty() ? std::string() : result.matches.front().label;
    const std::size_t ratioMatches = dtwRatioMatches(options);
    const auto measured = secondOpinion(result.matches, frames, reorder, ratioMatches);
    if (reorder >= 2 && result.matches.front().dtw) {
        result.psiTopLabel = psiTop;
        result.dtwReordered = reorder;
    }
    if (!options.withVerdict || m_alive == 0)
        return; // an empty library's reason is query()'s
    // A targeted question's verdict is about its target, whatever comes first;
    // otherwise about the first label, as a targeted question would get it when
    // that is not Ψ's.
    QueryOptions asked = options;
    if (!options.targetLabel && !result.matches.empty() && result.matches.front().label != psiTop)
        asked.targetLabel = result.matches.front().label;
    VerdictEvidence e = evidence(profile, asked);
    if (ratioMatches > 0 && !measured.empty()) {
        e.dtwMeasured = true;
        e.dtwRatio = dtwRatioOf(measured, e.label);
    }
    result.verdict = calibration().judge(e, options.targetLabel.value_or(std::string()));
}

VerdictEvidence MotionIndex::evidence(const PsiProfile &profile, const QueryOptions &options) const
{
    if (!m_core || m_core->space.isEmpty() || m_alive == 0 || profile.vectors.rows() != m_core->attributes)
        return {};
    // The verdict always looks at the exact answer, whatever mode ranked the list.
    QueryOptions probe = options;
    probe.topK = 1;
    probe.mode = SearchMode::Exact;
    probe.withTrace = false;
    probe.withVerdict = false;
    probe.targetLabel.reset();
    SearchStats ignored;
    VerdictEvidence evidence;
    if (options.targetLabel) {
        const std::string &target = *options.targetLabel;
        const int targetId = labelId(target);
        if (targetId >= 0) {
            // The best of the target's own takes: a label has few, so they are scanned.
            double bestTarget = -1.0;
            for (Slot s : slotsOfLabel(targetId))
                if (visible(s, probe))
                    bestTarget = std::max(bestTarget, psi(profile, s));
            if (bestTarget >= 0.0) {
                evidence.found = true;
                evidence.label = target;
                evidence.psi = bestTarget;
                QueryOptions others = probe;
                others.excludeLabels.push_back(targetId);
                const auto other = exactSearch(profile, others, ignored);
                evidence.otherPsi = other.empty() ? 0.0 : other.front().psi;
            }
        }
    } else {
        evidence = bestTwoLabels(profile, probe);
    }
    return evidence;
}

void MotionIndex::calibrate(unsigned threads)
{
    Core &core = const_cast<Core &>(*m_core);
    const auto start = std::chrono::steady_clock::now();
    const std::size_t count = core.size();
    // A reproducible sample when the library is large: every take up to the cap.
    std::vector<Slot> queries(count);
    for (Slot s = 0; s < Slot(count); ++s)
        queries[s] = s;
    const auto cap = std::size_t(std::max(1, core.params.verdict.maxCalibrationQueries));
    if (count > cap) {
        std::mt19937_64 random(20261215);
        std::shuffle(queries.begin(), queries.end(), random);
        queries.resize(cap);
        std::sort(queries.begin(), queries.end());
    }
    // Every sample asks two questions of the rest of the library: its best two
    // labels, and the best two once its own label is left out too (what the
    // library says of an unknown motion). The best three labels answer both,
    // whether or not the take's own label is among them.
    //
    // A sample's best labels are rarely far above the rest, so the exact
    // search's bound prunes little for them (at 100,000 synthetic takes a walk
    // cost six full scans). Instead every sample is scored against every take,
    // a batch of samples at a time, as one matrix product per singular vector:
    // compute-bound where a scan per sample is memory-bound. That Ψ is in
    // single precision, so it is used as a bound (with the slack below), and
    // only takes it does not rule out are scored with psi(): the calibration
    // is what searches would find.
    std::vector<QueryOptions> options(queries.size());
    for (std::size_t i = 0; i < queries.size(); ++i) {
        const Slot q = queries[i];
        options[i].excludeId = core.ids[q];
        // The take's group is left out with it, unless that leaves its label
        // without any reference: then only the take itself (a label recorded in
        // one session is still calibrated, if more optimistically).
        const int group = core.groupIds[q];
        const auto &sameLabel = core.slotsByLabel[std::size_t(core.labelIds[q])];
        if (group >= 0
            && std::any_of(sameLabel.begin(), sameLabel.end(), [&](Slot s) { return core.groupIds[s] != group; }))
            options[i].excludeGroup = group;
    }
    std::vector<VerdictSample> samples(queries.size());
    constexpr std::size_t kBatch = 64;    // samples per product: enough columns to be compute-bound
    constexpr Eigen::Index kBlock = 2048; // takes per product: its result stays in cache
    const std::size_t batches = (queries.size() + kBatch - 1) / kBatch;
    // Each batch writes its own samples, so the order, and the fit, is the
    // same on any number of threads (tests/core_search checks 1 against 2).
    parallelFor(
        batches,
        [&](std::size_t batch) {
            const std::size_t first = batch * kBatch;
            const auto width = Eigen::Index(std::min(kBatch, queries.size() - first));
            const Eigen::Index n = core.attributes;
            const std::size_t stride = std::size_t(n) * std::size_t(core.k);
            // All in single precision (twice the numbers per instruction),
            // from the stored single vectors psi() reads too: summing n
            // products moves a dot product by at most n·2⁻²⁴; Ψ's weights sum
            // to at most 2, and rounding them and summing the k weighted terms
            // adds at most (k + 1)·2⁻²⁴. So this Ψ is within (n + k + 1)·2⁻²⁴
            // of psi()'s; the slack of its bound, 2(n + k + 3)·2⁻²⁴, is more
            // than twice that.
            const double slack = 2.0 * double(n + core.k + 3) * std::ldexp(1.0, -24);
            std::vector<Eigen::MatrixXf> vectors(std::size_t(core.k), Eigen::MatrixXf(n, width));
            Eigen::MatrixXf weights(core.k, width);
            std::vector<PsiProfile> profiles{std::size_t(width)};
            for (Eigen::Index b = 0; b < width; ++b) {
                const std::size_t q = queries[first + std::size_t(b)];
                PsiProfile &profile = profiles[std::size_t(b)];
                profile = storedProfile(Slot(q));
                for (int i = 0; i < core.k; ++i)
                    vectors[std::size_t(i)].col(b) = profile.vectors.col(i).cast<float>();
                weights.col(b) = profile.weights.cast<float>();
            }
            std::vector<BestLabels> best(std::size_t(width), BestLabels(3));
            Eigen::MatrixXf dots, twicePsi;
            Eigen::VectorXf takeWeights;
            const auto library = Eigen::Index(count);
            for (Eigen::Index start = 0; start < library; start += kBlock) {
                const Eigen::Index rows = std::min(kBlock, library - start);
                twicePsi.setZero(rows, width);
                for (int i = 0; i < core.k; ++i) {
                    // Column t: take start + t's i-th singular vector.
                    const Eigen::Map<const Eigen::MatrixXf, 0, Eigen::OuterStride<>> takes(
                        core.psiVectors.data() + std::size_t(start) * stride + std::size_t(i) * std::size_t(n), n, rows,
                        Eigen::OuterStride<>(Eigen::Index(stride)));
                    takeWeights = Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<>>(
                                      core.psiWeights.data() + std::size_t(start) * std::size_t(core.k)
                                          + std::size_t(i),
                                      rows, Eigen::InnerStride<>(core.k))
                                      .cast<float>();
                    dots.noalias() = takes.transpose() * vectors[std::size_t(i)];
                    for (Eigen::Index b = 0; b < width; ++b)
                        twicePsi.col(b).array() += (takeWeights.array() + weights(i, b)) * dots.col(b).array().abs();
                }
                for (Eigen::Index b = 0; b < width; ++b) {
                    BestLabels &labels = best[std::size_t(b)];
                    const QueryOptions &visibility = options[first + std::size_t(b)];
                    for (Eigen::Index t = 0; t < rows; ++t) {
                        const double bound = 0.5 * double(twicePsi(t, b)) + slack;
                        if (labels.full() && bound < labels.threshold() - kBoundSlack)
                            continue;
                        const auto slot = Slot(start + t);
                        if (!visible(slot, visibility))
                            continue;
                        const int label = core.labelIds[slot];
                        if (!labels.skips(bound, label))
                            labels.offer(psi(profiles[std::size_t(b)], slot), core.ids[slot], slot, label);
                    }
                }
            }
            for (Eigen::Index b = 0; b < width; ++b) {
                const Slot q = queries[first + std::size_t(b)];
                VerdictSample &sample = samples[first + std::size_t(b)];
                sample.trueLabel = core.labels[std::size_t(core.labelIds[q])];
                sample.evidence = best[std::size_t(b)].evidence(*this);
                sample.unknown = best[std::size_t(b)].evidence(*this, core.labelIds[q]);
            }
        },
        threads, 1);
    if (verdictReadsDtw())
        addSecondOpinion(samples, queries, options, threads);
    core.calibration = VerdictCalibration::fit(samples, core.params.verdict);
    core.calibrationMs = millisecondsSince(start);
}

void MotionIndex::addSecondOpinion(std::vector<VerdictSample> &samples, const std::vector<Slot> &queries,
                                   const std::vector<QueryOptions> &options, unsigned threads) const
{
    // Each sample asks what a query given as its frames asks (reorderByDtw):
    // Ψ's best matches, DTW over them, and the verdict's evidence for the label
    // DTW puts first. One exact search per question: unlike the Ψ-only
    // evidence above, the matches themselves are needed, not only the best labels.
    const auto reorder = std::size_t(std::max(params().dtwRerank, 0));
    const std::size_t measure = std::max(reorder, std::size_t(kVerdictDtwMatches));
    parallelFor(
        samples.size(),
        [&](std::size_t i) {
            const Slot q = queries[i];
            const Eigen::MatrixXf *own = framesOf(q);
            if (!own || own->rows() > kVerdictDtwMaxFrames)
                return; // judged on Ψ alone, as a query of its length is
            const Eigen::MatrixXd frames = own->cast<double>();
            const PsiProfile profile = storedProfile(q);
            const auto judgeAsAQuery = [&](VerdictEvidence &e, QueryOptions asked) {
                if (!e.found)
                    return;
                asked.topK = int(measure);
                SearchStats ignored;
                std::vector<Match> matches = exactSearch(profile, asked, ignored);
                const auto measured = secondOpinion(matches, frames, reorder, measure);
                if (measured.empty())
                    return;
                const std::string &first = matches.front().label;
                if (first != e.label) {
                    // DTW's label: its best take is among the matches, ahead of the one
                    // DTW picked, and Ψ's first is the best of the other labels.
                    double ownPsi = 0.0;
                    double otherPsi = 0.0;
                    for (const Match &m : matches) {
                        double &best = m.label == first ? ownPsi : otherPsi;
                        best = std::max(best, m.psi);
                    }
                    e.label = first;
                    e.psi = ownPsi;
                    e.otherPsi = otherPsi;
                }
                e.dtwMeasured = true;
                e.dtwRatio = dtwRatioOf(measured, e.label);
            };
            judgeAsAQuery(samples[i].evidence, options[i]);
            QueryOptions unknown = options[i];
            unknown.excludeLabels.push_back(m_core->labelIds[q]);
            judgeAsAQuery(samples[i].unknown, unknown);
        },
        threads, 1);
}

std::vector<TraceStep> MotionIndex::trace(const Eigen::VectorXd &feature) const
{
    if (!m_core || m_core->space.isEmpty())
        return {};
    return m_core->tree.trace(feature);
}

std::optional<PruneExplanation> MotionIndex::explain(std::int64_t id, const PsiProfile &query) const
{
    const auto slot = slotOf(id);
    if (!slot || !m_core || m_core->space.isEmpty())
        return std::nullopt;
    const Eigen::VectorXd queryFeature = featureOf(query);
    const Eigen::VectorXd takeFeature = featureOfSlot(*slot);
    PruneExplanation why;
    why.psiBound = takeBound(boundQuery(query), *slot, &why.featureDistance);
    why.psi = psi(query, *slot);
    // Pruned at the first level whose query entry lies outside the take's insertion range.
    const auto &partitions = m_core->partitions;
    int level = 0;
    for (; level < int(partitions.size()); ++level) {
        const auto [first, last] = partitions[std::size_t(level)].insertionRange(takeFeature(level));
        const int entry = partitions[std::size_t(level)].entryCovering(queryFeature(level));
        if (entry < first || entry > last)
            break;
    }
    if (level == int(partitions.size()))
        return why;
    const LevelPartition &p = partitions[std::size_t(level)];
    const double c = takeFeature(level);
    const auto [first, last] = p.insertionRange(c);
    why.level = level + 1;
    why.takeValue = c;
    why.takeLower = c - p.halfWidth;
    why.takeUpper = c + p.halfWidth;
    why.takeFirstEntry = first;
    why.takeLastEntry = last;
    why.queryValue = queryFeature(level);
    why.queryEntry = p.entryCovering(why.queryValue);
    why.queryLower = p.lowerBound(why.queryEntry);
    why.queryUpper = p.upperBound(why.queryEntry);
    return why;
}

IndexStats MotionIndex::stats() const
{
    IndexStats s;
    s.takes = m_alive;
    if (!m_core)
        return s;
    const Core &core = *m_core;
    std::size_t removed = 0;
    for (char r : m_extra->removed)
        removed += r ? 1 : 0;
    s.takesSinceBuild = removed + m_extra->ids.size() + m_extra->relabelled.size();
    s.levels = int(core.partitions.size());
    for (const auto &p : core.partitions)
        s.entriesPerLevel.push_back(p.entries);
    s.delta = core.delta;
    s.materialisedLevels = core.tree.materialisedLevels();
    s.treeMaterialised = s.levels > 0 && s.materialisedLevels == s.levels;
    s.treeNodes = core.tree.nodeCount();
    s.treeLeaves = core.tree.bucketCount();
    s.treeLeafSlots = core.tree.bucketSlotCount();
    s.treeBytes = core.tree.memoryBytes();
    s.exactIndexBytes = (core.boundPoints.capacity() + m_extra->boundPoints.capacity()) * sizeof(float)
                        + (std::size_t(core.boundNorms.size() + core.boundWeights.size())
                           + m_extra->boundNorms.capacity())
                              * sizeof(double);
    s.meanReplication = core.size() ? double(s.treeLeafSlots) / double(core.size()) : 0.0;
    s.signatureBytes = (core.psiVectors.capacity() + m_extra->psiVectors.capacity()) * sizeof(float)
                       + (core.psiWeights.capacity() + m_extra->psiWeights.capacity()) * sizeof(double);
    for (const auto *frames : {&core.frames, &m_extra->frames})
        for (const auto &f : *frames)
            s.framesBytes += f ? std::size_t(f->size()) * sizeof(float) : 0;
    s.maxReplication = core.maxReplication;
    s.featureSpaceMs = core.featureSpaceMs;
    s.insertMs = core.insertMs;
    s.exactIndexMs = core.exactMs;
    s.calibrationMs = core.calibrationMs;
    return s;
}

} // namespace motiondex
