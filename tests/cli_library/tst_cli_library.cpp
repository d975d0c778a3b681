// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// `motiondex-cli library ...` as a user runs it: every subcommand's answer, its
// JSON, and its exit status on good input (0), bad input (1) and bad usage (2),
// including libraries that are missing, foreign, damaged or locked.
#include "cli_process.h"
#include "postgres_server.h"
#include "shared_data.h"
#include "sqlite_access.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>
#include <QTextStream>

#include <cmath>
#include <functional>
#include <memory>
#include <set>

namespace {

std::unique_ptr<QProcess> start(const QStringList &arguments)
{
    return startCommand(QStringList{QStringLiteral("library")} + arguments);
}

// motiondex-cli library ARGS...
Run cli(const QStringList &arguments)
{
    return command(QStringList{QStringLiteral("library")} + arguments);
}

QJsonDocument readJson(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll());
}

QByteArray fileBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QString auslan(const QString &relative)
{
    return sharedDataPath(QStringLiteral("auslan-hq/") + relative);
}

QStringList auslanFiles(const QString &session, int from, int count)
{
    const QDir dir(auslan(session));
    QStringList files;
    for (const QString &name : dir.entryList({QStringLiteral("*.tsd")}, QDir::Files, QDir::Name).mid(from, count))
        files << dir.filePath(name);
    return files;
}

QString hugadbWalk()
{
    return sharedDataPath(QStringLiteral("hugadb/HuGaDB_v1_walking_01_00.txt"));
}

// Flips eight bytes of one take's frames and leaves its size and checksum as they were.
bool damageFrames(const QString &path, qint64 id)
{
    return withDatabase(path, [id](QSqlDatabase &db) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral("SELECT frames FROM takes WHERE id=?"));
        q.addBindValue(id);
        if (!q.exec() || !q.next())
            return false;
        QByteArray blob = q.value(0).toByteArray();
        for (int i = 40; i < 48; ++i)
            blob[i] = char(~blob[i]);
        QSqlQuery update(db);
        update.prepare(QStringLiteral("UPDATE takes SET frames=? WHERE id=?"));
        update.addBindValue(blob);
        update.addBindValue(id);
        return update.exec() && update.numRowsAffected() == 1;
    });
}

// `library list FILE --json`: the takes by id.
QJsonArray listJson(const QString &library, const QString &json, Run *run = nullptr)
{
    const Run r = cli({QStringLiteral("list"), library, QStringLiteral("--json"), json});
    if (run)
        *run = r;
    return r.code == 0 ? readJson(json).array() : QJsonArray();
}

} // namespace

class TestCliLibrary : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void create();
    void import();
    void list();
    void query();
    void remove();
    void relabel();
    void lesson();
    void check();
    void configure();
    void missingForeignAndLockedLibraries();
    void usageErrors();
    void valuesBeyondTheLimitsAreRefused();
    void c3dContentOption();

private:
    // A copy of the prepared library (all of tctodd1), for a test to change.
    QString copyOfLibrary(const QString &name);
    QString path(const QString &name) const { return m_dir.filePath(name); }
    // Where a new library called `name` goes: a file in the temporary folder or,
    // in the run against PostgreSQL (MOTIONDEX_TEST_BACKEND=postgresql, ctest's
    // cli_library_postgresql), a new database on the server this suite started.
    QString newLibrary(const QString &name);
    static QString databaseName(const QString &name)
    {
        return QString(name).replace(QLatin1Char('.'), QLatin1Char('_')).replace(QLatin1Char('-'), QLatin1Char('_'));
    }

    const bool m_onServer = qEnvironmentVariable("MOTIONDEX_TEST_BACKEND") == QLatin1String("postgresql");
    PostgresServer m_server;
    QTemporaryDir m_dir;
    QString m_library; // tctodd1, 285 takes
    int m_takes = 0;
};

void TestCliLibrary::initTestCase()
{
    QVERIFY2(QFileInfo::exists(QStringLiteral(MOTIONDEX_CLI)), MOTIONDEX_CLI);
    QVERIFY(m_dir.isValid());
    if (m_onServer)
        MOTIONDEX_REQUIRE_POSTGRES(m_server);
    if (!QFileInfo::exists(auslan(QStringLiteral("tctodd1"))))
        return; // each test skips (or fails under CI) on its own
    m_library = newLibrary(QStringLiteral("tctodd1.motiondex"));
    const Run created = cli({QStringLiteral("create"), m_library});
    QVERIFY2(created.code == 0, qPrintable(created.text()));
    const Run imported = cli({QStringLiteral("import"), m_library, auslan(QStringLiteral("tctodd1")),
                              QStringLiteral("--alias"), QStringLiteral("her=his_hers")});
    QVERIFY2(imported.code == 0, qPrintable(imported.text()));
    m_takes = int(QDir(auslan(QStringLiteral("tctodd1"))).entryList({QStringLiteral("*.tsd")}, QDir::Files).size());
    QVERIFY(m_takes > 200);
    QVERIFY2(imported.out.contains(QStringLiteral("%1 take(s) imported").arg(m_takes)), qPrintable(imported.text()));
}

QString TestCliLibrary::newLibrary(const QString &name)
{
    if (!m_onServer)
        return path(name);
    QString error;
    if (!m_server.sql(QStringLiteral("postgres"), QStringLiteral("CREATE DATABASE %1").arg(databaseName(name)),
                      &error)) {
        qWarning("%s", qPrintable(error));
        return {};
    }
    return m_server.url(databaseName(name));
}

QString TestCliLibrary::copyOfLibrary(const QString &name)
{
    if (m_onServer) {
        // A server's copy of a database: the prepared library as the template of a new one.
        QString error;
        const bool copied = m_server.sql(
            QStringLiteral("postgres"),
            QStringLiteral("CREATE DATABASE %1 TEMPLATE %2")
                .arg(databaseName(name), databaseName(QStringLiteral("tctodd1.motiondex"))),
            &error);
        if (!copied)
            qWarning("%s", qPrintable(error));
        return copied ? m_server.url(databaseName(name)) : QString();
    }
    const QString copy = path(name);
    QFile::remove(copy);
    return QFile::copy(m_library, copy) ? copy : QString();
}

