// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QDir>
#include <QString>
#include <QTest>

// The public recordings beside the checkout (../shared/data). Tests that need
// them skip with a message when they are absent, except under CI (CI=true),
// where their absence is a failure.
inline QString sharedDataPath(const QString &relative = QString())
{
    return QDir(QStringLiteral(MOTIONDEX_SHARED_DATA)).filePath(relative);
}

#define MOTIONDEX_REQUIRE_SHARED_DATA(relative)                                                   \
    do {                                                                                          \
        if (!QFileInfo::exists(sharedDataPath(relative))) {                                      \
            if (qEnvironmentVariable("CI") == QLatin1String("true"))                              \
                QFAIL(qPrintable(QStringLiteral("shared data missing under CI: ") + sharedDataPath(relative))); \
            QSKIP(qPrintable(QStringLiteral("shared data not found: ") + sharedDataPath(relative))); \
        }                                                                                         \
    } while (false)
