// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "demo_library.h"
#include "evaluation.h"
#include "library_session.h"
#include "library_store.h"
#include "match_model.h"
#include "sweep.h"
#include "take_table_model.h"

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

using namespace motiondex;

class TestUiModels : public QObject
{
    Q_OBJECT

private slots:
    void cleanup() { LibrarySession::waitForClosedSessions(); }
    void storeRoundTrip();
    void storeRejectsCorruptLockedAndReadOnly();
    void takeModelEditsFiltersAndStatus();
    void sessionEnrollsQueriesAndRebuilds();
    void sessionImportsWithReaderOptions();
    void sweepIsTheEvaluation();
};

void TestUiModels::storeRoundTrip()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("lib.motiondex"));
    std::vector<Take> takes = {makeSyntheticGesture(0, 0, demoOptions()), makeSyntheticGesture(1, 0, demoOptions())};
    takes[0].performer = "ann";
    {
        LibraryStore store;
        QString error;
        QVERIFY2(store.open(path, &error), qPrintable(error));
        const auto added = store.add(takes, &error);
        QVERIFY2(added, qPrintable(error));
        QCOMPARE(added->size(), std::size_t(2));
        QVERIFY(store.setLabels({added->at(1).id}, {QStringLiteral("renamed")}, &error));
        QVERIFY(store.setMeta(QStringLiteral("index_params"), QJsonObject{{QStringLiteral("epsilon"), 0.5}}, &error));
    }
    LibraryStore store;
    QString error;
    QVERIFY(store.open(path, &error));
    const auto list = store.list();
    QCOMPARE(list.size(), std::size_t(2));
    QCOMPARE(list[0].performer, QStringLiteral("ann"));
    QCOMPARE(list[1].label, QStringLiteral("renamed"));
    QCOMPARE(list[0].frames, int(takes[0].frames.rows()));
    const auto back = store.take(list[0].id);
    QVERIFY(back);
    QVERIFY(back->frames == takes[0].frames); // bit-exact through the little-endian BLOB
    QCOMPARE(back->channelNames, takes[0].channelNames);
    QCOMPARE(store.meta(QStringLiteral("index_params"))->value(QStringLiteral("epsilon")).toDouble(), 0.5);
    const auto removed = store.remove({list[0].id}, &error);
    QVERIFY(removed);
    QCOMPARE(removed->size(), std::size_t(1));
    QCOMPARE(store.list().size(), std::size_t(1));
    // Undo: back under its old id, with its frames.
    QVERIFY(store.restore(*removed, &error));
    QCOMPARE(store.list().front().id, list[0].id);
    QVERIFY(store.take(list[0].id)->frames == takes[0].frames);
    QVERIFY(store.checkIntegrity().isEmpty());
}

void TestUiModels::storeRejectsCorruptLockedAndReadOnly()
{
    QTemporaryDir dir;
    const QString corrupt = dir.filePath(QStringLiteral("corrupt.motiondex"));
    {
        QFile f(corrupt);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray(4096, 'x'));
    }
    LibraryStore store;
    QString error;
    QVERIFY(!store.open(corrupt, &error));
    QVERIFY2(error.contains(QStringLiteral("not a MotionDex library")), qPrintable(error));

    const QString path = dir.filePath(QStringLiteral("ro.motiondex"));
    {
        LibraryStore s;
        QVERIFY(s.open(path, &error));
    }
    // Locked: another program holds the write lock (root is not exempt from that).
    {
        QSqlDatabase other = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("locker"));
        other.setDatabaseName(path);
        QVERIFY(other.open());
        QSqlQuery lock(other);
        QVERIFY(lock.exec(QStringLiteral("BEGIN EXCLUSIVE")));
        QVERIFY(!store.open(path, &error));
        QVERIFY2(error.contains(QStringLiteral("locked")), qPrintable(error));
        QVERIFY(lock.exec(QStringLiteral("ROLLBACK")));
        other.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("locker"));
    QVERIFY2(store.open(path, &error), qPrintable(error)); // free again: it opens
    QVERIFY(!store.isReadOnly());
    store.close();

    QFile::setPermissions(path, QFileDevice::ReadOwner);
    if (QFileInfo(path).isWritable()) {
        // As root permissions are not enforced; a read-only open is still what a read-only user gets.
        qInfo("running as root: the file stays writable, so its read-only opening is not exercised here");
        return;
    }
    QVERIFY2(store.open(path, &error), qPrintable(error));
    QVERIFY(store.isReadOnly());
    QVERIFY(!store.add({makeSyntheticGesture(0, 1, demoOptions())}, &error));
    QVERIFY2(error.contains(QStringLiteral("read-only")), qPrintable(error));
}

