// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "delimited_text_reader.h"
#include "input_error.h"
#include "reader_registry.h"
#include "shared_data.h"
#include "take_loader.h"

#include <QDir>
#include <QElapsedTimer>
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
    void textThatCannotBeATakeIsRefusedFromItsStart();
    void spreadsheetCsvWithDecimalCommaAndTimeColumn_data();
    void spreadsheetCsvWithDecimalCommaAndTimeColumn();
    void timeColumnMustIncrease();
    void realWalkSavedByAEuropeanSpreadsheet();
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

// What the registry says when it reads `path`: its InputError, or "(read)".
static QString registryRefusal(const QString &path)
{
    try {
        ReaderRegistry::instance().read(path.toStdString(), {});
        return QStringLiteral("(read)");
    } catch (const InputError &error) {
        return QString::fromUtf8(error.what());
    }
}

// Issue 13: folders, FIFOs, devices and dangling links all said "no such
// file", and a 2 GiB file was read whole before anything looked at it.
void tst_CoreDelimitedReader::whatIsNotATakeFileIsNamed()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString folder = dir.filePath(QStringLiteral("takes.csv"));
    QVERIFY(QDir().mkdir(folder));
    QVERIFY2(registryRefusal(folder).contains(QStringLiteral("takes.csv: a folder, not a take file")),
             qPrintable(registryRefusal(folder)));
    const QString fifo = dir.filePath(QStringLiteral("pipe.csv"));
    QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    QVERIFY2(registryRefusal(fifo).contains(QStringLiteral("not a regular file but a FIFO")),
             qPrintable(registryRefusal(fifo)));
    QVERIFY2(registryRefusal(QStringLiteral("/dev/null")).contains(QStringLiteral("character device")),
             qPrintable(registryRefusal(QStringLiteral("/dev/null"))));
    const QString dangling = dir.filePath(QStringLiteral("gone.csv"));
    QVERIFY(QFile::link(dir.filePath(QStringLiteral("missing.csv")), dangling));
    QVERIFY2(registryRefusal(dangling).contains(QStringLiteral("a symbolic link to a missing file")),
             qPrintable(registryRefusal(dangling)));
    QVERIFY2(registryRefusal(dir.filePath(QStringLiteral("none.csv"))).endsWith(QStringLiteral("no such file")),
             qPrintable(registryRefusal(dir.filePath(QStringLiteral("none.csv")))));
    // Sparse: 600 MiB of size, no blocks written.
    const QString huge = dir.filePath(QStringLiteral("huge.csv"));
    {
        QFile f(huge);
        QVERIFY(f.open(QIODevice::WriteOnly));
        QVERIFY(f.resize(qint64(600) << 20));
    }
    QVERIFY2(
        registryRefusal(huge).contains(QStringLiteral("the file is 629145600 bytes, more than the limit of 536870912")),
        qPrintable(registryRefusal(huge)));
}