void TestCliLibrary::create()
{
    const QString file = path(QStringLiteral("new.motiondex"));
    const Run created = cli({QStringLiteral("create"), file});
    QVERIFY2(created.code == 0, qPrintable(created.text()));
    QVERIFY(QFileInfo(file).isFile());
    // It is a library, and an empty one.
    const QJsonDocument empty = [&] {
        cli({QStringLiteral("list"), file, QStringLiteral("--json"), path(QStringLiteral("new.json"))});
        return readJson(path(QStringLiteral("new.json")));
    }();
    QVERIFY(empty.isArray());
    QVERIFY(empty.array().isEmpty());

    const QByteArray bytes = fileBytes(file);
    const Run again = cli({QStringLiteral("create"), file});
    QVERIFY2(again.code == 1, qPrintable(again.text()));
    QVERIFY2(again.err.contains(QLatin1String("already exists")), qPrintable(again.text()));
    QCOMPARE(fileBytes(file), bytes);

    // Into a folder that does not exist yet.
    const QString nested = path(QStringLiteral("sub/dir/lib.motiondex"));
    const Run inFolder = cli({QStringLiteral("create"), nested});
    QVERIFY2(inFolder.code == 0, qPrintable(inFolder.text()));
    QVERIFY(QFileInfo(nested).isFile());
}

void TestCliLibrary::import()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd2");
    MOTIONDEX_REQUIRE_SHARED_DATA("hugadb/HuGaDB_v1_walking_01_00.txt");
    const QString library = newLibrary(QStringLiteral("import.motiondex"));
    {
        const Run r1 = cli({QStringLiteral("create"), library});
        QVERIFY2(r1.code == 0, qPrintable(r1.text()));
    }

    const QStringList signs = auslanFiles(QStringLiteral("tctodd2"), 0, 6);
    const QString missing = path(QStringLiteral("nowhere/missing-1.tsd"));
    const QString json = path(QStringLiteral("import.json"));
    const Run run = cli(QStringList{QStringLiteral("import"), library} + signs
                        + QStringList{hugadbWalk(), missing, QStringLiteral("--json"), json});
    QVERIFY2(run.code == 0, qPrintable(run.text())); // something was imported; the refusals are reported
    QVERIFY2(run.out.contains(QLatin1String("6 take(s) imported, 2 refused")), qPrintable(run.text()));
    const QJsonObject report = readJson(json).object();
    QCOMPARE(report.value("library").toString(), library);
    QCOMPARE(report.value("imported").toInt(), 6);
    QCOMPARE(report.value("refused").toInt(), 2);
    QCOMPARE(report.value("failed").toInt(), 0);
    const QJsonArray files = report.value("files").toArray();
    QCOMPARE(files.size(), 8);
    // Each file once, whatever the order the report lists them in.
    QHash<QString, QJsonObject> byFile;
    for (const QJsonValue &value : files)
        byFile.insert(value.toObject().value("file").toString(), value.toObject());
    QCOMPARE(byFile.size(), 8);
    std::set<qint64> ids;
    for (const QString &sign : signs) {
        QVERIFY2(byFile.contains(sign), qPrintable(sign));
        const QJsonObject f = byFile.value(sign);
        QCOMPARE(f.value("status").toString(), QStringLiteral("imported"));
        QVERIFY(f.value("id").toInteger() >= 1);
        QVERIFY(!f.contains("reason"));
        ids.insert(f.value("id").toInteger());
    }
    QCOMPARE(ids.size(), std::size_t(6));
    QVERIFY(byFile.contains(hugadbWalk()));
    const QJsonObject walk = byFile.value(hugadbWalk());
    QCOMPARE(walk.value("status").toString(), QStringLiteral("refused"));
    QVERIFY(!walk.contains("id"));
    const QString walkReason = walk.value("reason").toString();
    QVERIFY2(walkReason.contains(QLatin1String("38 channel")) && walkReason.contains(QLatin1String("22 channel")),
             qPrintable(walkReason));
    QVERIFY(byFile.contains(missing));
    const QJsonObject gone = byFile.value(missing);
    QCOMPARE(gone.value("status").toString(), QStringLiteral("refused"));
    QVERIFY(!gone.contains("id"));
    QVERIFY2(gone.value("reason").toString().contains(QLatin1String("no such file")),
             qPrintable(gone.value("reason").toString()));
    QVERIFY2(!gone.value("reason").toString().startsWith(QLatin1Char(':')),
             qPrintable(gone.value("reason").toString()));
    // The ids are the library's: list shows the same takes under them.
    const QJsonArray listed = listJson(library, path(QStringLiteral("import-list.json")));
    QCOMPARE(listed.size(), 6);
    for (const QJsonValue &row : listed)
        QCOMPARE(byFile.value(row.toObject().value("source").toString()).value("id").toInteger(),
                 row.toObject().value("id").toInteger());
    // The refused files are named on stdout with their reasons.
    QVERIFY2(run.out.contains(QFileInfo(hugadbWalk()).fileName()) && run.out.contains(QLatin1String("missing-1.tsd")),
             qPrintable(run.text()));

    // Only refusals: nothing imported is an input error, and the library is as it was.
    const Run refused = cli({QStringLiteral("import"), library, hugadbWalk()});
    QVERIFY2(refused.code == 1, qPrintable(refused.text()));
    const Run onlyMissing = cli({QStringLiteral("import"), library, missing});
    QVERIFY2(onlyMissing.code == 1, qPrintable(onlyMissing.text()));
    QCOMPARE(listJson(library, path(QStringLiteral("import-list.json"))).size(), 6);

    // A folder imports every take in it.
    const Run folder = cli({QStringLiteral("import"), library, auslan(QStringLiteral("tctodd2"))});
    QVERIFY2(folder.code == 0, qPrintable(folder.text()));
    const int inFolder = int(
        QDir(auslan(QStringLiteral("tctodd2"))).entryList({QStringLiteral("*.tsd")}, QDir::Files).size());
    QCOMPARE(listJson(library, path(QStringLiteral("import-list.json"))).size(), 6 + inFolder);
}