void TestUiModels::takeModelEditsFiltersAndStatus()
{
    TakeTableModel model;
    TakeInfo a{1,
               QStringLiteral("wave"),
               QStringLiteral("ann"),
               QStringLiteral("/x/wave-1.tsd"),
               QDateTime::currentDateTime(),
               100,
               22,
               100.0,
               true,
               {}};
    TakeInfo b{2,
               QStringLiteral("point"),
               QStringLiteral("bob"),
               QStringLiteral("/x/point-1.tsd"),
               QDateTime::currentDateTime(),
               50,
               22,
               100.0,
               false,
               QStringLiteral("waiting")};
    model.reset({a, b});
    QCOMPARE(model.rowCount(), 2);
    QCOMPARE(model.labels(), QStringList({QStringLiteral("point"), QStringLiteral("wave")}));
    QCOMPARE(model.data(model.index(1, TakeTableModel::Duration)).toString(), QStringLiteral("0.50 s"));
    QCOMPARE(model.data(model.index(0, TakeTableModel::Indexed)).toString(), QStringLiteral("yes"));
    QVERIFY(model.data(model.index(1, TakeTableModel::Indexed)).toString().contains(QStringLiteral("waiting")));

    TakeInfo status;
    status.id = 2;
    status.indexed = true;
    model.setStatus({status});
    QCOMPARE(model.data(model.index(1, TakeTableModel::Indexed)).toString(), QStringLiteral("yes"));

    QSignalSpy spy(&model, &TakeTableModel::labelEditRequested);
    QVERIFY(model.setData(model.index(0, TakeTableModel::Label), QStringLiteral("hello")));
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.at(0).at(2).toString(), QStringLiteral("hello"));
    model.setLabels({1, 2}, {QStringLiteral("hello"), QStringLiteral("hello")});
    QCOMPARE(model.labelOf(2), QStringLiteral("hello"));
    QCOMPARE(model.idsWithLabel(QStringLiteral("hello")), (QList<qint64>{1, 2}));

    TakeFilterModel filter;
    filter.setSourceModel(&model);
    filter.setFilterFixedString(QStringLiteral("bob"));
    QCOMPARE(filter.rowCount(), 1);
    filter.setFilterFixedString(QString());
    filter.sort(TakeTableModel::Frames);
    QCOMPARE(filter.index(0, TakeTableModel::Frames).data().toInt(), 50);

    model.remove({1});
    QCOMPARE(model.rowCount(), 1);
    QCOMPARE(model.rowOf(2), 0);
}

void TestUiModels::sessionEnrollsQueriesAndRebuilds()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("w.motiondex"));
    const std::vector<Take> takes = demoLibraryTakes();
    {
        LibrarySession session(path);
        QTRY_VERIFY_WITH_TIMEOUT(session.isReady(), 5000);
        session.enroll(takes);
        QTRY_VERIFY_WITH_TIMEOUT(session.summary().state == IndexSummary::State::UpToDate
                                     && session.summary().stats.takes == takes.size(),
                                 10000);
        QCOMPARE(session.summary().derivedTakes, takes.size());

        // Queries answer from the snapshot: an unseen repetition finds its class.
        const Take probe = demoReplayTake(3);
        QSignalSpy answered(&session, &LibrarySession::queryFinished);
        QueryOptions options;
        options.topK = 5;
        session.query(probe.frames, options);
        QVERIFY(answered.wait(10000));
        const QueryOutcome &outcome = session.lastOutcome();
        QVERIFY2(outcome.hasResult(), qPrintable(outcome.error));
        QCOMPARE(outcome.result.matches.front().label, probe.label);
        QVERIFY(!outcome.result.trace.empty());
        QCOMPARE(session.matches()->data(session.matches()->index(0, MatchModel::Label)).toString(),
                 QString::fromStdString(probe.label));
        QCOMPARE(session.trace()->rowCount(), int(outcome.result.trace.size()));

        // Re-parameterise: a rebuild publishes a new snapshot with the new ε, stored in the library.
        const auto before = session.snapshot();
        IndexParams params = session.params();
        params.epsilon = 0.2;
        session.applyParams(params);
        QTRY_VERIFY_WITH_TIMEOUT(
            session.snapshot() != before && session.summary().state == IndexSummary::State::UpToDate, 10000);
        QCOMPARE(session.snapshot()->params().epsilon, 0.2);
        QCOMPARE(before->size(), takes.size()); // the old snapshot stays valid for queries in flight
    }
    LibrarySession::waitForClosedSessions();
    // Reopening the file gives back the takes and the library's own parameters.
    LibrarySession again(path);
    QTRY_VERIFY_WITH_TIMEOUT(again.isReady(), 5000);
    QCOMPARE(again.takes()->totalCount(), int(takes.size()));
    QCOMPARE(again.params().epsilon, 0.2);
}