// Issue 13: a sparse .tsd (zeros) of 500 MiB, under the file limit, took 7.6 s
// and 1 GiB (its one "line" of zeros was copied as a column name). A text
// take holds no NUL byte and no line of more than 16 MiB: both are found by a
// streaming pass before the file is read whole.
void tst_CoreDelimitedReader::textThatCannotBeATakeIsRefusedFromItsStart()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const auto write = [&](const QString &name, const QByteArray &bytes, qint64 size) {
        QFile f(dir.filePath(name));
        return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size()
               && f.resize(std::max(size, qint64(bytes.size())));
    };
    QVERIFY(write(QStringLiteral("sparse.tsd"), QByteArray(), qint64(500) << 20));
    QElapsedTimer timer;
    timer.start();
    const QString sparse = registryRefusal(dir.filePath(QStringLiteral("sparse.tsd")));
    QVERIFY2(sparse.contains(QStringLiteral("sparse.tsd: byte 0: a NUL byte")), qPrintable(sparse));
    QVERIFY2(timer.elapsed() < 5000, qPrintable(QString::number(timer.elapsed()))); // a hang guard, not a benchmark
    QVERIFY(write(QStringLiteral("late-nul.csv"), QByteArray("1,2\n3,4\n5,") + QByteArray(1, '\0') + "6\n", 0));
    QVERIFY2(
        registryRefusal(dir.filePath(QStringLiteral("late-nul.csv"))).contains(QStringLiteral("byte 10: a NUL byte")),
        qPrintable(registryRefusal(dir.filePath(QStringLiteral("late-nul.csv")))));
    // A UTF-16 CSV (as some spreadsheets save it) is told apart from a binary file by the hint.
    QVERIFY2(registryRefusal(dir.filePath(QStringLiteral("late-nul.csv"))).contains(QStringLiteral("UTF-16")),
             qPrintable(registryRefusal(dir.filePath(QStringLiteral("late-nul.csv")))));
    // One line of 17 MiB after two good lines; one of exactly 16 MiB passes the scan.
    QVERIFY(write(QStringLiteral("long-line.csv"), QByteArray("1,2\n3,4\n") + QByteArray(17 << 20, 'x') + "\n", 0));
    const QString longLine = registryRefusal(dir.filePath(QStringLiteral("long-line.csv")));
    QVERIFY2(longLine.contains(QStringLiteral("long-line.csv: line 3: longer than the limit of 16 MiB")),
             qPrintable(longLine));
    QVERIFY(write(QStringLiteral("sixteen.csv"), QByteArray("1,2\n") + QByteArray(16 << 20, ' ') + "\n3,4\n", 0));
    QCOMPARE(registryRefusal(dir.filePath(QStringLiteral("sixteen.csv"))), QStringLiteral("(read)"));
    // More values than a take may hold: refused at the first row past 2^25
    // values (3,356 rows of 10,000), before it is stored.
    {
        const QByteArray row = QByteArray("1 ").repeated(10000) + "\n";
        const QByteArray text = row.repeated(3357);
        try {
            DelimitedTextReader::parse(std::string_view(text.constData(), std::size_t(text.size())), "many.tsd", {});
            QFAIL("a take of more than 2^25 values was read");
        } catch (const InputError &error) {
            QVERIFY2(QString::fromUtf8(error.what())
                         .contains(QStringLiteral("many.tsd: line 3356: more than 3355 frames of 10000 values")),
                     error.what());
        }
    }
    // A header name past the name limit.
    QVERIFY(write(QStringLiteral("long-name.csv"), "a," + QByteArray(2000, 'b') + "\n1,2\n3,4\n", 0));
    const QString longName = registryRefusal(dir.filePath(QStringLiteral("long-name.csv")));
    QVERIFY2(longName.contains(QStringLiteral("line 1: a column name of 2000 bytes: longer than the limit of 1024")),
             qPrintable(longName));
}

// Issue 11: a CSV from a European spreadsheet (';' between fields, a decimal
// comma) failed, and a time column was read as a motion channel.
void tst_CoreDelimitedReader::spreadsheetCsvWithDecimalCommaAndTimeColumn_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<double>("rate");
    QTest::addColumn<QString>("names");
    QTest::addColumn<double>("lastValue");
    QTest::newRow("semicolons, decimal commas")
        << "Zeit;Beugung Daumen;Beugung Zeigefinger\n0,00;1,5;2,25\n0,01;1,75;2,5\n0,02;2,0;-2,75\n"
        << 100.0 << "Beugung Daumen|Beugung Zeigefinger" << -2.75;
    QTest::newRow("semicolons, decimal points") << "time;x;y\n0.0;1.5;2\n0.5;1.75;3\n1.0;2;3.5\n"
                                                << 2.0 << "x|y" << 3.5;
    QTest::newRow("commas, time in ms") << "timestamp_ms,x\n0,1\n10,2\n20,4\n" << 100.0 << "x" << 4.0;
    QTest::newRow("commas, Time (s)") << "a,Time (s),b\n1,0.0,2\n3,0.25,4\n5,0.5,6\n" << 4.0 << "a|b" << 6.0;
    QTest::newRow("no time column keeps the default rate") << "x;y\n1,5;2\n2,5;3\n" << 100.0 << "x|y" << 3.0;
}

