// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "evaluation.h"

#include "keep_alive.h"

#include <algorithm>
#include <chrono>
#include <random>
#include <set>
#include <stdexcept>

namespace motiondex {

namespace {

using Clock = std::chrono::steady_clock;

double microsecondsSince(Clock::time_point start)
{
    return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

} // namespace

Evaluation::Evaluation(const std::vector<Take> &takes, std::vector<std::string> groups, std::vector<char> heldOut,
                       bool keepFrames)
{
    if (takes.empty())
        throw std::invalid_argument("the evaluation needs at least one take");
    const Eigen::Index channels = takes.front().attributeCount();
    const auto start = Clock::now();
    std::vector<std::string> labels;
    for (const Take &take : takes) {
        if (take.attributeCount() != channels)
            throw std::invalid_argument(take.source + " has " + std::to_string(take.attributeCount())
                                        + " channels; the evaluation's first take has " + std::to_string(channels));
        try {
            m_moments.push_back(TakeMoments::of(take.frames));
        } catch (const std::invalid_argument &) {
            m_moments.emplace_back(); // no signature under any normalisation: skipped
        }
        labels.push_back(take.label);
        if (keepFrames)
            m_frames.push_back(framesForIndex(take.frames));
    }
    m_momentsUs = microsecondsSince(start) / double(takes.size());
    setUp(std::move(labels), std::move(groups), std::move(heldOut));
    for (std::size_t i = 0; i < m_queries.size() && m_timedFrames.size() < 1000; ++i)
        m_timedFrames.push_back(takes[m_queries[i]].frames);
}

Evaluation::Evaluation(std::vector<TakeMoments> moments, std::vector<std::string> labels,
                       std::vector<std::string> groups, std::vector<char> heldOut)
    : m_moments(std::move(moments))
{
    if (m_moments.empty())
        throw std::invalid_argument("the evaluation needs at least one take");
    if (labels.size() != m_moments.size())
        throw std::invalid_argument("the evaluation needs one label per take");
    setUp(std::move(labels), std::move(groups), std::move(heldOut));
}

void Evaluation::setUp(std::vector<std::string> labels, std::vector<std::string> groups, std::vector<char> heldOut)
{
    const std::size_t count = m_moments.size();
    if (!groups.empty() && groups.size() != count)
        throw std::invalid_argument("the evaluation needs one group per take");
    if (!heldOut.empty() && heldOut.size() != count)
        throw std::invalid_argument("the evaluation needs one held-out flag per take");
    m_labels = std::move(labels);
    m_groups = groups.empty() ? std::vector<std::string>(count) : std::move(groups);
    m_queriesInLibrary = std::find(heldOut.begin(), heldOut.end(), char(1)) == heldOut.end();
    std::map<std::string, int> labelIds;
    std::map<std::string, int> groupIds;
    for (std::size_t t = 0; t < count; ++t) {
        m_labelIds.push_back(labelIds.try_emplace(m_labels[t], int(labelIds.size())).first->second);
        // An empty group is the take's own.
        m_groupIds.push_back(
            m_groups[t].empty() ? -1 - int(t) : groupIds.try_emplace(m_groups[t], int(groupIds.size())).first->second);
        const bool library = m_queriesInLibrary || !heldOut[t];
        m_inLibrary.push_back(library ? 1 : 0);
        if (m_queriesInLibrary || heldOut[t])
            m_queries.push_back(t);
    }
    if (std::find(m_inLibrary.begin(), m_inLibrary.end(), char(1)) == m_inLibrary.end())
        throw std::invalid_argument("every take is held out: the library is empty");
}

std::vector<std::string> Evaluation::excludedLabels(int count) const
{
    std::set<std::string> labels;
    for (std::size_t t = 0; t < m_labels.size(); ++t)
        if (m_inLibrary[t])
            labels.insert(m_labels[t]);
    std::vector<std::string> sorted(labels.begin(), labels.end());
    std::mt19937_64 random(61); // reproducible: the same labels for every run and mode
    std::shuffle(sorted.begin(), sorted.end(), random);
    sorted.resize(std::min<std::size_t>(sorted.size(), std::size_t(std::max(count, 0))));
    std::sort(sorted.begin(), sorted.end());
    return sorted;
}

const Evaluation::Prepared &Evaluation::prepare(Normalisation kind, int psiK, const std::vector<char> &inLibrary) const
{
    const std::lock_guard lock(m_cacheMutex);
    auto key = std::make_tuple(int(kind), psiK, inLibrary);
    if (const auto it = m_cache.find(key); it != m_cache.end())
        return it->second;
    Prepared prepared;
    InputNormalisation::Accumulator accumulator;
    for (std::size_t t = 0; t < m_moments.size(); ++t)
        if (inLibrary[t] && !m_moments[t].isEmpty())
            accumulator.add(m_moments[t]);
    prepared.normalisation = accumulator.finish(kind);
    prepared.profiles.resize(m_moments.size());
    prepared.usable.assign(m_moments.size(), 0);
    for (std::size_t t = 0; t < m_moments.size(); ++t) {
        if (m_moments[t].isEmpty())
            continue;
        try {
            prepared.profiles[t] = PsiProfile::fromSignature(prepared.normalisation.signature(m_moments[t]), psiK);
            prepared.usable[t] = 1;
        } catch (const std::invalid_argument &) {
            // A still take under centring, an all-zero one: no direction to compare.
        }
    }
    return m_cache.emplace(std::move(key), std::move(prepared)).first->second;
}

EvaluationRow Evaluation::run(const IndexParams &params, const EvaluationOptions &options) const
{
    std::vector<char> inLibrary = m_inLibrary;
    const std::vector<std::string> excluded = excludedLabels(options.excludeLabels);
    for (std::size_t t = 0; t < m_labels.size(); ++t)
        if (std::binary_search(excluded.begin(), excluded.end(), m_labels[t]))
            inLibrary[t] = 0;
    if (options.dtwRerank < 0 || options.dtwRerank > options.topK)
        throw std::invalid_argument("the DTW reordering takes 0 to top-k (" + std::to_string(options.topK)
                                    + ") matches, not " + std::to_string(options.dtwRerank));
    if (options.dtwRerank > 0 && m_frames.size() != m_moments.size())
        throw std::invalid_argument("the DTW reordering needs an evaluation that kept its takes' frames");
    const Prepared &prepared = prepare(params.normalisation, params.psiK, inLibrary);

    std::vector<IndexedTake> library;
    for (std::size_t t = 0; t < m_moments.size(); ++t)
        if (inLibrary[t] && prepared.usable[t])
            library.push_back({std::int64_t(t), m_labels[t], m_groups[t], prepared.profiles[t],
                               options.dtwRerank > 0 ? m_frames[t] : nullptr});
    if (library.empty())
        throw std::invalid_argument("no library take has a signature under this normalisation");
    const std::size_t libraryTakes = library.size();
    IndexParams built = params;
    built.dtwRerank = options.dtwRerank;
    built.dtwBand = options.dtwBand;
    built.dtwRateWeight = options.dtwRateWeight;
    const MotionIndex index = MotionIndex::build(std::move(library), built, prepared.normalisation);

    EvaluationRow row;
    row.levels = index.featureSpace().components();
    row.epsilon = params.epsilon;
    row.takes = libraryTakes;
    row.index = index.stats();
    row.insertUs = 1000.0 * row.index.insertMs / double(libraryTakes);
    row.search = options.search;
    row.normalisation = params.normalisation;
    row.topK = options.topK;
    row.calibrationAccuracy = index.calibration().leaveOneOutAccuracy();
    row.dtwRerank = options.dtwRerank;
    row.matchThreshold = index.calibration().pooledMatchThreshold();

    // Relevant = a library take of the same label from another group; the
    // query's own group (the query itself, its sibling windows) does not count.
    std::map<int, std::size_t> perLabel;
    std::map<std::pair<int, int>, std::size_t> perLabelAndGroup;
    std::map<int, std::size_t> perGroup;
    for (std::size_t t = 0; t < m_moments.size(); ++t) {
        if (!inLibrary[t] || !prepared.usable[t])
            continue;
        ++perLabel[m_labelIds[t]];
        ++perLabelAndGroup[{m_labelIds[t], m_groupIds[t]}];
        ++perGroup[m_groupIds[t]];
    }

    std::vector<std::size_t> queries;
    for (std::size_t q : m_queries) {
        if (prepared.usable[q])
            queries.push_back(q);
        else
            ++row.skipped;
    }
    if (options.maxQueries > 0 && queries.size() > options.maxQueries) {
        std::vector<std::size_t> sample;
        const double step = double(queries.size()) / double(options.maxQueries);
        for (std::size_t i = 0; i < options.maxQueries; ++i)
            sample.push_back(queries[std::size_t(double(i) * step)]);
        queries = std::move(sample);
    }
    row.queries = queries.size();
    if (queries.empty())
        return row;

    std::size_t queriesWithRelevant = 0;
    std::size_t queriesWithIrrelevant = 0;
    std::vector<Eigen::VectorXd> features;
    auto optionsFor = [&](std::size_t q, SearchMode mode) {
        QueryOptions o;
        o.topK = options.topK;
        o.mode = mode;
        o.withTrace = false;
        o.withVerdict = false;
        if (inLibrary[q]) {
            o.excludeId = std::int64_t(q);
            o.excludeGroup = index.groupId(m_groups[q]);
        }
        return o;
    };
    for (std::size_t q : queries) {
        const PsiProfile &profile = prepared.profiles[q];
        const Eigen::VectorXd feature = index.featureOf(profile);
        features.push_back(feature);

        // Section 6: the tree's candidates, counted as the paper does.
        std::size_t relevantKept = 0;
        std::size_t irrelevantKept = 0;
        std::int64_t bestIndexed = -1;
        double bestScore = -1.0;
        std::set<std::int64_t> kept;
        for (auto slot : index.candidateSlots(feature)) {
            const auto c = std::size_t(index.idOf(slot));
            kept.insert(std::int64_t(c));
            if (m_groupIds[c] == m_groupIds[q])
                continue;
            (m_labelIds[c] == m_labelIds[q] ? relevantKept : irrelevantKept)++;
            const double score = index.psi(profile, slot);
            if (score > bestScore) {
                bestScore = score;
                bestIndexed = std::int64_t(c);
            }
        }
        const std::size_t relevant = perLabel[m_labelIds[q]] - perLabelAndGroup[{m_labelIds[q], m_groupIds[q]}];
        const std::size_t irrelevant = libraryTakes - perGroup[m_groupIds[q]] - relevant;
        if (relevant > 0) {
            ++queriesWithRelevant;
            row.recall += double(relevantKept) / double(relevant);
            row.fullRecallShare += relevantKept == relevant ? 1.0 : 0.0;
        }
        if (irrelevant > 0) {
            ++queriesWithIrrelevant;
            row.pruningRate += double(irrelevant - irrelevantKept) / double(irrelevant);
        }
        row.meanCandidates += double(relevantKept + irrelevantKept);
        row.top1Indexed += bestIndexed >= 0 && m_labelIds[std::size_t(bestIndexed)] == m_labelIds[q] ? 1.0 : 0.0;

        if (options.sectionSixOnly)
            continue;
        // The shipped search against a full scan, and the verdict.
        QueryOptions modeOptions = optionsFor(q, options.search);
        modeOptions.withVerdict = true;
        // The second opinion and the verdict may read more matches than the top-k compared with the scan.
        const std::size_t topK = std::size_t(std::max(options.topK, 0));
        if (options.dtwRerank > 0)
            modeOptions.topK = std::max(options.topK, int(index.secondOpinionMatches(modeOptions)));
        QueryResult result = index.query(profile, modeOptions);
        const QueryResult scan = options.search == SearchMode::Scan && result.matches.size() == topK
                                     ? result
                                     : index.query(profile, optionsFor(q, SearchMode::Scan));
        const std::int64_t fullTop1 = scan.matches.empty() ? -1 : scan.matches.front().id;
        row.top1FullScan += fullTop1 >= 0 && m_labelIds[std::size_t(fullTop1)] == m_labelIds[q] ? 1.0 : 0.0;
        row.fullScanTop1Kept += fullTop1 >= 0 && kept.count(fullTop1) ? 1.0 : 0.0;
        bool equal = std::min(result.matches.size(), topK) == scan.matches.size();
        for (std::size_t i = 0; equal && i < scan.matches.size(); ++i)
            equal = result.matches[i].id == scan.matches[i].id;
        row.topkEqualFullScan += equal ? 1.0 : 0.0;
        row.psiEvaluatedFraction += double(result.search.psiEvaluated) / double(std::max<std::size_t>(1, libraryTakes));

        const bool enrolled = relevant > 0;
        const bool unknown = !enrolled && perLabel[m_labelIds[q]] == 0;
        // The second opinion (the application's answer), and Ψ's order alone; when
        // the verdict reads DTW, Ψ's order is judged with DTW's ratio too, since
        // its thresholds were calibrated with it.
        std::string reorderedLabel = result.matches.empty() ? std::string() : result.matches.front().label;
        Verdict reorderedVerdict = result.verdict;
        if (options.dtwRerank > 0 && (enrolled || unknown)) {
            const Eigen::MatrixXd frames = m_frames[q]->cast<double>();
            if (index.verdictReadsDtw()) {
                QueryResult psiOrder = result;
                QueryOptions o = modeOptions;
                o.dtwRerank = 0;
                index.reorderByDtw(psiOrder, profile, frames, o);
                result.verdict = psiOrder.verdict;
            }
            const auto start = Clock::now();
            QueryResult reordered = result;
            index.reorderByDtw(reordered, profile, frames, modeOptions);
            row.dtwRerankUs += microsecondsSince(start);
            reorderedLabel = reordered.matches.empty() ? std::string() : reordered.matches.front().label;
            reorderedVerdict = reordered.verdict;
        }
        const Verdict &verdict = result.verdict;
        if (enrolled) {
            ++row.enrolledQueries;
            row.top1LabelAccuracy += !result.matches.empty() && result.matches.front().label == m_labels[q] ? 1.0 : 0.0;
            if (verdict.kind == VerdictKind::Match)
                (verdict.label == m_labels[q] ? row.verdictAcceptedCorrect : row.verdictAcceptedWrong) += 1.0;
            else if (verdict.kind == VerdictKind::Uncertain)
                row.verdictUncertain += 1.0;
            row.top1DtwRerank += reorderedLabel == m_labels[q] ? 1.0 : 0.0;
            if (reorderedVerdict.kind == VerdictKind::Match)
                (reorderedVerdict.label == m_labels[q] ? row.dtwVerdictAcceptedCorrect
                                                       : row.dtwVerdictAcceptedWrong) += 1.0;
            else if (reorderedVerdict.kind == VerdictKind::Uncertain)
                row.dtwVerdictUncertain += 1.0;
        } else if (unknown) {
            ++row.unknownQueries;
            row.verdictFalseAccept += verdict.kind == VerdictKind::Match ? 1.0 : 0.0;
            row.dtwVerdictFalseAccept += reorderedVerdict.kind == VerdictKind::Match ? 1.0 : 0.0;
        }
    }
    const double n = double(queries.size());
    row.recall = queriesWithRelevant ? row.recall / double(queriesWithRelevant) : 1.0;
    row.fullRecallShare = queriesWithRelevant ? row.fullRecallShare / double(queriesWithRelevant) : 1.0;
    row.pruningRate = queriesWithIrrelevant ? row.pruningRate / double(queriesWithIrrelevant) : 0.0;
    row.meanCandidates /= n;
    row.top1Indexed /= n;
    row.top1FullScan /= n;
    row.fullScanTop1Kept /= n;
    row.topkEqualFullScan /= n;
    row.psiEvaluatedFraction /= n;
    const double enrolled = double(std::max<std::size_t>(1, row.enrolledQueries));
    row.top1LabelAccuracy /= enrolled;
    row.top1DtwRerank /= enrolled;
    row.dtwVerdictAcceptedCorrect /= enrolled;
    row.dtwVerdictAcceptedWrong /= enrolled;
    row.dtwVerdictUncertain /= enrolled;
    row.dtwVerdictFalseAccept /= double(std::max<std::size_t>(1, row.unknownQueries));
    row.dtwRerankUs /= std::max(1.0, double(row.enrolledQueries + row.unknownQueries));
    row.verdictAcceptedCorrect /= enrolled;
    row.verdictAcceptedWrong /= enrolled;
    row.verdictUncertain /= enrolled;
    row.verdictFalseAccept /= double(std::max<std::size_t>(1, row.unknownQueries));

    if (options.onLabelScores) {
        auto report = [&](std::size_t t, bool libraryTake) {
            QueryOptions o = optionsFor(t, SearchMode::Scan);
            if (libraryTake) {
                o.excludeId = std::int64_t(t);
                o.excludeGroup = index.groupId(m_groups[t]);
            }
            std::map<std::string, std::vector<double>> best;
            for (MotionIndex::Slot s = 0; s < MotionIndex::Slot(index.slotCount()); ++s) {
                if (!index.isAlive(s) || (o.excludeId && index.idOf(s) == *o.excludeId)
                    || (o.excludeGroup >= 0 && index.groupOf(s) == o.excludeGroup))
                    continue;
                best[index.labelOf(s)].push_back(index.psi(prepared.profiles[t], s));
            }
            EvaluationOptions::LabelScores scores;
            scores.libraryTake = libraryTake;
            scores.take = t;
            scores.label = m_labels[t];
            scores.enrolled = perLabel[m_labelIds[t]]
                              > (libraryTake ? perLabelAndGroup[{m_labelIds[t], m_groupIds[t]}] : 0);
            std::vector<std::pair<std::string, std::vector<double>>> ranked;
            for (auto &[label, values] : best) {
                std::sort(values.begin(), values.end(), std::greater<>());
                values.resize(std::min<std::size_t>(values.size(), 3));
                ranked.emplace_back(label, values);
            }
            std::sort(ranked.begin(), ranked.end(),
                      [](const auto &a, const auto &b) { return a.second[0] > b.second[0]; });
            ranked.resize(std::min<std::size_t>(ranked.size(), 8));
            for (const auto &[label, values] : ranked) {
                scores.best.emplace_back(label, values.front());
                scores.top3.push_back(values);
            }
            options.onLabelScores(scores);
        };
        for (std::size_t q : queries)
            report(q, false);
        if (!m_queriesInLibrary)
            for (std::size_t t = 0; t < m_moments.size(); ++t)
                if (inLibrary[t] && prepared.usable[t])
                    report(t, true);
    }

    if (options.sectionSixOnly)
        return row;
    // End to end from the frames: moments, signature, feature, search.
    auto timeQueries = [&](SearchMode mode) {
        std::size_t timed = 0;
        const auto start = Clock::now();
        for (std::size_t i = 0; i < m_timedFrames.size() && timed < options.timedQueries; ++i) {
            const std::size_t q = m_queries[i];
            if (!prepared.usable[q])
                continue;
            const QueryResult r = index.query(TakeMoments::of(m_timedFrames[i]), optionsFor(q, mode));
            keepAlive(r);
            ++timed;
        }
        return timed ? microsecondsSince(start) / double(timed) : 0.0;
    };
    row.queryUs = timeQueries(options.search);
    row.fullScanQueryUs = timeQueries(SearchMode::Scan);

    // The paper times one root-to-leaf descent. Repeat the whole query set until
    // the loop is long enough for the clock (≥ 20 ms) and report the mean.
    if (options.timeTreeSearch) {
        std::size_t sink = 0;
        std::size_t rounds = 0;
        const auto start = Clock::now();
        double elapsedUs = 0.0;
        do {
            for (const auto &f : features)
                sink += index.treeSearch(f);
            ++rounds;
            elapsedUs = microsecondsSince(start);
        } while (elapsedUs < 20000.0);
        keepAlive(sink);
        row.searchUs = elapsedUs / double(rounds * features.size());
    }
    return row;
}

} // namespace motiondex
