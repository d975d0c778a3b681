#include "evaluation.h"
#include "shared_data.h"
#include "synthetic_motion.h"
#include "take_loader.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using namespace motiondex;

class tst_CoreEvaluation : public QObject
{
    Q_OBJECT

private slots:
    void auslanFullRecallWithPaperDelta_data();
    void auslanFullRecallWithPaperDelta();
    void smallerEpsilonPrunesMore();
    void syntheticGesturesAreRecognised();
    void heldOutQueriesMeetTheLibrary();
    void cliEvalWritesJson();
    void cliReportsSkippedFiles();
    void cliQueryListsMatchesAndTrace();
    void cliInfoNamesTheBadPlace();
};

static LoadOptions auslanOptions()
{
    LoadOptions options;
    options.labelAliases["her"] = "his_hers"; // tctodd1 spells the sign differently
    return options;
}

void tst_CoreEvaluation::auslanFullRecallWithPaperDelta_data()
{
    QTest::addColumn<QString>("folder");
    QTest::addColumn<int>("takes");
    QTest::newRow("tctodd1") << "auslan-hq/tctodd1" << 285;
    QTest::newRow("all sessions") << "auslan-hq" << 1710;
}

void tst_CoreEvaluation::auslanFullRecallWithPaperDelta()
{
    QFETCH(QString, folder);
    QFETCH(int, takes);
    MOTIONDEX_REQUIRE_SHARED_DATA(folder);
    const LoadedLibrary library = loadTakes(sharedDataPath(folder).toStdString(), auslanOptions());
    QCOMPARE(int(library.takes.size()), takes);
    const Evaluation evaluation(library.takes, 6);
    IndexParams params; // ε = 1.0, δ = the largest same-label spread, as the paper
    const EvaluationRow row = evaluation.run(params);
    QCOMPARE(row.takes, std::size_t(takes));
    QCOMPARE(row.recall, 1.0);
    QCOMPARE(row.fullRecallShare, 1.0);
    QCOMPARE(row.fullScanTop1Kept, 1.0);
    QVERIFY(row.pruningRate >= 0.0 && row.pruningRate <= 1.0);
    QVERIFY(row.meanCandidates <= double(takes - 1));
}

void tst_CoreEvaluation::smallerEpsilonPrunesMore()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd3");
    const LoadedLibrary library = loadTakes(sharedDataPath("auslan-hq/tctodd3").toStdString(), auslanOptions());
    const Evaluation evaluation(library.takes, 6);
    IndexParams params;
    params.delta.estimator = DeltaEstimator::Quantile;
    params.delta.quantile = 0.9;
    double previousPruning = -1.0;
    double previousRecall = 2.0;
    for (double epsilon : {1.5, 1.0, 0.7, 0.5}) {
        params.epsilon = epsilon;
        const EvaluationRow row = evaluation.run(params);
        QVERIFY2(row.pruningRate >= previousPruning, qPrintable(QString::number(epsilon)));
        QVERIFY2(row.recall <= previousRecall + 1e-12, qPrintable(QString::number(epsilon)));
        previousPruning = row.pruningRate;
        previousRecall = row.recall;
    }
}

void tst_CoreEvaluation::syntheticGesturesAreRecognised()
{
    SyntheticGestureOptions options;
    options.classes = 10;
    options.takesPerClass = 4;
    const auto takes = makeSyntheticGestureLibrary(options);
    const Evaluation evaluation(takes, 6);
    IndexParams params;
    params.levels = 6;
    const EvaluationRow row = evaluation.run(params);
    QCOMPARE(row.recall, 1.0);
    QVERIFY2(row.top1FullScan >= 0.9, qPrintable(QString::number(row.top1FullScan)));
    QVERIFY2(row.pruningRate > 0.3, qPrintable(QString::number(row.pruningRate)));
}

void tst_CoreEvaluation::heldOutQueriesMeetTheLibrary()
{
    SyntheticGestureOptions options;
    options.classes = 8;
    options.takesPerClass = 6;
    std::vector<Take> takes = makeSyntheticGestureLibrary(options);
    std::vector<char> heldOut;
    for (std::size_t t = 0; t < takes.size(); ++t)
        heldOut.push_back(t % 6 == 5); // the sixth repetition of each class only queries
    const Evaluation evaluation(takes, 6, {}, heldOut);
    QCOMPARE(evaluation.queryCount(), std::size_t(8));
    IndexParams params;
    params.levels = 6;
    const EvaluationRow row = evaluation.run(params);
    QCOMPARE(row.takes, std::size_t(40));
    QCOMPARE(row.queries, std::size_t(8));
    QVERIFY(row.meanCandidates <= 40.0);
    QVERIFY2(row.top1FullScan >= 7.0 / 8.0, qPrintable(QString::number(row.top1FullScan)));
    QVERIFY(row.recall > 0.0);
    // Every take held out leaves no library.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Evaluation(takes, 6, {}, std::vector<char>(takes.size(), 1)));
}

