// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "dtw_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace motiondex {

double dtwDistance(const Eigen::MatrixXd &a, const Eigen::MatrixXd &b, double band, double abandonAbove)
{
    if (a.rows() == 0 || b.rows() == 0)
        throw std::invalid_argument("DTW needs two takes with frames");
    if (a.cols() != b.cols())
        throw std::invalid_argument("DTW needs two takes with the same channels (" + std::to_string(a.cols()) + " and "
                                    + std::to_string(b.cols()) + ")");
    if (!(band >= 0.0 && band <= 1.0))
        throw std::invalid_argument("the DTW band must lie in [0, 1]");
    const Eigen::Index n = a.rows();
    const Eigen::Index m = b.rows();
    const auto width = std::max<Eigen::Index>(Eigen::Index(std::ceil(band * double(std::max(n, m)))),
                                              n > m ? n - m : m - n);
    // Frames as columns, so that one frame is contiguous.
    const Eigen::MatrixXd at = a.transpose();
    const Eigen::MatrixXd bt = b.transpose();
    constexpr double unreachable = std::numeric_limits<double>::infinity();
    std::vector<double> previous(std::size_t(m) + 1, unreachable);
    std::vector<double> current(std::size_t(m) + 1, unreachable);
    previous[0] = 0.0;
    // Costs only grow along a path, so once every cell of a row is above the
    // limit, so is the end. The limit is a little loose so that rounding never
    // abandons a distance the last comparison would keep.
    const double limit = abandonAbove * double(n + m) * (1.0 + 1e-9);
    for (Eigen::Index i = 1; i <= n; ++i) {
        std::fill(current.begin(), current.end(), unreachable);
        const Eigen::Index first = std::max<Eigen::Index>(1, i - width);
        const Eigen::Index last = std::min(m, i + width);
        double rowBest = unreachable;
        for (Eigen::Index j = first; j <= last; ++j) {
            const double cost = (at.col(i - 1) - bt.col(j - 1)).squaredNorm();
            const double best = std::min(
                {previous[std::size_t(j - 1)], previous[std::size_t(j)], current[std::size_t(j - 1)]});
            current[std::size_t(j)] = cost + best;
            rowBest = std::min(rowBest, current[std::size_t(j)]);
        }
        if (rowBest > limit)
            return unreachable;
        std::swap(previous, current);
    }
    const double distance = previous[std::size_t(m)] / double(n + m);
    return distance > abandonAbove ? unreachable : distance;
}

} // namespace motiondex
