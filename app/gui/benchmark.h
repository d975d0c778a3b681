// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QElapsedTimer>
#include <QString>

namespace motiondex {

// motiondex --benchmark: start-up, event-loop gaps during enroll and rebuild
// of a large synthetic library, and live matching of a 100 Hz 22-channel
// stream; with playFile, the 3-D view playing that take. Prints a table;
// writes JSON when jsonFile is given. Needs a running QApplication.
int runBenchmark(const QElapsedTimer &sinceProcessStart, const QString &jsonFile, int takeCount,
                 const QString &playFile);

} // namespace motiondex