void TestCliLibrary::list()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1");
    const QString json = path(QStringLiteral("list.json"));
    Run run;
    // Listing (and searching) a library reads it: its file is byte-identical afterwards.
    listJson(m_library, json, &run);
    QFile before(m_library);
    QVERIFY(before.open(QIODevice::ReadOnly));
    const QByteArray bytes = before.readAll();
    before.close();
    const QJsonArray rows = listJson(m_library, json, &run);
    QFile after(m_library);
    QVERIFY(after.open(QIODevice::ReadOnly));
    QVERIFY2(after.readAll() == bytes, "library list wrote into the library");
    QVERIFY2(run.code == 0, qPrintable(run.text()));
    QCOMPARE(rows.size(), m_takes);
    const QString hello = auslan(QStringLiteral("tctodd1/hello-2.tsd"));
    bool sawHello = false;
    std::set<qint64> ids;
    for (const QJsonValue &value : rows) {
        const QJsonObject t = value.toObject();
        for (const char *key : {"id", "label", "source", "frames", "channels", "indexed", "reason"})
            QVERIFY2(t.contains(QLatin1String(key)), key);
        ids.insert(t.value("id").toInteger());
        QCOMPARE(t.value("channels").toInt(), 22);
        QVERIFY(t.value("frames").toInt() >= 40);
        QVERIFY2(t.value("indexed").toBool(),
                 qPrintable(t.value("source").toString() + ": " + t.value("reason").toString()));
        QCOMPARE(t.value("reason").toString(), QString());
        QVERIFY(QFileInfo(t.value("source").toString()).isFile());
        QVERIFY(t.value("label").toString() != QLatin1String("her")); // the alias was applied at import
        if (t.value("source").toString() == hello) {
            sawHello = true;
            QCOMPARE(t.value("label").toString(), QStringLiteral("hello"));
        }
    }
    QVERIFY(sawHello);
    QCOMPARE(int(ids.size()), m_takes);
    // The table on stdout: a header and one line per take.
    QCOMPARE(run.out.count(QLatin1Char('\n')), m_takes + 1);
}

void TestCliLibrary::query()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1");
    // An easy query: a take the library holds finds itself first, whatever the search.
    const QString take = auslan(QStringLiteral("tctodd1/thank-2.tsd"));
    QJsonObject answers[3];
    const char *modes[3] = {"exact", "tree", "scan"};
    for (int i = 0; i < 3; ++i) {
        const QString json = path(QStringLiteral("query-%1.json").arg(QLatin1String(modes[i])));
        const Run run = cli({QStringLiteral("query"), m_library, take, QStringLiteral("--search"),
                             QLatin1String(modes[i]), QStringLiteral("--json"), json});
        QVERIFY2(run.code == 0, qPrintable(run.text()));
        answers[i] = readJson(json).object();
        const QJsonObject &o = answers[i];
        for (const char *key : {"matches", "candidates", "trace", "verdict"})
            QVERIFY2(o.contains(QLatin1String(key)), key);
        QCOMPARE(o.value("search").toObject().value("mode").toString(), QLatin1String(modes[i]));
        const QJsonArray matches = o.value("matches").toArray();
        QCOMPARE(matches.size(), 5); // --top defaults to 5
        // The library's default second opinion reorders the five best by DTW: nearest first.
        QCOMPARE(o.value("dtw_reordered").toInt(), 5);
        double previous = -1.0;
        for (const QJsonValue &m : matches) {
            const QJsonObject match = m.toObject();
            for (const char *key : {"id", "label", "source", "psi", "dtw"})
                QVERIFY2(match.contains(QLatin1String(key)), key);
            QVERIFY(match.value("dtw").toDouble(-1.0) >= previous);
            previous = match.value("dtw").toDouble();
        }
        const double itself = matches.first().toObject().value("dtw").toDouble(-1.0);
        QVERIFY2(itself >= 0.0 && itself < 1e-9, qPrintable(QString::number(itself))); // the take itself
        const QJsonObject top = matches.first().toObject();
        QCOMPARE(top.value("source").toString(), take);
        QCOMPARE(top.value("label").toString(), QStringLiteral("thank"));
        // Ψ of a take with itself is the share of its variance in the first k vectors: just below 1.
        QVERIFY2(top.value("psi").toDouble() > 0.99 && top.value("psi").toDouble() <= 1.0 + 1e-12,
                 qPrintable(QString::number(top.value("psi").toDouble(), 'g', 17)));
        QVERIFY(matches.at(1).toObject().value("psi").toDouble() < top.value("psi").toDouble());
        const QJsonArray trace = o.value("trace").toArray();
        QVERIFY(!trace.isEmpty());
        QCOMPARE(trace.first().toObject().value("level").toInt(), 1);
        QCOMPARE(trace.first().toObject().value("reachable").toInteger(), qint64(m_takes));
        QCOMPARE(o.value("verdict").toObject().value("label").toString(), QStringLiteral("thank"));
        QVERIFY(!o.value("verdict").toObject().value("kind").toString().isEmpty());
        QCOMPARE(o.value("verdict").toObject().value("target").toString(), QString());
    }
    QCOMPARE(answers[1].value("matches").toArray().first(), answers[0].value("matches").toArray().first());
    QCOMPARE(answers[2].value("matches").toArray().first(), answers[0].value("matches").toArray().first());
    {
        // Without the second opinion: Ψ's order, no distances.
        const QString json = path(QStringLiteral("query-psi-order.json"));
        const Run run = cli({QStringLiteral("query"), m_library, take, QStringLiteral("--dtw-rerank"),
                             QStringLiteral("0"), QStringLiteral("--json"), json});
        QVERIFY2(run.code == 0, qPrintable(run.text()));
        const QJsonObject o = readJson(json).object();
        QCOMPARE(o.value("dtw_reordered").toInt(-1), 0);
        double previous = 2.0;
        for (const QJsonValue &m : o.value("matches").toArray()) {
            QVERIFY(m.toObject().value("dtw").isNull());
            QVERIFY(m.toObject().value("psi").toDouble() <= previous);
            previous = m.toObject().value("psi").toDouble();
        }
    }
    // The full scan scores every take; the tree only what it keeps.
    QCOMPARE(answers[2].value("candidates").toInteger(), qint64(m_takes));
    QVERIFY(answers[1].value("candidates").toInteger() >= 1);
    QVERIFY(answers[1].value("candidates").toInteger() <= m_takes);

    // The teacher's question, and --top.
    const QString json = path(QStringLiteral("query-target.json"));
    const Run target = cli({QStringLiteral("query"), m_library, take, QStringLiteral("--target"),
                            QStringLiteral("hello"), QStringLiteral("--top"), QStringLiteral("3"),
                            QStringLiteral("--json"), json});
    QVERIFY2(target.code == 0, qPrintable(target.text()));
    const QJsonObject targeted = readJson(json).object();
    QCOMPARE(targeted.value("verdict").toObject().value("target").toString(), QStringLiteral("hello"));
    QCOMPARE(targeted.value("matches").toArray().size(), 3);
    QCOMPARE(targeted.value("dtw_reordered").toInt(), 5); // the second opinion still looks at five
    // Asked whether "thank" was "hello": not a match.
    QVERIFY2(targeted.value("verdict").toObject().value("kind").toString() != QLatin1String("match"),
             qPrintable(QJsonDocument(targeted.value("verdict").toObject()).toJson()));
    const QJsonObject itself = [&] {
        cli({QStringLiteral("query"), m_library, take, QStringLiteral("--target"), QStringLiteral("thank"),
             QStringLiteral("--json"), json});
        return readJson(json).object();
    }();
    QCOMPARE(itself.value("verdict").toObject().value("target").toString(), QStringLiteral("thank"));
    QVERIFY(itself.value("verdict").toObject().value("score").toDouble()
            > targeted.value("verdict").toObject().value("score").toDouble());

    // A query take that cannot be read.
    const Run unreadable = cli({QStringLiteral("query"), m_library, path(QStringLiteral("no-such-take.tsd"))});
    QVERIFY2(unreadable.code == 1, qPrintable(unreadable.text()));
}