void tst_CoreEvaluation::cliEvalWritesJson()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd4");
    QTemporaryDir dir;
    const QString json = dir.filePath("rows.json");
    QProcess cli;
    cli.start(MOTIONDEX_CLI, {"eval", sharedDataPath("auslan-hq/tctodd4"), "--levels", "5,9", "--epsilon", "1.0,0.8",
                              "--json", json});
    QVERIFY(cli.waitForFinished(120000));
    QCOMPARE(cli.exitCode(), 0);
    QVERIFY(cli.readAllStandardOutput().contains("prune%"));
    QFile file(json);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonArray rows = QJsonDocument::fromJson(file.readAll()).array();
    QCOMPARE(rows.size(), 4);
    for (const char *key : {"levels", "epsilon", "takes", "pruning_rate", "recall", "mean_candidates", "top1_indexed",
                            "top1_full_scan", "full_scan_top1_kept", "search_us", "insert_us"})
        QVERIFY2(rows[0].toObject().contains(key), key);
    QCOMPARE(rows[0].toObject()["levels"].toInt(), 5);
    QCOMPARE(rows[3].toObject()["epsilon"].toDouble(), 0.8);
    QCOMPARE(rows[0].toObject()["takes"].toInt(), 285);
    for (const auto &row : rows) {
        const double p = row.toObject()["pruning_rate"].toDouble(-1);
        QVERIFY(p >= 0 && p <= 1);
    }
}

void tst_CoreEvaluation::cliReportsSkippedFiles()
{
    QTemporaryDir dir;
    QFile(dir.filePath("a-1.tsd")).open(QIODevice::WriteOnly);
    {
        QFile f(dir.filePath("b-1.tsd"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("1 2\n3 nan\n");
    }
    for (int i = 1; i <= 3; ++i) {
        QFile f(dir.filePath(QStringLiteral("c-%1.tsd").arg(i)));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QStringLiteral("1 2 1\n%1 4 1\n5 %1 1\n").arg(i).toUtf8());
    }
    QProcess cli;
    cli.start(MOTIONDEX_CLI, {"eval", dir.path(), "--levels", "2"});
    QVERIFY(cli.waitForFinished(60000));
    QCOMPARE(cli.exitCode(), 0);
    const QString errors = QString::fromUtf8(cli.readAllStandardError());
    QVERIFY2(errors.contains("skipped 2 file(s)"), qPrintable(errors));
    QVERIFY2(errors.contains("a-1.tsd: the file is empty"), qPrintable(errors));
    QVERIFY2(errors.contains("b-1.tsd: line 2, column 2: value is not finite"), qPrintable(errors));
    QVERIFY(QString::fromUtf8(cli.readAllStandardOutput()).contains("takes: 3"));
}

void tst_CoreEvaluation::cliQueryListsMatchesAndTrace()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd5");
    QProcess cli;
    // The query file lies inside the library folder: it must be left out of the library.
    cli.start(MOTIONDEX_CLI, {"query", sharedDataPath("auslan-hq/tctodd5/hello-1.tsd"), sharedDataPath("auslan-hq/tctodd5"),
                              "--top", "3", "--levels", "6"});
    QVERIFY(cli.waitForFinished(60000));
    QCOMPARE(cli.exitCode(), 0);
    const QStringList lines = QString::fromUtf8(cli.readAllStandardOutput()).split('\n');
    QVERIFY(lines.filter("library: 284 takes").size() == 1);
    QCOMPARE(lines.filter(QRegularExpression("^\\s+[1-3]\\s+0\\.\\d{5}\\s+\\S+\\s+\\S+\\.tsd$")).size(), 3);
    QVERIFY(lines.filter("hello-1.tsd").size() == 1); // named once, as the query, never as a match
    // One trace row per level: level, value, entry, interval, entries, reachable.
    QCOMPARE(lines.filter(QRegularExpression("^\\s+[1-6]\\s+-?\\d\\.\\d{5}\\s+\\d+\\s+\\[")).size(), 6);
}

void tst_CoreEvaluation::cliInfoNamesTheBadPlace()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("c3d/c3d.org/sample18/bad_parameter_section.c3d");
    QProcess cli;
    cli.start(MOTIONDEX_CLI, {"info", sharedDataPath("c3d/c3d.org/sample18/bad_parameter_section.c3d")});
    QVERIFY(cli.waitForFinished(30000));
    QCOMPARE(cli.exitCode(), 1);
    const QString error = QString::fromUtf8(cli.readAllStandardError());
    QVERIFY2(error.contains("bad_parameter_section.c3d: byte "), qPrintable(error));
}

QTEST_GUILESS_MAIN(tst_CoreEvaluation)
#include "tst_core_evaluation.moc"
