// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "take.h"
#include "take_reader.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace motiondex {

// What the 3-D view draws: points in world coordinates (a skeleton's joints, a
// C3D or TRC file's markers, a glove's wrists and finger joints), frame by
// frame, and the bones that join them.
struct MotionFigure
{
    std::vector<std::string> names; // one per point
    std::vector<int> parents;       // per point: the point its bone starts from, -1 for none
    Eigen::MatrixXd positions;      // frames x (x, y, z of every point); y is up
    double frameRate = 0.0;

    Eigen::Index frameCount() const { return positions.rows(); }
    int pointCount() const { return int(names.size()); }
    Eigen::Vector3d point(Eigen::Index frame, int p) const
    {
        return positions.block<1, 3>(frame, Eigen::Index(3 * p)).transpose();
    }
};

// How the view reads a file: joint and marker positions where they are, in
// the file's own place and scale (not the index's normalised ones).
ReadOptions figureReadOptions();

// The figure of a take: of "<name>.x/.y/.z" column triples (skeletal takes read
// as joint positions, with their jointParents as bones; markers as points), or
// of an Auslan glove take (its 22 named channels) as two hands, each a wrist at
// the tracked place and five fingers whose joints bend with the finger's bend.
// Throws std::invalid_argument naming what the take has when it is neither.
MotionFigure figureOf(const Take &take);

} // namespace motiondex
