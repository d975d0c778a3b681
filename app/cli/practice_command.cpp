// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// practice LIBRARY ATTEMPT...: the teacher's practice session without a
// window. Each attempt file is graded against its target sign (by default the
// label its file name gives) with the library's calibrated verdict, and
// compared channel by channel with the target's references.
#include "cli_common.h"
#include "input_error.h"
#include "open_library.h"
#include "practice.h"
#include "query_export.h"
#include "take_moments.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QMap>

#include <map>
#include <optional>

namespace motiondex::cli {

namespace {

constexpr int kChannelsReported = 3;

QString number(double value)
{
    return QString::number(value, 'f', 4);
}

struct AttemptRow
{
    QString file;
    QString target;
    std::optional<PracticeGrade> grade;
    std::vector<ChannelDifference> channels; // most different first
    QString reason;                          // why it could not be graded, or the verdict's reason
};

bool writeCsv(const QString &path, const std::vector<AttemptRow> &rows, const LibraryLayout &layout)
{
    QString text = QStringLiteral(
        "file,target,verdict,matched_label,nearest_label,score,threshold,target_verdict,"
        "false_accept_rate");
    for (int i = 1; i <= kChannelsReported; ++i)
        text += QStringLiteral(",channel_%1,deviations_%1").arg(i);
    text += QStringLiteral(",reason\n");
    for (const AttemptRow &row : rows) {
        QStringList fields{csvField(row.file), csvField(row.target)};
        if (row.grade) {
            const PracticeGrade &g = *row.grade;
            fields << practiceOutcomeName(g.outcome) << csvField(QString::fromStdString(g.matchedLabel))
                   << csvField(g.nearest.empty() ? QString() : QString::fromStdString(g.nearest.front().label))
                   << number(g.targeted.score) << number(g.targeted.matchThreshold) << verdictKindName(g.targeted.kind)
                   << number(g.targeted.falseAcceptRate);
        } else {
            fields << QStringLiteral("error") << QString() << QString() << QString() << QString() << QString()
                   << QString();
        }
        for (int i = 0; i < kChannelsReported; ++i) {
            if (std::size_t(i) < row.channels.size())
                fields << csvField(layout.name(row.channels[std::size_t(i)].channel))
                       << number(row.channels[std::size_t(i)].deviations);
            else
                fields << QString() << QString();
        }
        fields << csvField(row.reason);
        text += fields.join(QLatin1Char(',')) + QLatin1Char('\n');
    }
    return writeFile(path, text.toUtf8());
}

QJsonArray rowsJson(const std::vector<AttemptRow> &rows, const LibraryLayout &layout)
{
    QJsonArray array;
    for (const AttemptRow &row : rows) {
        QJsonObject o{{"file", row.file}, {"target", row.target}, {"reason", row.reason}};
        if (row.grade) {
            const PracticeGrade &g = *row.grade;
            o["verdict"] = practiceOutcomeName(g.outcome);
            o["matched_label"] = QString::fromStdString(g.matchedLabel);
            o["target_verdict"] = verdictKindName(g.targeted.kind);
            o["score"] = g.targeted.score;
            o["threshold"] = g.targeted.matchThreshold;
            o["false_accept_rate"] = g.targeted.falseAcceptRate;
            o["best_verdict"] = QJsonObject{{"kind", verdictKindName(g.best.kind)},
                                            {"label", QString::fromStdString(g.best.label)},
                                            {"score", g.best.score},
                                            {"match_threshold", g.best.matchThreshold}};
            QJsonArray nearest;
            for (const Match &m : g.nearest)
                nearest.append(
                    QJsonObject{{"id", qint64(m.id)}, {"label", QString::fromStdString(m.label)}, {"psi", m.psi}});
            o["nearest"] = nearest;
        } else {
            o["verdict"] = "error";
        }
        QJsonArray channels;
        for (const ChannelDifference &c : row.channels)
            channels.append(QJsonObject{{"channel", layout.name(c.channel)},
                                        {"difference", c.difference},
                                        {"spread", c.spread},
                                        {"deviations", c.deviations}});
        o["channels"] = channels;
        array.append(o);
    }
    return array;
}

} // namespace

int runPractice(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addPositionalArgument("LIBRARY", "The library of reference takes (a .motiondex file).");
    parser.addPositionalArgument("ATTEMPT", "The attempt take files.", "ATTEMPT...");
    addLoadOptions(parser);
    parser.addOption({"target-from",
                      "Where an attempt's target comes from: name (its file name without the take number) or folder "
                      "(its folder's name) [name].",
                      "name|folder"});
    parser.addOption({"target", "Every attempt's target is LABEL (instead of --target-from).", "LABEL"});
    parser.addOption({"csv", "Write one row per attempt to OUT (required).", "OUT"});
    parser.addOption(
        {"json", "Also write the attempts, their verdicts and channel differences as JSON to OUT.", "OUT"});
    if (!parseSubcommand(parser, arguments,
                         "Grades each attempt file against its target with the library's calibrated verdict: match "
                         "(it was the target), wrong (it was confidently another label) or no-match (not recognised), "
                         "and names the channels that differed most from the target's references, in the references' "
                         "own spreads."))
        return parser.isSet("help") ? 0 : kExitUsage;
    QStringList args = parser.positionalArguments();
    if (args.size() < 2 || !parser.isSet("csv")) {
        err() << "usage: motiondex-cli practice LIBRARY ATTEMPT... [--target-from name|folder] [--target LABEL] "
                 "--csv OUT [--json OUT]\n";
        return kExitUsage;
    }
    auto load = loadOptionsFrom(parser);
    if (!load)
        return kExitUsage;
    if (parser.isSet("target-from")) {
        const QString from = parser.value("target-from");
        if (from != "name" && from != "folder") {
            err() << "error: --target-from is name or folder, got '" << from << "'\n";
            return kExitUsage;
        }
        load->labelSource = from == "name" ? LabelSource::FileName : LabelSource::Folder;
    }
    const QString libraryPath = args.takeFirst();
    if (!requireExisting(libraryPath))
        return kExitInput;
    OpenLibrary library(libraryPath);
    const std::shared_ptr<const MotionIndex> index = library.waitQueryable();
    if (!index)
        return kExitInput;
    LibrarySession &session = library.session();

    std::map<QString, std::vector<Eigen::MatrixXd>> references; // by target, fetched once
    std::vector<AttemptRow> rows;
    int failures = 0;
    QMap<QString, int> outcomes;
    for (const QString &file : args) {
        AttemptRow row;
        row.file = file;
        row.target = parser.isSet("target") ? parser.value("target")
                                            : QString::fromStdString(labelFor(file.toStdString(), *load));
        try {
            const Take take = loadTake(file.toStdString(), *load);
            if (take.frames.cols() != index->attributes())
                throw std::invalid_argument("the take has " + std::to_string(take.frames.cols())
                                            + " channels; the library's takes have "
                                            + session.layout().describe().toStdString());
            const PracticeGrade grade = gradeAttempt(*index, TakeMoments::of(take.frames), row.target.toStdString());
            row.reason = QString::fromStdString(grade.targeted.reason);
            if (!references.count(row.target)) {
                auto fetched = library.framesOfLabel(row.target);
                if (!fetched)
                    return kExitInput;
                references[row.target] = std::move(*fetched);
            }
            if (!references[row.target].empty())
                row.channels = channelDifferences(take.frames, references[row.target], index->normalisation());
            row.grade = grade;
        } catch (const InputError &error) {
            row.reason = QString::fromStdString(error.what());
        } catch (const std::invalid_argument &error) {
            row.reason = file + ": " + QString::fromStdString(error.what());
        }
        if (!row.grade) {
            ++failures;
            err() << "error: " << row.reason << "\n";
        }
        const QString outcome = row.grade ? practiceOutcomeName(row.grade->outcome) : "error";
        ++outcomes[outcome];
        out() << QStringLiteral("%1  target %2: %3").arg(file, row.target, outcome);
        if (row.grade && row.grade->outcome == PracticeOutcome::Wrong)
            out() << " (looked like " << QString::fromStdString(row.grade->matchedLabel) << ")";
        if (!row.channels.empty())
            out() << ", most different: " << session.layout().name(row.channels.front().channel);
        out() << "\n";
        rows.push_back(std::move(row));
    }
    out() << QStringLiteral("%1 attempts: %2 match, %3 wrong, %4 no-match, %5 not graded\n")
                 .arg(rows.size())
                 .arg(outcomes.value("match"))
                 .arg(outcomes.value("wrong"))
                 .arg(outcomes.value("no-match"))
                 .arg(outcomes.value("error"));
    if (!writeCsv(parser.value("csv"), rows, session.layout()))
        return kExitInput;
    if (parser.isSet("json") && !writeJson(parser.value("json"), rowsJson(rows, session.layout())))
        return kExitInput;
    return failures > 0 ? kExitInput : 0;
}

} // namespace motiondex::cli
