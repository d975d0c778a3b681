// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// LibrarySession on real SQLite files and real Auslan/HuGaDB recordings: the
// import contract (batches in any order give the index of one import), the
// background re-derivation, the channel-layout rule, cancel, undo, per-library
// parameters, what opening does to files that are not (or not yet) libraries,
// and switching libraries through SessionManager.
#include "library_location.h"
#include "library_params.h"
#include "library_session.h"
#include "library_store.h"
#include "postgres_server.h"
#include "session_manager.h"
#include "shared_data.h"
#include "sqlite_access.h"
#include "take_loader.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPointer>
#include <QSignalSpy>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QtEndian>
#include <QTest>

#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <set>

using namespace motiondex;

namespace {

constexpr int kWaitMs = 60000;

LoadOptions auslanOptions()
{
    LoadOptions options;
    options.labelAliases["her"] = "his_hers"; // tctodd1 spells the sign so
    return options;
}

QString auslanDir(const QString &session)
{
    return sharedDataPath(QStringLiteral("auslan-hq/") + session);
}

// The .tsd files of one Auslan session, in name order.
QStringList auslanFiles(const QString &session)
{
    const QDir dir(auslanDir(session));
    QStringList files;
    for (const QString &name : dir.entryList({QStringLiteral("*.tsd")}, QDir::Files, QDir::Name))
        files << dir.filePath(name);
    return files;
}

QString hugadbWalk()
{
    return sharedDataPath(QStringLiteral("hugadb/HuGaDB_v1_walking_01_00.txt"));
}

QByteArray fileBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Frames as LibraryStore writes them (little-endian doubles, row by row), written
// here independently so that the test checks the format, not the store against itself.
QByteArray encode(const Eigen::MatrixXd &frames)
{
    QByteArray blob(qsizetype(frames.size() * sizeof(double)), Qt::Uninitialized);
    auto *out = reinterpret_cast<uchar *>(blob.data());
    for (Eigen::Index r = 0; r < frames.rows(); ++r)
        for (Eigen::Index c = 0; c < frames.cols(); ++c, out += sizeof(double))
            qToLittleEndian(frames(r, c), out);
    return blob;
}

QString channelsJson(const Take &take)
{
    QStringList quoted;
    for (const std::string &name : take.channelNames)
        quoted << QLatin1Char('"') + QString::fromStdString(name) + QLatin1Char('"');
    return QLatin1Char('[') + quoted.join(QLatin1Char(',')) + QLatin1Char(']');
}

// One LibrarySession and the answers to its requests, by request id.
class Library
{
public:
    explicit Library(const QString &path)
        : m_session(std::make_unique<LibrarySession>(path))
    {
        LibrarySession *s = m_session.get();
        QObject::connect(s, &LibrarySession::importFinished, s,
                         [this](quint64 id, const ImportReport &report) { m_imports.insert(id, report); });
        QObject::connect(s, &LibrarySession::requestFinished, s, [this](quint64 id, bool ok, const QString &error) {
            m_requests.insert(id, {ok, error});
        });
        QObject::connect(s, &LibrarySession::takeFetched, s,
                         [this](quint64 id, qint64, const Take &take) { m_fetched.emplace(id, take); });
        QObject::connect(
            s, &LibrarySession::checkFinished, s,
            [this](quint64 id, const QStringList &problems, const QString &, bool) { m_checks.insert(id, problems); });
        QObject::connect(s, &LibrarySession::notify, s, [this](const Notification &n) {
            m_notifications.append(n.text + QLatin1Char('\n') + n.details);
        });
    }
    ~Library() { close(); }
    Library(const Library &) = delete;
    Library &operator=(const Library &) = delete;

    LibrarySession &session() const { return *m_session; }
    LibrarySession *operator->() const { return m_session.get(); }

    void close()
    {
        m_session.reset();
        LibrarySession::waitForClosedSessions();
    }

    // Ready (true) or failed (false).
    bool waitOpened()
    {
        (void)QTest::qWaitFor([this] { return m_session->state() != LibrarySession::State::Opening; }, kWaitMs);
        return m_session->isReady();
    }

    std::optional<ImportReport> waitImport(quint64 request)
    {
        if (!QTest::qWaitFor([&] { return m_imports.contains(request); }, kWaitMs))
            return std::nullopt;
        return m_imports.value(request);
    }
    std::optional<ImportReport> import(const QStringList &paths)
    {
        return waitImport(m_session->importPaths(paths, auslanOptions()).id);
    }

    // {ok, error}, or nothing when no answer came.
    std::optional<std::pair<bool, QString>> waitRequest(quint64 request)
    {
        if (!QTest::qWaitFor([&] { return m_requests.contains(request); }, kWaitMs))
            return std::nullopt;
        return m_requests.value(request);
    }

    // The take as the store has it, or nothing (then `error` says why).
    std::optional<Take> fetch(qint64 id, QString *error = nullptr)
    {
        const quint64 request = m_session->fetchTake(id);
        (void)QTest::qWaitFor([&] { return m_fetched.count(request) || m_requests.contains(request); }, kWaitMs);
        if (m_fetched.count(request))
            return m_fetched.at(request);
        if (error)
            *error = m_requests.value(request).second;
        return std::nullopt;
    }

    std::optional<QStringList> check()
    {
        const quint64 request = m_session->check();
        if (!QTest::qWaitFor([&] { return m_checks.contains(request); }, kWaitMs))
            return std::nullopt;
        return m_checks.value(request);
    }

    // Until the index is derived from exactly `takes` takes and serves them all, and
    // every take is a row of the table.
    bool waitUpToDate(std::size_t takes)
    {
        return QTest::qWaitFor(
            [&] {
                const IndexSummary &s = m_session->summary();
                return s.state == IndexSummary::State::UpToDate && s.derivedTakes == takes && s.stats.takes == takes
                       && !m_session->takes()->isInserting();
            },
            kWaitMs);
    }

    std::optional<QueryOutcome> query(const Eigen::MatrixXd &frames, const QueryOptions &options)
    {
        std::optional<QueryOutcome> outcome;
        const auto connection = QObject::connect(m_session.get(), &LibrarySession::queryFinished,
                                                 [&](const QueryOutcome &o) { outcome = o; });
        m_session->query(frames, options);
        (void)QTest::qWaitFor([&] { return outcome.has_value(); }, kWaitMs);
        QObject::disconnect(connection);
        return outcome;
    }

    // Every notification's text and details so far.
    const QStringList &notifications() const { return m_notifications; }

    const TakeInfo *info(qint64 id) const
    {
        const int row = m_session->takes()->rowOf(id);
        return row < 0 ? nullptr : &m_session->takes()->at(row);
    }
    QString sourceOf(qint64 id) const
    {
        const TakeInfo *i = info(id);
        return i ? i->source : QString();
    }

private:
    std::unique_ptr<LibrarySession> m_session;
    QHash<quint64, ImportReport> m_imports;
    QHash<quint64, std::pair<bool, QString>> m_requests;
    std::map<quint64, Take> m_fetched;
    QHash<quint64, QStringList> m_checks;
    QStringList m_notifications;
};

QString describe(const ImportReport &report)
{
    return report.summary().left(2000);
}

} // namespace

class TestSessionLibrary : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanup() { LibrarySession::waitForClosedSessions(); }

    void batchedImportsGiveTheIndexOfOneImport();
    void indexIsRederivedAsTheLibraryGrows();
    void openingIsNotUpToDateBeforeTheDerivation();
    void importIntoANewLibraryStoresWhatWasDerived();
    void anotherChannelLayoutIsRefused();
    void olderLibraryWithTwoLayoutsMigrates();
    void unnamedChannelsTakeTheirNames();
    void cancelledQueuedImportImportsNothing();
    void removedTakesComeBackUnderTheirIds();
    void parametersBelongToTheLibrary();
    void bodyCaptureLibraryKeepsRawValues();
    void foreignAndNewerFilesAreLeftUntouched();
    void damagedBlobIsNotIndexed();
    void switchingLibrariesLeavesNothingBehind();
    void lessonsBelongToTheLibrary();
    void queryAnswerIsExported();
    void serverAddressesAreRead_data();
    void serverAddressesAreRead();

private:
    void compareIndexes(Library &reference, Library &other, const QStringList &queries);
    // Where a test's library `name` lives: a file in `dir` or, in the run against
    // PostgreSQL (MOTIONDEX_TEST_BACKEND=postgresql, ctest's session_library_postgresql),
    // a database of its own on the server this suite started. The same name in
    // one test is the same library.
    QString location(const QTemporaryDir &dir, const QString &name);

    const bool m_onServer = qEnvironmentVariable("MOTIONDEX_TEST_BACKEND") == QLatin1String("postgresql");
    PostgresServer m_server;
    QSet<QString> m_databases;
};

