// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// A library on a PostgreSQL server, as a clinic or a school shares one: a real
// server this suite starts (tests/common/postgres_server.h), `motiondex-cli
// library` and the session code against it, compared with the same takes in a
// SQLite file; two clients importing at once; another client's changes
// reaching an open session; a read-only role; a server restarted and a client
// killed in the middle of an import.
#include "cli_process.h"
#include "library_session.h"
#include "library_store.h"
#include "postgres_server.h"
#include "shared_data.h"
#include "take_table_model.h"
#include "tcp_proxy.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace motiondex;

namespace {

Run cli(const QStringList &arguments)
{
    return command(QStringList{QStringLiteral("library")} + arguments);
}

QStringList auslanFiles(const QString &session, int from, int count)
{
    const QDir dir(sharedDataPath(QStringLiteral("auslan-hq/") + session));
    QStringList files;
    for (const QString &name : dir.entryList({QStringLiteral("*.tsd")}, QDir::Files, QDir::Name).mid(from, count))
        files << dir.filePath(name);
    return files;
}

// `library check`: SQLite's own check for a file, and every row read back against its checksum.
bool checkPasses(const QString &library, Run *run)
{
    *run = cli({QStringLiteral("check"), library});
    return run->code == 0 && run->out.contains(QLatin1String("integrity: ok"));
}

QJsonDocument readJson(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()) : QJsonDocument();
}

// The columns of the takes table, in order: a library file's, through SQLite.
QStringList fileColumns(const QString &path)
{
    QStringList columns;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("columns"));
        db.setDatabaseName(path);
        db.open();
        QSqlQuery q(db);
        q.exec(QStringLiteral("PRAGMA table_info(takes)"));
        while (q.next())
            columns << q.value(1).toString();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("columns"));
    return columns;
}

} // namespace

class TestLibraryPostgresql : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanup() { LibrarySession::waitForClosedSessions(); }
    void cliGivesTheAnswersOfASqliteFile();
    void bothBackEndsShareTheMigrations();
    void newerAndForeignDatabasesAreLeftUntouched();
    void addressWithAPasswordIsRefused();
    void twoClientsImportAtOnce();
    void anotherClientsChangesReachAnOpenSession();
    void readOnlyRoleSearchesButCannotChange();
    void revokedRightIsAClearErrorAndChangesNothing();
    void serverRestartMidImportLosesNothing();
    void idleSessionFollowsAfterAServerRestart();
    void networkDropMidImportLosesNothing();
    void killedClientLosesOnlyItsUncommittedBatch();

private:
    QString newLibrary(); // a new empty database's name
    // A new database made a library by `library create`: its URL, and its name in `database`.
    QString createLibrary(QString *database);
    qint64 count(const QString &database, const QString &where = QString());
    QStringList serverColumns(const QString &database);
    // A 570-take import that lost its connection on the way: it said so, and every take is stored once.
    void verifyImportOutlivedTheConnection(const Run &run, const QString &database, const QString &library);

    PostgresServer m_server;
    bool m_started = false;
};

void TestLibraryPostgresql::initTestCase()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1");
    MOTIONDEX_REQUIRE_POSTGRES(m_server);
    m_started = true;
}

QString TestLibraryPostgresql::newLibrary()
{
    QString error;
    const QString database = m_server.createDatabase(&error);
    if (database.isEmpty())
        qWarning("%s", qPrintable(error));
    return database;
}

QString TestLibraryPostgresql::createLibrary(QString *database)
{
    *database = newLibrary();
    const QString library = m_server.url(*database);
    const Run run = cli({QStringLiteral("create"), library});
    if (database->isEmpty() || run.code != 0) {
        qWarning("%s", qPrintable(run.text()));
        return {};
    }
    return library;
}

qint64 TestLibraryPostgresql::count(const QString &database, const QString &where)
{
    QString error;
    QVariant value;
    if (!m_server.sql(database, QStringLiteral("SELECT count(*) FROM takes ") + where, &error, &value))
        return -1;
    return value.toLongLong();
}

QStringList TestLibraryPostgresql::serverColumns(const QString &database)
{
    QString error;
    QVariant columns;
    m_server.sql(database,
                 QStringLiteral("SELECT string_agg(column_name, ',' ORDER BY ordinal_position) FROM "
                                "information_schema.columns WHERE table_schema = 'public' AND table_name = 'takes'"),
                 &error, &columns);
    return columns.toString().split(QLatin1Char(','));
}