void TestCliLibrary::remove()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1");
    const QString library = copyOfLibrary(QStringLiteral("remove.motiondex"));
    QVERIFY(!library.isEmpty());
    const Run run = cli({QStringLiteral("remove"), library, QStringLiteral("3"), QStringLiteral("10")});
    QVERIFY2(run.code == 0, qPrintable(run.text()));
    QVERIFY2(run.out.contains(QStringLiteral("%1 remain").arg(m_takes - 2)), qPrintable(run.text()));
    const QJsonArray rows = listJson(library, path(QStringLiteral("remove.json")));
    QCOMPARE(rows.size(), m_takes - 2);
    for (const QJsonValue &row : rows) {
        const qint64 id = row.toObject().value("id").toInteger();
        QVERIFY(id != 3 && id != 10);
        QVERIFY(row.toObject().value("indexed").toBool());
    }

    const Run unknown = cli({QStringLiteral("remove"), library, QStringLiteral("9999")});
    QVERIFY2(unknown.code == 1, qPrintable(unknown.text()));
    QVERIFY2(unknown.err.contains(QLatin1String("9999")), qPrintable(unknown.text()));
    const Run removedAlready = cli({QStringLiteral("remove"), library, QStringLiteral("3")});
    QVERIFY2(removedAlready.code == 1, qPrintable(removedAlready.text()));
    QCOMPARE(listJson(library, path(QStringLiteral("remove.json"))).size(), m_takes - 2);
}

void TestCliLibrary::relabel()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1");
    const QString library = copyOfLibrary(QStringLiteral("relabel.motiondex"));
    QVERIFY(!library.isEmpty());
    const Run run = cli({QStringLiteral("relabel"), library, QStringLiteral("5"), QStringLiteral("greeting")});
    QVERIFY2(run.code == 0, qPrintable(run.text()));
    const QJsonArray rows = listJson(library, path(QStringLiteral("relabel.json")));
    QCOMPARE(rows.size(), m_takes);
    int relabelled = 0;
    for (const QJsonValue &row : rows) {
        const bool isFive = row.toObject().value("id").toInteger() == 5;
        const bool greeting = row.toObject().value("label").toString() == QLatin1String("greeting");
        QCOMPARE(greeting, isFive);
        relabelled += greeting ? 1 : 0;
    }
    QCOMPARE(relabelled, 1);
    // The index answers with the new label.
    const QString json = path(QStringLiteral("relabel-query.json"));
    QString source;
    for (const QJsonValue &row : rows)
        if (row.toObject().value("id").toInteger() == 5)
            source = row.toObject().value("source").toString();
    {
        const Run r2 = cli({QStringLiteral("query"), library, source, QStringLiteral("--json"), json});
        QVERIFY2(r2.code == 0, qPrintable(r2.text()));
    }
    QCOMPARE(readJson(json).object().value("matches").toArray().first().toObject().value("label").toString(),
             QStringLiteral("greeting"));

    const Run unknown = cli({QStringLiteral("relabel"), library, QStringLiteral("9999"), QStringLiteral("x")});
    QVERIFY2(unknown.code == 1, qPrintable(unknown.text()));
    QVERIFY2(unknown.err.contains(QLatin1String("9999")), qPrintable(unknown.text()));
}

