// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// library create|import|list|query|remove|relabel|lesson|check|configure LIBRARY ...: a
// library file or server database through the same session code as the desktop application
// (same import batching, same layout rule, same re-derivation of the index).
#include "cli_common.h"
#include "library_location.h"
#include "library_session.h"
#include "open_library.h"
#include "query_export.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <functional>
#include <memory>

namespace motiondex::cli {

namespace {

QJsonObject takeJson(const TakeInfo &t)
{
    QJsonObject o;
    o["id"] = t.id;
    o["label"] = t.label;
    o["performer"] = t.performer;
    o["source"] = t.source;
    o["frames"] = t.frames;
    o["channels"] = t.attributes;
    o["frame_rate"] = t.frameRate;
    o["created"] = t.created.toString(Qt::ISODate);
    o["indexed"] = t.indexed;
    o["reason"] = t.reason;
    return o;
}

std::optional<QList<qint64>> idsFrom(const QStringList &args)
{
    QList<qint64> ids;
    for (const QString &arg : args) {
        bool ok = false;
        const qint64 id = arg.toLongLong(&ok);
        if (!ok || id < 1) {
            err() << "error: '" << arg << "' is not a take id (a whole number ≥ 1)\n";
            return std::nullopt;
        }
        ids << id;
    }
    return ids;
}

bool unknownIds(LibrarySession &session, const QList<qint64> &ids)
{
    QStringList missing;
    for (qint64 id : ids)
        if (session.takes()->rowOf(id) < 0 && session.takes()->labelOf(id).isNull())
            missing << QString::number(id);
    if (missing.isEmpty())
        return false;
    err() << "error: the library " << session.path() << " has no take " << missing.join(", ") << "\n";
    return true;
}

int create(const QStringList &args)
{
    if (args.size() != 1) {
        err() << "usage: motiondex-cli library create LIBRARY   (a FILE, or postgresql://user@host:port/database)\n";
        return kExitUsage;
    }
    // A server's database is made by its administrator (createdb); `create` gives an empty one the schema.
    if (!isServerLocation(args[0]) && QFileInfo::exists(args[0])) {
        err() << "error: " << args[0] << " already exists\n";
        return kExitInput;
    }
    OpenLibrary library(args[0]);
    if (!library.waitOpened())
        return kExitInput;
    out() << "created the library " << args[0] << "\n";
    return 0;
}

int import(const QCommandLineParser &parser, const QStringList &args)
{
    if (args.size() < 2) {
        err() << "usage: motiondex-cli library import LIBRARY PATH... [options]\n";
        return kExitUsage;
    }
    const auto load = loadOptionsFrom(parser);
    if (!load)
        return kExitUsage;
    if (!requireExisting(args[0]))
        return kExitInput;
    OpenLibrary library(args[0]);
    if (!library.waitOpened())
        return kExitInput;
    bool done = false;
    ImportReport report;
    const auto request = library.session().importPaths(args.mid(1), *load, parser.value("performer"));
    QObject::connect(&library.session(), &LibrarySession::importFinished, [&](quint64 id, const ImportReport &r) {
        if (id == request.id) {
            report = r;
            done = true;
        }
    });
    waitUntil([&] { return done; });
    const bool indexed = library.waitIndexed();
    const int imported = report.count(ImportItem::Status::Imported);
    const int refused = report.count(ImportItem::Status::Refused);
    const int failed = report.count(ImportItem::Status::Failed);
    out() << report.summary() << "\n";
    out() << library.session().summary().stateText() << ": " << library.session().summary().stats.takes
          << " take(s) indexed of " << library.session().takes()->totalCount() << "\n";
    if (parser.isSet("json")) {
        QJsonArray files;
        for (const ImportItem &item : report.items) {
            QJsonObject o;
            o["file"] = item.file;
            o["status"] = item.status == ImportItem::Status::Imported  ? "imported"
                          : item.status == ImportItem::Status::Refused ? "refused"
                                                                       : "failed";
            if (item.status == ImportItem::Status::Imported)
                o["id"] = item.id;
            else
                o["reason"] = item.reason;
            files.append(o);
        }
        QJsonObject o{
            {"library", args[0]}, {"imported", imported}, {"refused", refused}, {"failed", failed}, {"files", files}};
        if (!writeJson(parser.value("json"), o))
            return kExitInput;
    }
    // Not stored is data lost for the user; nothing imported at all is an input error too.
    return failed > 0 || (imported == 0 && refused > 0) || !indexed ? kExitInput : 0;
}

int list(const QCommandLineParser &parser, const QStringList &args)
{
    if (args.size() != 1) {
        err() << "usage: motiondex-cli library list LIBRARY [--json OUT]\n";
        return kExitUsage;
    }
    if (!requireExisting(args[0]))
        return kExitInput;
    OpenLibrary library(args[0]);
    if (!library.waitListed())
        return kExitInput;
    TakeTableModel *takes = library.session().takes();
    QJsonArray rows;
    out() << QStringLiteral("%1  %2  %3  %4  %5  %6\n")
                 .arg("id", 6)
                 .arg("label", -20)
                 .arg("frames", 6)
                 .arg("chan", 4)
                 .arg("indexed", -7)
                 .arg("source");
    for (int r = 0; r < takes->rowCount(); ++r) {
        const TakeInfo &t = takes->at(r);
        rows.append(takeJson(t));
        out() << QStringLiteral("%1  %2  %3  %4  %5  %6\n")
                     .arg(t.id, 6)
                     .arg(t.label, -20)
                     .arg(t.frames, 6)
                     .arg(t.attributes, 4)
                     .arg(t.indexed ? QStringLiteral("yes") : QStringLiteral("no"), -7)
                     .arg(t.indexed ? t.source : t.source + QStringLiteral("  (") + t.reason + QLatin1Char(')'));
    }
    if (parser.isSet("json") && !writeJson(parser.value("json"), rows))
        return kExitInput;
    return 0;
}

// Index options given on the command line, on top of the library's own.
std::optional<IndexParams> overriddenParams(const QCommandLineParser &parser, const IndexParams &library, bool *changed)
{
    const auto given = indexParamsFrom(parser);
    if (!given)
        return std::nullopt;
    IndexParams p = library;
    *changed = false;
    auto take = [&](const char *option, auto &field, const auto &value) {
        if (parser.isSet(option)) {
            field = value;
            *changed = true;
        }
    };
    take("levels", p.levels, given->levels);
    take("epsilon", p.epsilon, given->epsilon);
    take("delta", p.delta.estimator, given->delta.estimator);
    take("delta", p.delta.quantile, given->delta.quantile);
    take("delta-override", p.delta.overrides, given->delta.overrides);
    take("max-entries", p.maxEntriesPerNode, given->maxEntriesPerNode);
    take("k", p.psiK, given->psiK);
    take("replication-cap", p.maxMeanReplication, given->maxMeanReplication);
    take("memory-per-take", p.memoryBudgetPerTake, given->memoryBudgetPerTake);
    take("normalise", p.normalisation, given->normalisation);
    take("search", p.search, given->search);
    take("bound-vectors", p.boundVectors, given->boundVectors);
    take("bound-components", p.boundComponents, given->boundComponents);
    take("dtw-rerank", p.dtwRerank, given->dtwRerank);
    take("dtw-band", p.dtwBand, given->dtwBand);
    take("dtw-rates", p.dtwRateWeight, given->dtwRateWeight);
    take("far", p.verdict.falseAcceptRate, given->verdict.falseAcceptRate);
    take("uncertain-far", p.verdict.uncertainRate, given->verdict.uncertainRate);
    take("verdict-score", p.verdict.score, given->verdict.score);
    return p;
}

int query(const QCommandLineParser &parser, const QStringList &args)
{
    if (args.size() != 2) {
        err()
            << "usage: motiondex-cli library query LIBRARY TAKE_FILE [--top K] [--search exact|tree|scan] [options]\n";
        return kExitUsage;
    }
    const auto load = loadOptionsFrom(parser);
    const auto top = intList(parser.value("top"), "top");
    // Index options are checked before the library is opened: a usage error leaves it untouched.
    if (!load || !top || !indexParamsFrom(parser))
        return kExitUsage;
    if (!requireExisting(args[0]))
        return kExitInput;
    const std::optional<Take> take = loadTakeReporting(args[1], *load);
    if (!take)
        return kExitInput;
    OpenLibrary library(args[0]);
    if (!library.waitOpened() || !library.waitIndexed())
        return kExitInput;
    LibrarySession &session = library.session();
    bool changed = false;
    const auto params = overriddenParams(parser, session.params(), &changed);
    if (!params)
        return kExitUsage;
    // Other index options are this query's only: derived in memory, the file keeps its own.
    if (changed && (!library.request([&] { return session.applyParams(*params, false); }) || !library.waitIndexed()))
        return kExitInput;

    QueryOptions options;
    options.topK = top->front();
    options.mode = params->search;
    if (parser.isSet("target"))
        options.targetLabel = parser.value("target").toStdString();
    bool answered = false;
    QObject::connect(&session, &LibrarySession::queryFinished, [&](const QueryOutcome &) { answered = true; });
    session.query(take->frames, options);
    waitUntil([&] { return answered; });
    const QueryOutcome &outcome = session.lastOutcome();
    if (!outcome.hasResult()) {
        err() << "error: " << outcome.error << "\n";
        return kExitInput;
    }
    const QueryResult &result = outcome.result;
    const Verdict &v = result.verdict;
    auto sourceOf = [&](qint64 id) {
        const int row = session.takes()->rowOf(id);
        return row >= 0 ? session.takes()->at(row).source : QString();
    };
    out() << "query: " << args[1] << "\nlibrary: " << args[0] << ", " << result.search.libraryTakes << " takes, search "
          << searchModeName(result.search.mode) << ", " << result.search.psiEvaluated << " Psi-scored\n";
    out() << verdictLine(v) << secondOpinionLine(result)
          << "\nrank  Psi       DTW       id     label                source\n";
    int rank = 1;
    for (const Match &m : result.matches)
        out() << QStringLiteral("%1  %2  %3  %4  %5 %6\n")
                     .arg(rank++, 4)
                     .arg(m.psi, 8, 'f', 5)
                     .arg(dtwCell(m), 8)
                     .arg(m.id, 5)
                     .arg(QString::fromStdString(m.label), -20)
                     .arg(sourceOf(m.id));
    if (parser.isSet("json") && !writeJson(parser.value("json"), queryResultJson(result, sourceOf)))
        return kExitInput;
    return 0;
}

// A library opened to change existing takes: its table is loaded and every id
// is known. Null (after saying why) when it is not.
std::unique_ptr<OpenLibrary> openForChange(const QString &path, const QList<qint64> &ids)
{
    if (!requireExisting(path))
        return nullptr;
    auto library = std::make_unique<OpenLibrary>(path);
    if (!library->waitOpened())
        return nullptr;
    waitUntil([&] { return !library->session().takes()->isInserting(); });
    if (unknownIds(library->session(), ids))
        return nullptr;
    return library;
}

int remove(const QStringList &args)
{
    if (args.size() < 2) {
        err() << "usage: motiondex-cli library remove LIBRARY ID...\n";
        return kExitUsage;
    }
    const auto ids = idsFrom(args.mid(1));
    if (!ids)
        return kExitUsage;
    const auto library = openForChange(args[0], *ids);
    if (!library || !library->request([&] { return library->session().removeTakes(*ids); }) || !library->waitIndexed())
        return kExitInput;
    out() << "removed " << ids->size() << " take(s); " << library->session().takes()->totalCount() << " remain\n";
    return 0;
}

int relabel(const QStringList &args)
{
    if (args.size() != 3 || args[2].trimmed().isEmpty()) {
        err() << "usage: motiondex-cli library relabel LIBRARY ID LABEL\n";
        return kExitUsage;
    }
    const auto ids = idsFrom({args[1]});
    if (!ids)
        return kExitUsage;
    const auto library = openForChange(args[0], *ids);
    if (!library || !library->request([&] { return library->session().relabel(*ids, {args[2].trimmed()}); })
        || !library->waitIndexed())
        return kExitInput;
    out() << "take " << ids->front() << " is now \"" << args[2].trimmed() << "\"\n";
    return 0;
}

QJsonObject lessonJson(const Lesson &lesson)
{
    return QJsonObject{{"name", lesson.name}, {"labels", QJsonArray::fromStringList(lesson.labels)}};
}

// library lesson LIBRARY [NAME [LABEL...]] [--remove]: lists the lessons, one
// lesson's signs, adds signs to a lesson, or (--remove) takes them out of it
// or removes it, as Edit ▸ Add to a lesson does in the window.
int lesson(const QCommandLineParser &parser, const QStringList &args)
{
    const bool removing = parser.isSet("remove");
    if (args.isEmpty() || (removing && args.size() < 2)) {
        err() << "usage: motiondex-cli library lesson LIBRARY [NAME [LABEL...]] [--remove] [--json OUT]\n";
        return kExitUsage;
    }
    const QString name = args.value(1);
    if (args.size() > 1)
        if (const QString problem = lessonNameProblem(name); !problem.isEmpty()) {
            err() << "error: " << problem << "\n";
            return kExitUsage;
        }
    if (!requireExisting(args[0]))
        return kExitInput;
    OpenLibrary library(args[0]);
    if (!library.waitListed())
        return kExitInput;
    LibrarySession &session = library.session();
    if (args.size() == 1) {
        QJsonArray lessons;
        for (const Lesson &l : session.lessons()) {
            out() << l.name << ": " << l.labels.size() << " sign(s): " << l.labels.join(", ") << "\n";
            lessons.append(lessonJson(l));
        }
        if (session.lessons().isEmpty())
            out() << "the library has no lesson\n";
        return parser.isSet("json") && !writeJson(parser.value("json"), lessons) ? kExitInput : 0;
    }
    const QStringList old = session.lesson(name).value_or(Lesson{}).labels;
    const QStringList given = lessonLabels(args.mid(2));
    if (old.isEmpty() && (removing || given.isEmpty())) {
        sayNoSuchLesson(session, name);
        return kExitInput;
    }
    QStringList now = old;
    if (removing) {
        for (const QString &label : given)
            now.removeAll(label);
        if (given.isEmpty())
            now.clear();
    } else {
        QStringList unknown;
        const QStringList labels = session.takes()->labels();
        for (const QString &label : given)
            if (!labels.contains(label))
                unknown << label;
        if (!unknown.isEmpty()) {
            err() << "error: the library " << args[0] << " has no take labelled " << unknown.join(", ") << "\n";
            return kExitInput;
        }
        now = lessonLabels(old + given);
    }
    if (now != old && !library.request([&] { return session.setLesson(name, now); }))
        return kExitInput;
    if (now.isEmpty())
        out() << "removed the lesson \"" << name << "\"\n";
    else
        out() << "lesson \"" << name << "\": " << now.size() << " sign(s): " << now.join(", ") << "\n";
    return parser.isSet("json") && !writeJson(parser.value("json"), lessonJson({name, now})) ? kExitInput : 0;
}

int check(const QStringList &args)
{
    if (args.size() != 1) {
        err() << "usage: motiondex-cli library check LIBRARY\n";
        return kExitUsage;
    }
    if (!requireExisting(args[0]))
        return kExitInput;
    OpenLibrary library(args[0]);
    if (!library.waitOpened() || !library.waitIndexed())
        return kExitInput;
    bool done = false, derivationOk = false;
    QStringList problems;
    QString derivation;
    const quint64 request = library.session().check();
    QObject::connect(&library.session(), &LibrarySession::checkFinished,
                     [&](quint64 id, const QStringList &p, const QString &d, bool ok) {
                         if (id != request)
                             return;
                         problems = p;
                         derivation = d;
                         derivationOk = ok;
                         done = true;
                     });
    waitUntil([&] { return done; });
    for (const QString &p : problems)
        out() << "problem: " << p << "\n";
    out() << (problems.isEmpty() ? "integrity: ok\n" : "") << "derivation: " << derivation << "\n";
    return problems.isEmpty() && derivationOk ? 0 : kExitInput;
}

int configure(const QCommandLineParser &parser, const QStringList &args)
{
    if (args.size() != 1) {
        err() << "usage: motiondex-cli library configure LIBRARY [index options]\n";
        return kExitUsage;
    }
    if (!indexParamsFrom(parser)) // before the library is opened: a usage error leaves it untouched
        return kExitUsage;
    if (!requireExisting(args[0]))
        return kExitInput;
    OpenLibrary library(args[0]);
    if (!library.waitOpened() || !library.waitIndexed())
        return kExitInput;
    bool changed = false;
    const auto params = overriddenParams(parser, library.session().params(), &changed);
    if (!params)
        return kExitUsage;
    if (changed && (!library.request([&] { return library.session().applyParams(*params); }) || !library.waitIndexed()))
        return kExitInput;
    const IndexParams &p = library.session().params();
    out()
        << QStringLiteral(
               "normalise %1, search %2, levels %3, ε %4, δ %5, k %6, verdict score %7 at a false-accept rate of %8\n")
               .arg(normalisationName(p.normalisation), searchModeName(p.search))
               .arg(p.levels)
               .arg(p.epsilon)
               .arg(p.delta.estimator == DeltaEstimator::Quantile ? QStringLiteral("quantile %1").arg(p.delta.quantile)
                                                                  : QStringLiteral("largest spread"))
               .arg(p.psiK)
               .arg(verdictScoreName(p.verdict.score))
               .arg(p.verdict.falseAcceptRate);
    return 0;
}

} // namespace

int runLibrary(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addPositionalArgument("ACTION", "create, import, list, query, remove, relabel, lesson, check or configure.");
    parser.addPositionalArgument("LIBRARY",
                                 "The library: a .motiondex file, or a PostgreSQL database as "
                                 "postgresql://user@host:port/database[?sslmode=require] (the password from "
                                 "~/.pgpass or PGPASSWORD).");
    parser.addPositionalArgument(
        "ARGS", "import: PATH...; query: TAKE_FILE; remove: ID...; relabel: ID LABEL; lesson: [NAME [LABEL...]].",
        "[ARGS...]");
    addIndexOptions(parser, false);
    addLoadOptions(parser);
    parser.addOption({"performer", "import: the performer of every imported take [its folder's name].", "NAME"});
    parser.addOption({"top", "query: how many matches to list [5].", "K", "5"});
    parser.addOption(
        {"target", "query: ask whether the take is an attempt at LABEL (the teacher's question).", "LABEL"});
    parser.addOption({"json", "import, list, query, lesson: also write the answer as JSON to OUT.", "OUT"});
    parser.addOption({"remove", "lesson: take the LABELs out of lesson NAME (all of them: remove the lesson)."});
    if (!parseSubcommand(parser, arguments,
                         "Works on a library file as the desktop application does: create it, import takes into it, "
                         "list, query, remove or relabel them, group their signs into lessons, check it, or set its "
                         "index parameters."))
        return parser.isSet("help") ? 0 : kExitUsage;
    QStringList args = parser.positionalArguments();
    if (args.isEmpty()) {
        err() << "error: library needs an action (create, import, list, query, remove, relabel, lesson, check, "
                 "configure)\n";
        return kExitUsage;
    }
    const QString action = args.takeFirst();
    if (action == "create")
        return create(args);
    if (action == "import")
        return import(parser, args);
    if (action == "list")
        return list(parser, args);
    if (action == "query")
        return query(parser, args);
    if (action == "remove")
        return remove(args);
    if (action == "relabel")
        return relabel(args);
    if (action == "lesson")
        return lesson(parser, args);
    if (action == "check")
        return check(args);
    if (action == "configure")
        return configure(parser, args);
    err() << "error: unknown library action '" << action << "'\n";
    return kExitUsage;
}

} // namespace motiondex::cli