void TestLibraryPostgresql::verifyImportOutlivedTheConnection(const Run &run, const QString &database,
                                                              const QString &library)
{
    QVERIFY2(run.code == 0 && run.out.contains(QLatin1String("570 take(s) imported")), qPrintable(run.text()));
    QVERIFY2(run.err.contains(QLatin1String("lost and is back")), qPrintable(run.text()));
    QCOMPARE(count(database), 570);
    QCOMPARE(count(database, QStringLiteral("WHERE id IN (SELECT min(id) FROM takes GROUP BY source)")), 570);
    Run check;
    QVERIFY2(checkPasses(library, &check), qPrintable(check.text()));
}

void TestLibraryPostgresql::cliGivesTheAnswersOfASqliteFile()
{
    const QString database = newLibrary();
    QVERIFY(!database.isEmpty());
    const QString server = m_server.url(database);
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("same.motiondex"));
    const QStringList takes = auslanFiles(QStringLiteral("tctodd1"), 0, 90);
    QCOMPARE(takes.size(), 90);

    for (const QString &library : {server, file}) {
        Run run = cli({QStringLiteral("create"), library});
        QVERIFY2(run.code == 0, qPrintable(run.text()));
        run = cli(QStringList{QStringLiteral("import"), library} + takes);
        QVERIFY2(run.code == 0 && run.out.contains(QLatin1String("90 take(s) imported")), qPrintable(run.text()));
    }
    QCOMPARE(count(database), 90);

    // The same takes under the same ids, and the same answer to a query, to the last digit.
    QJsonArray lists[2];
    QJsonObject answers[2];
    const QString attempt = auslanFiles(QStringLiteral("tctodd2"), 3, 1).value(0);
    for (int i = 0; i < 2; ++i) {
        const QString library = i == 0 ? server : file;
        const QString json = dir.filePath(QStringLiteral("list%1.json").arg(i));
        Run run = cli({QStringLiteral("list"), library, QStringLiteral("--json"), json});
        QVERIFY2(run.code == 0, qPrintable(run.text()));
        lists[i] = readJson(json).array();
        const QString answer = dir.filePath(QStringLiteral("query%1.json").arg(i));
        run = cli({QStringLiteral("query"), library, attempt, QStringLiteral("--top"), QStringLiteral("5"),
                   QStringLiteral("--json"), answer});
        QVERIFY2(run.code == 0, qPrintable(run.text()));
        answers[i] = readJson(answer).object();
    }
    QCOMPARE(lists[0].size(), 90);
    for (int i = 0; i < 90; ++i) {
        QJsonObject a = lists[0][i].toObject(), b = lists[1][i].toObject();
        a.remove(QStringLiteral("created"));
        b.remove(QStringLiteral("created"));
        QCOMPARE(a, b);
    }
    QVERIFY(!answers[0][QStringLiteral("matches")].toArray().isEmpty());
    QCOMPARE(answers[0][QStringLiteral("matches")], answers[1][QStringLiteral("matches")]);
    QCOMPARE(answers[0][QStringLiteral("verdict")], answers[1][QStringLiteral("verdict")]);

    // The users' history (session_records.h) is kept on a server as in a file: a
    // practice session, and a comparison, kept again in place of the first.
    const QString label = QFileInfo(attempt).baseName().section(QLatin1Char('-'), 0, 0);
    for (int i = 0; i < 2; ++i) {
        const QString library = i == 0 ? server : file;
        const QString csv = dir.filePath(QStringLiteral("out%1.csv").arg(i));
        Run run = command({QStringLiteral("practice"), library, attempt, QStringLiteral("--csv"), csv,
                           QStringLiteral("--performer"), QStringLiteral("Kim"), QStringLiteral("--keep")});
        QVERIFY2(run.code == 0 && run.out.contains(QLatin1String("saved in the library as practice_session/")),
                 qPrintable(run.text()));
        const QString json = dir.filePath(QStringLiteral("compare%1.json").arg(i));
        const QStringList compare{QStringLiteral("compare"),
                                  library,
                                  attempt,
                                  QStringLiteral("--reference-label"),
                                  label,
                                  QStringLiteral("--csv"),
                                  csv,
                                  QStringLiteral("--json"),
                                  json};
        run = command(compare + QStringList{QStringLiteral("--keep")});
        QVERIFY2(run.code == 0 && run.out.contains(QLatin1String("the first comparison with these references")),
                 qPrintable(run.text()));
        run = command(compare + QStringList{QStringLiteral("--keep")});
        QVERIFY2(run.code == 0 && run.out.contains(QLatin1String("in place of the earlier comparison of this file")),
                 qPrintable(run.text()));
        run = command(compare);
        QVERIFY2(run.code == 0, qPrintable(run.text()));
        const QJsonArray earlier = readJson(json).object().value("earlier_comparisons").toArray();
        QCOMPARE(earlier.size(), 1);
        QCOMPARE(earlier.at(0).toObject().value("reference_label").toString(), label);
        QCOMPARE(earlier.at(0).toObject().value("take").toString(), QFileInfo(attempt).absoluteFilePath());
        QCOMPARE(earlier.at(0).toObject().value("channels").toInt(), 22);
    }
    QCOMPARE(count(database), 90); // the takes are untouched
    QVariant records;
    QString sqlError;
    QVERIFY2(m_server.sql(database,
                          QStringLiteral("SELECT count(*) FILTER (WHERE key LIKE 'practice_session/%') * 10 + "
                                         "count(*) FILTER (WHERE key LIKE 'comparison/%') FROM meta"),
                          &sqlError, &records),
             qPrintable(sqlError));
    QCOMPARE(records.toInt(), 11); // one practice session, one comparison

    // Edits land on the server and `check` reads every row back against its checksum.
    Run run = cli({QStringLiteral("relabel"), server, QStringLiteral("1"), QStringLiteral("renamed")});
    QVERIFY2(run.code == 0, qPrintable(run.text()));
    run = cli({QStringLiteral("remove"), server, QStringLiteral("2"), QStringLiteral("3")});
    QVERIFY2(run.code == 0, qPrintable(run.text()));
    QCOMPARE(count(database), 88);
    QCOMPARE(count(database, QStringLiteral("WHERE id = 1 AND label = 'renamed'")), 1);
    QVERIFY2(checkPasses(server, &run), qPrintable(run.text()));

    // A damaged row is found by `check` on a server as in a file.
    QString error;
    QVERIFY2(
        m_server.sql(database,
                     QStringLiteral("UPDATE takes SET frames = overlay(frames placing '\\xffffffff'::bytea from 41 "
                                    "for 4) WHERE id = 5"),
                     &error),
        qPrintable(error));
    run = cli({QStringLiteral("check"), server});
    QVERIFY2(run.code != 0 && run.out.contains(QLatin1String("take 5")), qPrintable(run.text()));
}

