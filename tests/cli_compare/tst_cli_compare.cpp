// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// The therapist's comparison without a window, on real gait recordings
// (HuGaDB): a library of five participants' walks, and new walks, none of
// them in the library, compared with participant 04's references by
// `motiondex-cli compare`: one of participant 04 and four of others.
#include "channel_difference.h"
#include "cli_process.h"
#include "csv_file.h"
#include "pdf_text.h"
#include "shared_data.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMap>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

namespace {

const QString kReference = QStringLiteral("HuGaDB_v1_walking_04");

QString walk(const QString &participantAndTake)
{
    return sharedDataPath(QStringLiteral("hugadb/HuGaDB_v1_walking_%1.txt").arg(participantAndTake));
}

double median(std::vector<double> values)
{
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0 : values[values.size() / 2];
}

QJsonObject readJson(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object() : QJsonObject();
}

} // namespace

class TestCliCompare : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void profileMeasuresLevelAndRangeInReferenceSpreads();
    void sameParticipantsNewWalkIsLikeTheReferences();
    void otherParticipantsWalksAreNot();
    void walksAreComparedStrideByStride();
    void reportIsPrinted();
    void keptComparisonsMakeTheTrend();
    void refusals();

private:
    // motiondex-cli compare on one walk: exit status, the CSV's rows and the JSON.
    struct Comparison
    {
        Run run;
        std::vector<std::map<QString, QString>> channels;
        QJsonObject json;
    };
    Comparison compare(const QString &take, const QStringList &extra = {});

    QTemporaryDir m_dir;
    QString m_library;
};

void TestCliCompare::initTestCase()
{
    QVERIFY2(QFileInfo::exists(QStringLiteral(MOTIONDEX_CLI)), MOTIONDEX_CLI);
    QVERIFY(m_dir.isValid());
    if (!QFileInfo::exists(walk(QStringLiteral("04_04"))))
        return; // each test that needs it skips (or fails under CI) on its own
    m_library = m_dir.filePath(QStringLiteral("gait.motiondex"));
    QCOMPARE(command({QStringLiteral("library"), QStringLiteral("create"), m_library}).code, 0);
    QStringList import{QStringLiteral("library"), QStringLiteral("import"), m_library};
    for (const char *take : {"01_00", "01_01", "01_02", "04_00", "04_01", "04_02", "04_03", "06_00", "06_01", "06_02",
                             "09_00", "09_01", "09_02", "12_00", "12_01", "12_02"})
        import << walk(QString::fromLatin1(take));
    const Run imported = command(import);
    QVERIFY2(imported.code == 0 && imported.out.contains(QLatin1String("16 take(s) imported")),
             qPrintable(imported.text()));
}

TestCliCompare::Comparison TestCliCompare::compare(const QString &take, const QStringList &extra)
{
    Comparison c;
    QStringList options = extra; // the output files' names say which options made them (not where a report went)
    options.removeIf([](const QString &a) { return a.contains(QLatin1Char('/')); });
    const QString name = QFileInfo(take).baseName() + options.join(QString()).remove(QLatin1Char('-'));
    const QString csv = m_dir.filePath(name + QStringLiteral(".csv"));
    const QString json = m_dir.filePath(name + QStringLiteral(".json"));
    c.run = command(QStringList{QStringLiteral("compare"), m_library, take, QStringLiteral("--reference-label"),
                                kReference, QStringLiteral("--csv"), csv, QStringLiteral("--json"), json}
                    + extra);
    c.channels = csvRecords(csv);
    c.json = readJson(json);
    return c;
}