void TestSessionLibrary::initTestCase()
{
    if (m_onServer)
        MOTIONDEX_REQUIRE_POSTGRES(m_server);
}

QString TestSessionLibrary::location(const QTemporaryDir &dir, const QString &name)
{
    if (!m_onServer)
        return dir.filePath(name);
    const QString database = (QString::fromLatin1(QTest::currentTestFunction()) + QLatin1Char('_') + name)
                                 .toLower()
                                 .replace(QLatin1Char('.'), QLatin1Char('_'))
                                 .replace(QLatin1Char('-'), QLatin1Char('_'));
    QString error;
    if (!m_databases.contains(database)
        && !m_server.sql(QStringLiteral("postgres"), QStringLiteral("CREATE DATABASE %1").arg(database), &error))
        qWarning("%s", qPrintable(error));
    m_databases.insert(database);
    return m_server.url(database);
}

// ---- the contract -----------------------------------------------------------

void TestSessionLibrary::compareIndexes(Library &a, Library &b, const QStringList &queries)
{
    const auto ia = a->snapshot();
    const auto ib = b->snapshot();
    QVERIFY(ia && ib);
    QCOMPARE(ib->size(), ia->size());
    QCOMPARE(ib->slotCount(), ia->slotCount());

    // The same takes in the same slots (the derivation's order is the contents', not the ids').
    int sameIds = 0;
    for (MotionIndex::Slot slot = 0; slot < ia->slotCount(); ++slot) {
        QVERIFY(ia->isAlive(slot) && ib->isAlive(slot));
        const QString source = a.sourceOf(ia->idOf(slot));
        QVERIFY(!source.isEmpty());
        QCOMPARE(b.sourceOf(ib->idOf(slot)), source);
        QCOMPARE(ib->labelOf(slot), ia->labelOf(slot));
        sameIds += ia->idOf(slot) == ib->idOf(slot) ? 1 : 0;
    }
    // Otherwise the comparison by source would prove nothing about the order.
    QVERIFY2(sameIds < int(ia->slotCount()), "both libraries gave their takes the same ids");

    // Z: its first r columns.
    const FeatureSpace &za = ia->featureSpace();
    const FeatureSpace &zb = ib->featureSpace();
    QVERIFY(!za.isEmpty());
    QCOMPARE(za.components(), a->summary().params.levels);
    QCOMPARE(zb.components(), za.components());
    QCOMPARE(zb.attributes(), za.attributes());
    const Eigen::MatrixXd diffZ = za.basis().leftCols(za.components()) - zb.basis().leftCols(zb.components());
    QVERIFY2(diffZ.cwiseAbs().maxCoeff() <= 1e-12,
             qPrintable(QStringLiteral("Z differs by %1").arg(diffZ.cwiseAbs().maxCoeff())));

    // δ, the normalisation's statistics and the partitions: the same derivation, bit for bit.
    QCOMPARE(ib->stats().delta, ia->stats().delta);
    QCOMPARE(ia->stats().delta.size(), std::size_t(za.components()));
    QVERIFY(ia->normalisation().kind() == Normalisation::Centred);
    QVERIFY(ia->normalisation().scale().size() == 22);
    QVERIFY(ib->normalisation() == ia->normalisation());
    QCOMPARE(ib->partitions().size(), ia->partitions().size());
    for (std::size_t i = 0; i < ia->partitions().size(); ++i) {
        const LevelPartition &pa = ia->partitions()[i];
        const LevelPartition &pb = ib->partitions()[i];
        QCOMPARE(pb.start, pa.start);
        QCOMPARE(pb.width, pa.width);
        QCOMPARE(pb.entries, pa.entries);
        QCOMPARE(pb.halfWidth, pa.halfWidth);
    }
    QString difference;
    QVERIFY2(DerivationRecord::of(*ia, 0, ia->size())
                 .agreesWith(DerivationRecord::of(*ib, 0, ib->size()), 1e-12, &difference),
             qPrintable(difference));

    // The same answers to held-out queries, compared by source.
    for (const QString &file : queries) {
        const Take query = loadTake(file.toStdString(), auslanOptions());
        for (SearchMode mode : {SearchMode::Exact, SearchMode::Tree}) {
            QueryOptions options;
            options.topK = 10;
            options.mode = mode;
            const auto oa = a.query(query.frames, options);
            const auto ob = b.query(query.frames, options);
            QVERIFY(oa && ob);
            QVERIFY2(oa->hasResult(), qPrintable(oa->error));
            QVERIFY2(ob->hasResult(), qPrintable(ob->error));
            const QueryResult &ra = oa->result;
            const QueryResult &rb = ob->result;
            const QString where = QStringLiteral("%1, %2").arg(QFileInfo(file).fileName(),
                                                               QLatin1String(searchModeName(mode)));
            QVERIFY2(!ra.matches.empty(), qPrintable(where));
            QVERIFY2(ra.matches.size() == rb.matches.size(), qPrintable(where));
            for (std::size_t k = 0; k < ra.matches.size(); ++k) {
                const Match &ma = ra.matches[k];
                const Match &mb = rb.matches[k];
                QVERIFY2(ma.label == mb.label, qPrintable(where));
                QVERIFY2(a.sourceOf(ma.id) == b.sourceOf(mb.id), qPrintable(where));
                QVERIFY2(
                    std::abs(ma.psi - mb.psi) <= 1e-12,
                    qPrintable(
                        QStringLiteral("%1: Ψ %2 vs %3").arg(where).arg(ma.psi, 0, 'g', 17).arg(mb.psi, 0, 'g', 17)));
            }
            QVERIFY2(ra.candidateCount == rb.candidateCount, qPrintable(QStringLiteral("%1: %2 vs %3 candidates")
                                                                            .arg(where)
                                                                            .arg(ra.candidateCount)
                                                                            .arg(rb.candidateCount)));
            QVERIFY2(ra.verdict.kind == rb.verdict.kind && ra.verdict.label == rb.verdict.label, qPrintable(where));
            QVERIFY2(std::abs(ra.verdict.score - rb.verdict.score) <= 1e-12, qPrintable(where));
        }
    }
}

void TestSessionLibrary::batchedImportsGiveTheIndexOfOneImport()
{
    for (const char *session : {"tctodd1", "tctodd2", "tctodd3", "tctodd4"})
        MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/") + QLatin1String(session));
    const std::size_t total = auslanFiles("tctodd1").size() + auslanFiles("tctodd2").size()
                              + auslanFiles("tctodd3").size();
    QVERIFY(total > 800);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());

    // One import of the three sessions.
    Library once(location(dir, QStringLiteral("once.motiondex")));
    QVERIFY2(once.waitOpened(), qPrintable(once->failure()));
    const auto all = once.import({auslanDir("tctodd1"), auslanDir("tctodd2"), auslanDir("tctodd3")});
    QVERIFY(all);
    QCOMPARE(std::size_t(all->count(ImportItem::Status::Imported)), total);
    QVERIFY(once.waitUpToDate(total));

    // Three requests queued at once: tctodd1, tctodd3, tctodd2.
    Library queued(location(dir, QStringLiteral("queued.motiondex")));
    QVERIFY2(queued.waitOpened(), qPrintable(queued->failure()));
    const quint64 q1 = queued->importPaths({auslanDir("tctodd1")}, auslanOptions()).id;
    const quint64 q3 = queued->importPaths({auslanDir("tctodd3")}, auslanOptions()).id;
    const quint64 q2 = queued->importPaths({auslanDir("tctodd2")}, auslanOptions()).id;
    std::size_t imported = 0;
    for (quint64 request : {q1, q3, q2}) {
        const auto report = queued.waitImport(request);
        QVERIFY(report);
        QVERIFY2(report->count(ImportItem::Status::Imported) == report->items.size(), qPrintable(describe(*report)));
        imported += std::size_t(report->count(ImportItem::Status::Imported));
    }
    QCOMPARE(imported, total);
    QVERIFY(queued.waitUpToDate(total));

    // Another order, each batch indexed before the next: tctodd2, tctodd1, tctodd3.
    Library stepwise(location(dir, QStringLiteral("stepwise.motiondex")));
    QVERIFY2(stepwise.waitOpened(), qPrintable(stepwise->failure()));
    std::size_t sofar = 0;
    for (const char *session : {"tctodd2", "tctodd1", "tctodd3"}) {
        const auto report = stepwise.import({auslanDir(session)});
        QVERIFY(report);
        sofar += std::size_t(report->count(ImportItem::Status::Imported));
        QVERIFY2(stepwise.waitUpToDate(sofar), session);
    }
    QCOMPARE(sofar, total);

    // 30 held-out takes of tctodd4, spread over its signs.
    const QStringList tctodd4 = auslanFiles("tctodd4");
    QStringList queries;
    for (int i = 0; i < 30; ++i)
        queries << tctodd4.at(i * tctodd4.size() / 30);

    compareIndexes(once, queued, queries);
    if (QTest::currentTestFailed())
        return;
    compareIndexes(once, stepwise, queries);
}