void TestLibraryPostgresql::bothBackEndsShareTheMigrations()
{
    const QString database = newLibrary();
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("columns.motiondex"));
    for (const QString &library : {m_server.url(database), file})
        QCOMPARE(cli({QStringLiteral("create"), library}).code, 0);
    const QStringList columns = serverColumns(database);
    QCOMPARE(columns, fileColumns(file));
    QVERIFY(columns.contains(QLatin1String("checksum")));
    QString error;
    QVariant version;
    QVERIFY(m_server.sql(database, QStringLiteral("SELECT value FROM meta WHERE key = 'schema_version'"), &error,
                         &version));
    QCOMPARE(version.toInt(), LibraryStore::schemaVersion);

    // A version-1 server library (no checksums yet) is upgraded by the same step
    // as a version-1 file: the column is added and every row gets its checksum.
    const QString old = newLibrary();
    for (const char *statement :
         {"CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)",
          "CREATE TABLE takes(id BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY, label TEXT NOT NULL, performer "
          "TEXT NOT NULL DEFAULT '', source TEXT NOT NULL DEFAULT '', created TEXT NOT NULL, frame_rate DOUBLE "
          "PRECISION NOT NULL, rows BIGINT NOT NULL, cols BIGINT NOT NULL, channels TEXT NOT NULL, frames BYTEA NOT "
          "NULL)",
          "INSERT INTO meta VALUES('schema_version', '1')",
          // Two frames of two channels: 0.5, 1, 1.5, 2 as little-endian doubles.
          "INSERT INTO takes(label, created, frame_rate, rows, cols, channels, frames) VALUES('old', "
          "'2026-01-01T00:00:00', 100, 2, 2, '[\"a\",\"b\"]', "
          "'\\x000000000000e03f000000000000f03f000000000000f83f0000000000000040'::bytea)"})
        QVERIFY2(m_server.sql(old, QString::fromLatin1(statement), &error), qPrintable(error));
    Run run;
    QVERIFY2(checkPasses(m_server.url(old), &run), qPrintable(run.text()));
    QVERIFY(m_server.sql(old, QStringLiteral("SELECT value FROM meta WHERE key = 'schema_version'"), &error, &version));
    QCOMPARE(version.toInt(), LibraryStore::schemaVersion);
    QCOMPARE(count(old, QStringLiteral("WHERE checksum IS NOT NULL")), 1);
    QCOMPARE(serverColumns(old), columns);
}

