// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "take_moments.h"

#include <stdexcept>

namespace motiondex {

Eigen::VectorXd TakeMoments::centredSquares() const
{
    return isThin() ? Eigen::VectorXd(centredFrames.colwise().squaredNorm().transpose())
                    : Eigen::VectorXd(centredGram.diagonal());
}

Eigen::MatrixXd TakeMoments::fullCentredGram() const
{
    return isThin() ? Eigen::MatrixXd(centredFrames.transpose() * centredFrames) : centredGram;
}

TakeMoments TakeMoments::of(const Eigen::MatrixXd &frames)
{
    if (frames.rows() == 0 || frames.cols() == 0)
        throw std::invalid_argument("cannot decompose an empty motion matrix");
    if (!frames.allFinite())
        throw std::invalid_argument("the motion matrix holds a NaN or Inf");
    TakeMoments moments;
    moments.frames = frames.rows();
    moments.mean = frames.colwise().mean().transpose();
    // The mean of a constant channel is its value: the rounded sum/m can miss it
    // by an ulp, which would leave a still channel (and a still take) with a
    // centred Gram matrix of rounding noise instead of exact zeros.
    for (Eigen::Index c = 0; c < frames.cols(); ++c)
        if (frames.col(c).minCoeff() == frames.col(c).maxCoeff())
            moments.mean(c) = frames(0, c);
    Eigen::MatrixXd centred = frames.rowwise() - moments.mean.transpose();
    if (frames.rows() < frames.cols()) {
        if (!centred.colwise().squaredNorm().allFinite())
            throw std::invalid_argument("the motion matrix's values are too large to square");
        moments.centredFrames = std::move(centred);
        return moments;
    }
    moments.centredGram = Eigen::MatrixXd::Zero(frames.cols(), frames.cols());
    moments.centredGram.selfadjointView<Eigen::Lower>().rankUpdate(centred.transpose());
    moments.centredGram = moments.centredGram.selfadjointView<Eigen::Lower>();
    if (!moments.centredGram.allFinite())
        throw std::invalid_argument("the motion matrix's values are too large to square");
    return moments;
}

} // namespace motiondex