// ---- re-derivation ------------------------------------------------------------

void TestSessionLibrary::indexIsRederivedAsTheLibraryGrows()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd5");
    QTemporaryDir dir;
    Library lib(location(dir, QStringLiteral("grow.motiondex")));
    QVERIFY2(lib.waitOpened(), qPrintable(lib->failure()));
    QCOMPARE(lib->summary().state, IndexSummary::State::Empty);

    const QStringList files = auslanFiles("tctodd5");
    const auto report = lib.import(files.mid(0, 12));
    QVERIFY(report);
    QCOMPARE(report->count(ImportItem::Status::Imported), 12);
    QVERIFY(lib.waitUpToDate(12));
    QCOMPARE(lib->summary().stats.takesSinceBuild, std::size_t(0));
    QCOMPARE(lib->summary().unindexed, std::size_t(0));
    QCOMPARE(lib->takes()->totalCount(), 12);
    for (const TakeInfo &t : lib->takes()->takes())
        QVERIFY2(t.indexed && t.reason.isEmpty(), qPrintable(t.source + QStringLiteral(": ") + t.reason));
    const quint64 generation = lib->summary().generation;
    // Z's first r columns: the ones the index uses (a library of fewer takes
    // than channels holds only those beyond its own span, so the shapes differ).
    const int r = lib->snapshot()->featureSpace().components();
    const Eigen::MatrixXd firstZ = lib->snapshot()->featureSpace().basis().leftCols(r);
    const std::size_t framesBefore = lib->summary().stats.framesBytes; // what the DTW second opinion reads
    QVERIFY(framesBefore > 0);

    // A few takes enrolled one request later: the index is derived again over all of them.
    std::vector<Take> more;
    std::size_t framesAdded = 0;
    for (int i = 12; i < 15; ++i) {
        more.push_back(loadTake(files.at(i).toStdString(), auslanOptions()));
        framesAdded += std::size_t(more.back().frames.size()) * sizeof(float);
    }
    const Eigen::MatrixXd lastFrames = more.back().frames;
    const auto enrolled = lib.waitImport(lib->enroll(std::move(more)));
    QVERIFY(enrolled);
    QCOMPARE(enrolled->count(ImportItem::Status::Imported), 3);
    QVERIFY(lib.waitUpToDate(15));
    const IndexSummary &s = lib->summary();
    QVERIFY(s.generation > generation);
    QCOMPARE(s.derivedTakes, std::size_t(15));
    QCOMPARE(s.changesSinceDerivation, std::size_t(0));
    QCOMPARE(s.stats.takesSinceBuild, std::size_t(0)); // in the derivation, not the overlay
    QCOMPARE(lib->takes()->totalCount(), 15);
    for (const TakeInfo &t : lib->takes()->takes())
        QVERIFY2(t.indexed && t.reason.isEmpty(), qPrintable(t.source + QStringLiteral(": ") + t.reason));
    // A new Z, from the 15 takes.
    QCOMPARE(lib->snapshot()->featureSpace().components(), r);
    QVERIFY((lib->snapshot()->featureSpace().basis().leftCols(r) - firstZ).cwiseAbs().maxCoeff() > 0.0);
    // The enrolled takes brought their frames: the last finds itself first, at DTW distance 0.
    QCOMPARE(s.stats.framesBytes, framesBefore + framesAdded);
    const auto outcome = lib.query(lastFrames, QueryOptions{});
    QVERIFY(outcome && outcome->hasResult());
    QCOMPARE(outcome->result.dtwReordered, std::size_t(5));
    QVERIFY(*outcome->result.matches.front().dtw < 1e-9); // the index keeps frames in single precision
}

void TestSessionLibrary::openingIsNotUpToDateBeforeTheDerivation()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd5");
    QTemporaryDir dir;
    const QString path = location(dir, QStringLiteral("reopen.motiondex"));
    {
        Library lib(path);
        QVERIFY2(lib.waitOpened(), qPrintable(lib->failure()));
        QVERIFY(lib.import(auslanFiles("tctodd5").mid(40, 9)));
        QVERIFY(lib.waitUpToDate(9));
    }
    // Reopened: every summary the session shows, from the first, says "up to date"
    // only of an index that holds the library's takes. (Waiting for "not rebuilding"
    // after opened() is how motiondex-cli knows the index is ready.)
    LibrarySession session(path);
    QList<IndexSummary> summaries;
    IndexSummary atOpen;
    connect(&session, &LibrarySession::indexChanged, this, [&](const IndexSummary &s) { summaries << s; });
    connect(&session, &LibrarySession::opened, this, [&] { atOpen = session.summary(); });
    QTRY_VERIFY_WITH_TIMEOUT(session.isReady(), kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(
        session.summary().state == IndexSummary::State::UpToDate && session.summary().stats.takes == 9, kWaitMs);
    QVERIFY2(
        atOpen.state != IndexSummary::State::UpToDate,
        qPrintable(
            QStringLiteral("at opened(): %1 with %2 take(s) indexed").arg(atOpen.stateText()).arg(atOpen.stats.takes)));
    for (const IndexSummary &s : summaries)
        if (s.state == IndexSummary::State::UpToDate)
            QVERIFY2(s.stats.takes == 9,
                     qPrintable(QStringLiteral("up to date with %1 take(s) indexed").arg(s.stats.takes)));
}

// A library created empty and opened again, with an import sent at once: the
// derivation of no takes finishes after the first takes arrived. The record it
// stores must describe no takes (before the overlay took them in), or each such
// opening warns that "the index statistics stored in the library did not match"
// (it did, on every `motiondex-cli library import` into a new library).
void TestSessionLibrary::importIntoANewLibraryStoresWhatWasDerived()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd5");
    QTemporaryDir dir;
    const QString path = location(dir, QStringLiteral("new.motiondex"));
    const auto mismatches = [](const Library &lib) {
        return lib.notifications().filter(QStringLiteral("did not match")).join(QLatin1Char('\n'));
    };
    {
        Library created(path);
        QVERIFY2(created.waitOpened(), qPrintable(created->failure()));
        QTRY_VERIFY_WITH_TIMEOUT(created->summary().state != IndexSummary::State::Rebuilding, kWaitMs);
    }
    {
        // Sent before the library is open, the import is queued on the worker
        // before the end of the first derivation is (as the CLI's import often is).
        Library lib(path);
        const quint64 request = lib->importPaths(auslanFiles("tctodd5").mid(0, 12), auslanOptions()).id;
        QVERIFY2(lib.waitOpened(), qPrintable(lib->failure()));
        QVERIFY(lib.waitImport(request));
        QVERIFY(lib.waitUpToDate(12));
        QVERIFY2(mismatches(lib).isEmpty(), qPrintable(mismatches(lib)));
    }
    Library reopened(path);
    QVERIFY2(reopened.waitOpened(), qPrintable(reopened->failure()));
    QVERIFY(reopened.waitUpToDate(12));
    QVERIFY2(mismatches(reopened).isEmpty(), qPrintable(mismatches(reopened)));
}

// ---- channel layouts ----------------------------------------------------------

// A library made when Auslan .tsd channels had no names ("channel N") takes the
// named takes of today's reader, and its channels then carry the names, also
// after reopening; a layout with other names is still refused.
void TestSessionLibrary::unnamedChannelsTakeTheirNames()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1");
    QTemporaryDir dir;
    const QString path = location(dir, QStringLiteral("names.motiondex"));
    {
        Library lib(path);
        QVERIFY2(lib.waitOpened(), qPrintable(lib->failure()));
        std::vector<Take> unnamed;
        for (const QString &file : auslanFiles("tctodd1").mid(0, 4)) {
            Take take = loadTake(file.toStdString(), auslanOptions());
            QCOMPARE(take.channelNames.at(17), std::string("dominant thumb"));
            for (std::size_t c = 0; c < take.channelNames.size(); ++c)
                take.channelNames[c] = "channel " + std::to_string(c + 1);
            unnamed.push_back(std::move(take));
        }
        const auto enrolled = lib.waitImport(lib->enroll(unnamed));
        QVERIFY(enrolled && enrolled->count(ImportItem::Status::Imported) == 4);
        QCOMPARE(lib->layout().name(17), QStringLiteral("channel 18"));

        QVERIFY(lib.import(auslanFiles("tctodd2").mid(0, 4)));
        QVERIFY(lib.waitUpToDate(8));
        QCOMPARE(lib->layout().name(17), QStringLiteral("dominant thumb"));
        QCOMPARE(lib->layout().name(0), QStringLiteral("non-dominant x"));
        for (const TakeInfo &t : lib->takes()->takes())
            QVERIFY2(t.indexed, qPrintable(t.source + QStringLiteral(": ") + t.reason));

        Take renamed = loadTake(auslanFiles("tctodd3").value(0).toStdString(), auslanOptions());
        renamed.channelNames[17] = "thumb";
        const auto refused = lib.waitImport(lib->enroll({renamed}));
        QVERIFY(refused && refused->count(ImportItem::Status::Refused) == 1);
    }
    Library reopened(path);
    QVERIFY2(reopened.waitOpened(), qPrintable(reopened->failure()));
    QVERIFY(reopened.waitUpToDate(8));
    QCOMPARE(reopened->layout().name(17), QStringLiteral("dominant thumb"));
    QCOMPARE(reopened->summary().unindexed, std::size_t(0));
}