// The profile's numbers on recordings whose difference is known.
void TestCliCompare::profileMeasuresLevelAndRangeInReferenceSpreads()
{
    std::vector<Eigen::MatrixXd> references;
    for (int i = 0; i < 4; ++i) {
        Eigen::MatrixXd r(200, 3);
        for (int t = 0; t < 200; ++t)
            r.row(t) << std::sin(0.1 * t + i) * (1.0 + 0.01 * i), 5.0 + 0.01 * i + std::cos(0.07 * t), 0.02 * i;
        references.push_back(r);
    }
    Eigen::MatrixXd take = references[1];
    take.col(1).array() += 2.0; // channel 1 two units higher: a difference of 2
    const auto profile = motiondex::channelProfile(take, references);
    QCOMPARE(profile.size(), std::size_t(3));
    for (std::size_t c = 0; c < 3; ++c)
        QCOMPARE(profile[c].channel, Eigen::Index(c)); // in channel order, like a profile
    QVERIFY(std::abs(profile[1].difference - 2.0) < 0.02);
    QVERIFY(profile[1].deviations > 50.0);
    QVERIFY2(profile[0].deviations < 2.0, qPrintable(QString::number(profile[0].deviations)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, motiondex::channelProfile(take, {}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, motiondex::channelProfile(take, {Eigen::MatrixXd::Zero(10, 2)}));
}

void TestCliCompare::sameParticipantsNewWalkIsLikeTheReferences()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("hugadb/HuGaDB_v1_walking_04_04.txt"));
    QVERIFY(!m_library.isEmpty());
    const Comparison whole = compare(walk(QStringLiteral("04_04")));
    QVERIFY2(whole.run.code == 0, qPrintable(whole.run.text()));
    QCOMPARE(whole.channels.size(), std::size_t(38)); // one row per sensor channel, by its HuGaDB name
    QCOMPARE(whole.channels.front().at("channel"), QStringLiteral("acc_rf_x"));
    std::vector<double> deviations;
    for (const auto &row : whole.channels) {
        bool ok = false;
        deviations.push_back(row.at("deviations").toDouble(&ok));
        QVERIFY(ok && std::isfinite(deviations.back()));
        QVERIFY(row.at("spread").toDouble() > 0.0);
    }
    // Within the references' usual spread (measured: median 0.29).
    QVERIFY2(median(deviations) < 1.0, qPrintable(QString::number(median(deviations))));
    const QJsonArray verdicts = whole.json.value("windows").toArray();
    QCOMPARE(verdicts.size(), 1);
    QCOMPARE(verdicts.at(0).toObject().value("frames").toString(), QStringLiteral("1–6188"));
    QCOMPARE(whole.json.value("references").toInt(), 4);
    // The whole walk scores above every other participant's whole walk. (Its
    // verdict is not asserted: a library of 16 walks calibrates on 16 samples,
    // and measured it said "no match" at 1.45 against a threshold of 1.71,
    // where a library of 23 walks said "match".)
    const double own = verdicts.at(0).toObject().value("score").toDouble();
    for (const char *other : {"06_06", "12_06", "01_03", "07_00"}) {
        const Comparison c = compare(walk(QString::fromLatin1(other)));
        QVERIFY2(c.run.code == 0, qPrintable(c.run.text()));
        const double score = c.json.value("windows").toArray().at(0).toObject().value("score").toDouble();
        QVERIFY2(own > score, qPrintable(QStringLiteral("04_04 %1, %2 %3").arg(own).arg(other).arg(score)));
    }

    // In windows of 128 frames every 64: one verdict per window, numbered by frames.
    const Comparison windows = compare(
        walk(QStringLiteral("04_04")),
        {QStringLiteral("--window"), QStringLiteral("128"), QStringLiteral("--hop"), QStringLiteral("64")});
    QVERIFY2(windows.run.code == 0, qPrintable(windows.run.text()));
    const QJsonArray perWindow = windows.json.value("windows").toArray();
    QCOMPARE(perWindow.size(), (6188 - 128) / 64 + 1);
    QCOMPARE(perWindow.at(1).toObject().value("frames").toString(), QStringLiteral("65–192"));
    QVERIFY2(windows.run.out.contains(QStringLiteral("%1 window(s):").arg(perWindow.size())),
             qPrintable(windows.run.out));
    // The windows are judged by thresholds calibrated on windows of the library's
    // takes: 16 of each of the 12 other participants' walks, each scored with its
    // walk and with its participant left out; 16 of each reference, each with its
    // reference left out. By the whole-walk thresholds not one of the 95 windows
    // matched; measured now 52 (a third is asserted).
    const QJsonObject calibration = windows.json.value("window_calibration").toObject();
    QCOMPARE(calibration.value("window").toInt(), 128);
    QCOMPARE(calibration.value("other_takes").toInt(), 12);
    QCOMPARE(calibration.value("wrong_windows").toInt(), 12 * 16 * 2);
    QCOMPARE(calibration.value("reference_windows").toInt(), 4 * 16);
    int matched = 0;
    for (const QJsonValue &w : perWindow) {
        const QJsonObject o = w.toObject();
        QCOMPARE(o.value("match_threshold").toDouble(), calibration.value("match_threshold").toDouble());
        matched += o.value("verdict").toString() == QLatin1String("match") ? 1 : 0;
    }
    QVERIFY2(matched >= perWindow.size() / 3, qPrintable(QString::number(matched)));
    QVERIFY2(windows.run.out.contains(QLatin1String("calibrated on 384 windows of 128 frames from 12 other take(s)")),
             qPrintable(windows.run.out));
    // A whole recording is judged as a whole take: no window calibration.
    QVERIFY(!whole.json.contains("window_calibration"));
}