void TestCliLibrary::lesson()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1");
    const QString library = copyOfLibrary(QStringLiteral("lesson.motiondex"));
    QVERIFY(!library.isEmpty());
    const QString lesson = QStringLiteral("Lesson 1");
    const auto run = [&](const QStringList &args) {
        return cli(QStringList{QStringLiteral("lesson"), library} + args);
    };
    const Run none = run({});
    QVERIFY2(none.code == 0 && none.out.contains(QLatin1String("no lesson")), qPrintable(none.text()));

    const Run made = run({lesson, QStringLiteral("I"), QStringLiteral("God")});
    QVERIFY2(made.code == 0, qPrintable(made.text()));
    QVERIFY2(made.out.contains(QLatin1String("2 sign(s): God, I")), qPrintable(made.text()));
    const QString json = path(QStringLiteral("lesson.json"));
    const Run added = run({lesson, QStringLiteral("alive"), QStringLiteral("--json"), json});
    QVERIFY2(added.code == 0, qPrintable(added.text()));
    QCOMPARE(readJson(json).object().value("labels").toArray().toVariantList(),
             QVariantList({QStringLiteral("alive"), QStringLiteral("God"), QStringLiteral("I")}));

    // A sign the library has no take of is refused, naming it; the lesson stays as it was.
    const Run unknown = run({lesson, QStringLiteral("zebra")});
    QVERIFY2(unknown.code == 1 && unknown.err.contains(QLatin1String("zebra")), qPrintable(unknown.text()));
    const QString all = path(QStringLiteral("lessons.json"));
    const Run listed = run({QStringLiteral("--json"), all});
    QVERIFY2(listed.code == 0 && listed.out.contains(QLatin1String("Lesson 1: 3 sign(s): alive, God, I")),
             qPrintable(listed.text()));
    QCOMPARE(readJson(all).array().size(), 1);
    QCOMPARE(readJson(all).array().first().toObject().value("name").toString(), lesson);

    const Run missing = run({QStringLiteral("Lesson 2"), QStringLiteral("--remove")});
    QVERIFY2(missing.code == 1 && missing.err.contains(QLatin1String("no lesson \"Lesson 2\""))
                 && missing.err.contains(lesson),
             qPrintable(missing.text()));
    const Run badName = run({QStringLiteral(" padded"), QStringLiteral("God")});
    QVERIFY2(badName.code == 2, qPrintable(badName.text()));

    const Run fewer = run({lesson, QStringLiteral("--remove"), QStringLiteral("I")});
    QVERIFY2(fewer.code == 0 && fewer.out.contains(QLatin1String("2 sign(s): alive, God")), qPrintable(fewer.text()));
    const Run shown = run({lesson});
    QVERIFY2(shown.code == 0 && shown.out.contains(QLatin1String("2 sign(s): alive, God")), qPrintable(shown.text()));
    const Run gone = run({lesson, QStringLiteral("--remove")});
    QVERIFY2(gone.code == 0 && gone.out.contains(QLatin1String("removed the lesson")), qPrintable(gone.text()));
    const Run empty = run({});
    QVERIFY2(empty.code == 0 && empty.out.contains(QLatin1String("no lesson")), qPrintable(empty.text()));
    // The takes are untouched by all of it.
    QCOMPARE(listJson(library, path(QStringLiteral("lesson-list.json"))).size(), m_takes);
}

void TestCliLibrary::check()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1");
    const QString library = copyOfLibrary(QStringLiteral("check.motiondex"));
    QVERIFY(!library.isEmpty());
    const Run good = cli({QStringLiteral("check"), library});
    QVERIFY2(good.code == 0, qPrintable(good.text()));
    QVERIFY2(good.out.contains(QLatin1String("integrity: ok")), qPrintable(good.text()));
    QVERIFY2(good.out.contains(QStringLiteral("matches the takes (%1 take(s))").arg(m_takes)), qPrintable(good.text()));

    // A stored derivation that no longer matches the takes (its first δ doubled) must be found.
    const QString tampered = copyOfLibrary(QStringLiteral("tampered.motiondex"));
    QVERIFY(withDatabase(tampered, [](QSqlDatabase &db) {
        QSqlQuery q(db);
        if (!q.exec(QStringLiteral("SELECT value FROM meta WHERE key='derivation'")) || !q.next())
            return false;
        QJsonObject record = QJsonDocument::fromJson(q.value(0).toString().toUtf8()).object();
        QJsonArray delta = record.value("delta").toArray();
        if (delta.isEmpty())
            return false;
        delta[0] = delta[0].toDouble() * 2;
        record["delta"] = delta;
        QSqlQuery update(db);
        update.prepare(QStringLiteral("UPDATE meta SET value=? WHERE key='derivation'"));
        update.addBindValue(QString::fromUtf8(QJsonDocument(record).toJson(QJsonDocument::Compact)));
        return update.exec() && update.numRowsAffected() == 1;
    }));
    const Run stale = cli({QStringLiteral("check"), tampered});
    // The record the file held when it was opened is the one checked, not the one derived since.
    QVERIFY2(stale.code == 1 && stale.out.contains(QLatin1String("did not match")), qPrintable(stale.text()));

    QVERIFY(damageFrames(library, 7));
    const Run damaged = cli({QStringLiteral("check"), library});
    QVERIFY2(damaged.code == 1, qPrintable(damaged.text()));
    QVERIFY2(damaged.out.contains(QLatin1String("take 7")) && damaged.out.contains(QLatin1String("checksum")),
             qPrintable(damaged.text()));
    QVERIFY2(!damaged.out.contains(QLatin1String("integrity: ok")), qPrintable(damaged.text()));
    // The rest of the library still opens; the damaged take is listed as not indexed.
    // (After the checks below: list re-derives and saves the derivation.)
    const QJsonArray rows = listJson(library, path(QStringLiteral("check.json")));
    QCOMPARE(rows.size(), m_takes);
    for (const QJsonValue &row : rows) {
        const QJsonObject t = row.toObject();
        const bool isSeven = t.value("id").toInteger() == 7;
        QCOMPARE(t.value("indexed").toBool(), !isSeven);
        if (isSeven)
            QVERIFY2(t.value("reason").toString().contains(QLatin1String("checksum")),
                     qPrintable(t.value("reason").toString()));
    }
}

