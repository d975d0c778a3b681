// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QDialog>

namespace motiondex {

// The first-start welcome: what the demo library is and how to make one's
// own. Never modal (a first start under a test, the benchmark or the
// screenshots must not wait for a click); MainWindow shows it once, when the
// QSettings flag kShownKey is not yet set, and Help ▸ Welcome shows it again.
class WelcomeDialog : public QDialog
{
    Q_OBJECT

public:
    explicit WelcomeDialog(QWidget *parent = nullptr);

    static constexpr const char *kShownKey = "help/welcomeShown";
    static QString welcomeText();

signals:
    void guideRequested();
    void newLibraryRequested();
    void importRequested();
};

} // namespace motiondex
