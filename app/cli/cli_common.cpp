// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "cli_common.h"

#include "input_error.h"
#include "library_derivation.h"
#include "pdf_report.h"

#include <QFile>
#include <QJsonDocument>
#include <QTextStream>

#include <cmath>
#include <map>

namespace motiondex::cli {

QTextStream &out()
{
    static QTextStream stream(stdout);
    return stream;
}

QTextStream &err()
{
    static QTextStream stream(stderr);
    return stream;
}

void addIndexOptions(QCommandLineParser &parser, bool listsAllowed)
{
    const QString list = listsAllowed ? QStringLiteral(" (a comma list runs a sweep)") : QString();
    parser.addOption({"levels", "Tree levels = feature components" + list + " [9].", "N", "9"});
    parser.addOption({"epsilon", "Entry interval factor ε" + list + " [1.0].", "E", "1.0"});
    parser.addOption({"delta", "δ estimator: max (the paper's largest same-label spread) or quantile:Q [max].",
                      "max|quantile:Q", "max"});
    parser.addOption(
        {"delta-override", "Set δ of one level by hand, LEVEL=VALUE with LEVEL from 1 (repeatable).", "LEVEL=VALUE"});
    parser.addOption({"max-entries", "Maximum entries per tree node [256].", "M", "256"});
    parser.addOption({"k", "Singular vectors Psi compares [6].", "K", "6"});
    parser.addOption({"replication-cap",
                      "Materialise tree levels while a take is copied into at most R buckets on "
                      "average [256]; a huge R gives the paper's full tree where memory allows.",
                      "R", "256"});
    parser.addOption(
        {"memory-per-take", "Index memory budget in bytes per take, on top of 32 MiB [8192].", "BYTES", "8192"});
    const IndexParams defaults;
    parser.addOption(
        {"normalise",
         QStringLiteral("Input normalisation: none (the paper: raw values), channels (each channel "
                        "standardised with the library's mean and spread) or centred (each take centred on "
                        "its own means, channels scaled by the library's within-take spread) or centred-scaled "
                        "(centred, then each channel also scaled by its spread in the take, floored at %2 "
                        "library spreads) [%1; none when most takes are body capture: BVH, ASF/AMC, C3D, TRC, "
                        "MVNX].")
             .arg(normalisationName(defaults.normalisation))
             .arg(kTakeScaleFloor),
         "none|channels|centred|centred-scaled", normalisationName(defaults.normalisation)});
    parser.addOption({"search",
                      QStringLiteral("exact (the full scan's top-k, found through a proven bound), tree (the paper's "
                                     "one-path tree search) or scan (Psi against every take) [%1].")
                          .arg(searchModeName(defaults.search)),
                      "exact|tree|scan", searchModeName(defaults.search)});
    parser.addOption(
        {"bound-vectors",
         QStringLiteral("Exact search: how many singular vectors its bound looks at [%1].").arg(defaults.boundVectors),
         "M", QString::number(defaults.boundVectors)});
    parser.addOption({"bound-components",
                      QStringLiteral("Exact search: components of each bounded vector's projection [%1].")
                          .arg(defaults.boundComponents),
                      "R", QString::number(defaults.boundComponents)});
    parser.addOption({"dtw-rerank",
                      QStringLiteral("The second opinion on the label: reorder the search's N best matches by "
                                     "dynamic time warping on the normalised frames; the verdict then judges "
                                     "the label it puts first (0: Psi's order) [%1].")
                          .arg(defaults.dtwRerank),
                      "N", QString::number(defaults.dtwRerank)});
    parser.addOption({"dtw-band",
                      QStringLiteral("The Sakoe-Chiba band of --dtw-rerank, as a share of the longer take [%1].")
                          .arg(defaults.dtwBand),
                      "B", QString::number(defaults.dtwBand)});
    parser.addOption({"dtw-rates",
                      QStringLiteral("The weight of each channel's rate of change beside its value in --dtw-rerank's "
                                     "DTW, the rates scaled to the library's spread (0: the values alone) [%1].")
                          .arg(defaults.dtwRateWeight),
                      "W", QString::number(defaults.dtwRateWeight)});
    parser.addOption({"far",
                      QStringLiteral("The verdict's false-accept rate: the share of wrong answers a \"match\" "
                                     "may let through, calibrated on the library [%1].")
                          .arg(defaults.verdict.falseAcceptRate),
                      "RATE", QString::number(defaults.verdict.falseAcceptRate)});
    parser.addOption({"uncertain-far",
                      QStringLiteral("The false-accept rate below which a verdict is \"uncertain\" "
                                     "rather than \"no match\" [%1].")
                          .arg(defaults.verdict.uncertainRate),
                      "RATE", QString::number(defaults.verdict.uncertainRate)});
    parser.addOption({"verdict-score",
                      QStringLiteral("What the verdict scores: psi, margin (Psi minus the best other "
                                     "label's), ratio (how many times closer than the best other "
                                     "label) or ratio-dtw (the lesser of that ratio and DTW's over "
                                     "Psi's 10 best matches) [%1].")
                          .arg(verdictScoreName(defaults.verdict.score)),
                      "psi|margin|ratio|ratio-dtw", verdictScoreName(defaults.verdict.score)});
}

void addLoadOptions(QCommandLineParser &parser)
{
    parser.addOption({"label-from",
                      "Where a take's label comes from: name (file name without its take number) "
                      "or folder (the parent folder) [name].",
                      "name|folder", "name"});
    parser.addOption(
        {"alias", "Treat label FROM as TO (repeatable), e.g. her=his_hers for Auslan tctodd1.", "FROM=TO"});
    parser.addOption({"rate", "Frame rate of formats that carry none (delimited text) [100].", "HZ", "100"});
    parser.addOption(
        {"columns", "Delimited text: the zero-based columns to keep, e.g. 0,1,5 [all but a label column].", "LIST"});
    parser.addOption(
        {"attributes",
         "Skeletal formats (BVH, ASF/AMC; MVNX: positions only): joint positions or joint angles [positions].",
         "positions|angles", "positions"});
    parser.addOption({"no-root-relative",
                      "Skeletal and marker formats (C3D, TRC): keep world positions instead of root-relative ones."});
    parser.addOption({"no-align-heading", "Skeletal formats and MVNX: do not turn the first frame's heading to zero."});
    parser.addOption({"no-scale-height", "Skeletal formats and MVNX: do not divide positions by the body's height."});
    parser.addOption({"resample", "Resample every take to HZ frames per second [keep the file's rate].", "HZ"});
    parser.addOption({"no-fill-gaps", "C3D, TRC: a missing marker is an error instead of being interpolated."});
    parser.addOption({"c3d",
                      "C3D: read the 3D points (markers) or the analog channels (force plates, EMG) at their own "
                      "rate [points].",
                      "points|analog", "points"});
}

std::optional<WindowCut> windowCutFrom(const QCommandLineParser &parser)
{
    if (!parser.isSet("window"))
        return WindowCut{};
    const auto w = intList(parser.value("window"), "window");
    const auto h = parser.isSet("hop") ? intList(parser.value("hop"), "hop") : w;
    if (!w || !h)
        return std::nullopt;
    if (w->size() != 1 || h->size() != 1 || w->front() < 2) {
        err() << "error: --window needs one length of at least 2 frames, --hop one step of at least 1\n";
        return std::nullopt;
    }
    return WindowCut{w->front(), h->front()};
}

std::optional<std::vector<int>> intList(const QString &text, const char *what)
{
    std::vector<int> values;
    for (const QString &part : text.split(',', Qt::SkipEmptyParts)) {
        bool ok = false;
        const int v = part.trimmed().toInt(&ok);
        if (!ok || v < 1) {
            err() << "error: --" << what << " wants whole numbers ≥ 1, got '" << part << "'\n";
            return std::nullopt;
        }
        values.push_back(v);
    }
    if (values.empty()) {
        err() << "error: --" << what << " is empty\n";
        return std::nullopt;
    }
    return values;
}

std::optional<std::vector<double>> doubleList(const QString &text, const char *what)
{
    std::vector<double> values;
    for (const QString &part : text.split(',', Qt::SkipEmptyParts)) {
        bool ok = false;
        const double v = part.trimmed().toDouble(&ok);
        if (!ok || !(v > 0) || !std::isfinite(v)) {
            err() << "error: --" << what << " wants positive numbers, got '" << part << "'\n";
            return std::nullopt;
        }
        values.push_back(v);
    }
    if (values.empty()) {
        err() << "error: --" << what << " is empty\n";
        return std::nullopt;
    }
    return values;
}

void chooseNormalisation(const QCommandLineParser &parser, IndexParams &params, const std::vector<Take> &takes)
{
    if (parser.isSet("normalise"))
        return;
    std::vector<std::string_view> sources;
    sources.reserve(takes.size());
    for (const Take &take : takes)
        sources.push_back(take.source);
    params.normalisation = defaultNormalisationFor(sources);
}

std::optional<IndexParams> indexParamsFrom(const QCommandLineParser &parser)
{
    IndexParams params;
    const auto levels = intList(parser.value("levels"), "levels");
    const auto epsilon = doubleList(parser.value("epsilon"), "epsilon");
    const auto entries = intList(parser.value("max-entries"), "max-entries");
    const auto k = intList(parser.value("k"), "k");
    if (!levels || !epsilon || !entries || !k)
        return std::nullopt;
    params.levels = levels->front();
    params.epsilon = epsilon->front();
    params.maxEntriesPerNode = std::min(entries->front(), 65535);
    params.psiK = k->front();
    const auto cap = doubleList(parser.value("replication-cap"), "replication-cap");
    if (!cap)
        return std::nullopt;
    params.maxMeanReplication = cap->front();
    const auto budget = doubleList(parser.value("memory-per-take"), "memory-per-take");
    if (!budget)
        return std::nullopt;
    params.memoryBudgetPerTake = std::size_t(std::min(budget->front(), 1e15));
    const QString delta = parser.value("delta");
    if (delta == "max") {
        params.delta.estimator = DeltaEstimator::LargestSpread;
    } else if (delta.startsWith("quantile:")) {
        bool ok = false;
        params.delta.estimator = DeltaEstimator::Quantile;
        params.delta.quantile = delta.mid(9).toDouble(&ok);
        if (!ok || params.delta.quantile < 0 || params.delta.quantile > 1) {
            err() << "error: --delta quantile:Q wants Q in [0,1], got '" << delta.mid(9) << "'\n";
            return std::nullopt;
        }
    } else {
        err() << "error: --delta is max or quantile:Q, got '" << delta << "'\n";
        return std::nullopt;
    }
    const auto normalisation = parseNormalisation(parser.value("normalise").toStdString());
    if (!normalisation) {
        err() << "error: --normalise is none, channels, centred or centred-scaled, got '" << parser.value("normalise")
              << "'\n";
        return std::nullopt;
    }
    params.normalisation = *normalisation;
    const auto boundVectors = intList(parser.value("bound-vectors"), "bound-vectors");
    const auto boundComponents = intList(parser.value("bound-components"), "bound-components");
    if (!boundVectors || !boundComponents)
        return std::nullopt;
    params.boundVectors = boundVectors->front();
    params.boundComponents = boundComponents->front();
    const auto search = parseSearchMode(parser.value("search").toStdString());
    if (!search) {
        err() << "error: --search is exact, tree or scan, got '" << parser.value("search") << "'\n";
        return std::nullopt;
    }
    params.search = *search;
    bool rerankOk = false, bandOk = false, ratesOk = false;
    params.dtwRerank = parser.value("dtw-rerank").toInt(&rerankOk);
    params.dtwBand = parser.value("dtw-band").toDouble(&bandOk);
    params.dtwRateWeight = parser.value("dtw-rates").toDouble(&ratesOk);
    if (!rerankOk || params.dtwRerank < 0 || params.dtwRerank > IndexParams::kMaxDtwRerank || !bandOk
        || !(params.dtwBand >= 0.0 && params.dtwBand <= 1.0) || !ratesOk
        || !(params.dtwRateWeight >= 0.0 && params.dtwRateWeight <= IndexParams::kMaxDtwRateWeight)) {
        err() << "error: --dtw-rerank wants a whole number from 0 to " << IndexParams::kMaxDtwRerank
              << ", --dtw-band a share in [0, 1] and --dtw-rates a weight from 0 to " << IndexParams::kMaxDtwRateWeight
              << "\n";
        return std::nullopt;
    }
    bool farOk = false, uncertainOk = false;
    params.verdict.falseAcceptRate = parser.value("far").toDouble(&farOk);
    params.verdict.uncertainRate = parser.value("uncertain-far").toDouble(&uncertainOk);
    if (!farOk || !uncertainOk || !(params.verdict.falseAcceptRate >= 0) || !(params.verdict.falseAcceptRate <= 1)
        || !(params.verdict.uncertainRate >= params.verdict.falseAcceptRate) || !(params.verdict.uncertainRate <= 1)) {
        err() << "error: --far and --uncertain-far want rates with 0 ≤ far ≤ uncertain-far ≤ 1\n";
        return std::nullopt;
    }
    if (!parseVerdictScore(parser.value("verdict-score").toStdString(), params.verdict.score)) {
        err() << "error: --verdict-score is psi, margin, ratio or ratio-dtw, got '" << parser.value("verdict-score")
              << "'\n";
        return std::nullopt;
    }
    for (const QString &item : parser.values("delta-override")) {
        const auto parts = item.split('=');
        bool levelOk = false, valueOk = false;
        const int level = parts.size() == 2 ? parts[0].toInt(&levelOk) : 0;
        const double value = parts.size() == 2 ? parts[1].toDouble(&valueOk) : 0.0;
        if (!levelOk || !valueOk || level < 1 || !(value >= 0) || !std::isfinite(value)) {
            err() << "error: --delta-override wants LEVEL=VALUE (level from 1, δ ≥ 0), got '" << item << "'\n";
            return std::nullopt;
        }
        params.delta.overrides[level - 1] = value;
    }
    return params;
}

std::optional<LoadOptions> loadOptionsFrom(const QCommandLineParser &parser)
{
    LoadOptions options;
    const QString from = parser.value("label-from");
    if (from == "name") {
        options.labelSource = LabelSource::FileName;
    } else if (from == "folder") {
        options.labelSource = LabelSource::Folder;
    } else {
        err() << "error: --label-from is name or folder, got '" << from << "'\n";
        return std::nullopt;
    }
    for (const QString &alias : parser.values("alias")) {
        const auto parts = alias.split('=');
        if (parts.size() != 2 || parts[0].isEmpty() || parts[1].isEmpty()) {
            err() << "error: --alias wants FROM=TO, got '" << alias << "'\n";
            return std::nullopt;
        }
        options.labelAliases[parts[0].toStdString()] = parts[1].toStdString();
    }
    const auto rate = doubleList(parser.value("rate"), "rate");
    if (!rate)
        return std::nullopt;
    options.read.defaultFrameRate = rate->front();
    if (parser.isSet("columns")) {
        for (const QString &part : parser.value("columns").split(',', Qt::SkipEmptyParts)) {
            bool ok = false;
            const int column = part.trimmed().toInt(&ok);
            if (!ok || column < 0) {
                err() << "error: --columns wants zero-based column numbers, got '" << part << "'\n";
                return std::nullopt;
            }
            options.read.columns.push_back(column);
        }
    }
    const QString attributes = parser.value("attributes");
    if (attributes != "positions" && attributes != "angles") {
        err() << "error: --attributes is positions or angles, got '" << attributes << "'\n";
        return std::nullopt;
    }
    options.read.skeletal = attributes == "angles" ? SkeletalAttributes::JointAngles
                                                   : SkeletalAttributes::JointPositions;
    options.read.rootRelative = !parser.isSet("no-root-relative");
    options.read.alignHeading = !parser.isSet("no-align-heading");
    options.read.scaleByHeight = !parser.isSet("no-scale-height");
    options.read.fillGaps = !parser.isSet("no-fill-gaps");
    const QString c3d = parser.value("c3d");
    if (c3d != "points" && c3d != "analog") {
        err() << "error: --c3d is points or analog, got '" << c3d << "'\n";
        return std::nullopt;
    }
    options.read.c3dContent = c3d == "analog" ? C3dContent::Analog : C3dContent::Points;
    if (parser.isSet("resample")) {
        const auto resample = doubleList(parser.value("resample"), "resample");
        if (!resample)
            return std::nullopt;
        options.read.resampleRate = resample->front();
    }
    return options;
}

std::optional<Take> loadTakeReporting(const QString &file, const LoadOptions &options)
{
    try {
        return loadTake(file.toStdString(), options);
    } catch (const InputError &error) {
        err() << "error: " << error.what() << "\n";
        return std::nullopt;
    }
}

LoadedLibrary loadLibraryReporting(const QString &folder, const LoadOptions &options)
{
    LoadedLibrary library = loadTakes(folder.toStdString(), options);
    // One library shares one attribute count: keep the most common one.
    std::map<Eigen::Index, std::size_t> counts;
    for (const auto &take : library.takes)
        ++counts[take.attributeCount()];
    if (counts.size() > 1) {
        const auto majority = std::max_element(counts.begin(), counts.end(), [](const auto &a, const auto &b) {
                                  return a.second < b.second;
                              })->first;
        std::vector<Take> kept;
        for (auto &take : library.takes) {
            if (take.attributeCount() == majority)
                kept.push_back(std::move(take));
            else
                library.failures.push_back({take.source, take.source + ": has " + std::to_string(take.attributeCount())
                                                             + " attributes; the library's takes have "
                                                             + std::to_string(majority)});
        }
        library.takes = std::move(kept);
    }
    if (!library.failures.empty()) {
        err() << "skipped " << library.failures.size() << " file(s):\n";
        for (const auto &failure : library.failures)
            err() << "  " << QString::fromStdString(failure.reason) << "\n";
    }
    err().flush();
    return library;
}

MotionIndex buildFolderIndex(const std::vector<Take> &takes, const IndexParams &params)
{
    std::vector<TakeMoments> moments;
    for (const Take &take : takes)
        moments.push_back(TakeMoments::of(take.frames));
    DerivationInput input;
    input.count = takes.size();
    input.moments = [&](std::size_t i) { return moments[i]; };
    input.id = [](std::size_t i) { return std::int64_t(i); };
    input.label = [&](std::size_t i) { return takes[i].label; };
    input.frames = [&](std::size_t i) { return framesForIndex(takes[i].frames); };
    DerivationResult derived = deriveIndex(input, params);
    for (const auto &[i, reason] : derived.unindexed)
        err() << "note: " << QString::fromStdString(takes[i].source)
              << " is left out: " << QString::fromStdString(reason) << "\n";
    return std::move(derived.index);
}

QString dtwCell(const Match &match)
{
    return match.dtw ? QString::number(*match.dtw, 'f', 4) : QStringLiteral("-");
}

QString verdictLine(const Verdict &v)
{
    QString line = "verdict: " + QString::fromUtf8(verdictKindName(v.kind))
                   + (v.label.empty() ? QString() : " \"" + QString::fromStdString(v.label) + "\"")
                   + QStringLiteral(" (score %1; match needs %2; false-accept rate at this score %3%")
                         .arg(v.score, 0, 'f', 3)
                         .arg(v.matchThreshold, 0, 'f', 3)
                         .arg(100 * v.falseAcceptRate, 0, 'f', 1);
    if (std::isfinite(v.dtwRatio))
        line += QStringLiteral("; the lesser of Psi's ratio %1 and DTW's %2")
                    .arg(v.psiRatio, 0, 'f', 3)
                    .arg(v.dtwRatio, 0, 'f', 3);
    return line + ")\n";
}

QString secondOpinionLine(const QueryResult &result)
{
    if (result.dtwReordered == 0 || result.matches.empty())
        return {};
    const QString first = QString::fromStdString(result.matches.front().label);
    const QString psiFirst = QString::fromStdString(result.psiTopLabel);
    return QStringLiteral("second opinion: DTW reordered the %1 best matches; ").arg(result.dtwReordered)
           + (!result.dtwChangedFirst()
                  ? QStringLiteral("Psi's first label, \"%1\", stays first\n").arg(first)
                  : QStringLiteral("it puts \"%1\" first, Psi put \"%2\"\n").arg(first, psiFirst));
}

bool writeFile(const QString &path, const QByteArray &bytes)
{
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) || file.write(bytes) < 0) {
        err() << "error: cannot write " << path << ": " << file.errorString() << "\n";
        return false;
    }
    return true;
}