void TestCliLibrary::configure()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1");
    const QString configured = copyOfLibrary(QStringLiteral("configured.motiondex"));
    const QString plain = copyOfLibrary(QStringLiteral("plain.motiondex"));
    QVERIFY(!configured.isEmpty() && !plain.isEmpty());
    const QString take = auslan(QStringLiteral("tctodd1/hello-1.tsd"));
    auto psis = [&](const QStringList &arguments) {
        const QString json = path(QStringLiteral("configure-query.json"));
        QFile::remove(json);
        const Run run = cli(
            QStringList{QStringLiteral("query"), arguments.front(), take, QStringLiteral("--json"), json}
            + arguments.mid(1));
        QList<std::pair<QString, double>> result;
        if (run.code != 0)
            qWarning("%s", qPrintable(run.text()));
        for (const QJsonValue &m : readJson(json).object().value("matches").toArray())
            result.append({m.toObject().value("source").toString(), m.toObject().value("psi").toDouble()});
        return result;
    };

    const Run before = cli({QStringLiteral("configure"), configured});
    QVERIFY2(before.code == 0 && before.out.contains(QLatin1String("normalise centred")), qPrintable(before.text()));
    const auto centred = psis({configured});
    QCOMPARE(centred.size(), 5);

    const Run set = cli(
        {QStringLiteral("configure"), configured, QStringLiteral("--normalise"), QStringLiteral("channels")});
    QVERIFY2(set.code == 0, qPrintable(set.text()));
    QVERIFY2(set.out.contains(QLatin1String("normalise channels")), qPrintable(set.text()));
    const Run reported = cli({QStringLiteral("configure"), configured});
    QVERIFY2(reported.code == 0 && reported.out.contains(QLatin1String("normalise channels")),
             qPrintable(reported.text()));

    // A later query uses it: the same answer as a one-off --normalise channels on the unconfigured copy.
    const auto stored = psis({configured});
    const auto oneOff = psis({plain, QStringLiteral("--normalise"), QStringLiteral("channels")});
    QCOMPARE(stored.size(), 5);
    QCOMPARE(oneOff.size(), 5);
    for (int i = 0; i < 5; ++i) {
        QCOMPARE(stored[i].first, oneOff[i].first);
        QVERIFY(std::abs(stored[i].second - oneOff[i].second) < 1e-12);
    }
    QVERIFY2(stored != centred, "the normalisation changed no answer");
    // ... and the one-off option did not stay with the unconfigured library.
    const Run still = cli({QStringLiteral("configure"), plain});
    QVERIFY2(still.code == 0 && still.out.contains(QLatin1String("normalise centred")), qPrintable(still.text()));
    QCOMPARE(psis({plain}), centred);
    // Its stored derivation still matches (a one-off derivation is not saved over it).
    const Run checked = cli({QStringLiteral("check"), plain});
    QVERIFY2(checked.code == 0, qPrintable(checked.text()));
    const Run checkedConfigured = cli({QStringLiteral("check"), configured});
    QVERIFY2(checkedConfigured.code == 0, qPrintable(checkedConfigured.text()));

    // Other parameters are stored too.
    const Run levels = cli({QStringLiteral("configure"), configured, QStringLiteral("--levels"), QStringLiteral("5"),
                            QStringLiteral("--search"), QStringLiteral("tree")});
    QVERIFY2(levels.code == 0, qPrintable(levels.text()));
    const Run again = cli({QStringLiteral("configure"), configured});
    QVERIFY2(again.out.contains(QLatin1String("normalise channels, search tree, levels 5")), qPrintable(again.text()));
    const QString json = path(QStringLiteral("configure-tree.json"));
    {
        const Run r3 = cli({QStringLiteral("query"), configured, take, QStringLiteral("--json"), json});
        QVERIFY2(r3.code == 0, qPrintable(r3.text()));
    }
    const QJsonObject tree = readJson(json).object();
    QCOMPARE(tree.value("search").toObject().value("mode").toString(), QStringLiteral("tree"));
    QCOMPARE(tree.value("trace").toArray().size(), 5);
}

