// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "asf_amc_reader.h"

#include "input_error.h"
#include "input_limits.h"
#include "reader_support.h"
#include "skeleton/body_normalisation.h"
#include "skeleton/skeleton.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <unordered_map>

namespace motiondex {

namespace {

constexpr double degreesPerRadian = 180.0 / std::numbers::pi;

std::string lineRef(std::size_t line)
{
    return "line " + std::to_string(line);
}

std::string excerpt(std::string_view text)
{
    return "'" + std::string(text.substr(0, 40)) + (text.size() > 40 ? "...'" : "'");
}

// Acclaim treats commas and parentheses as white space and '#' as the start
// of a comment.
std::vector<std::string_view> splitFields(std::string_view line)
{
    if (const auto hash = line.find('#'); hash != std::string_view::npos)
        line = line.substr(0, hash);
    const auto separator = [](char c) {
        return c == ' ' || c == '\t' || c == '\r' || c == ',' || c == '(' || c == ')' || c == '\f' || c == '\v';
    };
    std::vector<std::string_view> fields;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && separator(line[i]))
            ++i;
        const std::size_t start = i;
        while (i < line.size() && !separator(line[i]))
            ++i;
        if (i > start)
            fields.push_back(line.substr(start, i - start));
    }
    return fields;
}

std::optional<long long> toInteger(std::string_view field)
{
    long long value = 0;
    const char *end = field.data() + field.size();
    const auto result = std::from_chars(field.data(), end, value);
    if (field.empty() || result.ec != std::errc() || result.ptr != end)
        return std::nullopt;
    return value;
}

std::optional<ChannelKind> dofKind(std::string_view name)
{
    const std::string lower = lowerCase(name);
    if (lower == "tx")
        return ChannelKind::TranslationX;
    if (lower == "ty")
        return ChannelKind::TranslationY;
    if (lower == "tz")
        return ChannelKind::TranslationZ;
    if (lower == "rx")
        return ChannelKind::RotationX;
    if (lower == "ry")
        return ChannelKind::RotationY;
    if (lower == "rz")
        return ChannelKind::RotationZ;
    if (lower == "l")
        return ChannelKind::Length;
    return std::nullopt;
}

// An axis order such as "XYZ": each axis once.
bool isAxisOrder(std::string_view order)
{
    const std::string lower = lowerCase(order);
    return lower.size() == 3 && std::is_permutation(lower.begin(), lower.end(), std::string_view("xyz").begin());
}

// Rotations about fixed axes, the first letter's applied first; angles[i]
// turns about order[i].
Eigen::Matrix3d fixedAxesRotation(std::string_view order, const Eigen::Vector3d &degrees)
{
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    for (std::size_t i = 0; i < 3; ++i) {
        const char axis = char(std::tolower((unsigned char)order[i]));
        const ChannelKind kind = axis == 'x'   ? ChannelKind::RotationX
                                 : axis == 'y' ? ChannelKind::RotationY
                                               : ChannelKind::RotationZ;
        rotation = axisRotation(kind, degrees[Eigen::Index(i)]) * rotation;
    }
    return rotation;
}

struct Bone
{
    std::string name;
    std::size_t line = 0;
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();
    double length = 0.0;
    Eigen::Vector3d axis = Eigen::Vector3d::Zero(); // in the ASF's angle unit
    std::string axisOrder = "XYZ";
    std::vector<ChannelKind> dof;
    std::vector<std::string> dofNames;
    int parent = -1;
    bool hasParent = false;
};

struct AsfSkeleton
{
    bool radians = false;
    Bone root; // dof = the :root order; axis = orientation; direction = position
    std::vector<Bone> bones;
    std::unordered_map<std::string, int> byName; // -1 is the root
};

enum class Section { None, Units, Root, BoneData, Hierarchy, Other };

void readDof(Bone &bone, const std::vector<std::string_view> &fields, const std::string &fileName,
             const std::string &where)
{
    if (!bone.dof.empty())
        throw InputError(fileName, where, "a second channel list for " + excerpt(bone.name));
    for (std::size_t i = 1; i < fields.size(); ++i) {
        const auto kind = dofKind(fields[i]);
        if (!kind)
            throw InputError(fileName, where, "unknown degree of freedom " + excerpt(fields[i]));
        if (std::find(bone.dof.begin(), bone.dof.end(), *kind) != bone.dof.end())
            throw InputError(fileName, where, "degree of freedom " + excerpt(fields[i]) + " listed twice");
        bone.dof.push_back(*kind);
        bone.dofNames.push_back(lowerCase(fields[i]));
    }
}

