// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace motiondex {

// One recorded motion: m frames (rows) of n attributes (columns). Takes of one
// library share n; m differs from take to take.
struct Take
{
    Eigen::MatrixXd frames;
    std::vector<std::string> channelNames; // n names, one per column
    double frameRate = 0.0;                // frames per second; 0 when the source does not say
    std::string label;                     // class of the motion ("hello", "walk", ...)
    std::string performer;                 // performer or subject
    std::string source;                    // file path or device name it came from
    // A skeletal take read as joint positions ("<joint>.x/.y/.z" triples): the
    // parent of each joint (its triple's index), -1 for none, so a view can
    // draw the bones. Empty for every other take; not stored in a library.
    std::vector<int> jointParents;

    Eigen::Index frameCount() const { return frames.rows(); }
    Eigen::Index attributeCount() const { return frames.cols(); }
    double durationSeconds() const { return frameRate > 0 ? double(frames.rows()) / frameRate : 0.0; }
};

} // namespace motiondex
