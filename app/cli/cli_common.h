// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "motion_index.h"
#include "take_loader.h"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <optional>
#include <vector>

class QPagedPaintDevice;

namespace motiondex::cli {

// Options shared by the subcommands that build an index or load takes.
void addIndexOptions(QCommandLineParser &parser, bool listsAllowed);
void addLoadOptions(QCommandLineParser &parser);

// Parses what addIndexOptions added; on a bad value prints why and returns nullopt.
std::optional<IndexParams> indexParamsFrom(const QCommandLineParser &parser);
// Unless --normalise was given: the default for the kind of the takes (defaultNormalisationFor).
void chooseNormalisation(const QCommandLineParser &parser, IndexParams &params, const std::vector<Take> &takes);
std::optional<LoadOptions> loadOptionsFrom(const QCommandLineParser &parser);
std::optional<std::vector<int>> intList(const QString &text, const char *what);

// --window N [--hop H] (H defaults to N) of eval, bench and compare: {0, 0}
// when --window is not given; nothing, after saying why, unless both are one
// number (a window of at least 2 frames).
struct WindowCut
{
    int window = 0;
    int hop = 0;
};
std::optional<WindowCut> windowCutFrom(const QCommandLineParser &parser);
std::optional<std::vector<double>> doubleList(const QString &text, const char *what);

// One take file; nothing (after printing the InputError: file, place, reason) when it cannot be read.
std::optional<Take> loadTakeReporting(const QString &file, const LoadOptions &options);

// Loads a folder, prints what was skipped and why (to stderr), and keeps only
// the takes with the majority attribute count (a library shares one).
LoadedLibrary loadLibraryReporting(const QString &folder, const LoadOptions &options);

// The index over takes loaded from a folder, as a library would derive it:
// the normalisation fitted on the takes, then Z, δ, the trees and the
// verdict's calibration. Take ids are their positions. Throws std::invalid_argument.
MotionIndex buildFolderIndex(const std::vector<Take> &takes, const IndexParams &params);

// Writes a file whole; prints why and returns false when it cannot.
// A match table's DTW column: the distance where the second opinion
// (IndexParams::dtwRerank) measured one, "-" elsewhere.
QString dtwCell(const Match &match);
// What the second opinion did, on one line ending in a newline; empty when it did not run.
// The verdict as `query` and `library query` print it, ending in a newline.
QString verdictLine(const Verdict &verdict);
QString secondOpinionLine(const QueryResult &result);

bool writeFile(const QString &path, const QByteArray &bytes);
// Writes a JSON array or object to a file, as writeFile.
bool writeJson(const QString &path, const QJsonArray &rows);
bool writeJson(const QString &path, const QJsonObject &object);
// Writes a printed report (ui/report: the pages `paint` lays out) as a PDF
// file, as writeFile. Needs the QGuiApplication main() makes for --pdf.
bool writePdf(const QString &path, const QString &title, const std::function<void(QPagedPaintDevice &)> &paint);

// The subcommand being run ("info", "bench hostile"), for its usage line.
void setCommandName(const QString &name);
// The parser's help with the usage line naming "motiondex-cli <subcommand>".
QString helpTextOf(const QCommandLineParser &parser);
// Subcommand parsing with --help, as QCommandLineParser does for a program.
bool parseSubcommand(QCommandLineParser &parser, const QStringList &arguments, const QString &description);

int runEval(const QStringList &arguments);
int runQuery(const QStringList &arguments);
int runBench(const QStringList &arguments);
int runHostileBench(const QStringList &arguments);
int runStoreBench(const QStringList &arguments);
int runInfo(const QStringList &arguments);
int runLibrary(const QStringList &arguments);
int runPractice(const QStringList &arguments);
int runCompare(const QStringList &arguments);
int runSegment(const QStringList &arguments);

QTextStream &out();
QTextStream &err();

} // namespace motiondex::cli