Eigen::Vector3d readVector(const std::vector<std::string_view> &fields, std::size_t first, const std::string &fileName,
                           const std::string &where)
{
    if (fields.size() < first + 3)
        throw InputError(fileName, where, excerpt(fields[0]) + " needs three numbers");
    Eigen::Vector3d v;
    for (int axis = 0; axis < 3; ++axis) {
        const auto value = toNumber(fields[first + std::size_t(axis)]);
        if (!value || !std::isfinite(*value))
            throw InputError(fileName, where, "not a finite number: " + excerpt(fields[first + std::size_t(axis)]));
        v[axis] = *value;
    }
    return v;
}

double readScalar(const std::vector<std::string_view> &fields, const std::string &fileName, const std::string &where)
{
    const auto value = fields.size() >= 2 ? toNumber(fields[1]) : std::nullopt;
    if (!value || !std::isfinite(*value))
        throw InputError(fileName, where, excerpt(fields[0]) + " needs a finite number");
    return *value;
}

AsfSkeleton parseAsf(std::string_view text, const std::string &fileName)
{
    AsfSkeleton asf;
    asf.root.name = "root";
    asf.byName["root"] = -1;
    Section section = Section::None;
    std::optional<Bone> bone;
    bool inHierarchy = false;

    LineCursor lines(text);
    std::string_view line;
    while (lines.next(line)) {
        const auto fields = splitFields(line);
        if (fields.empty())
            continue;
        const std::string where = lineRef(lines.number());
        const std::string keyword = lowerCase(fields[0]);
        if (keyword.starts_with(':')) {
            if (bone)
                throw InputError(fileName, where,
                                 "section " + excerpt(fields[0]) + " inside the bone begun in " + lineRef(bone->line)
                                     + ": missing 'end'");
            section = keyword == ":units"       ? Section::Units
                      : keyword == ":root"      ? Section::Root
                      : keyword == ":bonedata"  ? Section::BoneData
                      : keyword == ":hierarchy" ? Section::Hierarchy
                                                : Section::Other;
            continue;
        }
        switch (section) {
        case Section::None:
            throw InputError(fileName, where, "expected a ':' section keyword, found " + excerpt(fields[0]));
        case Section::Units:
            if (keyword == "length") {
                if (!(readScalar(fields, fileName, where) > 0))
                    throw InputError(fileName, where, "the length unit must be positive");
            } else if (keyword == "angle") {
                const std::string unit = fields.size() >= 2 ? lowerCase(fields[1]) : std::string();
                if (unit != "deg" && unit != "rad")
                    throw InputError(fileName, where, "the angle unit must be 'deg' or 'rad'");
                asf.radians = unit == "rad";
            }
            break;
        case Section::Root:
            if (keyword == "order") {
                readDof(asf.root, fields, fileName, where);
                if (std::find(asf.root.dof.begin(), asf.root.dof.end(), ChannelKind::Length) != asf.root.dof.end())
                    throw InputError(fileName, where, "the root has no length to change ('l')");
            } else if (keyword == "axis") {
                if (fields.size() < 2 || !isAxisOrder(fields[1]))
                    throw InputError(fileName, where, "the root axis must be an order such as XYZ");
                asf.root.axisOrder = std::string(fields[1]);
            } else if (keyword == "position") {
                asf.root.direction = readVector(fields, 1, fileName, where);
            } else if (keyword == "orientation") {
                asf.root.axis = readVector(fields, 1, fileName, where);
            }
            break;
        case Section::BoneData:
            if (!bone) {
                if (keyword != "begin")
                    throw InputError(fileName, where, "expected 'begin' of a bone, found " + excerpt(fields[0]));
                bone.emplace();
                bone->line = lines.number();
            } else if (keyword == "end") {
                if (bone->name.empty())
                    throw InputError(fileName, lineRef(bone->line), "a bone without a name");
                if (asf.byName.count(bone->name))
                    throw InputError(fileName, lineRef(bone->line),
                                     "bone " + excerpt(bone->name) + " is defined twice");
                asf.byName[bone->name] = int(asf.bones.size());
                asf.bones.push_back(std::move(*bone));
                bone.reset();
            } else if (keyword == "begin") {
                throw InputError(fileName, where, "'begin' inside the bone begun in " + lineRef(bone->line));
            } else if (keyword == "name") {
                if (fields.size() < 2)
                    throw InputError(fileName, where, "'name' without a name");
                bone->name = std::string(fields[1]);
            } else if (keyword == "direction") {
                bone->direction = readVector(fields, 1, fileName, where);
            } else if (keyword == "length") {
                bone->length = readScalar(fields, fileName, where);
            } else if (keyword == "axis") {
                bone->axis = readVector(fields, 1, fileName, where);
                if (fields.size() >= 5) {
                    if (!isAxisOrder(fields[4]))
                        throw InputError(fileName, where,
                                         "the axis order must be such as XYZ, not " + excerpt(fields[4]));
                    bone->axisOrder = std::string(fields[4]);
                }
            } else if (keyword == "dof") {
                readDof(*bone, fields, fileName, where);
            }
            // id, limits and their continuation lines, bodymass, cofmass: not needed for kinematics.
            break;
        case Section::Hierarchy: {
            if (keyword == "begin") {
                inHierarchy = true;
                break;
            }
            if (keyword == "end") {
                inHierarchy = false;
                break;
            }
            if (!inHierarchy)
                throw InputError(fileName, where, "expected 'begin' in :hierarchy");
            const auto parent = asf.byName.find(std::string(fields[0]));
            if (parent == asf.byName.end())
                throw InputError(fileName, where, "unknown bone " + excerpt(fields[0]) + " in :hierarchy");
            for (std::size_t i = 1; i < fields.size(); ++i) {
                const auto child = asf.byName.find(std::string(fields[i]));
                if (child == asf.byName.end())
                    throw InputError(fileName, where, "unknown bone " + excerpt(fields[i]) + " in :hierarchy");
                if (child->second < 0)
                    throw InputError(fileName, where, "the root cannot be a child");
                Bone &childBone = asf.bones[std::size_t(child->second)];
                if (childBone.hasParent)
                    throw InputError(fileName, where, "bone " + excerpt(fields[i]) + " has a second parent");
                childBone.parent = parent->second;
                childBone.hasParent = true;
            }
            break;
        }
        case Section::Other: break;
        }
    }
    if (bone)
        throw InputError(fileName, lineRef(bone->line), "the bone begun here has no 'end': truncated file");
    if (section == Section::None)
        throw InputError(fileName, {}, "the skeleton file is empty");
    return asf;
}

