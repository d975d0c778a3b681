// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace motiondex {

namespace {

// The lowest score a "match" may have: above all but `rate` of the wrong answers.
double thresholdFor(const std::vector<double> &sortedWrong, double rate)
{
    if (sortedWrong.empty())
        return 0.0;
    const auto allowed = std::size_t(std::floor(std::clamp(rate, 0.0, 1.0) * double(sortedWrong.size())));
    if (allowed >= sortedWrong.size())
        return sortedWrong.front();
    // Accept only scores strictly above the highest wrong score that must be rejected.
    return std::nextafter(sortedWrong[sortedWrong.size() - allowed - 1], HUGE_VAL);
}

VerdictCalibration::Thresholds makeThresholds(std::string label, std::vector<double> wrong, const VerdictParams &params)
{
    std::sort(wrong.begin(), wrong.end());
    VerdictCalibration::Thresholds t;
    t.label = std::move(label);
    t.match = thresholdFor(wrong, params.falseAcceptRate);
    t.uncertain = std::min(t.match, thresholdFor(wrong, params.uncertainRate));
    t.wrongSamples = wrong.size();
    t.wrong = std::move(wrong);
    return t;
}

} // namespace

const char *verdictScoreName(VerdictParams::Score score)
{
    switch (score) {
    case VerdictParams::Score::Psi: return "psi";
    case VerdictParams::Score::Margin: return "margin";
    case VerdictParams::Score::Ratio: return "ratio";
    case VerdictParams::Score::RatioDtw: return "ratio-dtw";
    }
    return "ratio";
}

bool parseVerdictScore(const std::string &name, VerdictParams::Score &score)
{
    for (auto s : {VerdictParams::Score::Psi, VerdictParams::Score::Margin, VerdictParams::Score::Ratio,
                   VerdictParams::Score::RatioDtw}) {
        if (name == verdictScoreName(s)) {
            score = s;
            return true;
        }
    }
    return false;
}

const char *verdictKindName(VerdictKind kind)
{
    switch (kind) {
    case VerdictKind::NoMatch: return "no-match";
    case VerdictKind::Uncertain: return "uncertain";
    case VerdictKind::Match: return "match";
    }
    return "no-match";
}

double dtwRatioOf(const std::vector<std::pair<std::string, double>> &measured, const std::string &label)
{
    double own = HUGE_VAL;
    double other = HUGE_VAL;
    for (const auto &[l, distance] : measured) {
        double &nearest = l == label ? own : other;
        nearest = std::min(nearest, distance);
    }
    if (own == HUGE_VAL || other == HUGE_VAL)
        return HUGE_VAL;
    // A take DTW finds identical (distance 0) is capped as Ψ's ratio caps it.
    return other / std::max(own, 1e-6);
}

namespace {

// Distances 1 − Ψ; a perfect match (distance 0) is capped rather than infinite.
double psiRatio(const VerdictEvidence &evidence)
{
    const double own = std::max(1.0 - evidence.psi, 1e-6);
    const double other = std::max(1.0 - evidence.otherPsi, 0.0);
    return other / own;
}

} // namespace

double VerdictCalibration::score(const VerdictEvidence &evidence) const
{
    if (!evidence.found)
        return 0.0;
    switch (m_params.score) {
    case VerdictParams::Score::Psi: return evidence.psi;
    case VerdictParams::Score::Margin: return evidence.psi - evidence.otherPsi;
    case VerdictParams::Score::Ratio: return psiRatio(evidence);
    case VerdictParams::Score::RatioDtw:
        return evidence.dtwMeasured ? std::min(psiRatio(evidence), evidence.dtwRatio) : psiRatio(evidence);
    }
    return evidence.psi;
}

