// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "mvnx_reader.h"

#include "input_error.h"
#include "input_limits.h"
#include "reader_support.h"
#include "skeleton/body_normalisation.h"
#include "take_validation.h"

#include <Eigen/Geometry>

#include <QByteArray>
#include <QString>
#include <QXmlStreamReader>

#include <cmath>
#include <limits>
#include <map>
#include <optional>

namespace motiondex {

namespace {

constexpr std::string_view byteOrderMark = "\xEF\xBB\xBF";

std::string placeOf(const QXmlStreamReader &xml)
{
    return "line " + std::to_string(xml.lineNumber()) + ", column " + std::to_string(xml.columnNumber());
}

std::string excerpt(std::string_view text)
{
    return "'" + std::string(text.substr(0, 40)) + (text.size() > 40 ? "...'" : "'");
}

bool isBlank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

// Exactly `expected` finite numbers separated by white space, the content of
// a <position> or <orientation>; stops at the first number too many.
std::vector<double> numbers(const QString &content, std::size_t expected, const std::string &element,
                            const std::string &where, const std::string &fileName)
{
    // A number takes a few dozen characters at most: a longer content is
    // refused before it is copied again.
    if (std::size_t(content.size()) > 64 * expected + 4096)
        throw InputError(fileName, where,
                         "<" + element + "> holds " + std::to_string(content.size()) + " characters, far more than "
                             + std::to_string(expected) + " numbers take");
    const QByteArray bytes = content.toUtf8();
    const std::string_view text(bytes.constData(), std::size_t(bytes.size()));
    std::vector<double> values;
    values.reserve(expected);
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && isBlank(text[i]))
            ++i;
        const std::size_t start = i;
        while (i < text.size() && !isBlank(text[i]))
            ++i;
        if (i == start)
            break;
        const std::string_view word = text.substr(start, i - start);
        if (values.size() == expected)
            throw InputError(fileName, where,
                             "<" + element + "> has more than the " + std::to_string(expected)
                                 + " numbers its segments need");
        const auto value = toNumber(word);
        if (!value)
            throw InputError(fileName, where,
                             "number " + std::to_string(values.size() + 1) + " of <" + element
                                 + "> is not a number: " + excerpt(word));
        if (!std::isfinite(*value))
            throw InputError(fileName, where,
                             "number " + std::to_string(values.size() + 1) + " of <" + element
                                 + "> is not finite: " + excerpt(word));
        values.push_back(*value);
    }
    if (values.size() != expected)
        throw InputError(fileName, where,
                         "<" + element + "> has " + std::to_string(values.size()) + " numbers but its segments need "
                             + std::to_string(expected));
    return values;
}

// MVN's Z-up frame (x forward, y left, z up) to the Y-up frame of BVH and
// Acclaim: a rotation of −90° about x, (x, y, z) -> (x, z, −y).
Eigen::Matrix3d zUpToYUp()
{
    Eigen::Matrix3d turn;
    turn << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    return turn;
}

struct JointDeclaration
{
    std::string parent; // segment of <connector1>
    std::string child;  // segment of <connector2>
    std::string where;
};

// What the document holds, once read.
struct Document
{
    double frameRate = 0.0;
    std::string subjectWhere;
    std::vector<std::string> segments;
    std::map<std::string, int, std::less<>> segmentIndex;
    std::vector<JointDeclaration> joints;
    bool sawFrames = false;
    std::vector<double> positions; // normal frames × segments × 3, MVN frame
    std::size_t frames = 0;
    std::optional<Eigen::Quaterniond> firstRootOrientation;
    std::string firstFrameWhere;
};

int rootSegment(const Document &document)
{
    const auto pelvis = document.segmentIndex.find("Pelvis");
    return pelvis == document.segmentIndex.end() ? 0 : pelvis->second;
}

class MvnxParser
{
public:
    MvnxParser(std::string_view text, const std::string &fileName)
        : m_xml(QByteArray::fromRawData(text.data(), qsizetype(text.size())))
        , m_fileName(fileName)
    {}