void TestSessionLibrary::anotherChannelLayoutIsRefused()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1");
    MOTIONDEX_REQUIRE_SHARED_DATA("hugadb/HuGaDB_v1_walking_01_00.txt");
    QTemporaryDir dir;
    Library lib(location(dir, QStringLiteral("layout.motiondex")));
    QVERIFY2(lib.waitOpened(), qPrintable(lib->failure()));
    QVERIFY(lib.import(auslanFiles("tctodd1").mid(0, 6)));
    QVERIFY(lib.waitUpToDate(6));
    QCOMPARE(lib->layout().count(), 22);
    const quint64 generation = lib->summary().generation;

    const auto report = lib.import({hugadbWalk()});
    QVERIFY(report);
    QCOMPARE(report->items.size(), 1);
    const ImportItem &item = report->items.front();
    QCOMPARE(item.status, ImportItem::Status::Refused);
    QCOMPARE(item.file, hugadbWalk());
    QCOMPARE(item.id, qint64(0));
    QVERIFY2(item.reason.contains(QLatin1String("38 channel")) && item.reason.contains(QLatin1String("22 channel")),
             qPrintable(item.reason));
    const QString summary = report->summary();
    QVERIFY2(summary.contains(QFileInfo(hugadbWalk()).fileName()) && summary.contains(QLatin1String("38 channel"))
                 && summary.contains(QLatin1String("22 channel")),
             qPrintable(summary));

    // The same through enroll(): a recording of the other layout.
    Take walk = loadTake(hugadbWalk().toStdString());
    walk.frames.conservativeResize(300, Eigen::NoChange);
    const auto enrolled = lib.waitImport(lib->enroll({walk}));
    QVERIFY(enrolled);
    QCOMPARE(enrolled->count(ImportItem::Status::Refused), 1);
    QCOMPARE(enrolled->count(ImportItem::Status::Imported), 0);

    // Nothing came in, so nothing is "in the library but not searchable".
    QTest::qWait(200);
    QCOMPARE(lib->takes()->totalCount(), 6);
    QCOMPARE(lib->summary().unindexed, std::size_t(0));
    QCOMPARE(lib->summary().stats.takes, std::size_t(6));
    QCOMPARE(lib->summary().generation, generation);
    QCOMPARE(lib->layout().count(), 22);
    for (const TakeInfo &t : lib->takes()->takes()) {
        QVERIFY2(t.indexed, qPrintable(t.source + QStringLiteral(": ") + t.reason));
        QCOMPARE(t.attributes, 22);
    }
    lib.close();
    int rows = -1;
    QVERIFY(withDatabase(location(dir, QStringLiteral("layout.motiondex")), [&](QSqlDatabase &db) {
        QSqlQuery q(db);
        if (!q.exec(QStringLiteral("SELECT COUNT(*) FROM takes")) || !q.next())
            return false;
        rows = q.value(0).toInt();
        return true;
    }));
    QCOMPARE(rows, 6);
}

void TestSessionLibrary::olderLibraryWithTwoLayoutsMigrates()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd2");
    MOTIONDEX_REQUIRE_SHARED_DATA("hugadb/HuGaDB_v1_walking_01_00.txt");
    QTemporaryDir dir;
    const QString path = location(dir, QStringLiteral("old.motiondex"));

    // Five Auslan takes and one HuGaDB walk, as a schema-1 MotionDex wrote them
    // (no checksum column, no channel layout in meta).
    std::vector<Take> takes;
    for (const QString &file : auslanFiles("tctodd2").mid(30, 5))
        takes.push_back(loadTake(file.toStdString(), auslanOptions()));
    Take walk = loadTake(hugadbWalk().toStdString());
    walk.frames.conservativeResize(300, Eigen::NoChange);
    takes.push_back(walk);
    QVERIFY(withDatabase(path, [&](QSqlDatabase &db) {
        if (!exec(db, QStringLiteral("CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)"))
            || !exec(
                db,
                QStringLiteral(
                    "CREATE TABLE takes(id INTEGER PRIMARY KEY AUTOINCREMENT, label TEXT NOT NULL, "
                    "performer TEXT NOT NULL DEFAULT '', source TEXT NOT NULL DEFAULT '', created TEXT NOT NULL, "
                    "frame_rate REAL NOT NULL, rows INTEGER NOT NULL, cols INTEGER NOT NULL, channels TEXT NOT NULL, "
                    "frames BLOB NOT NULL)"))
            || !exec(db, QStringLiteral("INSERT INTO meta(key, value) VALUES('schema_version', '1')")))
            return false;
        QSqlQuery q(db);
        q.prepare(QStringLiteral(
            "INSERT INTO takes(label, performer, source, created, frame_rate, rows, cols, channels, frames) "
            "VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?)"));
        for (const Take &t : takes) {
            q.addBindValue(QString::fromStdString(t.label));
            q.addBindValue(QString::fromStdString(t.performer));
            q.addBindValue(QString::fromStdString(t.source));
            q.addBindValue(QStringLiteral("2024-05-01T10:00:00"));
            q.addBindValue(t.frameRate);
            q.addBindValue(qint64(t.frames.rows()));
            q.addBindValue(qint64(t.frames.cols()));
            q.addBindValue(channelsJson(t));
            q.addBindValue(encode(t.frames));
            if (!q.exec()) {
                qWarning("%s", qPrintable(q.lastError().text()));
                return false;
            }
        }
        return true;
    }));

    {
        Library lib(path);
        QVERIFY2(lib.waitOpened(), qPrintable(lib->failure()));
        QVERIFY(lib.waitUpToDate(5));
        QCOMPARE(lib->takes()->totalCount(), 6);
        QCOMPARE(lib->layout().count(), 22);
        QCOMPARE(lib->summary().unindexed, std::size_t(1));
        for (qint64 id = 1; id <= 6; ++id) {
            const TakeInfo *t = lib.info(id);
            QVERIFY(t);
            if (id == 6) {
                QVERIFY(!t->indexed);
                QVERIFY2(t->reason.contains(QLatin1String("38 channel"))
                             && t->reason.contains(QLatin1String("22 channel")),
                         qPrintable(t->reason));
            } else {
                QVERIFY2(t->indexed && t->reason.isEmpty(), qPrintable(t->reason));
            }
        }
        // The frames read back bit for bit from the old encoding.
        const auto back = lib.fetch(2);
        QVERIFY(back);
        QVERIFY(back->frames == takes[1].frames);
        QCOMPARE(back->label, takes[1].label);
        const auto odd = lib.fetch(6);
        QVERIFY(odd);
        QVERIFY(odd->frames == walk.frames);
    }

    // Migrated: schema 2, every row with the checksum of its frames.
    QString version;
    int rows = 0;
    bool checksumsRight = true;
    QVERIFY(withDatabase(path, [&](QSqlDatabase &db) {
        QSqlQuery q(db);
        if (!q.exec(QStringLiteral("SELECT value FROM meta WHERE key='schema_version'")) || !q.next())
            return false;
        version = q.value(0).toString();
        if (!q.exec(QStringLiteral("SELECT frames, checksum FROM takes ORDER BY id")))
            return false;
        while (q.next()) {
            ++rows;
            checksumsRight = checksumsRight && !q.value(1).isNull()
                             && quint64(q.value(1).toLongLong()) == LibraryStore::checksum(q.value(0).toByteArray());
        }
        return true;
    }));
    QCOMPARE(version, QStringLiteral("2"));
    QCOMPARE(rows, 6);
    QVERIFY(checksumsRight);
}

// ---- cancel -------------------------------------------------------------------

