// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "skeleton.h"

#include <algorithm>
#include <cassert>
#include <numbers>

namespace motiondex {

bool isRotation(ChannelKind kind)
{
    return kind == ChannelKind::RotationX || kind == ChannelKind::RotationY || kind == ChannelKind::RotationZ;
}

Eigen::Matrix3d axisRotation(ChannelKind axis, double degrees)
{
    const double radians = degrees * (std::numbers::pi / 180.0);
    switch (axis) {
    case ChannelKind::RotationX:
        return Eigen::AngleAxisd(radians, Eigen::Vector3d::UnitX()).toRotationMatrix();
    case ChannelKind::RotationY:
        return Eigen::AngleAxisd(radians, Eigen::Vector3d::UnitY()).toRotationMatrix();
    case ChannelKind::RotationZ:
        return Eigen::AngleAxisd(radians, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    default:
        return Eigen::Matrix3d::Identity();
    }
}

int Skeleton::addJoint(Joint joint)
{
    assert(joint.parent < int(m_joints.size()));
    joint.firstChannel = m_channelCount;
    m_channelCount += int(joint.channels.size());
    const int index = int(m_joints.size());
    if (joint.parent >= 0)
        m_children[std::size_t(joint.parent)].push_back(index);
    m_joints.push_back(std::move(joint));
    m_children.emplace_back();
    return index;
}

int Skeleton::findJoint(const std::string &name) const
{
    for (std::size_t j = 0; j < m_joints.size(); ++j)
        if (m_joints[j].name == name)
            return int(j);
    return -1;
}

void Skeleton::pose(const double *channelValues, std::vector<Eigen::Vector3d> &positions,
                    std::vector<Eigen::Matrix3d> &rotations) const
{
    positions.resize(m_joints.size());
    rotations.resize(m_joints.size());
    for (std::size_t j = 0; j < m_joints.size(); ++j) {
        const Joint &joint = m_joints[j];
        Eigen::Vector3d translation = joint.offset;
        Eigen::Matrix3d motion = Eigen::Matrix3d::Identity();
        const double *values = channelValues + joint.firstChannel;
        for (std::size_t c = 0; c < joint.channels.size(); ++c) {
            const ChannelKind kind = joint.channels[c];
            const double value = values[c];
            switch (kind) {
            case ChannelKind::TranslationX:
            case ChannelKind::TranslationY:
            case ChannelKind::TranslationZ: {
                const int axis = int(kind) - int(ChannelKind::TranslationX);
                translation[axis] = joint.translationReplacesOffset ? value : translation[axis] + value;
                break;
            }
            case ChannelKind::Length:
                translation += value * joint.lengthDirection;
                break;
            default:
                if (joint.convention == RotationConvention::Intrinsic)
                    motion = motion * axisRotation(kind, value);
                else
                    motion = axisRotation(kind, value) * motion;
                break;
            }
        }
        const Eigen::Matrix3d local = joint.preRotation * motion * joint.postRotation;
        if (joint.parent < 0) {
            rotations[j] = local;
            positions[j] = (joint.offsetRotatesWithJoint ? local : Eigen::Matrix3d::Identity()) * translation;
        } else {
            const auto p = std::size_t(joint.parent);
            rotations[j] = rotations[p] * local;
            positions[j] = positions[p] + (joint.offsetRotatesWithJoint ? rotations[j] : rotations[p]) * translation;
        }
    }
}

int Skeleton::bodyRoot() const
{
    if (m_joints.empty())
        return -1;
    int joint = 0;
    while (m_children[std::size_t(joint)].size() == 1)
        joint = m_children[std::size_t(joint)].front();
    // A chain never branches: there is no pelvis to prefer over the root.
    return m_children[std::size_t(joint)].empty() ? 0 : joint;
}

bool Skeleton::isAncestor(int ancestor, int joint) const
{
    for (int j = m_joints[std::size_t(joint)].parent; j >= 0; j = m_joints[std::size_t(j)].parent)
        if (j == ancestor)
            return true;
    return false;
}

double Skeleton::bodySize(const std::vector<Eigen::Vector3d> &positions) const
{
    const int root = bodyRoot();
    if (root < 0)
        return 0.0;
    // Children follow parents, so one backward sweep gives every joint's
    // longest downward path; the longest path overall bends at some joint
    // through its two longest child paths (the tree's diameter).
    std::vector<char> below(m_joints.size(), 0);
    below[std::size_t(root)] = 1;
    for (std::size_t j = std::size_t(root) + 1; j < m_joints.size(); ++j)
        below[j] = m_joints[j].parent >= 0 && below[std::size_t(m_joints[j].parent)];
    std::vector<double> down(m_joints.size(), 0.0);
    double longest = 0.0;
    for (std::size_t j = m_joints.size(); j-- > std::size_t(root);) {
        if (!below[j])
            continue;
        double first = 0.0;
        double second = 0.0;
        for (int child : m_children[j]) {
            const double path = down[std::size_t(child)] + (positions[std::size_t(child)] - positions[j]).norm();
            if (path > first) {
                second = first;
                first = path;
            } else if (path > second) {
                second = path;
            }
        }
        down[j] = first;
        longest = std::max(longest, first + second);
    }
    return longest;
}

} // namespace motiondex
