// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "bvh_reader.h"

#include "input_error.h"
#include "input_limits.h"
#include "reader_support.h"
#include "skeleton/body_normalisation.h"
#include "skeleton/skeleton.h"

#include <charconv>
#include <cmath>
#include <optional>

namespace motiondex {

namespace {

std::string lineRef(std::size_t line)
{
    return "line " + std::to_string(line);
}

bool isBlank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// Splits one line into whitespace-separated fields.
std::vector<std::string_view> splitFields(std::string_view line)
{
    std::vector<std::string_view> fields;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isBlank(line[i]))
            ++i;
        const std::size_t start = i;
        while (i < line.size() && !isBlank(line[i]))
            ++i;
        if (i > start)
            fields.push_back(line.substr(start, i - start));
    }
    return fields;
}

std::string excerpt(std::string_view text)
{
    return "'" + std::string(text.substr(0, 40)) + (text.size() > 40 ? "...'" : "'");
}

std::optional<ChannelKind> channelKind(std::string_view name)
{
    static const std::pair<std::string_view, ChannelKind> kinds[] = {
        {"Xposition", ChannelKind::TranslationX}, {"Yposition", ChannelKind::TranslationY},
        {"Zposition", ChannelKind::TranslationZ}, {"Xrotation", ChannelKind::RotationX},
        {"Yrotation", ChannelKind::RotationY},    {"Zrotation", ChannelKind::RotationZ},
    };
    for (const auto &[spelling, kind] : kinds) {
        if (name.size() == spelling.size()) {
            bool same = true;
            for (std::size_t i = 0; i < name.size() && same; ++i)
                same = std::tolower((unsigned char)name[i]) == std::tolower((unsigned char)spelling[i]);
            if (same)
                return kind;
        }
    }
    return std::nullopt;
}

struct Hierarchy
{
    std::vector<Joint> joints;
    int channelCount = 0;
};

