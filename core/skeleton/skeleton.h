// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace motiondex {

// What one value of a frame drives. Rotations are always in degrees here; a
// reader converts radians before handing frames over.
enum class ChannelKind { TranslationX, TranslationY, TranslationZ, RotationX, RotationY, RotationZ, Length };

bool isRotation(ChannelKind kind);

// How a joint's rotation channels combine. BVH lists them as intrinsic
// rotations (the first listed is the outermost factor); Acclaim lists them as
// rotations about fixed axes (the first listed is applied first, so it is the
// innermost factor).
enum class RotationConvention { Intrinsic, Extrinsic };

struct Joint
{
    std::string name;
    int parent = -1;                      // index of an earlier joint; -1 for the root
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    std::vector<ChannelKind> channels;    // in the order their values appear in a frame
    std::vector<std::string> channelNames; // as the file spells them ("Zrotation", "rx")
    int firstChannel = 0;                 // column of channels[0] in a frame; set by addJoint
    RotationConvention convention = RotationConvention::Intrinsic;

    // Local rotation = preRotation * (channel rotations) * postRotation. Acclaim
    // bones use C and C^-1 (their axis frame); BVH joints leave both identity.
    Eigen::Matrix3d preRotation = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d postRotation = Eigen::Matrix3d::Identity();

    // BVH places a joint at parent + parentRotation * offset and its position
    // channels replace the offset; an Acclaim bone ends at parent + ownRotation
    // * (direction * length) and root translations add to the preset position.
    bool offsetRotatesWithJoint = false;
    bool translationReplacesOffset = true;
    Eigen::Vector3d lengthDirection = Eigen::Vector3d::Zero(); // unit bone direction, for Acclaim "l"

    bool isEndSite = false; // a BVH End Site: geometry only, no channels
};

// A joint hierarchy in parent-before-child order, and forward kinematics from
// per-frame channel values to world joint positions.
class Skeleton
{
public:
    // Appends a joint; its parent must already be there. Returns its index.
    int addJoint(Joint joint);

    const std::vector<Joint> &joints() const { return m_joints; }
    int jointCount() const { return int(m_joints.size()); }
    int channelCount() const { return m_channelCount; }
    int findJoint(const std::string &name) const; // -1 when absent

    // World positions and rotations of every joint for one frame of channel values.
    void pose(const double *channelValues, std::vector<Eigen::Vector3d> &positions,
              std::vector<Eigen::Matrix3d> &rotations) const;

    // The joint the body hangs from: going down from the root through joints
    // with a single child, the first that branches (the pelvis). Files such as
    // the Bandai Namco set put a placement node above the pelvis; its position
    // says where the take was recorded, not how the body moved. A chain
    // without branches has the root itself.
    int bodyRoot() const;
    bool isAncestor(int ancestor, int joint) const;

    // Body size: the longest path through the skeleton below the body root
    // (about fingertip to toe), with bone lengths measured in the given pose.
    // It does not depend on posture, place or facing, unlike a vertical extent.
    double bodySize(const std::vector<Eigen::Vector3d> &positions) const;

private:
    std::vector<Joint> m_joints;
    std::vector<std::vector<int>> m_children;
    int m_channelCount = 0;
};

Eigen::Matrix3d axisRotation(ChannelKind axis, double degrees);

} // namespace motiondex
