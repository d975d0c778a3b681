// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "calibration.h"

#include "input_error.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QSaveFile>
#include <QStandardPaths>

#include <algorithm>

namespace motiondex {

Calibration::Calibration(const QStringList &channelNames)
{
    for (const QString &name : channelNames) {
        Channel c;
        c.name = name;
        m_channels.push_back(c);
    }
}

void Calibration::beginCapture()
{
    for (Channel &c : m_channels)
        c.captured = false;
    m_capturing = true;
}

void Calibration::capture(const double *values, std::size_t count)
{
    if (!m_capturing)
        return;
    count = std::min(count, m_channels.size());
    for (std::size_t i = 0; i < count; ++i) {
        Channel &c = m_channels[i];
        if (!c.captured) {
            c.rawMinimum = c.rawMaximum = values[i];
            c.captured = true;
        } else {
            c.rawMinimum = std::min(c.rawMinimum, values[i]);
            c.rawMaximum = std::max(c.rawMaximum, values[i]);
        }
    }
}

void Calibration::setRawRange(std::size_t index, double minimum, double maximum)
{
    Channel &c = m_channels.at(index);
    c.rawMinimum = minimum;
    c.rawMaximum = maximum;
    c.captured = true;
}

void Calibration::setOutputRange(std::size_t index, double minimum, double maximum)
{
    Channel &c = m_channels.at(index);
    c.outputMinimum = minimum;
    c.outputMaximum = maximum;
}

double Calibration::apply(std::size_t index, double raw) const
{
    const Channel &c = m_channels[index];
    const double span = c.rawMaximum - c.rawMinimum;
    if (!(span > 0))
        return c.outputMinimum;
    const double t = std::clamp((raw - c.rawMinimum) / span, 0.0, 1.0);
    return c.outputMinimum + t * (c.outputMaximum - c.outputMinimum);
}

void Calibration::applyInPlace(double *values, std::size_t count) const
{
    count = std::min(count, m_channels.size());
    for (std::size_t i = 0; i < count; ++i)
        values[i] = apply(i, values[i]);
}

std::vector<double> Calibration::apply(const std::vector<double> &values) const
{
    std::vector<double> out = values;
    applyInPlace(out.data(), out.size());
    return out;
}

QJsonObject Calibration::toJson() const
{
    QJsonArray channels;
    for (const Channel &c : m_channels) {
        channels.append(QJsonObject{{QStringLiteral("name"), c.name},
                                    {QStringLiteral("rawMin"), c.rawMinimum},
                                    {QStringLiteral("rawMax"), c.rawMaximum},
                                    {QStringLiteral("outMin"), c.outputMinimum},
                                    {QStringLiteral("outMax"), c.outputMaximum}});
    }
    return QJsonObject{{QStringLiteral("version"), 1}, {QStringLiteral("channels"), channels}};
}

Calibration Calibration::fromJson(const QJsonObject &json, const QString &origin)
{
    const auto fail = [&](const QString &field, const QString &reason) {
        throw InputError(origin.toStdString(), "field " + field.toStdString(), reason.toStdString());
    };
    if (json.value(QStringLiteral("version")).toInt() != 1)
        fail(QStringLiteral("version"), QStringLiteral("must be 1"));
    const QJsonValue channels = json.value(QStringLiteral("channels"));
    if (!channels.isArray())
        fail(QStringLiteral("channels"), QStringLiteral("must be an array"));
    Calibration calibration;
    const QJsonArray array = channels.toArray();
    for (qsizetype i = 0; i < array.size(); ++i) {
        const QString field = QStringLiteral("channels[%1]").arg(i);
        const QJsonObject o = array[i].toObject();
        Channel c;
        c.name = o.value(QStringLiteral("name")).toString();
        const char *keys[] = {"rawMin", "rawMax", "outMin", "outMax"};
        double *targets[] = {&c.rawMinimum, &c.rawMaximum, &c.outputMinimum, &c.outputMaximum};
        for (int k = 0; k < 4; ++k) {
            const QJsonValue v = o.value(QLatin1String(keys[k]));
            if (!v.isDouble())
                fail(field + QLatin1Char('.') + QLatin1String(keys[k]), QStringLiteral("must be a number"));
            *targets[k] = v.toDouble();
        }
        c.captured = true;
        calibration.m_channels.push_back(c);
    }
    return calibration;
}

QString Calibration::defaultFile(quint16 vendorId, quint16 productId, const QString &serialNumber)
{
    QString serial = serialNumber.isEmpty() ? QStringLiteral("noserial") : serialNumber;
    serial.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9._-]")), QStringLiteral("_"));
    const QString name = QStringLiteral("%1_%2_%3.json")
                             .arg(vendorId, 4, 16, QLatin1Char('0'))
                             .arg(productId, 4, 16, QLatin1Char('0'))
                             .arg(serial);
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("calibration/") + name);
}

bool Calibration::save(const QString &file, QString *error) const
{
    QDir().mkpath(QFileInfo(file).absolutePath());
    QSaveFile out(file);
    if (!out.open(QIODevice::WriteOnly)) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(file, out.errorString());
        return false;
    }
    out.write(QJsonDocument(toJson()).toJson());
    if (!out.commit()) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(file, out.errorString());
        return false;
    }
    return true;
}

Calibration Calibration::load(const QString &file)
{
    QFile in(file);
    if (!in.open(QIODevice::ReadOnly))
        throw InputError(file.toStdString(), "", in.errorString().toStdString());
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(in.readAll(), &parseError);
    if (parseError.error != QJsonParseError::NoError)
        throw InputError(file.toStdString(), "byte " + std::to_string(parseError.offset),
                         parseError.errorString().toStdString());
    return fromJson(document.object(), file);
}

} // namespace motiondex
