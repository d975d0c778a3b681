// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QString>

namespace motiondex {

class MainWindow;

// motiondex --screenshots DIR: once the demo library is indexed, replays a
// demo gesture, records, runs a sweep, and grabs each view into DIR, then quits.
void takeScreenshots(MainWindow *window, const QString &dir);

} // namespace motiondex
