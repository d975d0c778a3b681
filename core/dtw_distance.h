// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <Eigen/Core>

#include <limits>

namespace motiondex {

// Dynamic time warping between two takes (frames × channels, the same channel
// count, both already normalised): the least sum of squared frame differences
// along a warping path, over n + m so that long takes are not penalised for
// their length. The path stays within a Sakoe–Chiba band of `band` times the
// longer take's length, widened to the length difference so that a path
// always exists. It is what issue 9 names as the peers' method; `eval
// --dtw-rerank` measures it as a second opinion on Ψ's best matches
// (docs/results.md). Throws std::invalid_argument for an empty take, a
// channel-count mismatch or a band outside [0, 1].
//
// `abandonAbove`: a caller that only wants to know whether the distance is
// below a value it already has (the nearest of several takes) gets +∞ as soon
// as every path so far costs more; a distance at or below it is returned exactly.
double dtwDistance(const Eigen::MatrixXd &a, const Eigen::MatrixXd &b, double band = 0.1,
                   double abandonAbove = std::numeric_limits<double>::infinity());

} // namespace motiondex