struct BuiltSkeleton
{
    Skeleton skeleton;
    std::unordered_map<std::string, int> jointByName;
};

// Joints in depth-first order from the root, so parents precede children;
// bones that no path from the root reaches (missing from :hierarchy, or
// parented in a loop) are rejected.
BuiltSkeleton buildSkeleton(const AsfSkeleton &asf, const std::string &fileName)
{
    const double toDegrees = asf.radians ? degreesPerRadian : 1.0;
    std::vector<std::vector<int>> children(asf.bones.size() + 1);
    for (std::size_t b = 0; b < asf.bones.size(); ++b)
        if (asf.bones[b].hasParent)
            children[std::size_t(asf.bones[b].parent + 1)].push_back(int(b));

    BuiltSkeleton built;
    Joint root;
    root.name = "root";
    root.channels = asf.root.dof;
    root.channelNames = asf.root.dofNames;
    root.convention = RotationConvention::Extrinsic;
    root.offset = asf.root.direction;
    root.postRotation = fixedAxesRotation(asf.root.axisOrder, asf.root.axis * toDegrees);
    root.translationReplacesOffset = false;
    root.offsetRotatesWithJoint = false;
    built.jointByName["root"] = built.skeleton.addJoint(std::move(root));

    // (bone, joint index of its parent)
    std::vector<std::pair<int, int>> stack;
    for (auto it = children[0].rbegin(); it != children[0].rend(); ++it)
        stack.emplace_back(*it, 0);
    while (!stack.empty()) {
        const auto [b, parentJoint] = stack.back();
        stack.pop_back();
        const Bone &bone = asf.bones[std::size_t(b)];
        Joint joint;
        joint.name = bone.name;
        joint.parent = parentJoint;
        joint.channels = bone.dof;
        joint.channelNames = bone.dofNames;
        joint.convention = RotationConvention::Extrinsic;
        const double norm = bone.direction.norm();
        joint.lengthDirection = norm > 0 ? Eigen::Vector3d(bone.direction / norm) : Eigen::Vector3d::Zero();
        joint.offset = joint.lengthDirection * bone.length;
        joint.preRotation = fixedAxesRotation(bone.axisOrder, bone.axis * toDegrees);
        joint.postRotation = joint.preRotation.transpose();
        joint.translationReplacesOffset = false;
        joint.offsetRotatesWithJoint = true;
        const int index = built.skeleton.addJoint(std::move(joint));
        built.jointByName[bone.name] = index;
        const auto &kids = children[std::size_t(b + 1)];
        for (auto it = kids.rbegin(); it != kids.rend(); ++it)
            stack.emplace_back(*it, index);
    }
    for (const Bone &bone : asf.bones)
        if (!built.jointByName.count(bone.name))
            throw InputError(fileName, lineRef(bone.line),
                             "bone " + excerpt(bone.name) + " is not connected to the root in :hierarchy");
    return built;
}

