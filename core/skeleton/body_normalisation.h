// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "readers/take_reader.h"
#include "skeleton.h"

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace motiondex {

// Joint positions of a whole take, before normalisation. Y is up, as in BVH
// and Acclaim files.
struct BodyMotion
{
    Eigen::MatrixXd positions;          // frames x 3 per joint (x, y, z), world coordinates
    int rootJoint = 0;                  // joint (not column) whose position is the body's place
    Eigen::Vector3d heading = Eigen::Vector3d::UnitZ(); // a body-fixed direction in the first frame
    double height = 0.0;                // body size, in the units of the positions
};

// Yaw of a direction about the vertical (Y) axis, in radians; +Z is zero.
double headingAngle(const Eigen::Vector3d &direction);

// The root's most nearly horizontal local axis in world coordinates. Any
// body-fixed axis turns with the body, so its yaw is the body's heading up to a
// constant per skeleton; picking the most horizontal one keeps it well defined
// whatever the root's rest orientation (the Bandai Namco rest pose lies along X).
Eigen::Vector3d bodyHeading(const Eigen::Matrix3d &rootRotation);

// Applies ReadOptions' rootRelative, alignHeading and scaleByHeight, in that
// order, so that one motion done at another place, facing another way or by a
// taller performer gives (nearly) the same matrix. Throws InputError when
// scaling is asked for but the body has no size.
Eigen::MatrixXd normaliseBody(const BodyMotion &motion, const ReadOptions &options, const std::string &fileName);

// Linear resampling of every column to a new rate (ReadOptions::resampleRate).
Eigen::MatrixXd resampleFrames(const Eigen::MatrixXd &frames, double fromRate, double toRate,
                               const std::string &fileName);

// Forward kinematics, normalisation or joint-angle selection, resampling and
// validation: what the BVH and Acclaim readers share once they have per-frame
// channel values (frames x skeleton.channelCount(), rotations in degrees).
// `inputBytes` bounds the output: a skeleton of many joints without channels
// would otherwise turn a small file into gigabytes of positions.
Take takeFromSkeleton(const Skeleton &skeleton, const Eigen::MatrixXd &channels, double frameRate,
                      const ReadOptions &options, const std::string &fileName, std::size_t inputBytes);

} // namespace motiondex