void TestSessionLibrary::cancelledQueuedImportImportsNothing()
{
    for (const char *session : {"tctodd1", "tctodd2", "tctodd3", "tctodd6"})
        MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/") + QLatin1String(session));
    QTemporaryDir dir;
    Library lib(location(dir, QStringLiteral("cancel.motiondex")));
    QVERIFY2(lib.waitOpened(), qPrintable(lib->failure()));

    const auto large = lib->importPaths({auslanDir("tctodd1"), auslanDir("tctodd2"), auslanDir("tctodd3")},
                                        auslanOptions());
    const auto queued = lib->importPaths({auslanDir("tctodd6")}, auslanOptions());
    queued.cancel->store(true); // long before the worker is done with the first
    QVERIFY(large.id != queued.id);

    const auto second = lib.waitImport(queued.id);
    QVERIFY(second);
    QVERIFY(second->cancelled);
    QVERIFY2(second->items.isEmpty(), qPrintable(describe(*second)));
    QCOMPARE(second->count(ImportItem::Status::Imported), 0);

    const auto first = lib.waitImport(large.id);
    QVERIFY(first);
    QVERIFY(!first->cancelled);
    const int total = int(auslanFiles("tctodd1").size() + auslanFiles("tctodd2").size()
                          + auslanFiles("tctodd3").size());
    QCOMPARE(first->count(ImportItem::Status::Imported), total);
    QVERIFY(lib.waitUpToDate(std::size_t(total)));
    QCOMPARE(lib->takes()->totalCount(), total);
    for (const TakeInfo &t : lib->takes()->takes())
        QVERIFY2(!t.source.contains(QLatin1String("tctodd6")), qPrintable(t.source));
}

// ---- undo ---------------------------------------------------------------------

void TestSessionLibrary::removedTakesComeBackUnderTheirIds()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd2");
    QTemporaryDir dir;
    Library lib(location(dir, QStringLiteral("undo.motiondex")));
    QVERIFY2(lib.waitOpened(), qPrintable(lib->failure()));
    const QStringList files = auslanFiles("tctodd2").mid(100, 20);
    const auto report = lib.import(files);
    QVERIFY(report);
    QCOMPARE(report->count(ImportItem::Status::Imported), 20);
    QVERIFY(lib.waitUpToDate(20));

    // Three takes, with what they hold.
    QList<qint64> ids;
    std::map<qint64, Take> before;
    for (int i : {2, 7, 13}) {
        const ImportItem &item = report->items.at(i);
        ids << item.id;
        before[item.id] = loadTake(item.file.toStdString(), auslanOptions());
        QCOMPARE(lib.info(item.id)->label, QString::fromStdString(before[item.id].label));
    }

    UndoPayload payload = std::make_shared<StoredTakes>();
    const auto removed = lib.waitRequest(lib->removeTakes(ids, payload));
    QVERIFY(removed);
    QVERIFY2(removed->first, qPrintable(removed->second));
    QCOMPARE(payload->size(), std::size_t(3));
    QVERIFY(lib.waitUpToDate(17));
    QCOMPARE(lib->takes()->totalCount(), 17);
    for (qint64 id : ids) {
        QVERIFY(!lib.info(id));
        QVERIFY(!lib->snapshot()->slotOf(id));
        QString error;
        QVERIFY(!lib.fetch(id, &error));
        QVERIFY2(error.contains(QString::number(id)), qPrintable(error));
    }

    const auto restored = lib.waitRequest(lib->restoreTakes(payload));
    QVERIFY(restored);
    QVERIFY2(restored->first, qPrintable(restored->second));
    QVERIFY(lib.waitUpToDate(20));
    QCOMPARE(lib->takes()->totalCount(), 20);
    for (qint64 id : ids) {
        const Take &was = before.at(id);
        const TakeInfo *info = lib.info(id);
        QVERIFY(info);
        QCOMPARE(info->label, QString::fromStdString(was.label));
        QCOMPARE(info->source, QString::fromStdString(was.source));
        QVERIFY2(info->indexed, qPrintable(info->reason));
        QVERIFY(lib->snapshot()->slotOf(id));
        const auto back = lib.fetch(id);
        QVERIFY(back);
        QCOMPARE(back->label, was.label);
        QCOMPARE(back->source, was.source);
        QCOMPARE(back->channelNames, was.channelNames);
        QVERIFY(back->frames == was.frames);
    }
    // The next import continues after the highest id ever used.
    const auto next = lib.import(auslanFiles("tctodd2").mid(0, 1));
    QVERIFY(next);
    QCOMPARE(next->importedIds(), QList<qint64>{21});
}

// ---- parameters -----------------------------------------------------------------

void TestSessionLibrary::parametersBelongToTheLibrary()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd3");
    QTemporaryDir dir;
    const QString pathA = location(dir, QStringLiteral("a.motiondex"));
    const QString pathB = location(dir, QStringLiteral("b.motiondex"));
    const QStringList files = auslanFiles("tctodd3");

    IndexParams p;
    p.normalisation = Normalisation::Channels;
    p.levels = 7;
    p.epsilon = 0.8;
    p.psiK = 4;
    p.dtwRerank = 3;
    p.dtwBand = 0.2;
    p.dtwRateWeight = 0.5;
    QVERIFY(!(p == IndexParams{}));

    InputNormalisation normalisationA;
    std::vector<double> deltaA;
    Eigen::MatrixXd basisA;
    {
        Library a(pathA);
        QVERIFY2(a.waitOpened(), qPrintable(a->failure()));
        QVERIFY(a->params() == IndexParams{});
        QVERIFY(a.import(files.mid(0, 15)));
        QVERIFY(a.waitUpToDate(15));
        const quint64 generation = a->summary().generation;
        const auto applied = a.waitRequest(a->applyParams(p));
        QVERIFY(applied);
        QVERIFY2(applied->first, qPrintable(applied->second));
        QVERIFY(a->params() == p);
        QVERIFY(QTest::qWaitFor([&] { return a->summary().generation > generation; }, kWaitMs));
        QVERIFY(a.waitUpToDate(15));
        QVERIFY(a->summary().params == p);
        const auto index = a->snapshot();
        normalisationA = index->normalisation();
        deltaA = index->stats().delta;
        basisA = index->featureSpace().basis().leftCols(index->featureSpace().components());
        QVERIFY(normalisationA.kind() == Normalisation::Channels);
        QCOMPARE(normalisationA.offset().size(), Eigen::Index(22));
        QCOMPARE(basisA.cols(), Eigen::Index(7));
    }
    {
        Library b(pathB);
        QVERIFY2(b.waitOpened(), qPrintable(b->failure()));
        QVERIFY(b->params() == IndexParams{});
        QVERIFY(b.import(files.mid(15, 6)));
        QVERIFY(b.waitUpToDate(6));
        QVERIFY(b->summary().params == IndexParams{});
        QVERIFY(b->snapshot()->normalisation().kind() == Normalisation::Centred);
    }
    {
        Library a(pathA);
        QVERIFY2(a.waitOpened(), qPrintable(a->failure()));
        QVERIFY(a->params() == p);
        QVERIFY(a.waitUpToDate(15));
        QVERIFY(a->summary().params == p);
        QVERIFY(a->snapshot()->normalisation() == normalisationA);
    }

    // What the library stores: its parameters and the last derivation, which round-trips.
    LibraryStore store;
    QString error;
    QVERIFY2(store.open(pathA, &error), qPrintable(error));
    const auto storedParams = store.meta(QStringLiteral("index_params"), &error);
    QVERIFY2(storedParams, qPrintable(error));
    const auto params = indexParamsFromJson(*storedParams, &error);
    QVERIFY2(params, qPrintable(error));
    QVERIFY(*params == p);
    const auto stored = store.meta(QStringLiteral("derivation"), &error);
    QVERIFY2(stored, qPrintable(error));
    const auto record = derivationFromJson(*stored, &error);
    QVERIFY2(record, qPrintable(error));
    QCOMPARE(record->takes, std::size_t(15));
    QVERIFY(record->params == p);
    QVERIFY(record->normalisation == normalisationA);
    QVERIFY(record->normalisation.offset() == normalisationA.offset());
    QVERIFY(record->normalisation.scale() == normalisationA.scale());
    QCOMPARE(record->delta, deltaA);
    QVERIFY(record->basis == basisA);
    const auto again = derivationFromJson(toJson(*record), &error);
    QVERIFY2(again, qPrintable(error));
    QString difference;
    QVERIFY2(again->agreesWith(*record, 0.0, &difference), qPrintable(difference));
    QVERIFY(again->normalisation == record->normalisation);
    store.close();

    LibraryStore storeB;
    QVERIFY2(storeB.open(pathB, &error), qPrintable(error));
    QVERIFY(!storeB.meta(QStringLiteral("index_params")));
    const auto recordB = derivationFromJson(storeB.meta(QStringLiteral("derivation")).value_or(QJsonObject{}), &error);
    QVERIFY2(recordB, qPrintable(error));
    QVERIFY(recordB->params == IndexParams{});
    QCOMPARE(recordB->takes, std::size_t(6));
}

// ---- files that are not (or not yet) libraries --------------------------------------