void TestCliCompare::otherParticipantsWalksAreNot()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("hugadb/HuGaDB_v1_walking_04_04.txt"));
    QVERIFY(!m_library.isEmpty());
    int windows = 0, accepted = 0;
    for (const char *other : {"06_06", "12_06", "01_03", "07_00"}) {
        const Comparison c = compare(
            walk(QString::fromLatin1(other)),
            {QStringLiteral("--window"), QStringLiteral("128"), QStringLiteral("--hop"), QStringLiteral("64")});
        QVERIFY2(c.run.code == 0, qPrintable(c.run.text()));
        std::vector<double> deviations;
        for (const auto &row : c.channels)
            deviations.push_back(row.at("deviations").toDouble());
        // Measured: medians 4.0 to 12.4, against 0.29 for participant 04's own walk.
        QVERIFY2(median(deviations) > 2.0, qPrintable(QStringLiteral("%1: %2").arg(other).arg(median(deviations))));
        for (const QJsonValue &w : c.json.value("windows").toArray()) {
            ++windows;
            accepted += w.toObject().value("verdict").toString() == QLatin1String("match") ? 1 : 0;
        }
    }
    // Another person's walk taken for the patient's: the error the calibration bounds (5%).
    QVERIFY(windows > 400);
    QVERIFY2(accepted <= 0.03 * windows,
             qPrintable(QStringLiteral("%1 of %2 windows accepted").arg(accepted).arg(windows)));
}

