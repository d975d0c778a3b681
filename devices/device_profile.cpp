// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "device_profile.h"

#include "input_error.h"
#include "input_limits.h"

#include <QDir>
#include <QFile>
#include <QHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>

#include <cmath>

static void initDeviceResources()
{
    // A static library's resources are only registered when asked for.
    Q_INIT_RESOURCE(device_profiles);
}

namespace motiondex {

namespace {

// A profile is a few kilobytes; 1,024 channels (the limit) take about 150 KB.
// Any *.json of a profile folder is read, so the size is checked before the
// file is read whole.
constexpr qint64 MaxProfileBytes = qint64(1) << 20;
// The match and include lists of a profile name a few usages (the generic
// joystick profile: 3 and 2). The include list is searched for every element
// of a descriptor, so its length multiplies the cost of building a decoder.
constexpr qsizetype MaxMatchUsages = 256;
constexpr qsizetype MaxIncludeRanges = 256;

class ProfileReader
{
public:
    explicit ProfileReader(QString file)
        : m_file(std::move(file))
    {}

    [[noreturn]] void fail(const QString &field, const QString &reason) const
    {
        throw InputError(m_file.toStdString(), "field " + field.toStdString(), reason.toStdString());
    }

    // Numbers may be written as JSON numbers or as "0x..." strings (ids read
    // better in hex).
    qint64 integer(const QJsonObject &object, const QString &key, const QString &field, qint64 minimum, qint64 maximum,
                   std::optional<qint64> fallback = std::nullopt) const
    {
        const QJsonValue value = object.value(key);
        qint64 result = 0;
        if (value.isUndefined() || value.isNull()) {
            if (!fallback)
                fail(field, QStringLiteral("is required"));
            return *fallback;
        }
        if (value.isDouble()) {
            const double d = value.toDouble();
            if (d != std::trunc(d))
                fail(field, QStringLiteral("must be an integer"));
            // Checked before the cast: a double beyond qint64 (1e30) makes it undefined.
            if (d < double(minimum) || d > double(maximum))
                fail(field, QStringLiteral("%1 is outside %2..%3").arg(d, 0, 'g', 17).arg(minimum).arg(maximum));
            result = qint64(d);
        } else if (value.isString()) {
            bool ok = false;
            result = value.toString().toLongLong(&ok, 0);
            if (!ok)
                fail(field, QStringLiteral("\"%1\" is not a number").arg(value.toString()));
        } else {
            fail(field, QStringLiteral("must be a number"));
        }
        if (result < minimum || result > maximum)
            fail(field, QStringLiteral("%1 is outside %2..%3").arg(result).arg(minimum).arg(maximum));
        return result;
    }

    double real(const QJsonObject &object, const QString &key, const QString &field, double fallback) const
    {
        const QJsonValue value = object.value(key);
        if (value.isUndefined())
            return fallback;
        if (!value.isDouble())
            fail(field, QStringLiteral("must be a number"));
        return value.toDouble();
    }

    QString string(const QJsonObject &object, const QString &key, const QString &field, bool required) const
    {
        const QJsonValue value = object.value(key);
        if (value.isUndefined()) {
            if (required)
                fail(field, QStringLiteral("is required"));
            return {};
        }
        if (!value.isString())
            fail(field, QStringLiteral("must be a string"));
        return value.toString();
    }

    // A name: the profile's, or a channel's, which becomes a take's attribute
    // name, so it is held to the same length as the readers' names.
    QString name(const QJsonObject &object, const QString &key, const QString &field) const
    {
        const QString value = string(object, key, field, true);
        if (std::size_t(value.toUtf8().size()) > limits::kMaxNameLength)
            fail(field, QStringLiteral("%1 bytes long, more than the limit of %2")
                            .arg(value.toUtf8().size())
                            .arg(limits::kMaxNameLength));
        return value;
    }

    // An array of at most `maximum` entries (`required`: and at least one).
    QJsonArray array(const QJsonObject &object, const QString &key, const QString &field, bool required,
                     qsizetype maximum) const
    {
        const QJsonValue value = object.value(key);
        if (value.isUndefined() && !required)
            return {};
        if (!value.isArray() || (required && value.toArray().isEmpty()))
            fail(field, required ? QStringLiteral("is required and must be a non-empty array")
                                 : QStringLiteral("must be an array"));
        const QJsonArray result = value.toArray();
        if (result.size() > maximum)
            fail(field, QStringLiteral("%1 entries, more than the limit of %2").arg(result.size()).arg(maximum));
        return result;
    }