void TestLibraryPostgresql::newerAndForeignDatabasesAreLeftUntouched()
{
    const QString newer = newLibrary();
    QCOMPARE(cli({QStringLiteral("create"), m_server.url(newer)}).code, 0);
    QString error;
    QVERIFY(m_server.sql(newer, QStringLiteral("UPDATE meta SET value = '99' WHERE key = 'schema_version'"), &error));
    QVERIFY(m_server.sql(newer, QStringLiteral("CREATE TABLE later_feature(x INT)"), &error));
    const QString dumpMeta = QStringLiteral("SELECT string_agg(key || '=' || value, ';' ORDER BY key) FROM meta");
    QVariant before, after;
    QVERIFY(m_server.sql(newer, dumpMeta, &error, &before));
    for (const QString &action : {QStringLiteral("list"), QStringLiteral("check"), QStringLiteral("import")}) {
        QStringList arguments{action, m_server.url(newer)};
        if (action == QLatin1String("import"))
            arguments << auslanFiles(QStringLiteral("tctodd1"), 0, 1);
        const Run run = cli(arguments);
        QVERIFY2(run.code == 1 && run.err.contains(QLatin1String("newer MotionDex")), qPrintable(run.text()));
    }
    QVERIFY(m_server.sql(newer, dumpMeta, &error, &after));
    QCOMPARE(after, before); // nothing was written: not the version, the layout or the parameters
    QVERIFY(before.toString().contains(QLatin1String("schema_version=99")));
    QCOMPARE(count(newer), 0);
    QVariant value;

    const QString foreign = newLibrary();
    QVERIFY(m_server.sql(foreign, QStringLiteral("CREATE TABLE patients(id INT, name TEXT)"), &error));
    Run run = cli(
        {QStringLiteral("import"), m_server.url(foreign), auslanFiles(QStringLiteral("tctodd1"), 0, 1).value(0)});
    QVERIFY2(run.code == 1 && run.err.contains(QLatin1String("not a MotionDex library")), qPrintable(run.text()));
    QVERIFY(m_server.sql(foreign,
                         QStringLiteral("SELECT string_agg(table_name, ',') FROM information_schema.tables WHERE "
                                        "table_schema = 'public'"),
                         &error, &value));
    QCOMPARE(value.toString(), QStringLiteral("patients"));

    // A database that is not there, and a server that is not there: said, not crashed or hung.
    run = cli({QStringLiteral("list"), m_server.url(QStringLiteral("no_such_library"))});
    QVERIFY2(run.code == 1 && run.err.contains(QLatin1String("does not exist")), qPrintable(run.text()));
    run = cli({QStringLiteral("list"), QStringLiteral("postgresql://admin@127.0.0.1:1/x")});
    QVERIFY2(run.code == 1 && run.err.contains(QLatin1String("cannot be reached")), qPrintable(run.text()));
}

