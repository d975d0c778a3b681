#include "delimited_text_reader.h"
#include "input_error.h"
#include "reader_registry.h"
#include "shared_data.h"
#include "take_loader.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <fstream>

#include <sys/stat.h>

using namespace motiondex;

class tst_CoreDelimitedReader : public QObject
{
    Q_OBJECT

private slots:
    void badInput_data();
    void badInput();
    void constantChannelIsValid();
    void headerAndLabelColumn();
    void csvWithHeaderAndColumnChoice();
    void labelFromFileName_data();
    void labelFromFileName();
    void folderLoadSkipsBadFilesAndGoesOn();
    void readsEveryAuslanSession();
    void whatIsNotATakeFileIsNamed();
    void readsHugadb();
};

void tst_CoreDelimitedReader::badInput_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected"); // part of the message
    QTest::newRow("empty") << ""
                           << "the file is empty";
    QTest::newRow("blank lines") << "\n  \n\t\n"
                                 << "the file is empty";
    QTest::newRow("ragged") << "1 2 3\n4 5 6\n7 8\n"
                            << "line 3: ragged row: 2 values where line 1 has 3";
    QTest::newRow("non-numeric") << "1 2 3\n4 x5 6\n"
                                 << "line 2, column 2: not a number: 'x5'";
    QTest::newRow("nan") << "1 2 3\n4 nan 6\n"
                         << "line 2, column 2: value is not finite (nan)";
    QTest::newRow("inf") << "1 2\n3 4\n-inf 4\n"
                         << "line 3, column 1: value is not finite (-inf)";
    QTest::newRow("single frame") << "1 2 3\n"
                                  << "single frame";
    QTest::newRow("all zeros") << "0 0\n0.0 -0\n0 0\n"
                               << "every value is zero";
    QTest::newRow("value too large") << "1 2\n3 -1e200\n"
                                     << "frame 2, column 2: value -1e+200 is beyond the limit of ±1e+100";
    QTest::newRow("values too small") << "1e-200 2e-200\n3e-200 0\n"
                                      << "the largest value is 3e-200, below the limit of 1e-100";
    // Issue 13: 10^7 columns loaded (904 MiB).
    QTest::newRow("too many columns") << QString(QStringLiteral("1 ").repeated(10001) + QStringLiteral("\n"))
                                      << "line 1: more than 10000 columns (the limit of channels per take)";
    QTest::newRow("header only") << "a b c\n"
                                 << "no numeric frames";
    QTest::newRow("missing csv value") << "1,2,3\n4,,6\n"
                                       << "line 2, column 2: missing value";
}

void tst_CoreDelimitedReader::badInput()
{
    QFETCH(QString, text);
    QFETCH(QString, expected);
    try {
        DelimitedTextReader::parse(text.toStdString(), "bad.tsd", {});
        QFAIL("no error");
    } catch (const InputError &error) {
        const QString message = QString::fromUtf8(error.what());
        QVERIFY2(message.startsWith("bad.tsd"), qPrintable(message));
        QVERIFY2(message.contains(expected), qPrintable(message));
    }
}

void tst_CoreDelimitedReader::constantChannelIsValid()
{
    const Take take = DelimitedTextReader::parse("0.1\t1.0\t0\n0.2\t1.0\t0\n0.4\t1.0\t0\n", "idle.tsd", {});
    QCOMPARE(take.frameCount(), Eigen::Index(3));
    QCOMPARE(take.attributeCount(), Eigen::Index(3));
    QCOMPARE(take.frames(2, 0), 0.4);
    QCOMPARE(take.frameRate, 100.0);
}

void tst_CoreDelimitedReader::headerAndLabelColumn()
{
    const char *text = "#Activity\twalking\n#ActivityID\t1\nacc_x\tacc_y\tact\n1\t2\t1\n3\t4\t1\n";
    const Take take = DelimitedTextReader::parse(text, "HuGaDB_v1_walking_01_00.txt", {});
    QCOMPARE(take.attributeCount(), Eigen::Index(2)); // "act" is a label, not a channel
    QCOMPARE(take.channelNames, (std::vector<std::string>{"acc_x", "acc_y"}));
    QCOMPARE(take.frames(1, 1), 4.0);
}

void tst_CoreDelimitedReader::csvWithHeaderAndColumnChoice()
{
    ReadOptions options;
    options.columns = {2, 0};
    const Take take = DelimitedTextReader::parse("a,b,c\r\n1,2,3\r\n4,5,6\r\n", "x.csv", options);
    QCOMPARE(take.channelNames, (std::vector<std::string>{"c", "a"}));
    QCOMPARE(take.frames(1, 0), 6.0);
    options.columns = {5};
    QVERIFY_THROWS_EXCEPTION(InputError, DelimitedTextReader::parse("1,2\n3,4\n", "x.csv", options));
}

