// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <vector>

namespace motiondex {

// Per-channel range captured while the user moves through every pose (fist,
// open hand, ...), mapping raw values onto an output range: 0..1 by default,
// or degrees (e.g. 0..90 for a finger joint). Saved per device as JSON.
class Calibration
{
public:
    struct Channel
    {
        QString name;
        double rawMinimum = 0.0;
        double rawMaximum = 0.0;
        double outputMinimum = 0.0; // what rawMinimum maps to
        double outputMaximum = 1.0; // what rawMaximum maps to
        bool captured = false;      // rawMinimum/rawMaximum hold observed values
    };

    Calibration() = default;
    explicit Calibration(const QStringList &channelNames);

    // Capture: the range grows to include every frame given to capture().
    void beginCapture();
    void capture(const double *values, std::size_t count);
    void capture(const std::vector<double> &values) { capture(values.data(), values.size()); }
    void endCapture() { m_capturing = false; }
    bool isCapturing() const { return m_capturing; }

    std::size_t channelCount() const { return m_channels.size(); }
    const Channel &channel(std::size_t index) const { return m_channels.at(index); }
    void setRawRange(std::size_t index, double minimum, double maximum);
    void setOutputRange(std::size_t index, double minimum, double maximum);
    void setDegrees(std::size_t index, double degreesAtMinimum, double degreesAtMaximum)
    {
        setOutputRange(index, degreesAtMinimum, degreesAtMaximum);
    }

    // Linear map, clamped to the output range. A channel whose range is
    // empty (never moved) maps to its output minimum.
    double apply(std::size_t index, double raw) const;
    void applyInPlace(double *values, std::size_t count) const;
    std::vector<double> apply(const std::vector<double> &values) const;

    QJsonObject toJson() const;
    // Throws InputError naming `origin` and the field.
    static Calibration fromJson(const QJsonObject &json, const QString &origin);

    // <AppDataLocation>/calibration/<vid>_<pid>_<serial>.json (4-digit hex
    // ids; serial "noserial" when the device has none, unsafe characters
    // replaced).
    static QString defaultFile(quint16 vendorId, quint16 productId, const QString &serialNumber);
    bool save(const QString &file, QString *error = nullptr) const;
    static Calibration load(const QString &file); // throws InputError

private:
    std::vector<Channel> m_channels;
    bool m_capturing = false;
};

} // namespace motiondex