    Document read()
    {
        while (!m_xml.atEnd()) {
            const QXmlStreamReader::TokenType token = m_xml.readNext();
            if (token == QXmlStreamReader::StartElement)
                startElement();
            else if (token == QXmlStreamReader::EndElement)
                endElement();
        }
        if (m_xml.hasError())
            throw InputError(m_fileName, placeOf(m_xml),
                             "the XML is not well-formed: " + m_xml.errorString().toStdString());
        if (m_document.subjectWhere.empty())
            throw InputError(m_fileName, placeOf(m_xml), "no <subject> element: not an MVNX export");
        if (!m_document.sawFrames)
            throw InputError(m_fileName, m_document.subjectWhere, "the <subject> has no <frames> element");
        if (m_document.frames < 2)
            throw InputError(m_fileName, m_document.subjectWhere,
                             "the <frames> hold " + std::to_string(m_document.frames)
                                 + " frames of type 'normal': a motion needs at least two");
        return std::move(m_document);
    }

private:
    std::string attribute(const char *name) const { return m_xml.attributes().value(name).toString().toStdString(); }
    bool parentIs(const char16_t *name) const { return m_open.size() >= 2 && m_open[m_open.size() - 2] == name; }
    // The element's text; readElementText consumes its end tag.
    QString text()
    {
        m_open.pop_back();
        return m_xml.readElementText();
    }

    void startElement()
    {
        const std::string where = placeOf(m_xml);
        if (m_open.size() >= std::size_t(MvnxReader::kMaxDepth))
            throw InputError(m_fileName, where,
                             "elements nested more than " + std::to_string(MvnxReader::kMaxDepth)
                                 + " deep: not an MVNX export");
        m_open.push_back(m_xml.name().toString());
        const QStringView name = m_xml.name();
        if (name == u"subject")
            subject(where);
        else if (name == u"segment" && parentIs(u"segments"))
            segment(where);
        else if (name == u"joint" && parentIs(u"joints"))
            m_joint = JointDeclaration{{}, {}, where};
        else if ((name == u"connector1" || name == u"connector2") && parentIs(u"joint"))
            connector(name == u"connector1", where);
        else if (name == u"frames" && parentIs(u"subject"))
            frames(where);
        else if (name == u"frame" && parentIs(u"frames"))
            frame(where);
        else if (m_inNormalFrame && parentIs(u"frame") && name == u"position")
            position(where);
        else if (m_inNormalFrame && parentIs(u"frame") && name == u"orientation" && m_document.frames == 0)
            orientation(where);
    }

    void endElement()
    {
        if (m_open.empty())
            return; // the reader reports the stray end tag
        const QString &name = m_open.back();
        if (name == u"frame" && m_inNormalFrame) {
            if (!m_framePositioned)
                throw InputError(m_fileName, m_frameWhere, "a frame of type 'normal' without <position>");
            ++m_document.frames;
            m_inNormalFrame = false;
        } else if (name == u"joint" && parentIs(u"joints")) {
            if (m_joint.parent.empty() || m_joint.child.empty())
                throw InputError(m_fileName, m_joint.where, "a <joint> without <connector1> and <connector2>");
            m_document.joints.push_back(m_joint);
        }
        m_open.pop_back();
    }

    void subject(const std::string &where)
    {
        if (!m_document.subjectWhere.empty())
            throw InputError(m_fileName, where,
                             "a second <subject> (the first is at " + m_document.subjectWhere
                                 + "): files of one subject are read");
        m_document.subjectWhere = where;
        const std::string rateText = attribute("frameRate");
        if (rateText.empty())
            throw InputError(m_fileName, where, "the <subject> has no frameRate attribute");
        const auto rate = toNumber(rateText);
        if (!rate)
            throw InputError(m_fileName, where, "frameRate is not a number: " + excerpt(rateText));
        if (const std::string refusal = limits::frameRateRefusal(*rate); !refusal.empty())
            throw InputError(m_fileName, where, "frameRate: " + refusal);
        m_document.frameRate = *rate;
    }