void tst_CoreDelimitedReader::spreadsheetCsvWithDecimalCommaAndTimeColumn()
{
    QFETCH(QString, text);
    QFETCH(double, rate);
    QFETCH(QString, names);
    QFETCH(double, lastValue);
    const QByteArray bytes = text.toUtf8();
    const Take take = DelimitedTextReader::parse(std::string_view(bytes.constData(), std::size_t(bytes.size())),
                                                 "sheet.csv", {});
    QCOMPARE(take.frameRate, rate);
    QStringList channels;
    for (const std::string &name : take.channelNames)
        channels << QString::fromStdString(name);
    QCOMPARE(channels.join(QLatin1Char('|')), names);
    QCOMPARE(take.frames.cols(), Eigen::Index(channels.size()));
    QCOMPARE(take.frames(take.frames.rows() - 1, take.frames.cols() - 1), lastValue);
}

void tst_CoreDelimitedReader::timeColumnMustIncrease()
{
    const auto refusal = [](const char *text) {
        try {
            DelimitedTextReader::parse(text, "sheet.csv", {});
            return QStringLiteral("(read)");
        } catch (const InputError &error) {
            return QString::fromUtf8(error.what());
        }
    };
    QVERIFY2(refusal("time,x\n0,1\n0.1,2\n0.1,3\n")
                 .contains(QStringLiteral("frame 3: the time column 'time' does not increase")),
             qPrintable(refusal("time,x\n0,1\n0.1,2\n0.1,3\n")));
    QVERIFY2(refusal("time\n0\n1\n").contains(QStringLiteral("no motion channel")),
             qPrintable(refusal("time\n0\n1\n")));
    QVERIFY2(refusal("time,x\n0,1\n1000,2\n").contains(QStringLiteral("column 'time'")),
             qPrintable(refusal("time,x\n0,1\n1000,2\n")));
}

// A real recording (HuGaDB, 38 channels at 60 Hz) as a spreadsheet set to a
// European locale saves it: ';' between fields, decimal commas, the frame
// clock as its first column. It must read back as the same take.
void tst_CoreDelimitedReader::realWalkSavedByAEuropeanSpreadsheet()
{
    MOTIONDEX_REQUIRE_SHARED_DATA("hugadb/HuGaDB_v1_walking_01_00.txt");
    const Take original = loadTake(sharedDataPath("hugadb/HuGaDB_v1_walking_01_00.txt").toStdString());
    const double rate = 60.0;
    QByteArray text = "Zeit (s)";
    for (const std::string &name : original.channelNames)
        text += ";" + QByteArray::fromStdString(name);
    text += "\n";
    for (Eigen::Index r = 0; r < original.frames.rows(); ++r) {
        text += QByteArray::number(double(r) / rate, 'g', 17).replace('.', ',');
        for (Eigen::Index c = 0; c < original.frames.cols(); ++c)
            text += ";" + QByteArray::number(original.frames(r, c), 'g', 17).replace('.', ',');
        text += "\n";
    }
    const Take sheet = DelimitedTextReader::parse(std::string_view(text.constData(), std::size_t(text.size())),
                                                  "walk.csv", {});
    QCOMPARE(sheet.channelNames, original.channelNames); // the clock is not a channel
    QVERIFY2(std::abs(sheet.frameRate - rate) < 1e-9, qPrintable(QString::number(sheet.frameRate, 'g', 17)));
    QCOMPARE(sheet.frames.rows(), original.frames.rows());
    QVERIFY(sheet.frames == original.frames); // 17 digits: every value exactly
}

#include "tst_core_delimited_reader.moc"
