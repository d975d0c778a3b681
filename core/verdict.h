// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace motiondex {

// A verdict turns a ranking into an answer: "match" (with the label),
// "uncertain" or "no match". Its thresholds are calibrated on the library
// itself, leaving each take out (with its group: a session, a recording's
// windows) and asking what the rest says about it. Every calibration query
// gives one sample of the score the verdict would see for a *right* answer
// (its best label is its own) and, when it is wrong, one of a *wrong* answer;
// leaving the take's whole label out as well gives a sample of the score an
// unknown motion would get. The match threshold is the lowest score at which
// at most `falseAcceptRate` of the wrong samples would still be accepted.
struct VerdictParams
{
    // What is scored (docs/verdict.md compares them on held-out data).
    enum class Score {
        Psi,    // Ψ of the best match
        Margin, // Ψ of the best match minus Ψ of the best match of any other label
        Ratio,  // (1 − Ψ of the best other label) / (1 − Ψ of the best match): how many times closer
        // The lesser of the ratio and DTW's own: among Ψ's best kVerdictDtwMatches
        // matches, the DTW distance of the nearest take of another label over the
        // nearest of this one. Both must say the label is ahead. DTW's ratio
        // needs the takes' frames (IndexParams::dtwRerank > 1) and a query given
        // as frames; without them it is the ratio alone.
        RatioDtw
    };
    // RatioDtw was chosen on the Auslan tuning splits (docs/verdict.md): it
    // accepted more right answers than the ratio at every rate tried, on every
    // split, for no more wrong labels.
    Score score = Score::RatioDtw;
    // "match" at or above the score where this share of the calibration's wrong
    // answers remains; "uncertain" down to where `uncertainRate` remains. The
    // defaults were chosen on Auslan sessions 1–5 only (docs/verdict.md): at 5%
    // no held-out attempt got the wrong label and unknown signs were accepted at
    // about the calibrated rate, but only 60% of right answers were "match" (the
    // rest mostly "uncertain"); a higher rate accepts more of both.
    double falseAcceptRate = 0.05;
    double uncertainRate = 0.30;
    int minLabelSamples = 12;         // a label's own thresholds need this many wrong-answer samples, else pooled
    int maxCalibrationQueries = 3000; // a larger library calibrates on a reproducible sample

    bool operator==(const VerdictParams &) const = default;
};

// How many of Ψ's best matches DTW's ratio compares (VerdictParams::Score::RatioDtw).
// Ten: other labels are rarely among the first five (docs/verdict.md).
inline constexpr int kVerdictDtwMatches = 10;
// DTW's ratio is measured only when the query and those matches have at most
// this many frames; longer takes are judged on Ψ's ratio alone. DTW's cost
// grows with the square of the length: ten 6,000-frame walks cost seconds
// per question, and the calibration asks two questions of every sample.
// Signs (at most 96 frames in Auslan) and gait windows fit.
inline constexpr long kVerdictDtwMaxFrames = 256;

const char *verdictScoreName(VerdictParams::Score score); // "psi", "margin", "ratio", "ratio-dtw"
bool parseVerdictScore(const std::string &name, VerdictParams::Score &score);

enum class VerdictKind { NoMatch, Uncertain, Match };
const char *verdictKindName(VerdictKind kind); // "no-match", "uncertain", "match"

// What a query found that the verdict scores.
struct VerdictEvidence
{
    std::string label;     // the label of the best match
    double psi = 0.0;      // its Ψ
    double otherPsi = 0.0; // Ψ of the best match of any other label (0 when the library has one label)
    bool found = false;    // false: the library had nothing to compare with
    // DTW's ratio for `label` (dtwRatioOf), when it was measured; infinite
    // also when the matches DTW compared hold no other label.
    bool dtwMeasured = false;
    double dtwRatio = std::numeric_limits<double>::infinity();
};