    void segment(const std::string &where)
    {
        if (m_document.sawFrames)
            throw InputError(m_fileName, where, "a <segment> after the <frames>");
        std::string label = attribute("label");
        if (label.empty())
            throw InputError(m_fileName, where, "a <segment> without a label");
        if (label.size() > limits::kMaxNameLength)
            throw InputError(m_fileName, where,
                             "a segment label of " + std::to_string(label.size())
                                 + " bytes is longer than the limit of " + std::to_string(limits::kMaxNameLength));
        if (3 * (m_document.segments.size() + 1) > limits::kMaxAttributes)
            throw InputError(m_fileName, where,
                             "more than " + std::to_string(limits::kMaxAttributes / 3)
                                 + " segments: their positions exceed the limit of "
                                 + std::to_string(limits::kMaxAttributes) + " channels per take");
        if (!m_document.segmentIndex.emplace(label, int(m_document.segments.size())).second)
            throw InputError(m_fileName, where, "the segment label " + excerpt(label) + " is used twice");
        m_document.segments.push_back(std::move(label));
    }

    void connector(bool first, const std::string &where)
    {
        const std::string content = text().trimmed().toStdString();
        const std::string segment = content.substr(0, content.find('/'));
        if (segment.empty())
            throw InputError(m_fileName, where, "the connector names no segment: " + excerpt(content));
        (first ? m_joint.parent : m_joint.child) = segment;
    }

    void frames(const std::string &where)
    {
        if (m_document.segments.empty())
            throw InputError(m_fileName, where, "<frames> before any <segment>: the segments must come first");
        if (m_document.sawFrames)
            throw InputError(m_fileName, where, "a second <frames> element");
        m_document.sawFrames = true;
    }

    void frame(const std::string &where)
    {
        // identity, tpose and tpose-isb are calibration poses, not motion.
        m_inNormalFrame = m_xml.attributes().value("type") == u"normal";
        m_framePositioned = false;
        m_frameWhere = where;
        if (!m_inNormalFrame)
            return;
        if (m_document.frames == 0)
            m_document.firstFrameWhere = where;
        const double columns = 3.0 * double(m_document.segments.size());
        if (const std::string refusal = limits::valuesRefusal(double(m_document.frames + 1), columns); !refusal.empty())
            throw InputError(m_fileName, where, refusal);
    }

    void position(const std::string &where)
    {
        if (m_framePositioned)
            throw InputError(m_fileName, where, "a second <position> in the frame at " + m_frameWhere);
        const auto values = numbers(text(), 3 * m_document.segments.size(), "position", where, m_fileName);
        m_document.positions.insert(m_document.positions.end(), values.begin(), values.end());
        m_framePositioned = true;
    }

    void orientation(const std::string &where)
    {
        // Without segments there is no root to read (and `values` would be empty).
        if (m_document.segments.empty())
            throw InputError(m_fileName, where, "an <orientation> before any <segment> is declared");
        const auto values = numbers(text(), 4 * m_document.segments.size(), "orientation", where, m_fileName);
        const std::size_t at = 4 * std::size_t(rootSegment(m_document));
        // MVNX quaternions are q0 (scalar) q1 q2 q3.
        const Eigen::Quaterniond rotation(values[at], values[at + 1], values[at + 2], values[at + 3]);
        if (!(rotation.norm() > 1e-6))
            throw InputError(m_fileName, where, "the root segment's orientation is a zero quaternion");
        m_document.firstRootOrientation = rotation.normalized();
    }

    QXmlStreamReader m_xml;
    const std::string &m_fileName;
    Document m_document;
    std::vector<QString> m_open; // names of the open elements, outermost first
    JointDeclaration m_joint;
    bool m_inNormalFrame = false;
    bool m_framePositioned = false;
    std::string m_frameWhere;
};