bool writePdf(const QString &path, const QString &title, const std::function<void(QPagedPaintDevice &)> &paint)
{
    const QString error = report::writePdf(path, title, paint);
    if (!error.isEmpty())
        err() << "error: " << error << "\n";
    return error.isEmpty();
}

bool writeJson(const QString &path, const QJsonArray &rows)
{
    return writeFile(path, QJsonDocument(rows).toJson());
}

bool writeJson(const QString &path, const QJsonObject &object)
{
    return writeFile(path, QJsonDocument(object).toJson());
}

namespace {
QString g_commandName;
}

void setCommandName(const QString &name)
{
    g_commandName = name;
}

QString helpTextOf(const QCommandLineParser &parser)
{
    // QCommandLineParser names the program by the path it was started with; a
    // subcommand's usage line names the program and the subcommand.
    QString text = parser.helpText();
    const QString usage = QStringLiteral("Usage: ");
    if (const qsizetype end = text.indexOf(QLatin1Char(' '), usage.size()); text.startsWith(usage) && end > 0)
        text.replace(usage.size(), end - usage.size(), QStringLiteral("motiondex-cli ") + g_commandName);
    return text;
}

bool parseSubcommand(QCommandLineParser &parser, const QStringList &arguments, const QString &description)
{
    parser.setApplicationDescription(description);
    const QCommandLineOption help({"h", "help"}, "Show this help.");
    parser.addOption(help);
    if (!parser.parse(arguments)) {
        err() << "error: " << parser.errorText() << "\n\n" << helpTextOf(parser);
        return false;
    }
    if (parser.isSet(help)) {
        out() << helpTextOf(parser);
        out().flush();
        return false;
    }
    return true;
}

} // namespace motiondex::cli