// --cycles: the walk is cut into its strides (core/gait_cycles.h), each judged
// against thresholds calibrated on the library's strides.
void TestCliCompare::walksAreComparedStrideByStride()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("hugadb/HuGaDB_v1_walking_04_04.txt"));
    QVERIFY(!m_library.isEmpty());
    const QStringList cycles{QStringLiteral("--cycles")};
    const QString pdf = m_dir.filePath(QStringLiteral("strides.pdf"));
    const Comparison own = compare(walk(QStringLiteral("04_04")), cycles + QStringList{QStringLiteral("--pdf"), pdf});
    QVERIFY2(own.run.code == 0, qPrintable(own.run.text()));
    QCOMPARE(own.json.value("cut").toString(), QStringLiteral("gait-cycles"));
    const int stride = own.json.value("stride_frames").toInt();
    QVERIFY2(stride >= 40 && stride <= 75, qPrintable(QString::number(stride))); // about 1 s at HuGaDB's 56 Hz
    QVERIFY(own.json.value("stride_channel").toString().startsWith(QLatin1String("gyro_")));
    const QJsonArray strides = own.json.value("windows").toArray();
    // 6,188 frames: about 119 strides; measured 115, the walk's ends standing.
    QVERIFY2(strides.size() >= 100 && strides.size() <= 130, qPrintable(QString::number(strides.size())));
    QVERIFY2(own.run.out.contains(QStringLiteral("%1 gait cycle(s):").arg(strides.size())), qPrintable(own.run.out));
    int lastFrame = 0, matched = 0;
    for (const QJsonValue &w : strides) {
        const QStringList frames = w.toObject().value("frames").toString().split(QChar(0x2013));
        QCOMPARE(frames.size(), 2);
        const int first = frames[0].toInt(), last = frames[1].toInt();
        QVERIFY(first > lastFrame && last - first + 1 >= stride * 6 / 10 && last - first + 1 <= stride * 3 / 2);
        lastFrame = last;
        matched += w.toObject().value("verdict").toString() == QLatin1String("match") ? 1 : 0;
    }
    // The thresholds: 16 strides of each of the 12 other participants' walks, each
    // with its walk and with its participant left out; the references' own strides
    // (04_03 has 13) with their reference left out.
    const QJsonObject calibration = own.json.value("window_calibration").toObject();
    QVERIFY(calibration.value("gait_cycles").toBool());
    QCOMPARE(calibration.value("other_takes").toInt(), 12);
    QCOMPARE(calibration.value("wrong_windows").toInt(), 12 * 16 * 2);
    QCOMPARE(calibration.value("reference_windows").toInt(), 3 * 16 + 13);
    // Measured 76 of 115 strides (windows of 128 frames: 52 of 95); half is asserted.
    QVERIFY2(matched >= strides.size() / 2, qPrintable(QString::number(matched)));
    // The printed report counts strides.
    const PdfText printed = readPdf(pdf);
    QVERIFY2(printed.error.isEmpty(), qPrintable(printed.error));
    QVERIFY2(hasRow(printed.text, {QStringLiteral("Strides"), QStringLiteral("%1:").arg(strides.size()),
                                   QString::number(matched), QStringLiteral("match,")}),
             qPrintable(printed.text.left(2000)));

    int others = 0, accepted = 0;
    for (const char *other : {"06_06", "12_06", "01_03", "07_00"}) {
        const Comparison c = compare(walk(QString::fromLatin1(other)), cycles);
        QVERIFY2(c.run.code == 0, qPrintable(c.run.text()));
        for (const QJsonValue &w : c.json.value("windows").toArray()) {
            ++others;
            accepted += w.toObject().value("verdict").toString() == QLatin1String("match") ? 1 : 0;
        }
    }
    QVERIFY(others > 400);
    QVERIFY2(accepted <= 0.03 * others,
             qPrintable(QStringLiteral("%1 of %2 strides accepted").arg(accepted).arg(others)));

    // A recording too short for a stride, and both cuts at once, are refused.
    const Comparison tooShort = compare(walk(QStringLiteral("04_05")), cycles);
    QCOMPARE(tooShort.run.code, 1);
    QVERIFY2(tooShort.run.err.contains(QLatin1String("HuGaDB_v1_walking_04_05.txt: no gait cycles:")),
             qPrintable(tooShort.run.text()));
    const Comparison both = compare(walk(QStringLiteral("04_04")),
                                    {QStringLiteral("--cycles"), QStringLiteral("--window"), QStringLiteral("128")});
    QCOMPARE(both.run.code, 2);
    QVERIFY(both.run.err.contains(QLatin1String("--cycles")));
}

// --pdf: the therapist's printed report, read back with poppler, says what the CSV and the JSON say.
void TestCliCompare::reportIsPrinted()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("hugadb/HuGaDB_v1_walking_04_04.txt"));
    QVERIFY(!m_library.isEmpty());
    const QString pdf = m_dir.filePath(QStringLiteral("report.pdf"));
    const Comparison c = compare(walk(QStringLiteral("04_04")),
                                 {QStringLiteral("--window"), QStringLiteral("128"), QStringLiteral("--hop"),
                                  QStringLiteral("64"), QStringLiteral("--pdf"), pdf});
    QVERIFY2(c.run.code == 0, qPrintable(c.run.text()));
    const PdfText printed = readPdf(pdf);
    QVERIFY2(printed.error.isEmpty(), qPrintable(printed.error));
    QCOMPARE(printed.title, QStringLiteral("Comparison with the references"));
    QVERIFY(printed.pages >= 1);
    const QString &text = printed.text;
    QVERIFY2(hasRow(text, {QStringLiteral("References"), QStringLiteral("4"), QStringLiteral("take(s)"),
                           QStringLiteral("labelled"), QStringLiteral("\"%1\"").arg(kReference)}),
             qPrintable(text.left(2000)));
    QMap<QString, int> kinds;
    const QJsonArray windows = c.json.value("windows").toArray();
    for (const QJsonValue &w : windows)
        ++kinds[w.toObject().value("verdict").toString()];
    QVERIFY2(hasRow(text, {QStringLiteral("Windows"), QStringLiteral("%1:").arg(windows.size()),
                           QString::number(kinds.value("match")), QStringLiteral("match,"),
                           QString::number(kinds.value("uncertain")), QStringLiteral("uncertain,"),
                           QString::number(kinds.value("no-match")), QStringLiteral("no-match")}),
             qPrintable(text.left(2000)));
    // Every channel's row of the table, with its deviations as the CSV has them.
    QCOMPARE(c.channels.size(), std::size_t(38));
    for (const auto &row : c.channels)
        QVERIFY2(hasRow(text, {row.at("channel"), QStringLiteral("*"), QStringLiteral("*"),
                               QString::number(row.at("deviations").toDouble(), 'f', 2)}),
                 qPrintable(row.at("channel")));
}