void tst_CoreDelimitedReader::labelFromFileName_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("label");
    QTest::newRow("auslan") << "tctodd1/hello-2.tsd"
                            << "hello";
    QTest::newRow("auslan multi-digit") << "tctodd1/his_hers-12.tsd"
                                        << "his_hers";
    QTest::newRow("underscore take") << "walk_012.bvh"
                                     << "walk";
    QTest::newRow("no number") << "jump.csv"
                               << "jump";
    QTest::newRow("only digits") << "123.tsd"
                                 << "123";
    QTest::newRow("trailing separators") << "tctodd1/change_mind_-1.tsd"
                                         << "change_mind";
    QTest::newRow("separator in the label") << "tctodd1/computer_PC_-3.tsd"
                                            << "computer_PC";
}

void tst_CoreDelimitedReader::labelFromFileName()
{
    QFETCH(QString, file);
    QFETCH(QString, label);
    QCOMPARE(QString::fromStdString(motiondex::labelFromFileName(file.toStdString())), label);
}

void tst_CoreDelimitedReader::folderLoadSkipsBadFilesAndGoesOn()
{
    QTemporaryDir dir;
    auto write = [&](const char *name, const char *text) { std::ofstream(dir.filePath(name).toStdString()) << text; };
    write("good-1.tsd", "1 2\n3 4\n");
    write("good-2.tsd", "1 2\n3 5\n");
    write("ragged-1.tsd", "1 2\n3\n");
    write("empty-1.tsd", "");
    write("notes.md", "not a take");
    const LoadedLibrary library = loadTakes(dir.path().toStdString());
    QCOMPARE(library.takes.size(), std::size_t(2));
    QCOMPARE(library.takes[0].label, std::string("good"));
    QCOMPARE(library.failures.size(), std::size_t(2));
    QVERIFY(QString::fromStdString(library.failures[0].reason).contains("empty-1.tsd: the file is empty"));
    QVERIFY(QString::fromStdString(library.failures[1].reason).contains("ragged-1.tsd: line 2"));
}

void tst_CoreDelimitedReader::readsEveryAuslanSession()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq");
    const LoadedLibrary library = loadTakes(sharedDataPath("auslan-hq").toStdString());
    QCOMPARE(library.failures.size(), std::size_t(0));
    QCOMPARE(library.takes.size(), std::size_t(1710));
    for (const Take &take : library.takes) {
        QCOMPARE(take.attributeCount(), Eigen::Index(22));
        QVERIFY(take.frameCount() >= 45 && take.frameCount() <= 136);
    }
}

void tst_CoreDelimitedReader::readsHugadb()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("hugadb/HuGaDB_v1_walking_01_00.txt");
    const Take take = loadTake(sharedDataPath("hugadb/HuGaDB_v1_walking_01_00.txt").toStdString());
    QCOMPARE(take.attributeCount(), Eigen::Index(38)); // 36 IMU + 2 EMG; the activity column dropped
    QCOMPARE(take.channelNames.front(), std::string("acc_rf_x"));
}

QTEST_APPLESS_MAIN(tst_CoreDelimitedReader)

// Issue 13: folders, FIFOs, devices and dangling links all said "no such
// file", and a 2 GiB file was read whole before anything looked at it.
void tst_CoreDelimitedReader::whatIsNotATakeFileIsNamed()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const auto refusal = [](const QString &path) {
        try {
            ReaderRegistry::instance().read(path.toStdString(), {});
            return QStringLiteral("(read)");
        } catch (const InputError &error) {
            return QString::fromUtf8(error.what());
        }
    };
    const QString folder = dir.filePath(QStringLiteral("takes.csv"));
    QVERIFY(QDir().mkdir(folder));
    QVERIFY2(refusal(folder).contains(QStringLiteral("takes.csv: a folder, not a take file")),
             qPrintable(refusal(folder)));
    const QString fifo = dir.filePath(QStringLiteral("pipe.csv"));
    QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    QVERIFY2(refusal(fifo).contains(QStringLiteral("not a regular file but a FIFO")), qPrintable(refusal(fifo)));
    QVERIFY2(refusal(QStringLiteral("/dev/null")).contains(QStringLiteral("character device")),
             qPrintable(refusal(QStringLiteral("/dev/null"))));
    const QString dangling = dir.filePath(QStringLiteral("gone.csv"));
    QVERIFY(QFile::link(dir.filePath(QStringLiteral("missing.csv")), dangling));
    QVERIFY2(refusal(dangling).contains(QStringLiteral("a symbolic link to a missing file")),
             qPrintable(refusal(dangling)));
    QVERIFY2(refusal(dir.filePath(QStringLiteral("none.csv"))).endsWith(QStringLiteral("no such file")),
             qPrintable(refusal(dir.filePath(QStringLiteral("none.csv")))));
    // Sparse: 600 MiB of size, no blocks written.
    const QString huge = dir.filePath(QStringLiteral("huge.csv"));
    {
        QFile f(huge);
        QVERIFY(f.open(QIODevice::WriteOnly));
        QVERIFY(f.resize(qint64(600) << 20));
    }
    QVERIFY2(refusal(huge).contains(QStringLiteral("the file is 629145600 bytes, more than the limit of 536870912")),
             qPrintable(refusal(huge)));
}

#include "tst_core_delimited_reader.moc"