void TestLibraryPostgresql::addressWithAPasswordIsRefused()
{
    const QString database = newLibrary();
    for (const QString &address :
         {QStringLiteral("postgresql://admin:secret@127.0.0.1:%1/%2").arg(m_server.port()).arg(database),
          m_server.url(database) + QStringLiteral("?password=secret")}) {
        const Run run = cli({QStringLiteral("create"), address});
        QVERIFY2(run.code == 1 && run.err.contains(QLatin1String("PGPASSWORD")), qPrintable(run.text()));
    }
    const Run run = cli({QStringLiteral("create"), m_server.url(database) + QStringLiteral("?colour=blue")});
    QVERIFY2(run.code == 1 && run.err.contains(QLatin1String("\"colour\"")), qPrintable(run.text()));
    QString error;
    QVariant tables;
    QVERIFY(m_server.sql(database,
                         QStringLiteral("SELECT count(*) FROM information_schema.tables WHERE table_schema = 'public'"),
                         &error, &tables));
    QCOMPARE(tables.toInt(), 0);
}

void TestLibraryPostgresql::twoClientsImportAtOnce()
{
    QString database;
    const QString library = createLibrary(&database);
    QVERIFY(!library.isEmpty());
    const QStringList first = auslanFiles(QStringLiteral("tctodd1"), 0, 200);
    const QStringList second = auslanFiles(QStringLiteral("tctodd2"), 0, 200);
    QElapsedTimer timer;
    timer.start();
    auto a = startCommand(QStringList{QStringLiteral("library"), QStringLiteral("import"), library} + first);
    auto b = startCommand(QStringList{QStringLiteral("library"), QStringLiteral("import"), library} + second);
    const Run ra = finish(*a, timer);
    const Run rb = finish(*b, timer);
    QVERIFY2(ra.code == 0, qPrintable(ra.text()));
    QVERIFY2(rb.code == 0, qPrintable(rb.text()));
    QCOMPARE(count(database), 400);
    QCOMPARE(count(database, QStringLiteral("WHERE source LIKE '%tctodd1%'")), 200);
    QCOMPARE(count(database, QStringLiteral("WHERE source LIKE '%tctodd2%'")), 200);
    Run check;
    QVERIFY2(checkPasses(library, &check), qPrintable(check.text()));
}

void TestLibraryPostgresql::anotherClientsChangesReachAnOpenSession()
{
    QString database;
    const QString library = createLibrary(&database);
    QVERIFY(!library.isEmpty());
    QCOMPARE(cli(QStringList{QStringLiteral("import"), library} + auslanFiles(QStringLiteral("tctodd1"), 0, 30)).code,
             0);

    LibrarySession session(library);
    QSignalSpy notices(&session, &LibrarySession::notify);
    QTRY_VERIFY_WITH_TIMEOUT(session.isReady(), 20000);
    QTRY_COMPARE_WITH_TIMEOUT(session.takes()->totalCount(), 30, 20000);
    QVERIFY(!session.isReadOnly());

    // Another workstation imports, relabels and removes: this session follows each within a second or so
    // (the latency is printed, not asserted: the machines are shared).
    QElapsedTimer since;
    Run run = cli(QStringList{QStringLiteral("import"), library} + auslanFiles(QStringLiteral("tctodd1"), 30, 20));
    QVERIFY2(run.code == 0, qPrintable(run.text()));
    since.start();
    QTRY_COMPARE_WITH_TIMEOUT(session.takes()->totalCount(), 50, 10000);
    qInfo("an import by another client reached the session %lld ms after it ended", since.elapsed());

    run = cli({QStringLiteral("relabel"), library, QStringLiteral("4"), QStringLiteral("elsewhere")});
    QVERIFY2(run.code == 0, qPrintable(run.text()));
    since.start();
    QTRY_COMPARE_WITH_TIMEOUT(session.takes()->labelOf(4), QStringLiteral("elsewhere"), 10000);
    qInfo("a relabel by another client reached the session %lld ms after it ended", since.elapsed());

    run = cli({QStringLiteral("remove"), library, QStringLiteral("5"), QStringLiteral("6")});
    QVERIFY2(run.code == 0, qPrintable(run.text()));
    since.start();
    QTRY_COMPARE_WITH_TIMEOUT(session.takes()->totalCount(), 48, 10000);
    qInfo("a removal by another client reached the session %lld ms after it ended", since.elapsed());
    QCOMPARE(session.takes()->rowOf(5), -1);

    // The index follows: re-derived in the background over the 48 takes, with the new label in it.
    QTRY_VERIFY_WITH_TIMEOUT(session.summary().state == IndexSummary::State::UpToDate && session.snapshot()
                                 && session.snapshot()->size() == 48,
                             30000);
    bool saidSo = false;
    for (const QList<QVariant> &notice : notices)
        saidSo = saidSo || notice.at(0).value<Notification>().text.contains(QLatin1String("Another workstation"));
    QVERIFY(saidSo);

    // The library's parameters are the library's: set elsewhere, they reach this session and its index.
    QCOMPARE(session.params().normalisation, Normalisation::Centred);
    run = cli({QStringLiteral("configure"), library, QStringLiteral("--normalise"), QStringLiteral("channels")});
    QVERIFY2(run.code == 0, qPrintable(run.text()));
    QTRY_COMPARE_WITH_TIMEOUT(session.params().normalisation, Normalisation::Channels, 10000);
    QTRY_VERIFY_WITH_TIMEOUT(session.summary().state == IndexSummary::State::UpToDate
                                 && session.snapshot()->params().normalisation == Normalisation::Channels,
                             30000);

    // And this session's own edit reaches the server (the last writer wins).
    QSignalSpy finished(&session, &LibrarySession::requestFinished);
    const quint64 request = session.relabel({4}, {QStringLiteral("back")});
    QTRY_VERIFY_WITH_TIMEOUT(!finished.isEmpty(), 10000);
    QCOMPARE(finished.first().at(0).toULongLong(), request);
    QCOMPARE(count(database, QStringLiteral("WHERE id = 4 AND label = 'back'")), 1);
}

