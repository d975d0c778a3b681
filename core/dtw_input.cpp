// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "dtw_input.h"

#include <stdexcept>
#include <string>

namespace motiondex {

Eigen::MatrixXd rateOfChange(const Eigen::MatrixXd &frames)
{
    const Eigen::Index n = frames.rows();
    Eigen::MatrixXd rate = Eigen::MatrixXd::Zero(n, frames.cols());
    if (n < 2)
        return rate;
    rate.row(0) = frames.row(1) - frames.row(0);
    rate.row(n - 1) = frames.row(n - 1) - frames.row(n - 2);
    if (n > 2)
        rate.middleRows(1, n - 2) = 0.5 * (frames.bottomRows(n - 2) - frames.topRows(n - 2));
    return rate;
}

void DtwInput::Accumulator::add(const Eigen::MatrixXd &normalisedTake)
{
    if (m_sum.size() == 0) {
        m_sum = Eigen::VectorXd::Zero(normalisedTake.cols());
        m_squares = Eigen::VectorXd::Zero(normalisedTake.cols());
    }
    if (normalisedTake.cols() != m_sum.size())
        throw std::invalid_argument("DTW's rates: a take of " + std::to_string(normalisedTake.cols())
                                    + " channels in a library of " + std::to_string(m_sum.size()));
    const Eigen::MatrixXd rate = rateOfChange(normalisedTake);
    m_sum += rate.colwise().sum().transpose();
    m_squares += rate.colwise().squaredNorm().transpose();
    m_frames += double(rate.rows());
}

DtwInput DtwInput::Accumulator::finish(double weight) const
{
    if (!(weight >= 0.0))
        throw std::invalid_argument("the weight of DTW's rates must be 0 or more");
    DtwInput input;
    input.m_weight = weight;
    if (weight == 0.0 || m_frames == 0.0)
        return input;
    // E[r²] − E[r]² does not cancel here: rates average close to zero.
    const Eigen::VectorXd mean = m_sum / m_frames;
    input.m_rateSpread = (m_squares / m_frames - mean.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
    // A channel whose rate never changes keeps its rates as they are (all zero).
    for (double &s : input.m_rateSpread)
        if (!(s >= 1e-9))
            s = 1.0;
    return input;
}

Eigen::MatrixXd DtwInput::apply(Eigen::MatrixXd normalised) const
{
    if (m_weight == 0.0 || m_rateSpread.size() == 0)
        return normalised;
    if (normalised.cols() != m_rateSpread.size())
        throw std::invalid_argument("DTW's input: a take of " + std::to_string(normalised.cols())
                                    + " channels in a library of " + std::to_string(m_rateSpread.size()));
    Eigen::MatrixXd out(normalised.rows(), 2 * normalised.cols());
    out.leftCols(normalised.cols()) = normalised;
    out.rightCols(normalised.cols()) =
        (rateOfChange(normalised).array().rowwise() * (m_weight / m_rateSpread.array()).transpose()).matrix();
    return out;
}

} // namespace motiondex
