// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "motion_signature.h"
#include "take_moments.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace motiondex {

// How a take's values are prepared before its SVD. A library setting: fitted
// on the library's takes, stored with it, applied identically to the library
// and to every query, and re-derived whenever Z is.
//
// - None: the paper's raw values. A channel with a large offset (a bend sensor
//   resting at 0.9, a tracker far from its origin) dominates MᵀM whether it
//   moves or not, so u₁ mostly says where the hand rests.
// - Channels: every channel standardised with the library's mean and spread
//   over all frames. Offsets shared by the library vanish, but a take's own
//   resting posture still shifts its values.
// - Centred: every take centred on its own channel means, then each channel
//   divided by the library's pooled within-take spread. What is left is how
//   the take moves, each channel in proportion to how much channels usually
//   move; a still take has no signature at all.
// - CentredScaled: Centred, then each channel of the take divided by how much
//   it moves in this take, softened by a floor of kTakeScaleFloor library
//   spreads: × √((1 + f²) / (s² + f²)), s the channel's spread in the take
//   (in library spreads). A sign made with larger or smaller movements of some
//   fingers than the references (a new session, a new glove fit) moves less
//   far from them; a channel that barely moves is raised by at most √(1 + f²)/f.
enum class Normalisation { None, Channels, Centred, CentredScaled };

// f of CentredScaled, in library spreads (docs/results.md, "Each take's own scale").
inline constexpr double kTakeScaleFloor = 2.0;

const char *normalisationName(Normalisation kind); // "none", "channels", "centred", "centred-scaled"
std::optional<Normalisation> parseNormalisation(std::string_view name);

// The default for a kind of data, chosen on tuning splits (docs/results.md):
// body capture read from BVH, ASF/AMC, C3D, TRC or MVNX (positions already root-relative,
// heading-aligned and height-scaled) keeps its raw values, where centring each
// take lost up to 14 points of top-1; glove and sensor streams (delimited text,
// devices) are centred, which gained 21 points on the glove data. A set of
// sources gets the default of the majority (ties: centred).
bool isBodyCaptureSource(std::string_view sourcePath);
Normalisation defaultNormalisationFor(const std::vector<std::string_view> &sourcePaths);

class InputNormalisation
{
public:
    // Streams takes into the library statistics (Chan's pairwise update, so
    // large offsets do not cancel the spread away). Adding the same takes in
    // the same order gives bit-identical statistics.
    class Accumulator
    {
    public:
        void add(const TakeMoments &take);
        // Adds another accumulator's takes as if they followed this one's.
        void merge(const Accumulator &other);
        std::size_t takes() const { return m_takes; }
        // Throws std::invalid_argument when nothing was added for a kind that needs statistics.
        InputNormalisation finish(Normalisation kind) const;

    private:
        double m_frames = 0.0;
        Eigen::VectorXd m_mean;          // over all frames
        Eigen::VectorXd m_squaresAbout;  // Σ (x − mean)² over all frames
        Eigen::VectorXd m_withinSquares; // Σ (x − take mean)² over all frames
        std::size_t m_takes = 0;
    };

    InputNormalisation() = default; // None
    // Rebuilds a stored normalisation; throws std::invalid_argument when the parts do not fit the kind.
    static InputNormalisation fromParts(Normalisation kind, Eigen::VectorXd offset, Eigen::VectorXd scale);

    Normalisation kind() const { return m_kind; }
    // Whether each take is centred on its own mean (Centred, CentredScaled).
    bool centresEachTake() const { return m_kind == Normalisation::Centred || m_kind == Normalisation::CentredScaled; }
    const Eigen::VectorXd &offset() const { return m_offset; } // c (Channels), else empty
    const Eigen::VectorXd &scale() const { return m_scale; }   // diagonal of D (all but None), else empty
    Eigen::Index channels() const { return m_scale.size(); }   // 0 for None (any channel count)

    // MᵀM of the normalised take. Throws std::invalid_argument when the
    // take's channel count differs from the statistics'.
    Eigen::MatrixXd gram(const TakeMoments &take) const;
    // F with FᵀF = gram(take), for a thin take (fewer frames than channels):
    // its centred frames, and for None and Channels one more row √m·(μ − c)ᵀ,
    // scaled by D. (m+1)×n instead of n×n.
    Eigen::MatrixXd factor(const TakeMoments &take) const;
    // The normalised frames themselves (plots, tests); the index needs only gram() or factor().
    Eigen::MatrixXd apply(const Eigen::MatrixXd &frames) const;
    // The take's SVD facts after normalisation. Throws std::invalid_argument
    // when nothing is left to decompose: all zeros, or (centring) a take in which
    // no channel moves.
    MotionSignature signature(const TakeMoments &take) const;

    bool operator==(const InputNormalisation &other) const = default;

private:
    void checkChannels(Eigen::Index channels) const;
    // μ − c: the take mean's offset from the normalisation's (the mean itself
    // for None); empty for the centring kinds, which remove each take's own mean.
    Eigen::VectorXd shift(const TakeMoments &take) const;
    // What multiplies each channel after the shift: D, or for CentredScaled D
    // times the take's own factor (only that kind reads the take's spread).
    Eigen::VectorXd channelFactors(const TakeMoments &take) const;
    // CentredScaled's factors, from the take's Σ (x − take mean)² over `frames`.
    Eigen::VectorXd takeScaledFactors(const Eigen::VectorXd &withinSquares, double frames) const;

    Normalisation m_kind = Normalisation::None;
    Eigen::VectorXd m_offset;
    Eigen::VectorXd m_scale;
};

} // namespace motiondex