Eigen::MatrixXd parseAmc(std::string_view text, const std::string &fileName, const BuiltSkeleton &built,
                         bool asfRadians)
{
    const Skeleton &skeleton = built.skeleton;
    const auto &joints = skeleton.joints();
    const std::size_t channelCount = std::size_t(skeleton.channelCount());
    std::unordered_map<std::string_view, int> byName;
    for (const auto &[name, index] : built.jointByName)
        byName.emplace(joints[std::size_t(index)].name, index);

    bool radians = asfRadians;
    std::vector<double> values;
    std::vector<char> given(joints.size(), 0);
    std::size_t frames = 0;
    long long lastNumber = 0;
    std::size_t frameLine = 0;

    const auto finishFrame = [&](const std::string &where) {
        if (frames == 0)
            return;
        for (std::size_t j = 0; j < joints.size(); ++j)
            if (!given[j] && !joints[j].channels.empty())
                throw InputError(fileName, where,
                                 "frame " + std::to_string(lastNumber) + " (" + lineRef(frameLine)
                                     + ") has no values for " + excerpt(joints[j].name)
                                     + ": truncated or not fully specified");
    };

    LineCursor lines(text);
    std::string_view line;
    while (lines.next(line)) {
        const auto fields = splitFields(line);
        if (fields.empty())
            continue;
        const std::string where = lineRef(lines.number());
        if (fields[0].starts_with(':')) {
            if (frames > 0)
                throw InputError(fileName, where, "keyword " + excerpt(fields[0]) + " after the first frame");
            const std::string keyword = lowerCase(fields[0]);
            if (keyword == ":degrees")
                radians = false;
            else if (keyword == ":radians")
                radians = true;
            continue;
        }
        if (fields.size() == 1) {
            if (const auto number = toInteger(fields[0])) {
                finishFrame(where);
                // The first test keeps lastNumber + 1 from overflowing (frame 9223372036854775807).
                if (frames > 0 && (lastNumber == std::numeric_limits<long long>::max() || *number != lastNumber + 1))
                    throw InputError(fileName, where,
                                     "frame " + std::to_string(*number) + " follows frame " + std::to_string(lastNumber)
                                         + ": frames are missing or out of order");
                if (const std::string refusal = limits::valuesRefusal(double(frames + 1), double(channelCount));
                    !refusal.empty())
                    throw InputError(fileName, where, refusal);
                lastNumber = *number;
                frameLine = lines.number();
                ++frames;
                values.resize(values.size() + channelCount, 0.0);
                std::fill(given.begin(), given.end(), 0);
                continue;
            }
        }
        if (frames == 0)
            throw InputError(fileName, where, "bone values before the first frame number");
        const auto found = byName.find(fields[0]);
        if (found == byName.end())
            throw InputError(fileName, where, "unknown bone " + excerpt(fields[0]) + " (not in the skeleton)");
        const Joint &joint = joints[std::size_t(found->second)];
        if (given[std::size_t(found->second)])
            throw InputError(fileName, where,
                             "bone " + excerpt(joint.name) + " appears twice in frame " + std::to_string(lastNumber));
        given[std::size_t(found->second)] = 1;
        if (fields.size() - 1 != joint.channels.size())
            throw InputError(fileName, where,
                             "bone " + excerpt(joint.name) + " has " + std::to_string(fields.size() - 1)
                                 + " values but the skeleton gives it " + std::to_string(joint.channels.size())
                                 + " degrees of freedom");
        double *row = values.data() + (frames - 1) * channelCount + std::size_t(joint.firstChannel);
        for (std::size_t c = 0; c < joint.channels.size(); ++c) {
            const auto value = toNumber(fields[c + 1]);
            const std::string place = where + ", value " + std::to_string(c + 1);
            if (!value)
                throw InputError(fileName, place, "not a number: " + excerpt(fields[c + 1]));
            if (!std::isfinite(*value))
                throw InputError(fileName, place, "value is not finite: " + excerpt(fields[c + 1]));
            row[c] = radians && isRotation(joint.channels[c]) ? *value * degreesPerRadian : *value;
        }
    }
    finishFrame(lineRef(lines.number()));
    if (frames == 0)
        throw InputError(fileName, {}, "the motion file holds no frames");
    return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        values.data(), Eigen::Index(frames), Eigen::Index(channelCount));
}

} // namespace