// --keep adds a comparison to the library's history; every comparison with the
// same references lists the kept ones, oldest first, and the report charts them.
void TestCliCompare::keptComparisonsMakeTheTrend()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("hugadb/HuGaDB_v1_walking_04_04.txt"));
    QVERIFY(!m_library.isEmpty());
    const QStringList windows{QStringLiteral("--window"), QStringLiteral("128"), QStringLiteral("--hop"),
                              QStringLiteral("64")};
    const Comparison first = compare(walk(QStringLiteral("04_04")), windows + QStringList{QStringLiteral("--keep")});
    QVERIFY2(first.run.code == 0, qPrintable(first.run.text()));
    const int before = first.json.value("earlier_comparisons").toArray().size();
    QVERIFY2(first.run.out.contains(before == 0 ? QStringLiteral("the first comparison with these references")
                                                : QStringLiteral("after %1 earlier comparison(s)").arg(before)),
             qPrintable(first.run.out));
    const Comparison other = compare(walk(QStringLiteral("06_06")), windows + QStringList{QStringLiteral("--keep")});
    QVERIFY2(other.run.code == 0, qPrintable(other.run.text()));
    // The same file compared again replaces its record: one point per recording.
    const Comparison again = compare(walk(QStringLiteral("04_04")), windows + QStringList{QStringLiteral("--keep")});
    QVERIFY2(again.run.code == 0
                 && again.run.out.contains(QLatin1String("in place of the earlier comparison of this file")),
             qPrintable(again.run.text()));
    QCOMPARE(again.json.value("earlier_comparisons").toArray().size(), before + 1);

    // Without --keep nothing is added, but the kept ones are listed, in the order they were made.
    const QString pdf = m_dir.filePath(QStringLiteral("trend.pdf"));
    const Comparison later = compare(walk(QStringLiteral("12_06")),
                                     windows + QStringList{QStringLiteral("--pdf"), pdf});
    QVERIFY2(later.run.code == 0, qPrintable(later.run.text()));
    QVERIFY(!later.run.out.contains(QLatin1String("Kept in the library's history")));
    const QJsonArray earlier = later.json.value("earlier_comparisons").toArray();
    QCOMPARE(earlier.size(), before + 2);
    QCOMPARE(QFileInfo(earlier.at(before).toObject().value("take").toString()).fileName(),
             QStringLiteral("HuGaDB_v1_walking_06_06.txt"));
    const QJsonObject kept = earlier.at(before + 1).toObject();
    QCOMPARE(kept.value("take").toString(), QFileInfo(walk(QStringLiteral("04_04"))).absoluteFilePath());
    QCOMPARE(kept.value("windows").toInt(), first.json.value("windows").toArray().size());
    int matched = 0;
    for (const QJsonValue &w : first.json.value("windows").toArray())
        matched += w.toObject().value("verdict").toString() == QLatin1String("match") ? 1 : 0;
    QCOMPARE(kept.value("matched").toInt(), matched);
    std::vector<double> deviations;
    for (const auto &row : first.channels)
        deviations.push_back(row.at("deviations").toDouble());
    std::sort(deviations.begin(), deviations.end());
    const double median = 0.5 * (deviations[18] + deviations[19]); // 38 channels; the CSV has 6 digits
    QVERIFY2(std::abs(kept.value("median_deviations").toDouble() - median) < 1e-5 * median,
             qPrintable(QStringLiteral("%1 %2").arg(kept.value("median_deviations").toDouble()).arg(median)));
    QVERIFY(compare(walk(QStringLiteral("12_06")), windows).json.value("earlier_comparisons").toArray().size()
            == before + 2);

    // The report's trend: the kept comparisons, then this recording.
    const PdfText printed = readPdf(pdf);
    QVERIFY2(printed.error.isEmpty(), qPrintable(printed.error));
    QVERIFY2(printed.text.contains(QLatin1String("Trend over the earlier comparisons with these references")),
             qPrintable(printed.text.right(2000)));
    QVERIFY2(hasRow(printed.text, {QString::number(before + 2), QStringLiteral("*"), QStringLiteral("*"),
                                   QStringLiteral("%1 of %2 windows").arg(matched).arg(kept.value("windows").toInt()),
                                   QString::number(kept.value("median_deviations").toDouble(), 'f', 2),
                                   QStringLiteral("HuGaDB_v1_walking_04_04.txt")}),
             qPrintable(printed.text.right(2000)));
    QVERIFY2(
        hasRow(printed.text, {QString::number(before + 3), QStringLiteral("this"), QStringLiteral("recording"),
                              QStringLiteral("*"), QStringLiteral("of"), QStringLiteral("*"), QStringLiteral("windows"),
                              QStringLiteral("*"), QStringLiteral("HuGaDB_v1_walking_12_06.txt")}),
        qPrintable(printed.text.right(2000)));
    // A share and deviations on two charts, each on its own scale.
    for (const char *title : {"Share of the windows or strides that matched, comparison by comparison",
                              "Median deviations of the channels, comparison by comparison"})
        QVERIFY2(printed.text.contains(QLatin1String(title)), title);

    // A comparison of the whole recording is one verdict: its row says so, not "1 of 1 windows".
    const Comparison whole = compare(walk(QStringLiteral("06_06")), {QStringLiteral("--keep")});
    QVERIFY2(whole.run.code == 0, qPrintable(whole.run.text()));
    const QJsonArray verdict = whole.json.value("windows").toArray();
    QCOMPARE(verdict.size(), 1);
    const QString wholeCell = verdict.at(0).toObject().value("verdict").toString() == QLatin1String("match")
                                  ? QStringLiteral("whole recording: match")
                                  : QStringLiteral("whole recording: not a match");
    const QString wholePdf = m_dir.filePath(QStringLiteral("trend-whole.pdf"));
    QVERIFY(compare(walk(QStringLiteral("12_06")), windows + QStringList{QStringLiteral("--pdf"), wholePdf}).run.code
            == 0);
    const PdfText withWhole = readPdf(wholePdf);
    QVERIFY2(withWhole.error.isEmpty(), qPrintable(withWhole.error));
    QVERIFY2(withWhole.text.contains(wholeCell), qPrintable(withWhole.text.right(2000)));
    QVERIFY(!withWhole.text.contains(QLatin1String("1 of 1 windows")));
}

