// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "channel_difference.h"
#include "comparison_report.h"
#include "library_types.h"
#include "motion_index.h"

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
    QString error;                          // why there is no comparison (naming the file); empty when there is one

    int count(VerdictKind kind) const;
};

// `window` 0: the whole recording. Never throws; a recording that cannot be
// compared (another channel count, fewer frames than a window, no
// references) comes back with its error.
Comparison compareWithReferences(const MotionIndex &index, const Take &take, const QString &name,
                                 const QString &referenceLabel, const std::vector<Eigen::MatrixXd> &references,
                                 int window, int hop, const LibraryLayout &layout);

// The profile as CSV (channel, difference, spread, deviations), everything as
// JSON, and the printed report's lines.
QByteArray comparisonCsv(const Comparison &comparison);
QJsonObject comparisonJson(const Comparison &comparison);
report::ComparisonReport comparisonReport(const Comparison &comparison, const QString &library);

} // namespace motiondex

Q_DECLARE_METATYPE(motiondex::Comparison)