void TestCliLibrary::missingForeignAndLockedLibraries()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1");
    const QString take = auslan(QStringLiteral("tctodd1/hello-1.tsd"));
    // Every subcommand that works on an existing library, with its other arguments.
    const std::vector<std::pair<QString, QStringList>> actions = {
        {QStringLiteral("import"), {take}},
        {QStringLiteral("list"), {}},
        {QStringLiteral("query"), {take}},
        {QStringLiteral("remove"), {QStringLiteral("1")}},
        {QStringLiteral("relabel"), {QStringLiteral("1"), QStringLiteral("x")}},
        {QStringLiteral("check"), {}},
        {QStringLiteral("configure"), {QStringLiteral("--normalise"), QStringLiteral("none")}},
    };
    auto arguments = [](const std::pair<QString, QStringList> &action, const QString &library) {
        return QStringList{action.first, library} + action.second;
    };

    // No library at all.
    const QString missing = path(QStringLiteral("missing.motiondex"));
    for (const auto &action : actions) {
        const Run run = cli(arguments(action, missing));
        QVERIFY2(run.code == 1, qPrintable(action.first + QLatin1Char('\n') + run.text()));
        QVERIFY2(run.err.contains(QLatin1String("there is no library")), qPrintable(run.text()));
        QVERIFY2(!QFileInfo::exists(missing), qPrintable(action.first)); // and none was made
    }

    // Files that are not libraries: a text file and somebody's SQLite address book.
    const QString text = path(QStringLiteral("notes.motiondex"));
    {
        QFile f(text);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("shopping: milk, eggs\n");
    }
    const QString contacts = path(QStringLiteral("contacts.db"));
    QVERIFY(withDatabase(contacts, [](QSqlDatabase &db) {
        QSqlQuery q(db);
        return q.exec(QStringLiteral("CREATE TABLE contacts(name TEXT, phone TEXT)"))
               && q.exec(QStringLiteral("INSERT INTO contacts VALUES('Ann', '555-0100')"));
    }));
    for (const QString &foreign : {text, contacts}) {
        const QByteArray bytes = fileBytes(foreign);
        for (const auto &action : actions) {
            const Run run = cli(arguments(action, foreign));
            QVERIFY2(run.code == 1, qPrintable(action.first + QLatin1Char('\n') + run.text()));
            QVERIFY2(run.err.contains(QLatin1String("not a MotionDex library")),
                     qPrintable(action.first + QLatin1Char('\n') + run.text()));
        }
        const Run create = cli({QStringLiteral("create"), foreign});
        QVERIFY2(create.code == 1, qPrintable(create.text()));
        QVERIFY2(fileBytes(foreign) == bytes, qPrintable(foreign));
    }

    // A library another program holds an exclusive lock on: every subcommand waits a
    // little, then says so (all at once, so that the waits overlap).
    const QString locked = copyOfLibrary(QStringLiteral("locked.motiondex"));
    QVERIFY(!locked.isEmpty());
    const QByteArray bytes = fileBytes(locked);
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("locker"));
        db.setDatabaseName(locked);
        QVERIFY(db.open());
        QSqlQuery lock(db);
        QVERIFY2(lock.exec(QStringLiteral("BEGIN EXCLUSIVE")), qPrintable(lock.lastError().text()));
        QElapsedTimer timer;
        timer.start();
        std::vector<std::unique_ptr<QProcess>> processes;
        for (const auto &action : actions)
            processes.push_back(start(arguments(action, locked)));
        for (std::size_t i = 0; i < processes.size(); ++i) {
            const Run run = finish(*processes[i], timer);
            const QString what = actions[i].first + QLatin1Char('\n') + run.text();
            QVERIFY2(run.code == 1, qPrintable(what));
            QVERIFY2(run.err.contains(QLatin1String("locked")), qPrintable(what));
            QVERIFY2(run.ms >= 1000, qPrintable(what)); // it waited for the lock before giving up
        }
        QVERIFY(lock.exec(QStringLiteral("ROLLBACK")));
        lock = QSqlQuery();
        db.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("locker"));
    QCOMPARE(fileBytes(locked), bytes);
    // Unlocked, it is a library again.
    const Run run = cli({QStringLiteral("check"), locked});
    QVERIFY2(run.code == 0, qPrintable(run.text()));
}

void TestCliLibrary::usageErrors()
{
    const QString library = m_library.isEmpty() ? path(QStringLiteral("any.motiondex")) : m_library;
    const QString take = auslan(QStringLiteral("tctodd1/hello-1.tsd"));
    const std::vector<QStringList> cases = {
        {},
        {QStringLiteral("frobnicate"), library},
        {QStringLiteral("create")},
        {QStringLiteral("create"), path(QStringLiteral("u1.motiondex")), path(QStringLiteral("u2.motiondex"))},
        {QStringLiteral("import"), library},
        {QStringLiteral("import"), library, take, QStringLiteral("--label-from"), QStringLiteral("colour")},
        {QStringLiteral("list")},
        {QStringLiteral("list"), library, QStringLiteral("extra")},
        {QStringLiteral("query"), library},
        {QStringLiteral("query"), library, take, take},
        {QStringLiteral("query"), library, take, QStringLiteral("--top"), QStringLiteral("many")},
        {QStringLiteral("query"), library, take, QStringLiteral("--search"), QStringLiteral("sideways")},
        {QStringLiteral("remove"), library},
        {QStringLiteral("remove"), library, QStringLiteral("first")},
        {QStringLiteral("remove"), library, QStringLiteral("0")},
        {QStringLiteral("relabel"), library, QStringLiteral("1")},
        {QStringLiteral("relabel"), library, QStringLiteral("1"), QStringLiteral("  ")},
        {QStringLiteral("relabel"), library, QStringLiteral("one"), QStringLiteral("x")},
        {QStringLiteral("check")},
        {QStringLiteral("check"), library, QStringLiteral("extra")},
        {QStringLiteral("configure")},
        {QStringLiteral("configure"), library, QStringLiteral("extra")},
        {QStringLiteral("configure"), library, QStringLiteral("--normalise"), QStringLiteral("sometimes")},
        {QStringLiteral("list"), library, QStringLiteral("--no-such-option")},
    };
    const QByteArray bytes = fileBytes(library);
    for (const QStringList &arguments : cases) {
        const Run run = cli(arguments);
        QVERIFY2(run.code == 2, qPrintable(arguments.join(QLatin1Char(' ')) + QLatin1Char('\n') + run.text()));
        QVERIFY2(!run.err.isEmpty(), qPrintable(arguments.join(QLatin1Char(' '))));
    }
    QVERIFY(!QFileInfo::exists(path(QStringLiteral("u1.motiondex"))));
    QCOMPARE(fileBytes(library), bytes); // no usage error touched the library
    // --help is not an error.
    const Run help = cli({QStringLiteral("--help")});
    QCOMPARE(help.code, 0);
    QVERIFY(help.out.contains(QLatin1String("configure")));
    // Issue 11: --version was an unknown command, and a subcommand's usage line
    // named the program's path without the subcommand.
    const Run version = command({QStringLiteral("--version")});
    QCOMPARE(version.code, 0);
    QVERIFY2(version.out.startsWith(QLatin1String("motiondex-cli 0.")), qPrintable(version.text()));
    QVERIFY2(help.out.startsWith(QLatin1String("Usage: motiondex-cli library [options] ACTION LIBRARY")),
             qPrintable(help.out));
    const Run info = command({QStringLiteral("info"), QStringLiteral("--help")});
    QCOMPARE(info.code, 0);
    QVERIFY2(info.out.startsWith(QLatin1String("Usage: motiondex-cli info [options] FILE")), qPrintable(info.out));
    const Run hostile = command({QStringLiteral("bench"), QStringLiteral("hostile"), QStringLiteral("--nonsense")});
    QCOMPARE(hostile.code, 2);
    QVERIFY2(hostile.err.contains(QLatin1String("Usage: motiondex-cli bench hostile [options]")),
             qPrintable(hostile.err));
}

