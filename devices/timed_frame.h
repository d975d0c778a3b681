// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QtGlobal>

#include <vector>

namespace motiondex {

// One sample of every channel of a source, stamped when it arrived.
struct TimedFrame
{
    qint64 timestampNs = 0;     // monotonicNowNs() at arrival; comparable across sources
    std::vector<double> values; // one value per channel, in channelNames() order
};

// Nanoseconds on the steady (monotonic) clock. Wall-clock time jumps with NTP
// and DST; samples must not.
qint64 monotonicNowNs();

} // namespace motiondex