    bool boolean(const QJsonObject &object, const QString &key, const QString &field, bool fallback) const
    {
        const QJsonValue value = object.value(key);
        if (value.isUndefined())
            return fallback;
        if (!value.isBool())
            fail(field, QStringLiteral("must be true or false"));
        return value.toBool();
    }

    const QString &file() const { return m_file; }

private:
    QString m_file;
};

} // namespace

DeviceProfile DeviceProfile::fromJson(const QByteArray &json, const QString &file)
{
    const ProfileReader r(file);
    if (json.size() > MaxProfileBytes)
        throw InputError(file.toStdString(), "size",
                         std::to_string(json.size()) + " bytes, more than the limit of "
                             + std::to_string(MaxProfileBytes) + " for a device profile");
    QJsonParseError error;
    const QJsonDocument document = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError)
        throw InputError(file.toStdString(), "byte " + std::to_string(error.offset), error.errorString().toStdString());
    if (!document.isObject())
        r.fail(QStringLiteral("(root)"), QStringLiteral("must be a JSON object"));
    const QJsonObject root = document.object();

    DeviceProfile profile;
    profile.file = file;
    profile.name = r.name(root, QStringLiteral("name"), QStringLiteral("name"));
    profile.documentation = r.string(root, QStringLiteral("documentation"), QStringLiteral("documentation"), false);
    profile.nominalRate = r.real(root, QStringLiteral("nominalRate"), QStringLiteral("nominalRate"), 0.0);
    if (!(profile.nominalRate >= 0 && profile.nominalRate <= 100000)) // NaN too
        r.fail(QStringLiteral("nominalRate"), QStringLiteral("must be between 0 and 100000"));

    const QJsonValue matchValue = root.value(QStringLiteral("match"));
    if (!matchValue.isObject())
        r.fail(QStringLiteral("match"), QStringLiteral("is required and must be an object"));
    const QJsonObject match = matchValue.toObject();
    if (match.contains(QStringLiteral("vendorId")) != match.contains(QStringLiteral("productId")))
        r.fail(QStringLiteral("match"), QStringLiteral("vendorId and productId go together"));
    if (match.contains(QStringLiteral("vendorId"))) {
        profile.vendorId = quint16(
            r.integer(match, QStringLiteral("vendorId"), QStringLiteral("match.vendorId"), 0, 0xFFFF));
        profile.productId = quint16(
            r.integer(match, QStringLiteral("productId"), QStringLiteral("match.productId"), 0, 0xFFFF));
    }
    if (match.contains(QStringLiteral("usagePage"))) {
        const quint16 page = quint16(
            r.integer(match, QStringLiteral("usagePage"), QStringLiteral("match.usagePage"), 0, 0xFFFF));
        const QJsonArray array = r.array(match, QStringLiteral("usages"), QStringLiteral("match.usages"), true,
                                         MaxMatchUsages);
        for (qsizetype i = 0; i < array.size(); ++i) {
            QJsonObject wrapper{{QStringLiteral("u"), array[i]}};
            profile.applicationUsages.emplace_back(
                page,
                quint16(r.integer(wrapper, QStringLiteral("u"), QStringLiteral("match.usages[%1]").arg(i), 0, 0xFFFF)));
        }
    }
    if (!profile.vendorId && profile.applicationUsages.empty())
        r.fail(QStringLiteral("match"), QStringLiteral("needs vendorId/productId or usagePage/usages"));

    const QString layout = r.string(root, QStringLiteral("layout"), QStringLiteral("layout"), false);
    if (layout.isEmpty() || layout == QLatin1String("channels"))
        profile.layout = Layout::Channels;
    else if (layout == QLatin1String("descriptor"))
        profile.layout = Layout::Descriptor;
    else
        r.fail(QStringLiteral("layout"),
               QStringLiteral("\"%1\" is neither \"channels\" nor \"descriptor\"").arg(layout));

    if (profile.layout == Layout::Descriptor) {
        const QJsonArray array = r.array(root, QStringLiteral("include"), QStringLiteral("include"), false,
                                         MaxIncludeRanges);
        for (qsizetype i = 0; i < array.size(); ++i) {
            const QString field = QStringLiteral("include[%1]").arg(i);
            if (!array[i].isObject())
                r.fail(field, QStringLiteral("must be an object"));
            const QJsonObject o = array[i].toObject();
            ReportDecoder::DescriptorFilter::Range range;
            range.usagePage = quint16(
                r.integer(o, QStringLiteral("usagePage"), field + QStringLiteral(".usagePage"), 0, 0xFFFF));
            range.usageMinimum = quint32(
                r.integer(o, QStringLiteral("usageMin"), field + QStringLiteral(".usageMin"), 0, 0xFFFF));
            range.usageMaximum = quint32(r.integer(o, QStringLiteral("usageMax"), field + QStringLiteral(".usageMax"),
                                                   range.usageMinimum, 0xFFFF));
            profile.filter.include.push_back(range);
        }
        return profile;
    }