QTEST_GUILESS_MAIN(TestCliLibrary)

// Issue 13: a take of 1e200 or 1e-200 passed `info`, then aborted `query` and
// `eval` (exit 134) or failed the whole library. Now it is refused at load,
// naming the file, the place and the limit, and the other takes go on.
void TestCliLibrary::valuesBeyondTheLimitsAreRefused()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString folder = dir.filePath(QStringLiteral("takes"));
    QVERIFY(QDir().mkpath(folder));
    const auto write = [](const QString &file, double scale, int seed) {
        QFile f(file);
        if (!f.open(QIODevice::WriteOnly))
            return false;
        QTextStream text(&f);
        text << "a,b,c\n";
        for (int r = 0; r < 12; ++r)
            text << QString::number(scale * (1 + (r * 7 + seed) % 5), 'g', 17) << ','
                 << QString::number(scale * (1 + (r * 3 + seed) % 4), 'g', 17) << ','
                 << QString::number(scale * (r % 3 + seed), 'g', 17) << '\n';
        return true;
    };
    const QString big = QDir(folder).filePath(QStringLiteral("big-1.csv"));
    const QString tiny = dir.filePath(QStringLiteral("tiny-1.csv"));
    QVERIFY(write(big, 1e200, 1));
    QVERIFY(write(tiny, 1e-200, 2));
    for (int i = 0; i < 4; ++i)
        QVERIFY(write(QDir(folder).filePath(QStringLiteral("wave-%1.csv").arg(i + 1)), 1.0, i));

    const Run info = command({QStringLiteral("info"), big});
    QVERIFY2(info.code == 1, qPrintable(info.text()));
    QVERIFY2(
        info.err.contains(QStringLiteral("big-1.csv: frame 1, column 1: value 2e+200 is beyond the limit of ±1e+100")),
        qPrintable(info.text()));

    // A file that reads: info --json says what it holds, as the text does.
    const QString wave = QDir(folder).filePath(QStringLiteral("wave-2.csv"));
    const QString infoJson = dir.filePath(QStringLiteral("info.json"));
    const Run good = command({QStringLiteral("info"), wave, QStringLiteral("--json"), infoJson});
    QVERIFY2(good.code == 0, qPrintable(good.text()));
    const QJsonObject described = readJson(infoJson).object();
    QCOMPARE(described.value("file").toString(), wave);
    QCOMPARE(described.value("label").toString(), QStringLiteral("wave"));
    QCOMPARE(described.value("attributes").toInt(), 3);
    QCOMPARE(described.value("channels").toArray().size(), 3);
    QCOMPARE(described.value("channels").toArray().at(0).toString(), QStringLiteral("a"));
    QVERIFY2(good.out.contains(QStringLiteral("frames:     %1").arg(described.value("frames").toInt())),
             qPrintable(good.out));
    QVERIFY(described.value("frames").toInt() > 1);

    const Run tinyQuery = command({QStringLiteral("query"), tiny, folder});
    QVERIFY2(tinyQuery.code == 1, qPrintable(tinyQuery.text()));
    QVERIFY2(
        tinyQuery.err.contains(QStringLiteral("tiny-1.csv: the largest value is 5e-200, below the limit of 1e-100")),
        qPrintable(tinyQuery.text()));

    // The library folder holds the big take: it is named and left out, the rest answer.
    const Run query = command({QStringLiteral("query"), QDir(folder).filePath(QStringLiteral("wave-1.csv")), folder});
    QVERIFY2(query.code == 0, qPrintable(query.text()));
    QVERIFY2(query.err.contains(QStringLiteral("big-1.csv")), qPrintable(query.text()));
    QVERIFY2(query.out.contains(QStringLiteral("rank")), qPrintable(query.text()));

    const Run eval = command({QStringLiteral("eval"), folder});
    QVERIFY2(eval.code == 0, qPrintable(eval.text()));
    QVERIFY2(eval.err.contains(QStringLiteral("big-1.csv")), qPrintable(eval.text()));
}

// --c3d analog reads a C3D file's analog channels instead of its markers.
void TestCliLibrary::c3dContentOption()
{
    const QString relative = QStringLiteral("c3d/others/Gait.c3d");
    MOTIONDEX_REQUIRE_SHARED_DATA(relative);
    const QString gait = sharedDataPath(relative);
    const Run analog = command({QStringLiteral("info"), gait, QStringLiteral("--c3d"), QStringLiteral("analog")});
    QVERIFY2(analog.code == 0, qPrintable(analog.text()));
    QVERIFY2(analog.out.contains(QLatin1String("attributes: 28\n")), qPrintable(analog.text()));
    QVERIFY2(analog.out.contains(QLatin1String("rate:       1000 Hz")), qPrintable(analog.text()));
    QVERIFY2(analog.out.contains(QLatin1String(" F1X F1Y F1Z")), qPrintable(analog.text()));
    const Run points = command({QStringLiteral("info"), gait, QStringLiteral("--c3d"), QStringLiteral("points")});
    QVERIFY2(points.code == 0 && points.out.contains(QLatin1String("rate:       100 Hz")), qPrintable(points.text()));
    const Run bad = command({QStringLiteral("info"), gait, QStringLiteral("--c3d"), QStringLiteral("sideways")});
    QVERIFY2(bad.code == 2 && bad.err.contains(QLatin1String("--c3d is points or analog")), qPrintable(bad.text()));
    const Run help = command({QStringLiteral("info"), QStringLiteral("--help")});
    QVERIFY2(help.out.contains(QLatin1String("--c3d <points|analog>")), qPrintable(help.text()));
}

#include "tst_cli_library.moc"