// The longest path between two segment origins along the joints, in the
// first frame (what Skeleton::bodySize is for BVH and Acclaim). The joints must
// connect the segments into a tree.
double bodySize(const Document &document, const Eigen::MatrixXd &positions, const std::string &fileName)
{
    const std::size_t count = document.segments.size();
    std::vector<std::vector<std::pair<std::size_t, double>>> neighbours(count);
    for (const JointDeclaration &joint : document.joints) {
        const auto parent = document.segmentIndex.find(joint.parent);
        const auto child = document.segmentIndex.find(joint.child);
        if (parent == document.segmentIndex.end() || child == document.segmentIndex.end())
            throw InputError(fileName, joint.where,
                             "the joint connects " + excerpt(joint.parent) + " and " + excerpt(joint.child)
                                 + ", which are not both segments");
        const auto a = std::size_t(parent->second);
        const auto b = std::size_t(child->second);
        const double length =
            (positions.block<1, 3>(0, Eigen::Index(3 * a)) - positions.block<1, 3>(0, Eigen::Index(3 * b))).norm();
        neighbours[a].emplace_back(b, length);
        neighbours[b].emplace_back(a, length);
    }
    const auto notATree = [&] {
        return InputError(fileName, document.subjectWhere,
                          "the <joints> do not connect the " + std::to_string(count)
                              + " segments into one body: cannot scale by height");
    };
    if (document.joints.size() + 1 != count)
        throw notATree();
    // Farthest segment from `from` and its distance, by an explicit stack.
    const auto farthest = [&](std::size_t from) {
        std::vector<double> distance(count, -1.0);
        std::vector<std::size_t> stack{from};
        distance[from] = 0.0;
        std::size_t best = from;
        std::size_t reached = 0;
        while (!stack.empty()) {
            const std::size_t at = stack.back();
            stack.pop_back();
            ++reached;
            if (distance[at] > distance[best])
                best = at;
            for (const auto &[next, length] : neighbours[at]) {
                if (distance[next] < 0.0) {
                    distance[next] = distance[at] + length;
                    stack.push_back(next);
                }
            }
        }
        if (reached != count)
            throw notATree();
        return std::pair(best, distance[best]);
    };
    return farthest(farthest(0).first).second;
}

} // namespace

bool MvnxReader::recognises(std::string_view head) const
{
    if (head.starts_with(byteOrderMark))
        head.remove_prefix(byteOrderMark.size());
    return head.find("<mvnx") != std::string_view::npos;
}

Take MvnxReader::read(const std::filesystem::path &file, const ReadOptions &options) const
{
    return parse(readTextFile(file), file.string(), options);
}

Take MvnxReader::parse(std::string_view text, const std::string &fileName, const ReadOptions &options)
{
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
        throw InputError(fileName, {}, "the file is empty");
    if (options.skeletal == SkeletalAttributes::JointAngles)
        throw InputError(fileName, {}, "MVNX joint angles are not read: choose joint positions");
    if (text.size() > std::size_t(std::numeric_limits<qsizetype>::max()))
        throw InputError(fileName, {}, "the file is too large");
    const Document document = MvnxParser(text, fileName).read();

    const auto segments = Eigen::Index(document.segments.size());
    const Eigen::Matrix3d turn = zUpToYUp();
    BodyMotion motion;
    motion.rootJoint = rootSegment(document);
    motion.positions.resize(Eigen::Index(document.frames), 3 * segments);
    for (Eigen::Index frame = 0; frame < motion.positions.rows(); ++frame) {
        for (Eigen::Index segment = 0; segment < segments; ++segment) {
            const Eigen::Vector3d mvn = Eigen::Map<const Eigen::Vector3d>(document.positions.data()
                                                                          + 3 * (frame * segments + segment));
            motion.positions.block<1, 3>(frame, 3 * segment) = (turn * mvn).transpose();
        }
    }
    if (options.alignHeading) {
        if (!document.firstRootOrientation)
            throw InputError(fileName, document.firstFrameWhere,
                             "the first frame has no <orientation>, so its heading cannot be aligned");
        motion.heading = bodyHeading(turn * document.firstRootOrientation->toRotationMatrix() * turn.transpose());
    }
    if (options.scaleByHeight)
        motion.height = bodySize(document, motion.positions, fileName);

    Take take;
    take.source = fileName;
    take.frameRate = document.frameRate;
    take.frames = normaliseBody(motion, options, fileName);
    for (const std::string &segment : document.segments)
        for (const char *axis : {".x", ".y", ".z"})
            take.channelNames.push_back(segment + axis);
    if (options.resampleRate > 0.0 && options.resampleRate != document.frameRate) {
        take.frames = resampleFrames(take.frames, document.frameRate, options.resampleRate, fileName);
        take.frameRate = options.resampleRate;
    }
    validateTake(take);
    return take;
}

} // namespace motiondex
