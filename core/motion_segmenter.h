// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <Eigen/Core>

#include <deque>
#include <optional>
#include <vector>

namespace motiondex {

// When an attempt starts and ends in a live stream, told by how fast it moves.
// Speeds are in channel spreads per second: each channel's frame-to-frame
// change times its weight (the inverse of the library's within-take spread, as
// its centred normalisation scales channels, so a glove's bend and its tracker
// count alike), the root mean square over channels, times the rate, smoothed
// over `smoothingSeconds`. The default speeds were chosen on Auslan sessions
// 1–5 (`motiondex-cli segment --sweep`; docs/results.md).
struct SegmenterOptions
{
    double onsetSpeed = 6.0;      // an attempt starts when the speed stays above this...
    double onsetSeconds = 0.05;   // ...for this long
    double offsetSpeed = 3.0;     // and ends when it stays below this...
    double quietSeconds = 0.25;   // ...for this long (the quiet end is not part of it)
    double leadSeconds = 0.05;    // frames kept from before the onset
    double tailSeconds = 0.25;    // and from the quiet end (at most quietSeconds)
    double minimumSeconds = 0.15; // shorter movements (lead and tail aside) are not attempts
    double maximumSeconds = 10.0; // a longer one is cut here
    double smoothingSeconds = 0.05;

    bool operator==(const SegmenterOptions &) const = default;
};

class MotionSegmenter
{
public:
    // `weights` has one entry per channel (0: the channel does not count), or is empty for all ones.
    MotionSegmenter(int channels, double rate, Eigen::VectorXd weights = {}, SegmenterOptions options = {});

    // Feeds the next frame (`channels` values); returns an attempt when this frame ended one.
    std::optional<Eigen::MatrixXd> push(const double *values);
    // The stream ends: the attempt under way, if it is long enough.
    std::optional<Eigen::MatrixXd> flush();
    // The stream's frame index (from 0) where the last attempt returned began.
    long long lastStart() const { return m_lastStart; }
    bool inAttempt() const { return m_inAttempt; }
    double speed() const { return m_speed; } // the smoothed speed of the last frame
    const SegmenterOptions &options() const { return m_options; }

private:
    // Returns the first `keep` frames when `moving` (the frames above the offset speed) is long enough.
    std::optional<Eigen::MatrixXd> finish(std::size_t keep, long long moving);

    int m_channels;
    double m_rate;
    Eigen::VectorXd m_weights;
    SegmenterOptions m_options;
    int m_onsetFrames, m_quietFrames, m_leadFrames, m_tailFrames, m_minimumFrames, m_maximumFrames;
    double m_alpha; // of the exponential smoothing

    std::vector<double> m_previous;
    double m_speed = 0.0;
    long long m_frame = -1;
    int m_above = 0, m_below = 0;
    bool m_inAttempt = false;
    long long m_start = 0, m_lastStart = -1;
    long long m_motionStart = 0;              // the first frame of the onset
    std::deque<std::vector<double>> m_frames; // the lead while at rest; the attempt while in one
};

} // namespace motiondex
