// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "motion_segmenter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace motiondex {

namespace {

int framesOf(double seconds, double rate)
{
    return std::max(1, int(std::lround(seconds * rate)));
}

} // namespace

MotionSegmenter::MotionSegmenter(int channels, double rate, Eigen::VectorXd weights, SegmenterOptions options)
    : m_channels(channels)
    , m_rate(rate)
    , m_options(options)
{
    if (channels <= 0 || !(rate > 0) || !std::isfinite(rate))
        throw std::invalid_argument("motion segmenter: needs at least one channel and a positive frame rate");
    if (weights.size() != 0 && weights.size() != channels)
        throw std::invalid_argument("motion segmenter: " + std::to_string(weights.size()) + " weights for "
                                    + std::to_string(channels) + " channels");
    m_weights = Eigen::VectorXd::Ones(channels);
    for (Eigen::Index c = 0; c < weights.size(); ++c)
        m_weights[c] = weights[c] >= 0 && std::isfinite(weights[c]) ? weights[c] : 0.0;
    m_onsetFrames = framesOf(options.onsetSeconds, rate);
    m_quietFrames = framesOf(options.quietSeconds, rate);
    m_leadFrames = int(std::lround(std::max(0.0, options.leadSeconds) * rate));
    m_tailFrames = std::min(m_quietFrames, int(std::lround(std::max(0.0, options.tailSeconds) * rate)));
    m_minimumFrames = framesOf(options.minimumSeconds, rate);
    m_maximumFrames = std::max(m_minimumFrames, framesOf(options.maximumSeconds, rate));
    m_alpha = 1.0 - std::exp(-1.0 / std::max(1.0, options.smoothingSeconds * rate));
}

std::optional<Eigen::MatrixXd> MotionSegmenter::push(const double *values)
{
    ++m_frame;
    double raw = 0.0;
    if (!m_previous.empty()) {
        double sum = 0.0;
        for (int c = 0; c < m_channels; ++c) {
            const double change = (values[c] - m_previous[std::size_t(c)]) * m_weights[c];
            sum += std::isfinite(change) ? change * change : 0.0; // a dropped sample is not motion
        }
        raw = std::sqrt(sum / m_channels) * m_rate;
    }
    m_previous.assign(values, values + m_channels);
    m_speed += m_alpha * (raw - m_speed);
    m_frames.emplace_back(values, values + m_channels);

    if (!m_inAttempt) {
        m_above = m_speed > m_options.onsetSpeed ? m_above + 1 : 0;
        if (m_above >= m_onsetFrames) {
            m_inAttempt = true;
            m_below = 0;
            m_motionStart = m_frame - m_above + 1;
        }
        // At rest only the lead and the frames above the onset are kept.
        while (int(m_frames.size()) > m_leadFrames + std::max(m_above, 1))
            m_frames.pop_front();
        m_start = m_frame - (long long)(m_frames.size()) + 1;
        return std::nullopt;
    }
    m_below = m_speed < m_options.offsetSpeed ? m_below + 1 : 0;
    if (m_below >= m_quietFrames)
        return finish(m_frames.size() - std::size_t(m_below - m_tailFrames), m_frame - m_below - m_motionStart + 1);
    if (int(m_frames.size()) >= m_maximumFrames)
        return finish(m_frames.size(), m_frame - m_motionStart + 1);
    return std::nullopt;
}

std::optional<Eigen::MatrixXd> MotionSegmenter::flush()
{
    if (!m_inAttempt)
        return std::nullopt;
    return finish(m_frames.size(), m_frame - m_below - m_motionStart + 1);
}

std::optional<Eigen::MatrixXd> MotionSegmenter::finish(std::size_t keep, long long moving)
{
    m_inAttempt = false;
    m_above = m_below = 0;
    std::optional<Eigen::MatrixXd> attempt;
    if (moving >= m_minimumFrames) { // the lead and the tail do not make a twitch an attempt
        attempt = Eigen::MatrixXd(Eigen::Index(keep), m_channels);
        for (std::size_t r = 0; r < keep; ++r)
            for (int c = 0; c < m_channels; ++c)
                (*attempt)(Eigen::Index(r), c) = m_frames[r][std::size_t(c)];
        m_lastStart = m_start;
    }
    while (int(m_frames.size()) > m_leadFrames) // the rest that follows is the next attempt's lead
        m_frames.pop_front();
    m_start = m_frame - (long long)(m_frames.size()) + 1;
    return attempt;
}

} // namespace motiondex