VerdictCalibration VerdictCalibration::fit(const std::vector<VerdictSample> &samples, const VerdictParams &params)
{
    VerdictCalibration calibration;
    calibration.m_params = params;
    std::vector<double> pooledWrong;
    std::map<std::string, std::vector<double>> wrongByLabel;
    std::size_t right = 0;
    std::size_t answered = 0;
    for (const VerdictSample &s : samples) {
        if (s.evidence.found) {
            ++answered;
            const double value = calibration.score(s.evidence);
            if (s.evidence.label == s.trueLabel) {
                ++right;
            } else {
                pooledWrong.push_back(value);
                wrongByLabel[s.evidence.label].push_back(value);
            }
        }
        if (s.unknown.found) {
            const double value = calibration.score(s.unknown);
            pooledWrong.push_back(value);
            wrongByLabel[s.unknown.label].push_back(value);
        }
    }
    calibration.m_samples = samples.size();
    calibration.m_accuracy = answered ? double(right) / double(answered) : 0.0;
    calibration.m_pooled = makeThresholds({}, std::move(pooledWrong), params);
    for (auto &[label, wrong] : wrongByLabel) {
        if (int(wrong.size()) < params.minLabelSamples)
            continue;
        Thresholds own = makeThresholds(label, std::move(wrong), params);
        // A label's own thresholds only ever make it stricter than the pooled ones: a
        // label that few wrong answers resemble must not become easier to accept.
        own.match = std::max(own.match, calibration.m_pooled.match);
        own.uncertain = std::max(own.uncertain, calibration.m_pooled.uncertain);
        calibration.m_perLabel.push_back(std::move(own));
    }
    if (params.score == VerdictParams::Score::RatioDtw) {
        VerdictParams ratio = params;
        ratio.score = VerdictParams::Score::Ratio;
        calibration.m_withoutDtw = std::make_shared<const VerdictCalibration>(fit(samples, ratio));
    }
    return calibration;
}

const VerdictCalibration::Thresholds &VerdictCalibration::thresholdsFor(const std::string &label) const
{
    const auto it = std::lower_bound(m_perLabel.begin(), m_perLabel.end(), label,
                                     [](const Thresholds &t, const std::string &l) { return t.label < l; });
    return it != m_perLabel.end() && it->label == label ? *it : m_pooled;
}

VerdictCalibration::Thresholds VerdictCalibration::thresholdsOf(std::string label,
                                                                std::vector<double> wrongScores) const
{
    return makeThresholds(std::move(label), std::move(wrongScores), m_params);
}

double VerdictCalibration::falseAcceptRate(const Thresholds &t, double score)
{
    if (t.wrong.empty())
        return 1.0;
    const auto atLeast = t.wrong.end() - std::lower_bound(t.wrong.begin(), t.wrong.end(), score);
    return double(atLeast) / double(t.wrong.size());
}

Verdict VerdictCalibration::judge(const VerdictEvidence &evidence, const std::string &target) const
{
    if (m_withoutDtw && !evidence.dtwMeasured)
        return m_withoutDtw->judge(evidence, target);
    const Thresholds &t = thresholdsFor(evidence.label);
    Verdict verdict = judgeWith(evidence, t, target);
    if (evidence.found && !isCalibrated()) {
        verdict.kind = VerdictKind::Uncertain;
        verdict.matchThreshold = 0.0;
        verdict.uncertainThreshold = 0.0;
        verdict.falseAcceptRate = 1.0;
        verdict.reason = "the library is too small to calibrate a verdict (it needs takes of at least two labels)";
    }
    verdict.labelThresholds = evidence.found && &t != &m_pooled;
    return verdict;
}

Verdict VerdictCalibration::judgeWith(const VerdictEvidence &evidence, const Thresholds &t,
                                      const std::string &target) const
{
    Verdict verdict;
    verdict.target = target;
    verdict.label = evidence.label;
    verdict.psi = evidence.psi;
    verdict.score = score(evidence);
    if (m_params.score == VerdictParams::Score::RatioDtw && evidence.dtwMeasured) {
        verdict.psiRatio = psiRatio(evidence);
        verdict.dtwRatio = evidence.dtwRatio;
    }
    if (!evidence.found) {
        verdict.reason = target.empty() ? "the library has no take to compare with"
                                        : "the library has no take labelled \"" + target + "\"";
        return verdict;
    }
    verdict.matchThreshold = t.match;
    verdict.uncertainThreshold = t.uncertain;
    verdict.falseAcceptRate = falseAcceptRate(t, verdict.score);
    if (verdict.score >= t.match) {
        verdict.kind = VerdictKind::Match;
        verdict.reason = "score above the match threshold";
    } else if (verdict.score >= t.uncertain) {
        verdict.kind = VerdictKind::Uncertain;
        verdict.reason = "score between the uncertain and the match thresholds";
    } else {
        verdict.kind = VerdictKind::NoMatch;
        verdict.reason = "score below the uncertain threshold";
    }
    if (std::isfinite(verdict.dtwRatio)) {
        char parts[96];
        std::snprintf(parts, sizeof parts, " (the lesser of Ψ's ratio %.2f and DTW's %.2f)", verdict.psiRatio,
                      verdict.dtwRatio);
        verdict.reason += parts;
    }
    return verdict;
}

} // namespace motiondex
