#include "application.h"

#include "benchmark.h"
#include "demo_library.h"
#include "main_window.h"
#include "match_model.h"

#include <QApplication>
#include <QComboBox>
#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QTableView>
#include <QTimer>

namespace motiondex {

namespace {

// Grabs each main view once the demo replay has produced a ranking.
void takeScreenshots(MainWindow *window, const QString &dir)
{
    QDir().mkpath(dir);
    auto grabAll = [window, dir] {
        const struct { MainWindow::Tab tab; const char *name; } views[] = {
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
        window->stopSource();
        QApplication::quit();
    };
    QObject::connect(window, &MainWindow::indexUpdated, window, [window, grabAll] {
        static bool started = false;
        if (started || window->indexSummary().stats.takes == 0)
            return;
        started = true;
        window->takeView()->selectRow(3);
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

} // namespace

int runApplication(int argc, char **argv)
{
    QElapsedTimer startup;
    startup.start();
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("MotionDex"));
    QApplication::setOrganizationName(QStringLiteral("MotionDex"));
    QApplication::setApplicationVersion(QStringLiteral(MOTIONDEX_VERSION));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Capture, label and search motion."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption library(QStringLiteral("library"), QStringLiteral("Open this library file."), QStringLiteral("file"));
    const QCommandLineOption screenshots(QStringLiteral("screenshots"), QStringLiteral("Save a screenshot of each view into dir and quit."), QStringLiteral("dir"));
    const QCommandLineOption benchmark(QStringLiteral("benchmark"), QStringLiteral("Measure responsiveness with 10,000 synthetic takes."));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Write the benchmark figures to file."), QStringLiteral("file"));
    const QCommandLineOption takes(QStringLiteral("takes"), QStringLiteral("Benchmark library size (default 10000)."), QStringLiteral("n"), QStringLiteral("10000"));
    parser.addOptions({library, screenshots, benchmark, json, takes});
    parser.process(app);

    if (parser.isSet(benchmark))
        return runBenchmark(startup, parser.value(json), parser.value(takes).toInt());

    MainWindowOptions options;
    options.libraryPath = parser.value(library);
    if (parser.isSet(screenshots)) {
        // A fresh demo library, and no settings of a real user touched. Not in
        // the output folder: the library label in the pictures would show
        // wherever the docs were checked out.
        const QString demoDir = QDir(QDir::tempPath()).filePath(QStringLiteral("motiondex-screenshots"));
        QDir().mkpath(demoDir);
        options.libraryPath = QDir(demoDir).filePath(QStringLiteral("demo.motiondex"));
        QFile::remove(options.libraryPath);
        options.useSettings = false;
        options.seedDemoLibrary = true;
    }
    int status = 0;
    {
        MainWindow window(options);
        window.show();
        if (parser.isSet(screenshots))
            takeScreenshots(&window, parser.value(screenshots));
        status = app.exec();
    }
    if (parser.isSet(screenshots))
        QFile::remove(options.libraryPath); // after the window (and its worker's SQLite connection) is gone
    return status;
}

} // namespace motiondex