// A new library takes the input normalisation of its first takes' kind (body
// capture: none), stores it, and never overrides what the user chose.
void TestSessionLibrary::bodyCaptureLibraryKeepsRawValues()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("bandai-namco-ds2");
    const QString folder = sharedDataPath(
        QStringLiteral("bandai-namco-ds2/dataset/Bandai-Namco-Research-Motiondataset-2/data"));
    QStringList files;
    for (const QString &name :
         {QStringLiteral("dataset-2_run_normal_001.bvh"), QStringLiteral("dataset-2_run_normal_002.bvh"),
          QStringLiteral("dataset-2_walk-turn-left_normal_001.bvh")})
        files << folder + QLatin1Char('/') + name;
    QTemporaryDir dir;
    const QString pathA = location(dir, QStringLiteral("body.motiondex"));
    {
        Library a(pathA);
        QVERIFY2(a.waitOpened(), qPrintable(a->failure()));
        QVERIFY(a->params().normalisation == Normalisation::Centred);
        const auto report = a.waitImport(a->importPaths(files, LoadOptions{}).id);
        QVERIFY(report);
        QCOMPARE(report->importedIds().size(), qsizetype(3));
        QVERIFY(a.waitUpToDate(3));
        QVERIFY(a->params().normalisation == Normalisation::None);
        QVERIFY(a->snapshot()->normalisation().kind() == Normalisation::None);
    }
    {
        Library reopened(pathA);
        QVERIFY2(reopened.waitOpened(), qPrintable(reopened->failure()));
        QVERIFY(reopened->params().normalisation == Normalisation::None);
    }
    // Chosen by hand before the first import: kept.
    const QString pathB = location(dir, QStringLiteral("chosen.motiondex"));
    Library b(pathB);
    QVERIFY2(b.waitOpened(), qPrintable(b->failure()));
    IndexParams centred;
    centred.levels = 7;
    const auto applied = b.waitRequest(b->applyParams(centred));
    QVERIFY(applied && applied->first);
    QVERIFY(b.waitImport(b->importPaths(files, LoadOptions{}).id));
    QVERIFY(b.waitUpToDate(3));
    QVERIFY(b->params().normalisation == Normalisation::Centred);
    QVERIFY(b->snapshot()->normalisation().kind() == Normalisation::Centred);
}

void TestSessionLibrary::foreignAndNewerFilesAreLeftUntouched()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1");
    QTemporaryDir dir;

    // Somebody's address book.
    const QString contacts = dir.filePath(QStringLiteral("contacts.db"));
    QVERIFY(withDatabase(contacts, [](QSqlDatabase &db) {
        return exec(db, QStringLiteral("CREATE TABLE contacts(name TEXT, phone TEXT)"))
               && exec(db, QStringLiteral("INSERT INTO contacts VALUES('Ann', '555-0100')"));
    }));
    // A text file with a library's name.
    const QString text = location(dir, QStringLiteral("notes.motiondex"));
    {
        QFile f(text);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("shopping: milk, eggs\n");
    }
    // A library written by a newer MotionDex.
    const QString newer = location(dir, QStringLiteral("newer.motiondex"));
    {
        Library lib(newer);
        QVERIFY2(lib.waitOpened(), qPrintable(lib->failure()));
        QVERIFY(lib.import(auslanFiles("tctodd1").mid(0, 4)));
        QVERIFY(lib.waitUpToDate(4));
    }
    QVERIFY(withDatabase(newer, [](QSqlDatabase &db) {
        return exec(db, QStringLiteral("UPDATE meta SET value='99' WHERE key='schema_version'"));
    }));

    const QStringList filesBefore = QDir(dir.path()).entryList(QDir::Files, QDir::Name);
    struct Expectation
    {
        QString path;
        QStringList words;
    };
    const std::vector<Expectation> cases = {
        {contacts, {QStringLiteral("not a MotionDex library"), QStringLiteral("contacts")}},
        {text, {QStringLiteral("not a MotionDex library")}},
        {newer, {QStringLiteral("newer"), QStringLiteral("99")}},
    };
    for (const Expectation &c : cases) {
        const QByteArray bytes = fileBytes(c.path);
        const QDateTime modified = QFileInfo(c.path).lastModified();
        QVERIFY(!bytes.isEmpty());
        QTest::qWait(20);
        {
            Library lib(c.path);
            QVERIFY2(!lib.waitOpened(), qPrintable(c.path));
            QCOMPARE(lib->state(), LibrarySession::State::Failed);
            for (const QString &word : c.words)
                QVERIFY2(lib->failure().contains(word), qPrintable(lib->failure()));
            QCOMPARE(lib->takes()->totalCount(), 0);
        }
        QVERIFY2(fileBytes(c.path) == bytes, qPrintable(c.path));
        QCOMPARE(QFileInfo(c.path).lastModified(), modified);
    }
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files, QDir::Name), filesBefore); // no journal left behind either
}

void TestSessionLibrary::damagedBlobIsNotIndexed()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1");
    QTemporaryDir dir;
    const QString path = location(dir, QStringLiteral("damaged.motiondex"));
    {
        Library lib(path);
        QVERIFY2(lib.waitOpened(), qPrintable(lib->failure()));
        QVERIFY(lib.import(auslanFiles("tctodd1").mid(60, 8)));
        QVERIFY(lib.waitUpToDate(8));
    }
    // Bytes 100..107 of take 4's frames flipped, the size and checksum left as they were.
    const qint64 damaged = 4;
    QVERIFY(withDatabase(path, [&](QSqlDatabase &db) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral("SELECT frames FROM takes WHERE id=?"));
        q.addBindValue(damaged);
        if (!q.exec() || !q.next())
            return false;
        QByteArray blob = q.value(0).toByteArray();
        for (int i = 100; i < 108; ++i)
            blob[i] = char(~blob[i]);
        QSqlQuery update(db);
        update.prepare(QStringLiteral("UPDATE takes SET frames=? WHERE id=?"));
        update.addBindValue(blob);
        update.addBindValue(damaged);
        return update.exec() && update.numRowsAffected() == 1;
    }));

    // Take 6 claims a negative row count; take 7 holds a NaN under a checksum
    // that matches it (so only the value check can catch it).
    const qint64 negative = 6, notANumber = 7;
    QVERIFY(withDatabase(path, [&](QSqlDatabase &db) {
        QSqlQuery q(db);
        if (!q.exec(QStringLiteral("UPDATE takes SET rows=-3 WHERE id=%1").arg(negative)))
            return false;
        q.prepare(QStringLiteral("SELECT frames FROM takes WHERE id=?"));
        q.addBindValue(notANumber);
        if (!q.exec() || !q.next())
            return false;
        QByteArray blob = q.value(0).toByteArray();
        const double nan = std::numeric_limits<double>::quiet_NaN();
        std::memcpy(blob.data() + 16, &nan, sizeof nan);
        QSqlQuery update(db);
        update.prepare(QStringLiteral("UPDATE takes SET frames=?, checksum=? WHERE id=?"));
        update.addBindValue(blob);
        update.addBindValue(qint64(LibraryStore::checksum(blob)));
        update.addBindValue(notANumber);
        return update.exec() && update.numRowsAffected() == 1;
    }));

    Library lib(path);
    QVERIFY2(lib.waitOpened(), qPrintable(lib->failure()));
    QVERIFY(lib.waitUpToDate(5));
    QCOMPARE(lib->takes()->totalCount(), 8);
    QCOMPARE(lib->summary().unindexed, std::size_t(3));
    const std::map<qint64, QString> reasons{{damaged, QStringLiteral("checksum")},
                                            {negative, QStringLiteral("do not match its size")},
                                            {notANumber, QStringLiteral("NaN")}};
    for (qint64 id = 1; id <= 8; ++id) {
        const TakeInfo *t = lib.info(id);
        QVERIFY(t);
        if (const auto it = reasons.find(id); it != reasons.end()) {
            QVERIFY(!t->indexed);
            QVERIFY2(t->reason.contains(it->second), qPrintable(t->reason));
        } else {
            QVERIFY2(t->indexed, qPrintable(t->reason));
        }
    }
    // Opening named each bad row with its id and reason, once.
    const QString told = lib.notifications().join(QLatin1Char('\n'));
    QVERIFY2(told.contains(QLatin1String("3 take(s)")), qPrintable(told));
    for (const auto &[id, reason] : reasons)
        QVERIFY2(told.contains(QStringLiteral("take %1: its frames").arg(id)) && told.contains(reason),
                 qPrintable(told));
    QString error;
    QVERIFY(!lib.fetch(damaged, &error));
    QVERIFY2(error.contains(QLatin1String("checksum")), qPrintable(error));
    QVERIFY(lib.fetch(damaged + 1));
    const auto problems = lib.check();
    QVERIFY(problems);
    QCOMPARE(problems->size(), 3);
    QVERIFY2(problems->front().contains(QStringLiteral("take %1").arg(damaged))
                 && problems->front().contains(QLatin1String("checksum")),
             qPrintable(problems->front()));
}

// ---- SessionManager -------------------------------------------------------------

