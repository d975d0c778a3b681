// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "body_normalisation.h"

#include "input_error.h"
#include "input_limits.h"
#include "take_validation.h"

#include <Eigen/Geometry>

#include <cmath>

namespace motiondex {

namespace {

// Output values allowed per input byte (plus a fixed allowance). Real files
// give fewer than one position value per byte; this only stops amplification.
constexpr std::size_t valuesPerInputByte = 64;
constexpr std::size_t valueAllowance = std::size_t(1) << 20;

} // namespace

double headingAngle(const Eigen::Vector3d &direction)
{
    return std::atan2(direction.x(), direction.z());
}

Eigen::Vector3d bodyHeading(const Eigen::Matrix3d &rootRotation)
{
    int best = 0;
    for (int axis = 1; axis < 3; ++axis)
        if (std::abs(rootRotation(1, axis)) < std::abs(rootRotation(1, best)))
            best = axis;
    return rootRotation.col(best);
}

Eigen::MatrixXd normaliseBody(const BodyMotion &motion, const ReadOptions &options, const std::string &fileName)
{
    Eigen::MatrixXd result = motion.positions;
    const Eigen::Index joints = result.cols() / 3;
    if (options.rootRelative) {
        for (Eigen::Index r = 0; r < result.rows(); ++r) {
            const Eigen::Vector3d root = result.block<1, 3>(r, 3 * motion.rootJoint).transpose();
            for (Eigen::Index j = 0; j < joints; ++j)
                result.block<1, 3>(r, 3 * j) -= root.transpose();
        }
    }
    if (options.alignHeading) {
        const Eigen::Matrix3d turn =
            Eigen::AngleAxisd(-headingAngle(motion.heading), Eigen::Vector3d::UnitY()).toRotationMatrix();
        for (Eigen::Index r = 0; r < result.rows(); ++r)
            for (Eigen::Index j = 0; j < joints; ++j)
                result.block<1, 3>(r, 3 * j) = (turn * result.block<1, 3>(r, 3 * j).transpose()).transpose();
    }
    if (options.scaleByHeight) {
        if (!(motion.height > 0.0) || !std::isfinite(motion.height))
            throw InputError(fileName, "skeleton",
                             "the body has no size (all bones have zero length): cannot scale by height");
        result /= motion.height;
    }
    return result;
}

Eigen::MatrixXd resampleFrames(const Eigen::MatrixXd &frames, double fromRate, double toRate,
                               const std::string &fileName)
{
    if (!(fromRate > 0.0) || !(toRate > 0.0) || !std::isfinite(fromRate) || !std::isfinite(toRate))
        throw InputError(fileName, {}, "cannot resample: the frame rate is unknown or invalid");
    if (frames.rows() < 2)
        return frames;
    const double span = double(frames.rows() - 1) * toRate / fromRate;
    if (const std::string refusal = limits::resampleRefusal(frames.rows(), frames.cols(), fromRate, toRate);
        !refusal.empty())
        throw InputError(fileName, {}, refusal);
    const Eigen::Index count = Eigen::Index(std::floor(span + 1e-9)) + 1;
    Eigen::MatrixXd result(count, frames.cols());
    for (Eigen::Index i = 0; i < count; ++i) {
        const double source = double(i) * fromRate / toRate;
        const Eigen::Index k = std::min<Eigen::Index>(Eigen::Index(std::floor(source)), frames.rows() - 2);
        const double t = source - double(k);
        result.row(i) = (1.0 - t) * frames.row(k) + t * frames.row(k + 1);
    }
    return result;
}

Take takeFromSkeleton(const Skeleton &skeleton, const Eigen::MatrixXd &channels, double frameRate,
                      const ReadOptions &options, const std::string &fileName, std::size_t inputBytes)
{
    Take take;
    take.source = fileName;
    take.frameRate = frameRate;
    const auto &joints = skeleton.joints();
    if (channels.rows() == 0)
        throw InputError(fileName, {}, "the take has no frames");

    if (options.skeletal == SkeletalAttributes::JointAngles) {
        std::vector<Eigen::Index> columns;
        for (const Joint &joint : joints) {
            for (std::size_t c = 0; c < joint.channels.size(); ++c) {
                if (isRotation(joint.channels[c])) {
                    columns.push_back(joint.firstChannel + Eigen::Index(c));
                    take.channelNames.push_back(joint.name + "." + joint.channelNames[c]);
                }
            }
        }
        take.frames.resize(channels.rows(), Eigen::Index(columns.size()));
        for (std::size_t k = 0; k < columns.size(); ++k)
            take.frames.col(Eigen::Index(k)) = channels.col(columns[k]);
    } else {
        // End Sites carry no channel and, in the Bandai Namco files, sit on
        // their parent; joints above the body root only say where the take was
        // recorded. Neither describes the motion.
        if (skeleton.jointCount() == 0)
            throw InputError(fileName, {}, "the skeleton has no joints");
        const int bodyRoot = skeleton.bodyRoot();
        std::vector<char> aboveBody(joints.size(), 0);
        for (int j = joints[std::size_t(bodyRoot)].parent; j >= 0; j = joints[std::size_t(j)].parent)
            aboveBody[std::size_t(j)] = 1;
        std::vector<int> kept;
        int rootColumn = 0;
        for (int j = 0; j < skeleton.jointCount(); ++j) {
            if (joints[std::size_t(j)].isEndSite || aboveBody[std::size_t(j)])
                continue;
            if (j == bodyRoot)
                rootColumn = int(kept.size());
            kept.push_back(j);
        }
        const double values = double(channels.rows()) * 3.0 * double(kept.size());
        if (values > double(inputBytes) * double(valuesPerInputByte) + double(valueAllowance))
            throw InputError(fileName, {},
                             "the skeleton has " + std::to_string(kept.size()) + " joints for "
                                 + std::to_string(channels.rows())
                                 + " frames: far more positions than the file's size can justify");

        BodyMotion motion;
        motion.rootJoint = rootColumn;
        motion.positions.resize(channels.rows(), Eigen::Index(3 * kept.size()));
        std::vector<Eigen::Vector3d> positions;
        std::vector<Eigen::Matrix3d> rotations;
        Eigen::VectorXd frame(skeleton.channelCount());
        for (Eigen::Index r = 0; r < channels.rows(); ++r) {
            frame = channels.row(r).transpose();
            skeleton.pose(frame.data(), positions, rotations);
            if (r == 0) {
                motion.heading = bodyHeading(rotations[std::size_t(bodyRoot)]);
                motion.height = skeleton.bodySize(positions);
            }
            for (std::size_t k = 0; k < kept.size(); ++k)
                motion.positions.block<1, 3>(r, Eigen::Index(3 * k)) = positions[std::size_t(kept[k])].transpose();
        }
        if (channels.rows() > 0)
            take.frames = normaliseBody(motion, options, fileName);
        std::vector<int> keptIndex(joints.size(), -1);
        for (std::size_t k = 0; k < kept.size(); ++k)
            keptIndex[std::size_t(kept[k])] = int(k);
        for (int j : kept) {
            for (const char *axis : {".x", ".y", ".z"})
                take.channelNames.push_back(joints[std::size_t(j)].name + axis);
            // The nearest kept ancestor (joints above the body are left out).
            int parent = joints[std::size_t(j)].parent;
            while (parent >= 0 && keptIndex[std::size_t(parent)] < 0)
                parent = joints[std::size_t(parent)].parent;
            take.jointParents.push_back(parent >= 0 ? keptIndex[std::size_t(parent)] : -1);
        }
    }

    if (options.resampleRate > 0.0 && options.resampleRate != frameRate) {
        take.frames = resampleFrames(take.frames, frameRate, options.resampleRate, fileName);
        take.frameRate = options.resampleRate;
    }
    validateTake(take);
    return take;
}

} // namespace motiondex