void TestLibraryPostgresql::readOnlyRoleSearchesButCannotChange()
{
    QString database;
    const QString owner = createLibrary(&database);
    QVERIFY(!owner.isEmpty());
    QCOMPARE(cli(QStringList{QStringLiteral("import"), owner} + auslanFiles(QStringLiteral("tctodd1"), 0, 40)).code, 0);
    QString error;
    m_server.sql(database, QStringLiteral("CREATE ROLE student LOGIN"), &error); // once per server
    QVERIFY2(m_server.sql(database, QStringLiteral("GRANT SELECT ON ALL TABLES IN SCHEMA public TO student"), &error),
             qPrintable(error));
    const QString reader = m_server.url(database, QStringLiteral("student"));

    QTemporaryDir dir;
    const QString json = dir.filePath(QStringLiteral("list.json"));
    Run run = cli({QStringLiteral("list"), reader, QStringLiteral("--json"), json});
    QVERIFY2(run.code == 0, qPrintable(run.text()));
    QCOMPARE(readJson(json).array().size(), 40);
    run = cli({QStringLiteral("query"), reader, auslanFiles(QStringLiteral("tctodd2"), 0, 1).value(0)});
    QVERIFY2(run.code == 0 && run.out.contains(QLatin1String("rank")), qPrintable(run.text()));
    for (const QStringList &edit :
         {QStringList{QStringLiteral("import"), reader, auslanFiles(QStringLiteral("tctodd2"), 0, 1).value(0)},
          QStringList{QStringLiteral("relabel"), reader, QStringLiteral("1"), QStringLiteral("x")},
          QStringList{QStringLiteral("remove"), reader, QStringLiteral("1")}}) {
        run = cli(edit);
        QVERIFY2(run.code == 1 && (run.err + run.out).contains(QLatin1String("The role student may not change")),
                 qPrintable(edit.first() + QLatin1Char('\n') + run.text()));
    }
    // Nor keep a practice session or a comparison in it; the grading and the
    // comparing themselves are allowed, and their CSVs are written.
    const QString attempt = auslanFiles(QStringLiteral("tctodd2"), 0, 1).value(0);
    const QString label = QFileInfo(attempt).baseName().section(QLatin1Char('-'), 0, 0);
    for (const QString &kind : {QStringLiteral("practice"), QStringLiteral("compare")}) {
        const QString csv = dir.filePath(kind + QStringLiteral(".csv"));
        QStringList edit{kind, reader, attempt, QStringLiteral("--csv"), csv, QStringLiteral("--keep")};
        if (kind == QLatin1String("compare"))
            edit << QStringLiteral("--reference-label") << label;
        run = command(edit);
        QVERIFY2(run.code == 1 && (run.err + run.out).contains(QLatin1String("The role student may not change")),
                 qPrintable(kind + QLatin1Char('\n') + run.text()));
        QVERIFY2(QFileInfo::exists(csv), qPrintable(csv));
    }
    QVariant records;
    QVERIFY2(m_server.sql(database, QStringLiteral("SELECT count(*) FROM meta WHERE key LIKE '%/%'"), &error, &records),
             qPrintable(error));
    QCOMPARE(records.toInt(), 0);
    QCOMPARE(count(database), 40);
    QCOMPARE(count(database, QStringLiteral("WHERE label = 'x'")), 0);

    // The desktop's session says why, for the window to show on every disabled edit.
    LibrarySession session(reader);
    QTRY_VERIFY_WITH_TIMEOUT(session.isReady(), 20000);
    QVERIFY(session.isReadOnly());
    QVERIFY2(session.readOnlyReason().contains(QLatin1String("student")), qPrintable(session.readOnlyReason()));
}

