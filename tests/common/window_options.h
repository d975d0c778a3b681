// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "main_window.h"

#include <QString>

// A main window for a test: on the library at `path`, without the demo library
// and without the user's settings (a test must not read or change them).
inline motiondex::MainWindowOptions testWindowOptions(const QString &path)
{
    motiondex::MainWindowOptions options;
    options.libraryPath = path;
    options.seedDemoLibrary = false;
    options.useSettings = false;
    return options;
}