    const int defaultReportId = int(
        r.integer(root, QStringLiteral("reportId"), QStringLiteral("reportId"), -1, 255, -1));
    const QJsonValue channels = root.value(QStringLiteral("channels"));
    if (!channels.isArray() || channels.toArray().isEmpty())
        r.fail(QStringLiteral("channels"), QStringLiteral("is required and must be a non-empty array"));
    const QJsonArray array = channels.toArray();
    if (std::size_t(array.size()) > limits::kMaxDeviceChannels)
        r.fail(
            QStringLiteral("channels"),
            QStringLiteral("%1 channels, more than the limit of %2").arg(array.size()).arg(limits::kMaxDeviceChannels));
    QHash<QString, qsizetype> channelByName;
    for (qsizetype i = 0; i < array.size(); ++i) {
        const QString field = QStringLiteral("channels[%1]").arg(i);
        if (!array[i].isObject())
            r.fail(field, QStringLiteral("must be an object"));
        const QJsonObject o = array[i].toObject();
        ChannelLayout c;
        c.name = r.name(o, QStringLiteral("name"), field + QStringLiteral(".name"));
        c.reportId = int(
            r.integer(o, QStringLiteral("reportId"), field + QStringLiteral(".reportId"), -1, 255, defaultReportId));
        c.byteOffset = quint32(r.integer(o, QStringLiteral("byte"), field + QStringLiteral(".byte"), 0, 4095));
        c.bitOffset = quint32(r.integer(o, QStringLiteral("bit"), field + QStringLiteral(".bit"), 0, 7, 0));
        c.bitSize = quint32(r.integer(o, QStringLiteral("bits"), field + QStringLiteral(".bits"), 1, 32));
        c.isSigned = r.boolean(o, QStringLiteral("signed"), field + QStringLiteral(".signed"), false);
        const QString endian = r.string(o, QStringLiteral("endian"), field + QStringLiteral(".endian"), false);
        if (endian.isEmpty() || endian == QLatin1String("little"))
            c.endian = ChannelLayout::Endian::Little;
        else if (endian == QLatin1String("big"))
            c.endian = ChannelLayout::Endian::Big;
        else
            r.fail(field + QStringLiteral(".endian"),
                   QStringLiteral("\"%1\" is neither \"little\" nor \"big\"").arg(endian));
        const QString type = r.string(o, QStringLiteral("type"), field + QStringLiteral(".type"), false);
        if (type.isEmpty() || type == QLatin1String("int"))
            c.type = ChannelLayout::Type::Integer;
        else if (type == QLatin1String("float32"))
            c.type = ChannelLayout::Type::Float32;
        else
            r.fail(field + QStringLiteral(".type"),
                   QStringLiteral("\"%1\" is neither \"int\" nor \"float32\"").arg(type));
        if (c.type == ChannelLayout::Type::Float32 && (c.bitSize != 32 || c.bitOffset != 0))
            r.fail(field + QStringLiteral(".bits"), QStringLiteral("a float32 channel is 32 bits at bit 0"));
        // The whole channel within one report as HidGloveSource reads it.
        if (c.byteOffset + (c.bitOffset + c.bitSize + 7) / 8 > limits::kMaxReportBytes)
            r.fail(field + QStringLiteral(".byte"),
                   QStringLiteral("a %1-bit channel at byte %2 ends past the %3 bytes of a report")
                       .arg(c.bitSize)
                       .arg(c.byteOffset)
                       .arg(limits::kMaxReportBytes));
        if (const auto other = channelByName.constFind(c.name); other != channelByName.cend())
            r.fail(field + QStringLiteral(".name"),
                   QStringLiteral("\"%1\" is already the name of channels[%2]").arg(c.name).arg(*other));
        channelByName.insert(c.name, i);
        c.scale = r.real(o, QStringLiteral("scale"), field + QStringLiteral(".scale"), 1.0);
        c.offset = r.real(o, QStringLiteral("offset"), field + QStringLiteral(".offset"), 0.0);
        if (!(std::abs(c.scale) <= limits::kMaxChannelScale) || c.scale == 0.0)
            r.fail(field + QStringLiteral(".scale"),
                   QStringLiteral("%1 is not a non-zero number within ±%2").arg(c.scale).arg(limits::kMaxChannelScale));
        if (!(std::abs(c.offset) <= limits::kMaxChannelScale))
            r.fail(field + QStringLiteral(".offset"),
                   QStringLiteral("%1 is not within ±%2").arg(c.offset).arg(limits::kMaxChannelScale));
        // Default range: what the raw bits can hold, scaled.
        double rawMin = c.isSigned ? -std::ldexp(1.0, int(c.bitSize) - 1) : 0.0;
        double rawMax = c.isSigned ? std::ldexp(1.0, int(c.bitSize) - 1) - 1 : std::ldexp(1.0, int(c.bitSize)) - 1;
        c.rangeMinimum = r.real(o, QStringLiteral("min"), field + QStringLiteral(".min"), rawMin * c.scale + c.offset);
        c.rangeMaximum = r.real(o, QStringLiteral("max"), field + QStringLiteral(".max"), rawMax * c.scale + c.offset);
        profile.channels.push_back(c);
    }
    // Layout errors (mixed report ids and the like) name the channel.
    (void)ReportDecoder(profile.channels, file);
    return profile;
}