void TestLibraryPostgresql::revokedRightIsAClearErrorAndChangesNothing()
{
    QString database;
    const QString owner = createLibrary(&database);
    QVERIFY(!owner.isEmpty());
    QString error;
    m_server.sql(database, QStringLiteral("CREATE ROLE teacher LOGIN"), &error);
    QVERIFY2(
        m_server.sql(database,
                     QStringLiteral("GRANT SELECT, INSERT, UPDATE, DELETE ON ALL TABLES IN SCHEMA public TO teacher"),
                     &error),
        qPrintable(error));
    LibrarySession session(m_server.url(database, QStringLiteral("teacher")));
    QTRY_VERIFY_WITH_TIMEOUT(session.isReady(), 20000);
    QVERIFY(!session.isReadOnly());
    // The administrator takes the right away while the session is open: the
    // server refuses the import, the message says so, and no row was written.
    QVERIFY(m_server.sql(database, QStringLiteral("REVOKE INSERT ON takes FROM teacher"), &error));
    QSignalSpy imported(&session, &LibrarySession::importFinished);
    session.importPaths(auslanFiles(QStringLiteral("tctodd1"), 0, 3), LoadOptions{}, QString());
    QTRY_VERIFY_WITH_TIMEOUT(!imported.isEmpty(), 20000);
    const ImportReport report = imported.first().at(1).value<ImportReport>();
    QCOMPARE(report.count(ImportItem::Status::Imported), 0);
    QCOMPARE(report.count(ImportItem::Status::Failed), 3);
    QVERIFY2(report.items.first().reason.contains(QLatin1String("refused the change")),
             qPrintable(report.items.first().reason));
    QCOMPARE(count(database), 0);
    QVariant layouts;
    QVERIFY(m_server.sql(database, QStringLiteral("SELECT count(*) FROM meta WHERE key = 'channel_layout'"), &error,
                         &layouts));
    QCOMPARE(layouts.toInt(), 0); // the layout was to be stored in the same transaction, and was not
}

void TestLibraryPostgresql::serverRestartMidImportLosesNothing()
{
    QString database;
    const QString library = createLibrary(&database);
    QVERIFY(!library.isEmpty());
    const QStringList files = auslanFiles(QStringLiteral("tctodd3"), 0, 285)
                              + auslanFiles(QStringLiteral("tctodd4"), 0, 285);
    QCOMPARE(files.size(), 570);
    QElapsedTimer timer;
    timer.start();
    auto import = startCommand(QStringList{QStringLiteral("library"), QStringLiteral("import"), library} + files);
    // Once the first batch is in, the server restarts under the import.
    QTRY_VERIFY_WITH_TIMEOUT(count(database) >= 64, 60000);
    QVERIFY2(import->state() == QProcess::Running, "the import finished before the server could be restarted");
    QString error;
    QVERIFY2(m_server.restart(&error), qPrintable(error));
    verifyImportOutlivedTheConnection(finish(*import, timer), database, library);
}