// Reads HIERARCHY up to and including the MOTION line. Nesting is tracked
// with an explicit stack so that deep input cannot overflow the call stack.
Hierarchy parseHierarchy(LineCursor &cursor, const std::string &fileName)
{
    Hierarchy hierarchy;
    std::vector<int> open;
    bool seenHeader = false;
    bool closed = false;   // the ROOT block has ended
    int pendingBrace = -1; // joint declared, its '{' not yet seen
    std::size_t pendingLine = 0;

    std::string_view line;
    while (cursor.next(line)) {
        const auto fields = splitFields(line);
        const std::string where = lineRef(cursor.number());
        for (std::size_t i = 0; i < fields.size();) {
            const std::string_view word = fields[i];
            if (!seenHeader) {
                if (word != "HIERARCHY")
                    throw InputError(fileName, where, "expected HIERARCHY, found " + excerpt(word));
                seenHeader = true;
                ++i;
                continue;
            }
            // Three attributes per joint or End Site at least (its position):
            // past the limit the take could never be indexed, so stop here.
            const auto admitJoint = [&](const std::string &at) {
                if (3 * (hierarchy.joints.size() + 1) > limits::kMaxAttributes)
                    throw InputError(fileName, at,
                                     "more than " + std::to_string(limits::kMaxAttributes / 3)
                                         + " joints: their positions exceed the limit of "
                                         + std::to_string(limits::kMaxAttributes) + " channels per take");
            };
            if (pendingBrace >= 0) {
                if (word != "{")
                    throw InputError(fileName, where,
                                     "expected '{' to open the joint declared in " + lineRef(pendingLine) + ", found "
                                         + excerpt(word));
                open.push_back(pendingBrace);
                pendingBrace = -1;
                ++i;
                continue;
            }
            if (word == "MOTION") {
                if (!open.empty())
                    throw InputError(fileName, where,
                                     "MOTION while " + std::to_string(open.size())
                                         + " joint block(s) are still open: unbalanced braces");
                if (hierarchy.joints.empty())
                    throw InputError(fileName, where, "MOTION before any ROOT");
                if (hierarchy.channelCount == 0)
                    throw InputError(fileName, where, "the hierarchy declares no channels");
                return hierarchy;
            }
            if (closed && word == "}")
                throw InputError(fileName, where, "'}' without a matching '{': unbalanced braces");
            if (closed)
                throw InputError(fileName, where,
                                 "expected MOTION after the ROOT block, found " + excerpt(word)
                                     + (word == "ROOT" ? " (several ROOTs are not supported)" : ""));
            if (word == "ROOT" || word == "JOINT") {
                if (word == "ROOT" && !open.empty())
                    throw InputError(fileName, where, "ROOT inside another joint");
                if (word == "JOINT" && open.empty())
                    throw InputError(fileName, where, "JOINT outside the ROOT block");
                // Names run to the end of the line; some exporters put '{' there too.
                std::size_t last = fields.size();
                const bool braceHere = fields.back() == "{" && last > i + 1;
                if (braceHere)
                    --last;
                if (last <= i + 1)
                    throw InputError(fileName, where, std::string(word) + " without a name");
                const char *begin = fields[i + 1].data();
                const char *end = fields[last - 1].data() + fields[last - 1].size();
                if (std::size_t(end - begin) > limits::kMaxNameLength)
                    throw InputError(fileName, where,
                                     std::string(word) + " name of " + std::to_string(end - begin)
                                         + " bytes: longer than the limit of "
                                         + std::to_string(limits::kMaxNameLength));
                admitJoint(where);
                Joint joint;
                joint.name.assign(begin, std::size_t(end - begin));
                joint.parent = open.empty() ? -1 : open.back();
                hierarchy.joints.push_back(std::move(joint));
                const int index = int(hierarchy.joints.size()) - 1;
                if (braceHere)
                    open.push_back(index);
                else {
                    pendingBrace = index;
                    pendingLine = cursor.number();
                }
                i = fields.size();
                continue;
            }
            if (word == "End") {
                if (i + 1 >= fields.size() || fields[i + 1] != "Site")
                    throw InputError(fileName, where, "expected 'End Site'");
                if (open.empty())
                    throw InputError(fileName, where, "End Site outside the ROOT block");
                admitJoint(where);
                Joint joint;
                joint.parent = open.back();
                joint.name = hierarchy.joints[std::size_t(joint.parent)].name + "_end";
                joint.isEndSite = true;
                hierarchy.joints.push_back(std::move(joint));
                pendingBrace = int(hierarchy.joints.size()) - 1;
                pendingLine = cursor.number();
                i += 2;
                continue;
            }
            if (word == "}") {
                if (open.empty())
                    throw InputError(fileName, where, "'}' without a matching '{': unbalanced braces");
                open.pop_back();
                closed = open.empty();
                ++i;
                continue;
            }
            if (open.empty())
                throw InputError(fileName, where, "expected ROOT, found " + excerpt(word));
            Joint &joint = hierarchy.joints[std::size_t(open.back())];
            if (word == "OFFSET") {
                if (i + 3 >= fields.size())
                    throw InputError(fileName, where, "OFFSET needs three numbers");
                for (int axis = 0; axis < 3; ++axis) {
                    const auto value = toNumber(fields[i + 1 + std::size_t(axis)]);
                    if (!value || !std::isfinite(*value))
                        throw InputError(fileName, where,
                                         "OFFSET value is not a finite number: "
                                             + excerpt(fields[i + 1 + std::size_t(axis)]));
                    joint.offset[axis] = *value;
                }
                i += 4;
                continue;
            }
            if (word == "CHANNELS") {
                if (joint.isEndSite)
                    throw InputError(fileName, where, "an End Site cannot have CHANNELS");
                if (!joint.channels.empty())
                    throw InputError(fileName, where, "a second CHANNELS line for joint " + excerpt(joint.name));
                if (i + 1 >= fields.size())
                    throw InputError(fileName, where, "CHANNELS without a count");
                std::size_t count = 0;
                const std::string_view countField = fields[i + 1];
                const auto parsed = std::from_chars(countField.data(), countField.data() + countField.size(), count);
                if (parsed.ec != std::errc() || parsed.ptr != countField.data() + countField.size())
                    throw InputError(fileName, where, "CHANNELS count is not a whole number: " + excerpt(countField));
                const std::size_t listed = fields.size() - (i + 2);
                if (count != listed)
                    throw InputError(fileName, where,
                                     "CHANNELS declares " + std::to_string(count) + " channels but lists "
                                         + std::to_string(listed));
                for (std::size_t c = 0; c < count; ++c) {
                    const std::string_view name = fields[i + 2 + c];
                    const auto kind = channelKind(name);
                    if (!kind)
                        throw InputError(fileName, where, "unknown channel " + excerpt(name));
                    joint.channels.push_back(*kind);
                    joint.channelNames.emplace_back(name);
                }
                hierarchy.channelCount += int(count);
                i = fields.size();
                continue;
            }
            throw InputError(fileName, where, "unexpected " + excerpt(word) + " in the hierarchy");
        }
    }
    const std::string where = lineRef(cursor.number());
    if (!seenHeader)
        throw InputError(fileName, {}, "the file is empty");
    if (!open.empty() || pendingBrace >= 0)
        throw InputError(fileName, where, "the file ends inside a joint block: unbalanced braces or a truncated file");
    throw InputError(fileName, where, "the file ends before the MOTION section");
}

// Next line that holds something, or nothing at the end of the input.
bool nextNonBlank(LineCursor &cursor, std::vector<std::string_view> &fields)
{
    std::string_view line;
    while (cursor.next(line)) {
        fields = splitFields(line);
        if (!fields.empty())
            return true;
    }
    return false;
}

// Frame rates are written as a rounded frame time (0.0333333); the rate meant
// is the whole number nearby.
double rateFromFrameTime(double frameTime)
{
    const double rate = 1.0 / frameTime;
    const double whole = std::round(rate);
    return whole > 0 && std::abs(rate - whole) < 1e-4 * rate ? whole : rate;
}

} // namespace

