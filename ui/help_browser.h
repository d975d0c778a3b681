// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QDialog>
#include <QUrl>

class QTextBrowser;

namespace motiondex {

// The user guide (docs/user-guide.md and its screenshots, built in as the
// resource qrc:/help), in a window of its own that stays open beside the main
// window: F1 shows it, a second F1 brings it to the front.
class HelpBrowser : public QDialog
{
    Q_OBJECT

public:
    explicit HelpBrowser(QWidget *parent = nullptr);

    static QUrl guideUrl();
    QTextBrowser *browser() const { return m_browser; }
    void showTop();

private:
    QTextBrowser *m_browser = nullptr;
};

} // namespace motiondex
