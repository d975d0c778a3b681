// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "channel_difference.h"
#include "comparison_report.h"
#include "library_types.h"
#include "motion_index.h"
#include "window_calibration.h"

#include <QByteArray>
#include <QDateTime>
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

// What the therapist asks: compare with the takes labelled `referenceLabel`,
// in windows of `window` frames every `hop` (0: the whole recording), or stride
// by stride when `gaitCycles` (core/gait_cycles.h; `window` is then ignored);
// `keep` adds the comparison to the library's history (session_records.h).
struct ComparisonQuestion
{
    QString referenceLabel;
    int window = 0;
    int hop = 0;
    bool keep = false;
    bool gaitCycles = false;
};

// One comparison as the library's history keeps it: what a trend over a
// patient's sessions needs.
struct ComparisonSummary
{
    QDateTime when; // UTC
    QString take;
    int window = 0;
    bool gaitCycles = false;
    int windows = 0; // or cycles
    int matched = 0;
    double medianScore = 0.0;
    double medianDeviations = 0.0; // of the profile's channels
    int channelsWithinSpread = 0;
    int channels = 0;

    double matchedShare() const { return windows ? double(matched) / double(windows) : 0.0; }
    bool isWholeRecording() const { return !gaitCycles && window == 0; } // one verdict, not windows
};

struct Comparison
{
    QString take; // the recording's file, or what it was called
    QString referenceLabel;
    int references = 0;
    int window = 0; // 0: the whole recording, or gait cycles
    int hop = 0;
    bool gaitCycles = false;
    int stride = 0;                         // with gaitCycles: the stride found, in frames
    QString strideChannel;                  // and the channel whose peaks cut it
    std::vector<ComparisonWindow> windows;  // in time order; one for the whole recording
    std::vector<ChannelDifference> profile; // in channel order
    QStringList channelNames;               // of `profile`
    // Windows are judged against thresholds calibrated on windows
    // (core/window_calibration.h); uncalibrated for a whole recording, or when
    // the library has no other label's takes long enough to cut into windows
    // (then the library's whole-take thresholds judge, and `calibrationNote` says so).
    WindowCalibration windowCalibration;
    QString calibrationNote; // how the windows' thresholds were calibrated, in words
    // The earlier comparisons with the same references, oldest first (the trend),
    // and whether this one was kept with them, in words.
    std::vector<ComparisonSummary> history;
    QString historyNote;
    bool kept = false; // this comparison was added to the history
    QString error;     // why there is no comparison (naming the file); empty when there is one

    int count(VerdictKind kind) const;
    ComparisonSummary summary(const QDateTime &when) const;
    // The earlier comparisons, then this one as of `now`: what the tab and the report show.
    std::vector<ComparisonSummary> trend(const QDateTime &now) const;
};

// The question's `window` 0: the whole recording, judged by the library's own
// thresholds; otherwise each window or gait cycle, by `pieces` (calibrateWindows
// or calibrateCycles for the same label and cut) when it is calibrated. Never
// throws; a recording that cannot be compared (another channel count, fewer
// frames than a window, no gait cycle found, no references) comes back with
// its error.
Comparison compareWithReferences(const MotionIndex &index, const Take &take, const QString &name,
                                 const ComparisonQuestion &question, const std::vector<Eigen::MatrixXd> &references,
                                 const WindowCalibration *pieces, const LibraryLayout &layout);

// The profile as CSV (channel, difference, spread, deviations), everything as
// JSON, and the printed report's lines.
QByteArray comparisonCsv(const Comparison &comparison);
QJsonObject comparisonJson(const Comparison &comparison);
report::ComparisonReport comparisonReport(const Comparison &comparison, const QString &library);

} // namespace motiondex

Q_DECLARE_METATYPE(motiondex::Comparison)