bool BvhReader::recognises(std::string_view head) const
{
    if (head.starts_with("\xEF\xBB\xBF"))
        head.remove_prefix(3);
    const auto start = head.find_first_not_of(" \t\r\n");
    return start != std::string_view::npos && head.substr(start).starts_with("HIERARCHY");
}

Take BvhReader::read(const std::filesystem::path &file, const ReadOptions &options) const
{
    return parse(readTextFile(file), file.string(), options);
}

Take BvhReader::parse(std::string_view text, const std::string &fileName, const ReadOptions &options)
{
    if (text.starts_with("\xEF\xBB\xBF"))
        text.remove_prefix(3);
    LineCursor cursor(text);
    Hierarchy hierarchy = parseHierarchy(cursor, fileName);
    const std::size_t channelCount = std::size_t(hierarchy.channelCount);

    std::vector<std::string_view> fields;
    if (!nextNonBlank(cursor, fields) || fields[0].substr(0, 6) != "Frames")
        throw InputError(fileName, lineRef(cursor.number()), "expected 'Frames:' after MOTION");
    const std::size_t framesLine = cursor.number();
    std::size_t declared = 0;
    {
        const std::string_view count = fields.back();
        const auto parsed = std::from_chars(count.data(), count.data() + count.size(), declared);
        if (fields.size() < 2 || parsed.ec != std::errc() || parsed.ptr != count.data() + count.size())
            throw InputError(fileName, lineRef(framesLine), "the frame count is not a whole number: " + excerpt(count));
    }
    // Every value takes at least a digit and a separator: a count the rest of
    // the file cannot hold is rejected before anything is allocated for it.
    const std::size_t room = (cursor.remainingBytes() + 1) / (2 * channelCount);
    if (declared > room)
        throw InputError(fileName, lineRef(framesLine),
                         "declares " + std::to_string(declared) + " frames but the rest of the file can hold at most "
                             + std::to_string(room) + ": truncated or corrupt");

    if (const std::string refusal = limits::valuesRefusal(double(declared), double(channelCount)); !refusal.empty())
        throw InputError(fileName, lineRef(framesLine), "declares " + std::to_string(declared) + " frames: " + refusal);

    if (!nextNonBlank(cursor, fields) || fields.size() < 2 || fields[0] != "Frame" || fields[1].substr(0, 4) != "Time")
        throw InputError(fileName, lineRef(cursor.number()), "expected 'Frame Time:' after 'Frames:'");
    const auto frameTime = toNumber(fields.back());
    if (!frameTime || !std::isfinite(*frameTime) || *frameTime <= 0)
        throw InputError(fileName, lineRef(cursor.number()),
                         "the frame time is not a positive number: " + excerpt(fields.back()));
    if (!limits::frameRateRefusal(1.0 / *frameTime).empty())
        throw InputError(fileName, lineRef(cursor.number()),
                         "the frame time " + excerpt(fields.back()) + " s is outside "
                             + std::to_string(1.0 / limits::kMaxFrameRate) + "–"
                             + std::to_string(1.0 / limits::kMinFrameRate) + " s (one frame per 100 s to 10^6 per s)");

    std::vector<double> values;
    values.reserve(declared * channelCount);
    std::size_t frames = 0;
    while (nextNonBlank(cursor, fields)) {
        const std::string where = lineRef(cursor.number());
        if (frames == declared)
            throw InputError(fileName, where,
                             "more frame lines than the " + std::to_string(declared) + " declared in "
                                 + lineRef(framesLine));
        if (fields.size() != channelCount)
            throw InputError(fileName, where,
                             "frame " + std::to_string(frames + 1) + " has " + std::to_string(fields.size())
                                 + " values but the hierarchy has " + std::to_string(channelCount) + " channels");
        for (std::size_t c = 0; c < fields.size(); ++c) {
            const auto value = toNumber(fields[c]);
            if (!value)
                throw InputError(fileName, where + ", value " + std::to_string(c + 1),
                                 "not a number: " + excerpt(fields[c]));
            if (!std::isfinite(*value))
                throw InputError(fileName, where + ", value " + std::to_string(c + 1),
                                 "value is not finite: " + excerpt(fields[c]));
            values.push_back(*value);
        }
        ++frames;
    }
    if (frames < declared)
        throw InputError(fileName, lineRef(cursor.number()),
                         "the file ends after " + std::to_string(frames) + " of the " + std::to_string(declared)
                             + " frames declared in " + lineRef(framesLine) + ": truncated");

    Skeleton skeleton;
    for (Joint &joint : hierarchy.joints)
        skeleton.addJoint(std::move(joint));
    const Eigen::MatrixXd channels =
        Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            values.data(), Eigen::Index(frames), Eigen::Index(channelCount));
    return takeFromSkeleton(skeleton, channels, rateFromFrameTime(*frameTime), options, fileName, text.size());
}

} // namespace motiondex
