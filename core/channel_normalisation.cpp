#include "channel_normalisation.h"

#include <stdexcept>

namespace motiondex {

ChannelNormalisation ChannelNormalisation::fit(const std::vector<Take> &takes)
{
    if (takes.empty())
        throw std::invalid_argument("a channel normalisation needs at least one take");
    const Eigen::Index n = takes.front().attributeCount();
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(n);
    Eigen::RowVectorXd squares = Eigen::RowVectorXd::Zero(n);
    double frames = 0;
    for (const Take &take : takes) {
        if (take.attributeCount() != n)
            throw std::invalid_argument("takes with different attribute counts cannot share a normalisation");
        sum += take.frames.colwise().sum();
        frames += double(take.frameCount());
    }
    ChannelNormalisation normalisation;
    normalisation.m_mean = sum / frames;
    for (const Take &take : takes)
        squares += (take.frames.rowwise() - normalisation.m_mean).array().square().colwise().sum().matrix();
    const Eigen::RowVectorXd spread = (squares / frames).cwiseSqrt();
    normalisation.m_scale = Eigen::RowVectorXd::Ones(n);
    for (Eigen::Index c = 0; c < n; ++c) {
        if (spread(c) > 1e-12 * std::max(1.0, std::abs(normalisation.m_mean(c))))
            normalisation.m_scale(c) = 1.0 / spread(c);
    }
    return normalisation;
}

Eigen::MatrixXd ChannelNormalisation::apply(const Eigen::MatrixXd &frames) const
{
    if (isIdentity())
        return frames;
    if (frames.cols() != m_mean.size())
        throw std::invalid_argument("the take has " + std::to_string(frames.cols()) + " attributes; the normalisation has "
                                    + std::to_string(m_mean.size()));
    return ((frames.rowwise() - m_mean).array().rowwise() * m_scale.array()).matrix();
}

} // namespace motiondex
