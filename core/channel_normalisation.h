#pragma once

#include "take.h"

#include <Eigen/Core>

#include <vector>

namespace motiondex {

// An optional extension beyond the paper: one affine map per channel, fitted
// on a whole library, applied to every take (and to queries) before the SVDs.
// The paper feeds raw sensor values, so a channel with a large offset (a bend
// sensor resting at 0.9) dominates MᵀM whether it moves or not. Standardising
// with the library's own mean and spread keeps every take's shape while
// letting each channel speak in proportion to how much it varies. A channel
// that never varies keeps scale 1 (its values become 0): never a division by 0.
class ChannelNormalisation
{
public:
    ChannelNormalisation() = default;
    static ChannelNormalisation fit(const std::vector<Take> &takes);

    bool isIdentity() const { return m_mean.size() == 0; }
    Eigen::MatrixXd apply(const Eigen::MatrixXd &frames) const;

    const Eigen::RowVectorXd &mean() const { return m_mean; }
    const Eigen::RowVectorXd &scale() const { return m_scale; }

private:
    Eigen::RowVectorXd m_mean;
    Eigen::RowVectorXd m_scale; // multiplies (x - mean)
};

} // namespace motiondex
