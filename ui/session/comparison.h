// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "channel_difference.h"
#include "comparison_report.h"
#include "library_types.h"
#include "motion_index.h"
#include "window_calibration.h"

#include <QByteArray>
#include <QJsonObject>
#include <QMetaType>
#include <QString>
#include <QStringList>

#include <vector>

namespace motiondex {

// The therapist's comparison of a new recording (a walk) with a label's
// reference takes (a patient's reference walks): the calibrated verdict of
// the whole recording or of each window, and the per-channel level-and-range
// profile (channelProfile). What `motiondex-cli compare` writes and the
// window's Compare tab shows; computed on the library's worker thread
// (LibrarySession::compareRecording).
struct ComparisonWindow
{
    int firstFrame = 1; // 1-based, inclusive
    int lastFrame = 1;
    Verdict verdict;

    QString frames() const { return QStringLiteral("%1–%2").arg(firstFrame).arg(lastFrame); }
};

struct Comparison
{
    QString take; // the recording's file, or what it was called
    QString referenceLabel;
    int references = 0;
    std::vector<ComparisonWindow> windows;  // in time order; one for the whole recording
    std::vector<ChannelDifference> profile; // in channel order
    QStringList channelNames;               // of `profile`
    // Windows are judged against thresholds calibrated on windows
    // (core/window_calibration.h); uncalibrated for a whole recording, or when
    // the library has no other label's takes long enough to cut into windows
    // (then the library's whole-take thresholds judge, and `calibrationNote` says so).
    WindowCalibration windowCalibration;
    QString calibrationNote; // how the windows' thresholds were calibrated, in words
    QString error;           // why there is no comparison (naming the file); empty when there is one

    int count(VerdictKind kind) const;
};

// `window` 0: the whole recording, judged by the library's own thresholds;
// otherwise each window, by `windows` (calibrateWindows for the same label and
// window length) when it is calibrated. Never throws; a recording that cannot
// be compared (another channel count, fewer frames than a window, no
// references) comes back with its error.
Comparison compareWithReferences(const MotionIndex &index, const Take &take, const QString &name,
                                 const QString &referenceLabel, const std::vector<Eigen::MatrixXd> &references,
                                 int window, int hop, const WindowCalibration *windows, const LibraryLayout &layout);

// The profile as CSV (channel, difference, spread, deviations), everything as
// JSON, and the printed report's lines.
QByteArray comparisonCsv(const Comparison &comparison);
QJsonObject comparisonJson(const Comparison &comparison);
report::ComparisonReport comparisonReport(const Comparison &comparison, const QString &library);

} // namespace motiondex

Q_DECLARE_METATYPE(motiondex::Comparison)
