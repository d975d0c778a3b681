#include "demo_library.h"
#include "evaluation.h"
#include "index_worker.h"
#include "match_model.h"
#include "sweep.h"
#include "take_store.h"
#include "take_table_model.h"

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

using namespace motiondex;

class TestUiModels : public QObject
{
    Q_OBJECT

private slots:
    void storeRoundTrip();
    void storeRejectsCorruptAndReadOnly();
    void takeModelEditsAndFilters();
    void workerEnrollsQueriesAndRebuilds();
    void workerImportsWithReaderOptions();
    void sweepMatchesTheEvaluation();
};

void TestUiModels::storeRoundTrip()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("lib.motiondex"));
    std::vector<Take> takes = {makeSyntheticGesture(0, 0, demoOptions()), makeSyntheticGesture(1, 0, demoOptions())};
    takes[0].performer = "ann";
    {
        TakeStore store;
        QString error;
        QVERIFY2(store.open(path, &error), qPrintable(error));
        const auto added = store.add(takes, &error);
        QVERIFY2(added, qPrintable(error));
        QCOMPARE(added->size(), std::size_t(2));
        QVERIFY(store.setLabel(added->at(1).id, QStringLiteral("renamed"), &error));
    }
    TakeStore store;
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
    QVERIFY(store.remove({list[0].id}, &error));
    QCOMPARE(store.list().size(), std::size_t(1));
}

void TestUiModels::storeRejectsCorruptAndReadOnly()
{
    QTemporaryDir dir;
    const QString corrupt = dir.filePath(QStringLiteral("corrupt.motiondex"));
    {
        QFile f(corrupt);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray(4096, 'x'));
    }
    TakeStore store;
    QString error;
    QVERIFY(!store.open(corrupt, &error));
    QVERIFY2(error.contains(QStringLiteral("damaged")), qPrintable(error));

    const QString readOnly = dir.filePath(QStringLiteral("ro.motiondex"));
    {
        TakeStore s;
        QVERIFY(s.open(readOnly, &error));
    }
    // Locked: another program holds the write lock (root is not exempt from that).
    {
        QSqlDatabase other = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("locker"));
        other.setDatabaseName(readOnly);
        QVERIFY(other.open());
        QSqlQuery lock(other);
        QVERIFY(lock.exec(QStringLiteral("BEGIN EXCLUSIVE")));
        QVERIFY(!store.open(readOnly, &error));
        QVERIFY2(error.contains(QStringLiteral("locked")), qPrintable(error));
        QVERIFY(lock.exec(QStringLiteral("ROLLBACK")));
        other.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("locker"));
    QVERIFY2(store.open(readOnly, &error), qPrintable(error)); // free again: it opens
    store.close();

    QFile::setPermissions(readOnly, QFileDevice::ReadOwner);
    if (QFileInfo(readOnly).isWritable())
        QSKIP("running as root: file permissions are not enforced, so the read-only case cannot be made here");
    QVERIFY(!store.open(readOnly, &error));
    QVERIFY2(error.contains(QStringLiteral("read-only")), qPrintable(error));
}

void TestUiModels::takeModelEditsAndFilters()
{
    TakeTableModel model;
    TakeInfo a{1, QStringLiteral("wave"), QStringLiteral("ann"), QStringLiteral("/x/wave-1.tsd"), QDateTime::currentDateTime(), 100, 22, 100.0};
    TakeInfo b{2, QStringLiteral("point"), QStringLiteral("bob"), QStringLiteral("/x/point-1.tsd"), QDateTime::currentDateTime(), 50, 22, 100.0};
    model.reset({a, b});
    QCOMPARE(model.rowCount(), 2);
    QCOMPARE(model.labels(), QStringList({QStringLiteral("point"), QStringLiteral("wave")}));
    QCOMPARE(model.data(model.index(1, TakeTableModel::Duration)).toString(), QStringLiteral("0.50 s"));

    QSignalSpy spy(&model, &TakeTableModel::labelEditRequested);
    QVERIFY(model.setData(model.index(0, TakeTableModel::Label), QStringLiteral("hello")));
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.at(0).at(2).toString(), QStringLiteral("hello"));
    model.setLabel(1, QStringLiteral("hello"));
    QCOMPARE(model.labelOf(1), QStringLiteral("hello"));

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

