// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QDateTime>
#include <QString>

#include <vector>

class QPagedPaintDevice;

namespace motiondex::report {

// The verdict of one window of the new recording against the references.
struct ComparisonWindowLine
{
    int firstFrame = 1; // 1-based, inclusive
    int lastFrame = 1;
    QString verdict; // "match", "uncertain", "no-match"
    double score = 0.0;
    double threshold = 0.0;
    double falseAcceptRate = 0.0;
};

// One channel of the level-and-range profile (core/channel_difference.h, channelProfile).
struct ComparisonChannelLine
{
    QString channel;
    double difference = 0.0;
    double spread = 0.0;
    double deviations = 0.0;
};

// One comparison in the patient's trend: an earlier one from the library's
// history, or this one (`current`).
struct ComparisonTrendLine
{
    QDateTime when;
    QString take;
    int windows = 0; // or strides
    int matched = 0;
    double medianDeviations = 0.0;
    bool current = false;
    bool strides = false; // judged stride by stride, not in windows
    bool whole = false;   // judged as a whole recording: one verdict
};

struct ComparisonReport
{
    QString take;           // the new recording's file
    QString library;        // as the user named it
    QString referenceLabel; // the patient's references
    int references = 0;     // how many takes carry it
    QDateTime when;
    QString calibration; // how the windows' thresholds were calibrated (empty for a whole recording)
    std::vector<ComparisonWindowLine> windows;   // in time order; one for the whole recording
    std::vector<ComparisonChannelLine> channels; // in channel order
    std::vector<ComparisonTrendLine> trend;      // oldest first, this comparison last; empty without history
    bool strides = false;                        // each verdict is a gait cycle's, not a window's
};

// The therapist's report on A4 pages: the verdict counts, the score over time
// against the threshold, the per-channel difference profile, and its table.
void paintComparisonReport(QPagedPaintDevice &device, const ComparisonReport &report);

} // namespace motiondex::report
