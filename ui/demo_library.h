// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "synthetic_motion.h"

#include <QString>
#include <QStringList>

#include <utility>
#include <vector>

namespace motiondex {

// The embedded default: a library the application generates itself on first
// start (synthetic 22-channel glove gestures), and repetitions that are not in
// it to replay, so replay -> live matching works without any file.
SyntheticGestureOptions demoOptions();
std::vector<Take> demoLibraryTakes();
int demoClassCount();
// Two lessons of the demo's gestures (name, labels), so that the Practice
// tab's lessons show on first start.
std::vector<std::pair<QString, QStringList>> demoLessons();
// A repetition of class `classIndex` that the demo library does not contain.
Take demoReplayTake(int classIndex);

} // namespace motiondex