DeviceProfile DeviceProfile::load(const QString &file)
{
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly))
        throw InputError(file.toStdString(), "", f.errorString().toStdString());
    // One byte past the limit is enough for fromJson() to refuse it, whatever
    // the file's real size (or a size the file system does not report).
    return fromJson(f.read(MaxProfileBytes + 1), file);
}

int DeviceProfile::matchScore(const HidDeviceInfo &info, const ReportDescriptor *descriptor) const
{
    if (vendorId && productId)
        return (*vendorId == info.vendorId && *productId == info.productId) ? 2 : 0;
    quint16 page = info.usagePage;
    quint16 usage = info.usage;
    if (descriptor && descriptor->applicationUsagePage != 0) {
        page = descriptor->applicationUsagePage;
        usage = descriptor->applicationUsage;
    }
    for (const auto &[p, u] : applicationUsages) {
        if (p == page && u == usage)
            return 1;
    }
    return 0;
}

ReportDecoder DeviceProfile::makeDecoder(const ReportDescriptor *descriptor) const
{
    if (layout == Layout::Channels)
        return ReportDecoder(channels, file);
    if (!descriptor)
        throw InputError(file.toStdString(), "field layout",
                         "profile reads the report descriptor, but the device's descriptor is not available");
    return ReportDecoder::fromDescriptor(*descriptor, filter);
}

const QString DeviceProfileLibrary::BuiltinDirectory = QStringLiteral(":/motiondex/devices");

QString DeviceProfileLibrary::userProfileDirectory()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(QStringLiteral("devices"));
}

QStringList DeviceProfileLibrary::searchPaths()
{
    initDeviceResources();
    QStringList paths;
    const QString env = qEnvironmentVariable("MOTIONDEX_DEVICE_PROFILES");
    for (const QString &p : env.split(QLatin1Char(':'), Qt::SkipEmptyParts))
        paths << p;
    paths << userProfileDirectory() << BuiltinDirectory;
    return paths;
}

DeviceProfileLibrary DeviceProfileLibrary::standard()
{
    DeviceProfileLibrary library;
    for (const QString &path : searchPaths())
        library.loadDirectory(path);
    return library;
}

void DeviceProfileLibrary::loadDirectory(const QString &directory)
{
    initDeviceResources();
    const QDir dir(directory);
    const QStringList files = dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
    for (const QString &name : files) {
        try {
            m_profiles.push_back(DeviceProfile::load(dir.filePath(name)));
        } catch (const InputError &e) {
            m_errors << QString::fromStdString(e.what());
        }
    }
}

const DeviceProfile *DeviceProfileLibrary::find(const QString &name) const
{
    for (const DeviceProfile &p : m_profiles) {
        if (p.name == name)
            return &p;
    }
    return nullptr;
}

const DeviceProfile *DeviceProfileLibrary::bestMatch(const HidDeviceInfo &info,
                                                     const ReportDescriptor *descriptor) const
{
    const DeviceProfile *best = nullptr;
    int bestScore = 0;
    for (const DeviceProfile &p : m_profiles) {
        const int score = p.matchScore(info, descriptor);
        if (score > bestScore) {
            best = &p;
            bestScore = score;
        }
    }
    return best;
}

} // namespace motiondex