bool AsfAmcReader::recognises(std::string_view head) const
{
    for (std::string_view keyword : {":FULLY-SPECIFIED", ":DEGREES", ":RADIANS"}) {
        const auto at = head.find(keyword);
        if (at != std::string_view::npos && (at == 0 || head[at - 1] == '\n'))
            return true;
    }
    return false;
}

Take AsfAmcReader::parse(std::string_view asfText, const std::string &asfName, std::string_view amcText,
                         const std::string &amcName, const ReadOptions &options, double frameRate)
{
    const AsfSkeleton asf = parseAsf(asfText, asfName);
    const BuiltSkeleton built = buildSkeleton(asf, asfName);
    const Eigen::MatrixXd channels = parseAmc(amcText, amcName, built, asf.radians);
    return takeFromSkeleton(built.skeleton, channels, frameRate, options, amcName, amcText.size() + asfText.size());
}

std::filesystem::path AsfAmcReader::findSkeletonFile(const std::filesystem::path &amcFile)
{
    const std::filesystem::path folder = amcFile.has_parent_path() ? amcFile.parent_path() : ".";
    const std::string stem = lowerCase(amcFile.stem().string());
    std::vector<std::filesystem::path> skeletons;
    std::error_code ec;
    for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        if (lowerCase(it->path().extension().string()) == ".asf" && it->is_regular_file(ec))
            skeletons.push_back(it->path());
    }
    if (ec)
        throw InputError(amcFile.string(), {}, "cannot list the folder to find its .asf skeleton: " + ec.message());
    std::sort(skeletons.begin(), skeletons.end());

    const std::filesystem::path *best = nullptr;
    std::size_t bestLength = 0;
    for (const auto &asf : skeletons) {
        const std::string asfStem = lowerCase(asf.stem().string());
        if (asfStem == stem)
            return asf;
        if (stem.size() > asfStem.size() && stem.starts_with(asfStem) && stem[asfStem.size()] == '_'
            && asfStem.size() > bestLength) {
            best = &asf;
            bestLength = asfStem.size();
        }
    }
    if (best)
        return *best;
    if (skeletons.size() == 1)
        return skeletons.front();
    throw InputError(amcFile.string(), {},
                     skeletons.empty() ? "no .asf skeleton beside the motion file"
                                       : "several .asf skeletons beside the motion file and none matches its name");
}

double AsfAmcReader::frameRateFor(const std::filesystem::path &amcFile)
{
    const std::string stem = amcFile.stem().string();
    if (lowerCase(stem).starts_with("hdm_")) {
        const auto underscore = stem.rfind('_');
        if (const auto rate = toInteger(std::string_view(stem).substr(underscore + 1));
            rate && *rate > 0 && *rate <= 10000)
            return double(*rate);
    }
    return defaultFrameRate;
}

Take AsfAmcReader::read(const std::filesystem::path &file, const ReadOptions &options) const
{
    const std::filesystem::path asfFile = findSkeletonFile(file);
    const FileBytes asfText = readTextFile(asfFile);
    const FileBytes amcText = readTextFile(file);
    Take take = parse(asfText, asfFile.string(), amcText, file.string(), options, frameRateFor(file));
    // The skeleton is the performer's body: HDM_bd.asf is actor bd, 01.asf CMU subject 01.
    take.performer = asfFile.stem().string();
    return take;
}

} // namespace motiondex