void TestUiModels::sessionImportsWithReaderOptions()
{
    // Two folders of text takes; the import options say labels come from the
    // folder and only columns 0 and 2 are channels.
    QTemporaryDir dir;
    for (const char *folder : {"walk", "run"}) {
        QVERIFY(QDir(dir.path()).mkpath(QString::fromLatin1(folder)));
        for (int take = 1; take <= 2; ++take) {
            QFile f(dir.filePath(QStringLiteral("%1/take-%2.csv").arg(QLatin1String(folder)).arg(take)));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(QStringLiteral("1,2,3\n4,%1,6\n7,8,%1\n").arg(take * 3).toUtf8());
        }
    }
    LibrarySession session(dir.filePath(QStringLiteral("w.motiondex")));
    QTRY_VERIFY_WITH_TIMEOUT(session.isReady(), 5000);
    QSignalSpy finished(&session, &LibrarySession::importFinished);
    LoadOptions options;
    options.labelSource = LabelSource::Folder;
    options.read.columns = {0, 2};
    session.importPaths({dir.path()}, options);
    QVERIFY(finished.wait(10000));
    const auto report = finished.at(0).at(1).value<ImportReport>();
    QCOMPARE(report.count(ImportItem::Status::Imported), 4);
    QTRY_COMPARE(session.takes()->totalCount(), 4);
    QStringList labels;
    for (const TakeInfo &info : session.takes()->takes()) {
        labels << info.label;
        QCOMPARE(info.attributes, 2);
    }
    labels.sort();
    QCOMPARE(labels, (QStringList{"run", "run", "walk", "walk"}));
}

void TestUiModels::sweepIsTheEvaluation()
{
    // The tuning charts show motiondex-cli eval's pruning and recall for the library's takes.
    QTemporaryDir dir;
    LibrarySession session(dir.filePath(QStringLiteral("s.motiondex")));
    QTRY_VERIFY_WITH_TIMEOUT(session.isReady(), 5000);
    const std::vector<Take> takes = demoLibraryTakes();
    session.enroll(takes);
    QTRY_VERIFY_WITH_TIMEOUT(session.summary().state == IndexSummary::State::UpToDate
                                 && session.summary().stats.takes == takes.size(),
                             10000);
    QSignalSpy swept(&session, &LibrarySession::sweepFinished);
    session.runSweep();
    QVERIFY(swept.wait(60000));
    const SweepResult result = swept.at(0).at(0).value<SweepResult>();
    QVERIFY(!result.byEpsilon.empty());
    QCOMPARE(result.params, session.params());

    const Evaluation evaluation(takes);
    EvaluationOptions options;
    options.sectionSixOnly = true;
    for (const SweepPoint &point : result.byEpsilon) {
        IndexParams params = session.params();
        params.epsilon = point.x;
        const EvaluationRow row = evaluation.run(params, options);
        QVERIFY2(std::abs(point.pruningRate - row.pruningRate) < 1e-12, qPrintable(QString::number(point.x)));
        QVERIFY2(std::abs(point.recall - row.recall) < 1e-12, qPrintable(QString::number(point.x)));
    }
}

QTEST_MAIN(TestUiModels)
#include "tst_ui_models.moc"