void TestUiModels::workerEnrollsQueriesAndRebuilds()
{
    QTemporaryDir dir;
    QThread thread;
    auto *worker = new IndexWorker;
    worker->moveToThread(&thread);
    connect(&thread, &QThread::finished, worker, &QObject::deleteLater);
    thread.start();
    QSignalSpy opened(worker, &IndexWorker::libraryOpened);
    QSignalSpy indexed(worker, &IndexWorker::indexChanged);
    const QString path = dir.filePath(QStringLiteral("w.motiondex"));
    QMetaObject::invokeMethod(worker, [worker, path] { worker->openLibrary(path); });
    QVERIFY(opened.wait(5000));

    const std::vector<Take> takes = demoLibraryTakes();
    QMetaObject::invokeMethod(worker, [worker, takes] { worker->addTakes(takes); });
    QTRY_VERIFY_WITH_TIMEOUT(worker->snapshot() && worker->snapshot()->size() == takes.size(), 10000);

    // Queries answer from the snapshot: an unseen repetition finds its class.
    const Take probe = demoReplayTake(3);
    const QueryResult result = worker->snapshot()->query(computeSignature(probe.frames), 5, true);
    QVERIFY(!result.matches.empty());
    QCOMPARE(result.matches.front().label, probe.label);
    QVERIFY(!result.trace.empty());

    MatchModel matches;
    matches.setMatches(result.matches);
    QCOMPARE(matches.data(matches.index(0, MatchModel::Label)).toString(), QString::fromStdString(probe.label));
    TraceModel trace;
    trace.setTrace(result.trace);
    QCOMPARE(trace.rowCount(), int(result.trace.size()));

    // Re-parameterise: a rebuild publishes a new snapshot with the new ε.
    const auto before = worker->snapshot();
    indexed.clear();
    IndexParams params;
    params.epsilon = 0.2;
    QMetaObject::invokeMethod(worker, [worker, params] { worker->setParams(params); });
    QTRY_VERIFY_WITH_TIMEOUT(worker->snapshot() != before, 10000);
    QCOMPARE(worker->snapshot()->params().epsilon, 0.2);
    QVERIFY(before->size() == takes.size()); // the old snapshot stays valid for queries in flight

    // Reopening the file gives back what was stored.
    QSignalSpy reopened(worker, &IndexWorker::libraryOpened);
    QMetaObject::invokeMethod(worker, [worker, path] { worker->openLibrary(path); });
    QVERIFY(reopened.wait(10000));
    QCOMPARE(reopened.at(0).at(1).value<QList<TakeInfo>>().size(), qsizetype(takes.size()));

    thread.quit();
    thread.wait();
}

void TestUiModels::workerImportsWithReaderOptions()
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
    QThread thread;
    auto *worker = new IndexWorker;
    worker->moveToThread(&thread);
    connect(&thread, &QThread::finished, worker, &QObject::deleteLater);
    thread.start();
    QSignalSpy opened(worker, &IndexWorker::libraryOpened);
    QSignalSpy added(worker, &IndexWorker::takesAdded);
    QSignalSpy finished(worker, &IndexWorker::importFinished);
    const QString path = dir.filePath(QStringLiteral("w.motiondex"));
    QMetaObject::invokeMethod(worker, [worker, path] { worker->openLibrary(path); });
    QVERIFY(opened.wait(5000));
    LoadOptions options;
    options.labelSource = LabelSource::Folder;
    options.read.columns = {0, 2};
    QMetaObject::invokeMethod(worker, [worker, dir = dir.path(), options] { worker->importPaths({dir}, options); });
    QVERIFY(finished.wait(10000));
    QCOMPARE(finished.at(0).at(0).toInt(), 4);
    QStringList labels;
    for (const auto &signal : added)
        for (const TakeInfo &info : signal.at(0).value<QList<TakeInfo>>()) {
            labels << info.label;
            QCOMPARE(info.attributes, 2);
        }
    labels.sort();
    QCOMPARE(labels, (QStringList{"run", "run", "walk", "walk"}));
    thread.quit();
    thread.wait();
}

void TestUiModels::sweepMatchesTheEvaluation()
{
    // The tuning charts and motiondex-cli eval must agree on pruning and recall.
    const std::vector<Take> takes = demoLibraryTakes();
    std::vector<MotionIndex::Input> inputs;
    for (std::size_t t = 0; t < takes.size(); ++t)
        inputs.push_back({std::int64_t(t), takes[t].label, computeSignature(takes[t].frames)});
    const Evaluation evaluation(takes, 6);
    for (double epsilon : {0.5, 1.0}) {
        IndexParams params;
        params.epsilon = epsilon;
        const EvaluationRow row = evaluation.run(params);
        const SweepPoint point = measure(MotionIndex::build(inputs, params), inputs, epsilon, inputs.size());
        QVERIFY(std::abs(point.pruningRate - row.pruningRate) < 1e-12);
        QVERIFY(std::abs(point.recall - row.recall) < 1e-12);
    }
}

QTEST_MAIN(TestUiModels)
#include "tst_ui_models.moc"
