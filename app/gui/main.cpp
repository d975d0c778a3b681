// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// motiondex: the desktop application. Options, then the window; the
// benchmark and the screenshots drive the same window.
#include "benchmark.h"
#include "library_session.h"
#include "main_window.h"
#include "screenshots.h"
#include "translations.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>

#include <cstdio>

using namespace motiondex;

namespace {

void describeOptions(QCommandLineParser &parser)
{
    parser.setApplicationDescription(
        QStringLiteral("Capture, label and search motion: data-glove gestures and body motion capture."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("FILE"),
                                 QStringLiteral("A library (.motiondex) to open, and take files to import into it."),
                                 QStringLiteral("[FILE...]"));
    parser.addOption({QStringLiteral("library"), QStringLiteral("Open this library file."), QStringLiteral("file")});
    parser.addOption({QStringLiteral("screenshots"),
                      QStringLiteral("Save a screenshot of each view into dir and quit."), QStringLiteral("dir")});
    parser.addOption(
        {QStringLiteral("benchmark"), QStringLiteral("Measure responsiveness with 10,000 synthetic takes.")});
    parser.addOption(
        {QStringLiteral("json"), QStringLiteral("Write the benchmark figures to file."), QStringLiteral("file")});
    parser.addOption({QStringLiteral("takes"), QStringLiteral("Benchmark library size (default 10000)."),
                      QStringLiteral("n"), QStringLiteral("10000")});
    parser.addOption({QStringLiteral("play"),
                      QStringLiteral("Benchmark also the 3-D view playing this take file (BVH, ASF/AMC, C3D, .tsd)."),
                      QStringLiteral("file")});
}

void identify()
{
    QCoreApplication::setApplicationName(QStringLiteral("MotionDex"));
    QCoreApplication::setOrganizationName(QStringLiteral("MotionDex"));
    QCoreApplication::setApplicationVersion(QStringLiteral(MOTIONDEX_VERSION));
}

} // namespace

int main(int argc, char **argv)
{
    QElapsedTimer startup;
    startup.start();
    // --help and --version answer without a display: no QApplication for them.
    for (int i = 1; i < argc; ++i) {
        const QByteArray arg(argv[i]);
        if (arg == "--help" || arg == "-h" || arg == "--help-all" || arg == "--version" || arg == "-v") {
            QCoreApplication core(argc, argv);
            identify();
            QCommandLineParser parser;
            describeOptions(parser);
            parser.process(core); // prints and exits 0
            return 0;
        }
    }
    QApplication app(argc, argv);
    installTranslations(app);
    identify();
    QCommandLineParser parser;
    describeOptions(parser);
    parser.process(app);

    if (parser.isSet(QStringLiteral("benchmark"))) {
        const int status = runBenchmark(startup, parser.value(QStringLiteral("json")),
                                        parser.value(QStringLiteral("takes")).toInt(),
                                        parser.value(QStringLiteral("play")));
        LibrarySession::waitForClosedSessions();
        return status;
    }
    MainWindowOptions options;
    options.libraryPath = parser.value(QStringLiteral("library"));
    const bool screenshots = parser.isSet(QStringLiteral("screenshots"));
    if (screenshots) {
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
        if (!parser.positionalArguments().isEmpty())
            window.openFiles(parser.positionalArguments());
        if (screenshots)
            takeScreenshots(&window, parser.value(QStringLiteral("screenshots")));
        status = app.exec();
    }
    LibrarySession::waitForClosedSessions(); // closed libraries finish their last writes
    if (screenshots)
        QFile::remove(options.libraryPath);
    return status;
}