// DTW's ratio for a label among the matches DTW measured (label, distance): the
// nearest distance of another label over the label's nearest. Infinite when
// the matches hold no take of the label or none of another: then DTW adds no
// doubt, and the verdict is Ψ's.
double dtwRatioOf(const std::vector<std::pair<std::string, double>> &measured, const std::string &label);

struct Verdict
{
    VerdictKind kind = VerdictKind::NoMatch;
    std::string label;  // the label it matches, or looked most like
    double score = 0.0; // the verdict's score for that label
    // The two parts of a RatioDtw score; DTW's is infinite when it was not measured.
    double psiRatio = 0.0;
    double dtwRatio = std::numeric_limits<double>::infinity();
    double psi = 0.0;                // Ψ of that label's best take
    double matchThreshold = 0.0;     // the score "match" needs
    double uncertainThreshold = 0.0; // the score "uncertain" needs
    double falseAcceptRate = 1.0;    // share of calibration wrong answers scoring at least `score`
    bool labelThresholds = false;    // the thresholds are the label's own (else the pooled ones)
    std::string target;              // a targeted question's label ("was this X?"), empty otherwise
    std::string reason;              // why, in words
};

// One calibration query: the take's own label and what the rest of the library said.
struct VerdictSample
{
    std::string trueLabel;
    VerdictEvidence evidence; // the take left out (with its group)
    VerdictEvidence unknown;  // the take's whole label left out as well: an unknown motion
};

class VerdictCalibration
{
public:
    VerdictCalibration() = default;
    static VerdictCalibration fit(const std::vector<VerdictSample> &samples, const VerdictParams &params);

    bool isCalibrated() const { return !m_pooled.wrong.empty(); }
    const VerdictParams &params() const { return m_params; }
    std::size_t samples() const { return m_samples; }
    double pooledMatchThreshold() const { return m_pooled.match; }
    double pooledUncertainThreshold() const { return m_pooled.uncertain; }
    // Share of the calibration queries that got the right label as their best match.
    double leaveOneOutAccuracy() const { return m_accuracy; }

    // With the RatioDtw score, evidence without DTW's ratio is scored and judged
    // by Ψ's ratio alone, against thresholds calibrated for Ψ's ratio on the
    // same samples: a query DTW could not measure is not judged more leniently.
    double score(const VerdictEvidence &evidence) const;
    // The answer for a query's best match; `target` non-empty asks "was this an attempt at target?":
    // evidence then scores the target label (its Ψ against the best of the other labels).
    Verdict judge(const VerdictEvidence &evidence, const std::string &target = {}) const;
    // The same answer against thresholds calibrated elsewhere (windows of a
    // recording: core/window_calibration.h) rather than the library's own.
    struct Thresholds;
    Verdict judgeWith(const VerdictEvidence &evidence, const Thresholds &thresholds,
                      const std::string &target = {}) const;

    // For storing with the library and the trace panel.
    struct Thresholds
    {
        std::string label; // empty for the pooled ones
        double match = 0.0;
        double uncertain = 0.0;
        std::size_t wrongSamples = 0;
        std::vector<double> wrong; // sorted scores of wrong answers (the false-accept curve)
    };
    const Thresholds &pooled() const { return m_pooled; }
    const std::vector<Thresholds> &perLabel() const { return m_perLabel; }
    // Thresholds at this calibration's rates from a set of wrong-answer scores.
    Thresholds thresholdsOf(std::string label, std::vector<double> wrongScores) const;
    static double falseAcceptRate(const Thresholds &t, double score);

private:
    const Thresholds &thresholdsFor(const std::string &label) const;

    VerdictParams m_params;
    Thresholds m_pooled;
    std::vector<Thresholds> m_perLabel; // sorted by label
    std::size_t m_samples = 0;
    double m_accuracy = 0.0;
    std::shared_ptr<const VerdictCalibration> m_withoutDtw; // RatioDtw: Ψ's ratio alone
};

} // namespace motiondex