// A teacher's lessons: kept in the library they were made in (either back-end),
// read again when it opens, followed by another workstation of a server
// library, never shown in another library; a name that cannot be one is refused.
void TestSessionLibrary::lessonsBelongToTheLibrary()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1");
    QTemporaryDir dir;
    const QString pathA = location(dir, QStringLiteral("a.motiondex"));
    const QString pathB = location(dir, QStringLiteral("b.motiondex"));
    const auto setLesson = [](Library &lib, const QString &name, const QStringList &labels) {
        const auto answer = lib.waitRequest(lib->setLesson(name, labels));
        return answer ? *answer : std::pair{false, QStringLiteral("no answer")};
    };
    {
        Library a(pathA);
        QVERIFY2(a.waitOpened(), qPrintable(a->failure()));
        QVERIFY(a.import(auslanFiles("tctodd1").mid(0, 6)));
        QVERIFY(a.waitUpToDate(6));
        QVERIFY(a->lessons().isEmpty());
        QSignalSpy changed(&a.session(), &LibrarySession::lessonsChanged);
        // Given unsorted, twice and with an empty label: kept sorted as a reader looks for them, each once.
        QVERIFY(setLesson(a, QStringLiteral("Lesson 1"), {"you", "God", "", "alive", "God"}).first);
        QTRY_COMPARE_WITH_TIMEOUT(changed.size(), 1, kWaitMs);
        QCOMPARE(a->lessons().size(), 1);
        QCOMPARE(a->lessons().front().name, QStringLiteral("Lesson 1"));
        QCOMPARE(a->lessons().front().labels, QStringList({"alive", "God", "you"}));
        QVERIFY(setLesson(a, QStringLiteral("greetings"), {"hello"}).first);
        QTRY_COMPARE_WITH_TIMEOUT(a->lessons().size(), 2, kWaitMs);
        QCOMPARE(a->lessons().front().name, QStringLiteral("greetings")); // names in order, whatever their case
        QVERIFY(setLesson(a, QStringLiteral("greetings"), {}).first);     // no sign left: no lesson
        QTRY_COMPARE_WITH_TIMEOUT(a->lessons().size(), 1, kWaitMs);
        for (const QString &bad :
             {QString(), QStringLiteral(" padded"), QString(101, QLatin1Char('x')), QStringLiteral("tab\there")}) {
            const auto refused = setLesson(a, bad, {"God"});
            QVERIFY2(!refused.first, qPrintable(bad));
            QVERIFY2(refused.second.contains(QLatin1String("lesson")), qPrintable(refused.second));
        }
        QCOMPARE(a->lessons().size(), 1);
        QVERIFY(!a->lesson(QStringLiteral("greetings")));
        QVERIFY(a->lesson(QStringLiteral("Lesson 1")));

        if (m_onServer) {
            // Another workstation on the same server library sees the lesson change.
            Library other(pathA);
            QVERIFY2(other.waitOpened(), qPrintable(other->failure()));
            QTRY_COMPARE_WITH_TIMEOUT(other->lessons().size(), 1, kWaitMs);
            QVERIFY(setLesson(a, QStringLiteral("Lesson 1"), {"God"}).first);
            QTRY_VERIFY_WITH_TIMEOUT(
                other->lessons().size() == 1 && other->lessons().front().labels == QStringList{"God"}, kWaitMs);
            QVERIFY(setLesson(other, QStringLiteral("Lesson 1"), {"alive", "God", "you"}).first);
            QTRY_VERIFY_WITH_TIMEOUT(a->lessons().front().labels.size() == 3, kWaitMs);
        }
    }
    {
        Library b(pathB);
        QVERIFY2(b.waitOpened(), qPrintable(b->failure()));
        QVERIFY(b.import(auslanFiles("tctodd1").mid(6, 3)));
        QVERIFY(b.waitUpToDate(3));
        QVERIFY(b->lessons().isEmpty()); // another library's lessons are not this one's
    }
    {
        // A record this version cannot read is left alone, not taken for a lesson.
        LibraryStore store;
        QString error;
        QVERIFY2(store.open(pathA, &error), qPrintable(error));
        QVERIFY2(store.setMeta(QStringLiteral("lesson/broken"), QJsonObject{{"labels", 3}}, &error), qPrintable(error));
        QVERIFY2(store.setMeta(QStringLiteral("lesson/"), QJsonObject{{"labels", QJsonArray{"God"}}}, &error),
                 qPrintable(error));
    }
    Library a(pathA);
    QVERIFY2(a.waitOpened(), qPrintable(a->failure()));
    QVERIFY(a.waitUpToDate(6));
    QCOMPARE(a->lessons().size(), 1);
    QCOMPARE(a->lessons().front().name, QStringLiteral("Lesson 1"));
    QCOMPARE(a->lessons().front().labels, QStringList({"alive", "God", "you"}));
}