void TestLibraryPostgresql::idleSessionFollowsAfterAServerRestart()
{
    QString database;
    const QString library = createLibrary(&database);
    QVERIFY(!library.isEmpty());
    QCOMPARE(cli(QStringList{QStringLiteral("import"), library} + auslanFiles(QStringLiteral("tctodd2"), 0, 10)).code,
             0);
    LibrarySession session(library);
    QSignalSpy notices(&session, &LibrarySession::notify);
    QTRY_VERIFY_WITH_TIMEOUT(session.isReady() && session.takes()->totalCount() == 10, 20000);
    // The server restarts while the session does nothing: its LISTEN connection
    // is gone with it. It must find out, connect again, say so, and catch up
    // with what another client stored meanwhile.
    QString error;
    QVERIFY2(m_server.restart(&error), qPrintable(error));
    const Run run = cli(QStringList{QStringLiteral("import"), library} + auslanFiles(QStringLiteral("tctodd2"), 10, 5));
    QVERIFY2(run.code == 0, qPrintable(run.text()));
    QTRY_COMPARE_WITH_TIMEOUT(session.takes()->totalCount(), 15, 20000);
    bool saidSo = false;
    for (const QList<QVariant> &notice : notices)
        saidSo = saidSo || notice.at(0).value<Notification>().text.contains(QLatin1String("lost and is back"));
    QVERIFY(saidSo);
    // And it hears the next change as it happens again (it listens on the new connection).
    QVERIFY(cli({QStringLiteral("relabel"), library, QStringLiteral("1"), QStringLiteral("heard")}).code == 0);
    QTRY_COMPARE_WITH_TIMEOUT(session.takes()->labelOf(1), QStringLiteral("heard"), 10000);
}

void TestLibraryPostgresql::networkDropMidImportLosesNothing()
{
    QString database;
    QVERIFY(!createLibrary(&database).isEmpty());
    // The client reaches the server through a relay; the relay drops every
    // connection and refuses new ones for three seconds, as a network that goes away.
    TcpProxy relay(quint16(m_server.port()));
    QVERIFY(relay.port() > 0);
    const QString library = QStringLiteral("postgresql://admin@127.0.0.1:%1/%2").arg(relay.port()).arg(database);
    const QStringList files = auslanFiles(QStringLiteral("tctodd5"), 0, 285)
                              + auslanFiles(QStringLiteral("tctodd6"), 0, 285);
    QElapsedTimer timer;
    timer.start();
    auto import = startCommand(QStringList{QStringLiteral("library"), QStringLiteral("import"), library} + files);
    QTRY_VERIFY_WITH_TIMEOUT(count(database) >= 64, 60000);
    QVERIFY2(import->state() == QProcess::Running, "the import finished before the network could be dropped");
    relay.setRefusing(true);
    relay.cut();
    QTest::qWait(3000);
    relay.setRefusing(false);
    // The relay runs on this event loop: wait with it running.
    QTRY_VERIFY_WITH_TIMEOUT(import->state() == QProcess::NotRunning, 120000);
    verifyImportOutlivedTheConnection(finish(*import, timer), database, m_server.url(database));
}

void TestLibraryPostgresql::killedClientLosesOnlyItsUncommittedBatch()
{
    QString database;
    const QString library = createLibrary(&database);
    QVERIFY(!library.isEmpty());
    const QStringList files = auslanFiles(QStringLiteral("tctodd5"), 0, 285)
                              + auslanFiles(QStringLiteral("tctodd6"), 0, 285);
    auto import = startCommand(QStringList{QStringLiteral("library"), QStringLiteral("import"), library} + files);
    QTRY_VERIFY_WITH_TIMEOUT(count(database) >= 64, 60000);
    QVERIFY2(import->state() == QProcess::Running, "the import finished before it could be killed");
    import->kill(); // SIGKILL: no chance to finish its batch
    QVERIFY(import->waitForFinished(10000));
    QCOMPARE(import->exitStatus(), QProcess::CrashExit);
    // What it committed is there, whole batches of 64 takes in file order; its open batch is gone.
    const qint64 stored = count(database);
    QVERIFY2(stored >= 64 && stored < 570 && stored % 64 == 0, qPrintable(QString::number(stored)));
    QString error;
    QVariant last;
    QVERIFY(m_server.sql(database, QStringLiteral("SELECT source FROM takes ORDER BY id DESC LIMIT 1"), &error, &last));
    QCOMPARE(last.toString(), files.at(int(stored) - 1));
    Run check;
    QVERIFY2(checkPasses(library, &check), qPrintable(check.text()));
}

QTEST_GUILESS_MAIN(TestLibraryPostgresql)
#include "tst_library_postgresql.moc"