void TestCliCompare::refusals()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("hugadb/HuGaDB_v1_walking_04_04.txt"));
    QVERIFY(!m_library.isEmpty());
    const QString csv = m_dir.filePath(QStringLiteral("refused.csv"));
    const Run unknown = command({QStringLiteral("compare"), m_library, walk(QStringLiteral("04_04")),
                                 QStringLiteral("--reference-label"), QStringLiteral("nobody"), QStringLiteral("--csv"),
                                 csv});
    QCOMPARE(unknown.code, 1);
    QVERIFY2(unknown.err.contains(QLatin1String("no indexed take labelled \"nobody\"")), qPrintable(unknown.err));
    const Run shortWalk = command({QStringLiteral("compare"), m_library, walk(QStringLiteral("04_05")),
                                   QStringLiteral("--reference-label"), kReference, QStringLiteral("--window"),
                                   QStringLiteral("128"), QStringLiteral("--csv"), csv});
    QCOMPARE(shortWalk.code, 1);
    QVERIFY2(shortWalk.err.contains(QLatin1String("53 frames are fewer than one window of 128")),
             qPrintable(shortWalk.err));
    const Run noLabel = command(
        {QStringLiteral("compare"), m_library, walk(QStringLiteral("04_04")), QStringLiteral("--csv"), csv});
    QCOMPARE(noLabel.code, 2);
    QVERIFY(!QFileInfo::exists(csv));
}

QTEST_GUILESS_MAIN(TestCliCompare)
#include "tst_cli_compare.moc"