void TestSessionLibrary::switchingLibrariesLeavesNothingBehind()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1");
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd2");
    QTemporaryDir dir;
    const QString pathA = location(dir, QStringLiteral("a.motiondex"));
    const QString pathB = location(dir, QStringLiteral("b.motiondex"));
    const QStringList filesA = auslanFiles("tctodd1").mid(0, 12);  // the first four signs
    const QStringList filesB = auslanFiles("tctodd2").mid(270, 6); // two of the last signs
    for (const auto &[path, files] : {std::pair{pathA, filesA}, std::pair{pathB, filesB}}) {
        Library lib(path);
        QVERIFY2(lib.waitOpened(), qPrintable(lib->failure()));
        QVERIFY(lib.import(files));
        QVERIFY(lib.waitUpToDate(std::size_t(files.size())));
    }

    SessionManager manager;
    QSignalSpy changed(&manager, &SessionManager::currentSessionChanged);
    LibrarySession *a = manager.open(pathA);
    QVERIFY(a);
    QCOMPARE(manager.current(), a);
    QTRY_VERIFY_WITH_TIMEOUT(a->isReady(), kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(a->summary().state == IndexSummary::State::UpToDate && a->summary().stats.takes == 12
                                 && !a->takes()->isInserting(),
                             kWaitMs);
    const QStringList labelsA = a->takes()->labels();
    QCOMPARE(labelsA.size(), 4);
    const Take queryA = loadTake(filesA.at(1).toStdString());
    bool answered = false;
    connect(a, &LibrarySession::queryFinished, this, [&] { answered = true; });
    QueryOptions options;
    options.topK = 5;
    a->query(queryA.frames, options);
    QTRY_VERIFY_WITH_TIMEOUT(answered, kWaitMs);
    QCOMPARE(a->matches()->rowCount(), 5);
    QVERIFY(a->trace()->rowCount() > 0);
    QCOMPARE(a->matches()->matches().front().label, queryA.label); // itself

    QPointer<LibrarySession> previous(a);
    LibrarySession *b = manager.open(pathB);
    QVERIFY(b);
    QVERIFY(previous.isNull()); // A's session is gone whole
    QCOMPARE(manager.current(), b);
    QCOMPARE(changed.size(), 2);
    QCOMPARE(changed.last().at(0).value<LibrarySession *>(), b);
    QCOMPARE(b->path(), pathB);
    // Before B has even opened, nothing of A shows.
    QCOMPARE(b->matches()->rowCount(), 0);
    QCOMPARE(b->trace()->rowCount(), 0);
    QVERIFY(!b->lastOutcome().hasResult());
    QVERIFY(b->takes()->labels().isEmpty());

    QTRY_VERIFY_WITH_TIMEOUT(b->isReady(), kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(b->summary().state == IndexSummary::State::UpToDate && b->summary().stats.takes == 6
                                 && !b->takes()->isInserting(),
                             kWaitMs);
    QCOMPARE(b->takes()->totalCount(), 6);
    const QStringList labelsB = b->takes()->labels();
    QCOMPARE(labelsB.size(), 2);
    for (const QString &label : labelsA)
        QVERIFY2(!labelsB.contains(label), qPrintable(label));
    for (qint64 id = 7; id <= 12; ++id) { // ids only A has
        QCOMPARE(b->takes()->rowOf(id), -1);
        QVERIFY(b->takes()->labelOf(id).isEmpty());
        QVERIFY(!b->snapshot()->slotOf(id));
    }
    QCOMPARE(b->matches()->rowCount(), 0);
    QVERIFY(b->snapshot()->isEmpty() == false);
    QCOMPARE(b->snapshot()->size(), std::size_t(6));

    // A's query against B answers with B's takes only.
    answered = false;
    connect(b, &LibrarySession::queryFinished, this, [&] { answered = true; });
    b->query(queryA.frames, options);
    QTRY_VERIFY_WITH_TIMEOUT(answered, kWaitMs);
    QVERIFY(b->lastOutcome().hasResult());
    QCOMPARE(b->matches()->rowCount(), 5);
    for (const Match &m : b->matches()->matches()) {
        QVERIFY(labelsB.contains(QString::fromStdString(m.label)));
        QVERIFY(m.id >= 1 && m.id <= 6);
    }
    bool fetched = false;
    connect(b, &LibrarySession::takeFetched, this, [&] { fetched = true; });
    bool failed = false;
    const quint64 request = b->fetchTake(10);
    connect(b, &LibrarySession::requestFinished, this, [&](quint64 id, bool ok) { failed = id == request && !ok; });
    QTRY_VERIFY_WITH_TIMEOUT(failed, kWaitMs);
    QVERIFY(!fetched);

    manager.close();
    QVERIFY(!manager.current());
    QCOMPARE(changed.size(), 3);
}

// Export matches… / Export trace…: the file holds the answer the session shows,
// CSV or JSON by the name, written by the worker (an existing file stays when
// the write fails), and nothing is written before there is an answer.
void TestSessionLibrary::queryAnswerIsExported()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1");
    QTemporaryDir dir;
    Library lib(location(dir, QStringLiteral("signs.motiondex")));
    QVERIFY2(lib.waitOpened(), qPrintable(lib->failure()));
    const QStringList files = auslanFiles("tctodd1").mid(0, 30);
    QVERIFY(lib.import(files));
    QVERIFY(lib.waitUpToDate(std::size_t(files.size())));

    const QString early = dir.filePath(QStringLiteral("early.csv"));
    const auto none = lib.waitRequest(lib->exportQuery(QueryExport::Matches, early));
    QVERIFY(none && !none->first);
    QVERIFY2(none->second.contains(QLatin1String("no query result")), qPrintable(none->second));
    QVERIFY(!QFileInfo::exists(early));

    QueryOptions options;
    options.topK = 5;
    const Take query = loadTake(files.at(4).toStdString(), auslanOptions());
    const auto outcome = lib.query(query.frames, options);
    QVERIFY(outcome && outcome->hasResult());
    const QueryResult &result = outcome->result;
    QCOMPARE(result.matches.size(), std::size_t(5));

    const QString csv = dir.filePath(QStringLiteral("matches.csv"));
    const auto wroteCsv = lib.waitRequest(lib->exportQuery(QueryExport::Matches, csv));
    QVERIFY2(wroteCsv && wroteCsv->first, qPrintable(wroteCsv ? wroteCsv->second : QString()));
    const QStringList lines = QString::fromUtf8(fileBytes(csv)).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 6);
    QCOMPARE(lines[0], QStringLiteral("rank,id,label,source,psi,dtw,verdict,verdict_label,score,match_threshold,"
                                      "false_accept_rate"));
    for (int i = 0; i < 5; ++i) {
        const QStringList f = lines[i + 1].split(QLatin1Char(','));
        const Match &m = result.matches[std::size_t(i)];
        QCOMPARE(f.value(0), QString::number(i + 1));
        QCOMPARE(f.value(1).toLongLong(), qint64(m.id));
        QCOMPARE(f.value(2), QString::fromStdString(m.label));
        QCOMPARE(f.value(3), lib.sourceOf(m.id));
        QVERIFY(std::abs(f.value(4).toDouble() - m.psi) < 1e-9);
        // The library's default second opinion measured the five it reordered.
        QVERIFY(m.dtw.has_value());
        QVERIFY(std::abs(f.value(5).toDouble() - *m.dtw) < 1e-9 * std::max(1.0, *m.dtw)); // ten digits
        QCOMPARE(f.value(6), QString::fromLatin1(verdictKindName(result.verdict.kind)));
    }

    const QString json = dir.filePath(QStringLiteral("matches.json"));
    const auto wroteJson = lib.waitRequest(lib->exportQuery(QueryExport::Matches, json));
    QVERIFY(wroteJson && wroteJson->first);
    const QJsonObject o = QJsonDocument::fromJson(fileBytes(json)).object();
    QCOMPARE(o.value("matches").toArray().size(), 5);
    QCOMPARE(o.value("matches").toArray().at(0).toObject().value("id").toInteger(), qint64(result.matches[0].id));
    QCOMPARE(o.value("matches").toArray().at(0).toObject().value("dtw").toDouble(-1), *result.matches[0].dtw);
    QCOMPARE(o.value("dtw_reordered").toInt(), 5);
    QCOMPARE(o.value("verdict").toObject().value("kind").toString(),
             QString::fromLatin1(verdictKindName(result.verdict.kind)));
    QCOMPARE(o.value("search").toObject().value("psi_evaluated").toInteger(), qint64(result.search.psiEvaluated));
    QCOMPARE(o.value("trace").toArray().size(), qsizetype(result.trace.size()));

    const QString trace = dir.filePath(QStringLiteral("trace.csv"));
    const auto wroteTrace = lib.waitRequest(lib->exportQuery(QueryExport::Trace, trace));
    QVERIFY(wroteTrace && wroteTrace->first);
    const QStringList levels = QString::fromUtf8(fileBytes(trace)).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QVERIFY(!result.trace.empty());
    QCOMPARE(levels.size(), qsizetype(result.trace.size()) + 1);
    QCOMPARE(levels[1].split(QLatin1Char(',')).value(0), QString::number(result.trace.front().level));

    // A folder that does not exist: the request fails and says where.
    const QString nowhere = dir.filePath(QStringLiteral("no/such/folder/m.csv"));
    const auto failed = lib.waitRequest(lib->exportQuery(QueryExport::Matches, nowhere));
    QVERIFY(failed && !failed->first);
    QVERIFY2(failed->second.contains(nowhere), qPrintable(failed->second));
}

// ---- server library addresses ----------------------------------------------------

void TestSessionLibrary::serverAddressesAreRead_data()
{
    QTest::addColumn<QString>("address");
    QTest::addColumn<QString>("host");
    QTest::addColumn<int>("port");
    QTest::addColumn<QString>("database");
    QTest::addColumn<QString>("user");
    QTest::addColumn<QString>("options"); // the connect options, or the error's telling word
    QTest::addColumn<bool>("usable");
    QTest::newRow("full") << "postgresql://teacher@db.school.example:6543/signs?sslmode=require"
                          << "db.school.example" << 6543 << "signs"
                          << "teacher"
                          << "sslmode='require';connect_timeout=5" << true;
    QTest::newRow("short scheme, defaults") << "postgres:///signs"
                                            << "" << -1 << "signs"
                                            << ""
                                            << "connect_timeout=5" << true;
    QTest::newRow("socket directory") << "postgresql:///signs?host=/run/postgresql"
                                      << "/run/postgresql" << -1 << "signs"
                                      << ""
                                      << "connect_timeout=5" << true;
    QTest::newRow("own timeout kept") << "postgresql://h/signs?connect_timeout=12"
                                      << "h" << -1 << "signs"
                                      << ""
                                      << "connect_timeout='12'" << true;
    QTest::newRow("password in the address") << "postgresql://teacher:secret@h/signs"
                                             << "" << -1 << ""
                                             << ""
                                             << "PGPASSWORD" << false;
    QTest::newRow("password as an option") << "postgresql://h/signs?password=secret"
                                           << "" << -1 << ""
                                           << ""
                                           << "PGPASSWORD" << false;
    QTest::newRow("unknown option") << "postgresql://h/signs?colour=blue"
                                    << "" << -1 << ""
                                    << ""
                                    << "\"colour\"" << false;
    QTest::newRow("no database") << "postgresql://h:5432"
                                 << "" << -1 << ""
                                 << ""
                                 << "names no database" << false;
    QTest::newRow("a quote in a value") << "postgresql://h/signs?application_name=o'brien"
                                        << "h" << -1 << "signs"
                                        << ""
                                        << "application_name='o\\'brien';connect_timeout=5" << true;
}

void TestSessionLibrary::serverAddressesAreRead()
{
    QFETCH(QString, address);
    QFETCH(bool, usable);
    QFETCH(QString, options);
    QVERIFY(isServerLocation(address));
    QString error;
    const auto server = parseServerLocation(address, &error);
    QCOMPARE(server.has_value(), usable);
    if (!usable) {
        QVERIFY2(error.contains(options), qPrintable(error));
        QVERIFY2(!error.contains(QLatin1String("secret")), qPrintable(error)); // a password is never repeated
        return;
    }
    QTEST(server->host, "host");
    QTEST(server->port, "port");
    QTEST(server->database, "database");
    QTEST(server->user, "user");
    QCOMPARE(server->options, options);
    QVERIFY(!isServerLocation(QStringLiteral("/home/teacher/signs.motiondex")));
    QCOMPARE(locationDisplayName(QStringLiteral("/home/teacher/signs.motiondex")), QStringLiteral("signs.motiondex"));
}

QTEST_GUILESS_MAIN(TestSessionLibrary)
#include "tst_session_library.moc"
