// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "screenshots.h"

#include "demo_library.h"
#include "help_browser.h"
#include "library_panel.h"
#include "library_session.h"
#include "main_window.h"
#include "welcome_dialog.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QTableView>
#include <QTimer>

namespace motiondex {

void takeScreenshots(MainWindow *window, const QString &dir)
{
    QDir().mkpath(dir);
    auto grabAll = [window, dir] {
        const struct
        {
            MainWindow::Tab tab;
            const char *name;
        } views[] = {
            {MainWindow::LibraryTab, "library"},
            {MainWindow::RecordTab, "record-and-match"},
            {MainWindow::TraceTab, "traversal-trace"},
            {MainWindow::TuningTab, "tuning"},
        };
        for (const auto &v : views) {
            window->showTab(v.tab);
            QApplication::processEvents();
            window->grab().save(QDir(dir).filePath(QString::fromLatin1(v.name) + QStringLiteral(".png")));
        }
        // The help windows, for the user guide (which shows them itself).
        window->showTab(MainWindow::LibraryTab);
        window->showWelcome();
        QApplication::processEvents();
        window->welcomeDialog()->grab().save(QDir(dir).filePath(QStringLiteral("welcome.png")));
        window->welcomeDialog()->close();
        window->showUserGuide();
        window->helpBrowser()->resize(900, 700);
        QApplication::processEvents();
        window->helpBrowser()->grab().save(QDir(dir).filePath(QStringLiteral("user-guide.png")));
        window->helpBrowser()->close();
        window->stopSource();
        QApplication::quit();
    };
    auto started = std::make_shared<bool>(false);
    QObject::connect(window, &MainWindow::indexUpdated, window, [window, grabAll, started] {
        LibrarySession *s = window->session();
        if (*started || !s || s->summary().state != IndexSummary::State::UpToDate || s->summary().stats.takes == 0)
            return;
        *started = true;
        window->libraryPanel()->view()->selectRow(3);
        window->showTab(MainWindow::RecordTab);
        if (auto *combo = window->findChild<QComboBox *>(QStringLiteral("sourceCombo")))
            combo->setCurrentIndex(2);
        window->startReplay(demoReplayTake(2), true);
        QTimer::singleShot(1500, window, [window] { window->setRecording(true); });
        QTimer::singleShot(2600, window, [window] { window->setRecording(false); });
        QTimer::singleShot(3000, window, [window] { window->runSweep(); });
        QTimer::singleShot(9000, window, grabAll);
    });
}

} // namespace motiondex
