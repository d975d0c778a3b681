// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// The teacher's practice session without a window, on real data: a library of
// Auslan sessions 1–5, the attempts of session 6 (never in the library) as the
// student's, graded by `motiondex-cli practice`; and the per-channel
// comparison it reports, on motions whose difference is known.
#include "cli_process.h"
#include "csv_file.h"
#include "input_normalisation.h"
#include "pdf_text.h"
#include "practice.h"
#include "shared_data.h"
#include "sqlite_access.h"
#include "take_loader.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <map>
#include <set>

namespace {

using motiondex::ChannelDifference;
using motiondex::channelDifferences;
using motiondex::InputNormalisation;

QString auslan(const QString &relative)
{
    return sharedDataPath(QStringLiteral("auslan-hq/") + relative);
}

// A smooth five-channel course sampled at `frames` frames, with a little noise.
Eigen::MatrixXd course(int frames, double noise, unsigned seed)
{
    Eigen::MatrixXd m(frames, 5);
    std::srand(seed);
    for (int r = 0; r < frames; ++r) {
        const double t = double(r) / double(frames - 1);
        for (int c = 0; c < 5; ++c)
            m(r, c) = std::sin(3.0 * t + c) * (1.0 + 0.2 * c) + noise * (double(std::rand()) / RAND_MAX - 0.5);
    }
    return m;
}

} // namespace

class TestCliPractice : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void channelDifferencesFindTheChannelThatDiffers();
    void channelHeldStillIsCountedAgainstTheFloor();
    void channelDifferencesRefuseWhatCannotBeCompared();
    void heldOutSessionIsGraded();
    void attemptsAtAnotherSignAreNotAccepted();
    void lessonKeepsToItsSigns();
    void earlierSessionsOfAPerformerAreListed();
    void unreadableAttemptIsAnErrorRow();
    void sessionReportIsPrinted();
    void usageErrors();
    void streamIsCutIntoAttempts();

private:
    QString path(const QString &name) const { return m_dir.filePath(name); }

    QTemporaryDir m_dir;
    QString m_library;
    QStringList m_session6;
};

void TestCliPractice::initTestCase()
{
    QVERIFY2(QFileInfo::exists(QStringLiteral(MOTIONDEX_CLI)), MOTIONDEX_CLI);
    QVERIFY(m_dir.isValid());
    if (!QFileInfo::exists(auslan(QStringLiteral("tctodd6"))))
        return; // each test that needs it skips (or fails under CI) on its own
    m_library = path(QStringLiteral("sessions1-5.motiondex"));
    const Run created = command({QStringLiteral("library"), QStringLiteral("create"), m_library});
    QVERIFY2(created.code == 0, qPrintable(created.text()));
    QStringList import{QStringLiteral("library"), QStringLiteral("import"), m_library};
    for (int s = 1; s <= 5; ++s)
        import << auslan(QStringLiteral("tctodd%1").arg(s));
    const Run imported = command(import + QStringList{QStringLiteral("--alias"), QStringLiteral("her=his_hers")});
    QVERIFY2(imported.code == 0, qPrintable(imported.text()));
    QVERIFY2(imported.out.contains(QStringLiteral("1425 take(s) imported")), qPrintable(imported.text()));
    const QDir session6(auslan(QStringLiteral("tctodd6")));
    for (const QString &name : session6.entryList({QStringLiteral("*.tsd")}, QDir::Files, QDir::Name))
        m_session6 << session6.filePath(name);
    QCOMPARE(m_session6.size(), 285);
}

void TestCliPractice::channelDifferencesFindTheChannelThatDiffers()
{
    // References of different lengths (speeds), an attempt at yet another speed.
    std::vector<Eigen::MatrixXd> references;
    for (int i = 0; i < 5; ++i)
        references.push_back(course(40 + 10 * i, 0.05, 1 + i));
    Eigen::MatrixXd attempt = course(57, 0.05, 99);
    const InputNormalisation none;

    // The same motion, slower: no channel stands out.
    auto same = channelDifferences(attempt, references, none);
    QCOMPARE(same.size(), std::size_t(5));
    for (const auto &c : same)
        QVERIFY2(c.deviations < 3.0, qPrintable(QStringLiteral("channel %1: %2").arg(c.channel).arg(c.deviations)));

    // Channel 3 held half a unit higher: it is first, far beyond the references' spread.
    attempt.col(3).array() += 0.5;
    const auto off = channelDifferences(attempt, references, none);
    QCOMPARE(off.front().channel, Eigen::Index(3));
    QVERIFY2(off.front().deviations > 5.0, qPrintable(QString::number(off.front().deviations)));
    QVERIFY(std::abs(off.front().difference - 0.5) < 0.05);
    QVERIFY(off[1].deviations < 3.0);
    for (std::size_t i = 1; i < off.size(); ++i)
        QVERIFY(off[i - 1].deviations >= off[i].deviations);
}

void TestCliPractice::channelHeldStillIsCountedAgainstTheFloor()
{
    // Channel 0 held still in every reference: its spread is 0, so the attempt's
    // difference there is counted against the floor (a tenth of the median
    // channel's spread), not divided by zero, and the row says so (the Practice
    // tab marks it); the channels that move are counted against their own spread.
    std::vector<Eigen::MatrixXd> references;
    for (int i = 0; i < 3; ++i) {
        references.push_back(course(40, 0.05, 1 + i));
        references.back().col(0).setConstant(0.5);
    }
    Eigen::MatrixXd attempt = references[1];
    attempt.col(0).array() += 0.2;
    attempt.col(1).array() += 0.3;
    const std::vector<ChannelDifference> rows = channelDifferences(attempt, references, InputNormalisation{}, 32);
    QCOMPARE(rows.size(), std::size_t(5));
    for (const ChannelDifference &c : rows) {
        QVERIFY(std::isfinite(c.deviations));
        if (c.channel == 0) {
            QVERIFY(c.stillInReferences);
            QCOMPARE(c.spread, 0.0);
            QVERIFY(c.difference > 0.19 && c.difference < 0.21);
            QVERIFY(c.deviations < c.difference / 1e-6); // against the floor, not the zero spread
        } else {
            QVERIFY2(!c.stillInReferences, qPrintable(QString::number(c.channel)));
            QCOMPARE(c.deviations, c.difference / c.spread);
        }
    }
}

void TestCliPractice::channelDifferencesRefuseWhatCannotBeCompared()
{
    const InputNormalisation none;
    const Eigen::MatrixXd attempt = course(30, 0.0, 1);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, channelDifferences(attempt, {}, none));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, channelDifferences(attempt, {Eigen::MatrixXd::Zero(30, 4)}, none));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, channelDifferences(attempt, {Eigen::MatrixXd::Zero(1, 5)}, none));
}

void TestCliPractice::heldOutSessionIsGraded()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/tctodd6"));
    QVERIFY(!m_library.isEmpty());
    const QString csv = path(QStringLiteral("session6.csv"));
    const Run run = command(QStringList{QStringLiteral("practice"), m_library} + m_session6
                            + QStringList{QStringLiteral("--csv"), csv});
    QVERIFY2(run.code == 0, qPrintable(run.text()));

    const std::vector<QStringList> rows = readCsv(csv);
    QVERIFY(!rows.empty());
    for (const char *column :
         {"file", "target", "verdict", "matched_label", "score", "threshold", "channel_1", "channel_2", "channel_3"})
        QVERIFY2(rows[0].contains(QLatin1String(column)), column);
    const auto records = csvRecords(csv);
    QCOMPARE(records.size(), std::size_t(285));
    std::map<QString, int> counts;
    for (std::size_t i = 0; i < records.size(); ++i) {
        const auto &r = records[i];
        const QString context = r.at("file");
        QCOMPARE(r.at("file"), m_session6[int(i)]);
        // The target is the sign the file name gives (the student was asked for it).
        QCOMPARE(r.at("target"),
                 QString::fromStdString(motiondex::labelFromFileName(m_session6[int(i)].toStdString())));
        const QString verdict = r.at("verdict");
        ++counts[verdict];
        QVERIFY2(verdict == "match" || verdict == "wrong" || verdict == "uncertain" || verdict == "no-match",
                 qPrintable(context));
        if (verdict == "match")
            QCOMPARE(r.at("matched_label"), r.at("target"));
        if (verdict == "wrong")
            QVERIFY2(!r.at("matched_label").isEmpty() && r.at("matched_label") != r.at("target"), qPrintable(context));
        if (verdict == "uncertain" || verdict == "no-match")
            QVERIFY2(r.at("matched_label").isEmpty(), qPrintable(context));
        // Not the target and not confidently another sign: "uncertain" exactly when
        // the targeted verdict is.
        if (verdict == "uncertain" || verdict == "no-match")
            QCOMPARE(r.at("target_verdict") == "uncertain", verdict == "uncertain");
        // A match is a score at or above the threshold, and only then.
        bool ok = false;
        const double score = r.at("score").toDouble(&ok);
        QVERIFY2(ok && std::isfinite(score), qPrintable(context));
        const double threshold = r.at("threshold").toDouble(&ok);
        QVERIFY2(ok && threshold > 0.0, qPrintable(context));
        if (std::abs(score - threshold) > 1e-3) // the CSV rounds both to four decimals
            QCOMPARE(r.at("target_verdict") == "match", score >= threshold);
        // Three channels named as the library names them: an Auslan .tsd's are each
        // hand's position, orientation and finger bends ("dominant thumb").
        static const QRegularExpression auslan(
            QStringLiteral("^(non-)?dominant (x|y|z|roll|pitch|yaw|thumb|fore|middle|ring|little)$"));
        for (const char *column : {"channel_1", "channel_2", "channel_3"})
            QVERIFY2(auslan.match(r.at(column)).hasMatch(), qPrintable(context + " " + column + " " + r.at(column)));
        QVERIFY(r.at("deviations_1").toDouble() >= r.at("deviations_2").toDouble());
    }
    // What the held-out verdict measured (docs/results.md: 69% of session 6
    // accepted with the right label, none with a wrong one), with room for
    // small changes of the calibration but not for a broken one.
    QVERIFY2(counts["match"] >= 0.6 * 285, qPrintable(QStringLiteral("%1 matches").arg(counts["match"])));
    QVERIFY2(counts["wrong"] <= 0.02 * 285, qPrintable(QStringLiteral("%1 wrong").arg(counts["wrong"])));
    QVERIFY2(counts["uncertain"] > 0, "no attempt close to its sign but below its threshold");
    QVERIFY2(
        run.out.contains(QStringLiteral("285 attempts: %1 match, %2 wrong, %3 uncertain, %4 no-match, 0 not graded")
                             .arg(counts["match"])
                             .arg(counts["wrong"])
                             .arg(counts["uncertain"])
                             .arg(counts["no-match"])),
        qPrintable(run.out.right(400)));
}

// `practice --lesson`: a teacher grades a whole session's files, and only the
// attempts at the lesson's signs are graded; the others are named as skipped.
void TestCliPractice::lessonKeepsToItsSigns()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/tctodd6"));
    QVERIFY(!m_library.isEmpty());
    const QStringList signs{QStringLiteral("God"), QStringLiteral("alive"), QStringLiteral("thank")};
    const Run made = command(
        QStringList{QStringLiteral("library"), QStringLiteral("lesson"), m_library, QStringLiteral("lesson 1")}
        + signs);
    QVERIFY2(made.code == 0, qPrintable(made.text()));
    int inLesson = 0;
    for (const QString &file : m_session6)
        inLesson += signs.contains(QString::fromStdString(motiondex::labelFromFileName(file.toStdString()))) ? 1 : 0;
    QCOMPARE(inLesson, 9); // three attempts at each sign
    const QString csv = path(QStringLiteral("lesson.csv"));
    const QString pdf = path(QStringLiteral("lesson.pdf"));
    const Run run = command(QStringList{QStringLiteral("practice"), m_library} + m_session6
                            + QStringList{QStringLiteral("--lesson"), QStringLiteral("lesson 1"),
                                          QStringLiteral("--csv"), csv, QStringLiteral("--pdf"), pdf,
                                          QStringLiteral("--keep")});
    QVERIFY2(run.code == 0, qPrintable(run.text()));
    QVERIFY2(run.out.contains(QStringLiteral("9 attempts:")) && run.out.contains(QStringLiteral("276 skipped")),
             qPrintable(run.text().left(4000)));
    const auto records = csvRecords(csv);
    QCOMPARE(records.size(), std::size_t(inLesson));
    for (const auto &r : records)
        QVERIFY2(signs.contains(r.at("target")), qPrintable(r.at("file")));
    // The report and the session kept in the library name the lesson.
    const PdfText printed = readPdf(pdf);
    QVERIFY2(printed.error.isEmpty(), qPrintable(printed.error));
    QVERIFY2(printed.text.contains(QLatin1String("lesson lesson 1")), qPrintable(printed.text.left(600)));
    QStringList lessons;
    QVERIFY(withDatabase(m_library, [&](QSqlDatabase &db) {
        QSqlQuery q(db);
        if (!q.exec(QStringLiteral("SELECT value FROM meta WHERE key LIKE 'practice_session/%'")))
            return false;
        while (q.next())
            lessons << QJsonDocument::fromJson(q.value(0).toString().toUtf8()).object().value("lesson").toString();
        return true;
    }));
    QVERIFY2(lessons.contains(QStringLiteral("lesson 1")), qPrintable(lessons.join(", ")));

    const Run unknown = command({QStringLiteral("practice"), m_library, m_session6.front(), QStringLiteral("--lesson"),
                                 QStringLiteral("lesson 2"), QStringLiteral("--csv"), path(QStringLiteral("x.csv"))});
    QVERIFY2(unknown.code == 1 && unknown.err.contains(QLatin1String("no lesson \"lesson 2\""))
                 && unknown.err.contains(QLatin1String("lesson 1")),
             qPrintable(unknown.text()));
    // The library the other tests use is left without it.
    const Run removed = command({QStringLiteral("library"), QStringLiteral("lesson"), m_library,
                                 QStringLiteral("lesson 1"), QStringLiteral("--remove")});
    QVERIFY2(removed.code == 0, qPrintable(removed.text()));
}

// A teacher's second and third session with the same student: the sessions
// kept before are listed (the same name, whatever its case and spaces), with
// their counts, and printed in the report beside this one; another student's
// are not.
void TestCliPractice::earlierSessionsOfAPerformerAreListed()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/tctodd6"));
    QVERIFY(!m_library.isEmpty());
    const auto practise = [&](const QStringList &files, const QString &performer, const QStringList &extra) {
        return command(QStringList{QStringLiteral("practice"), m_library} + files
                       + QStringList{QStringLiteral("--csv"), path(QStringLiteral("ben.csv")),
                                     QStringLiteral("--performer"), performer}
                       + extra);
    };
    // "N attempts: a match, b wrong, c uncertain, d no-match" as the history lists it: "a / b / c / d of N".
    const auto counts = [](const QString &out) {
        static const QRegularExpression summary(
            QStringLiteral("(\\d+) attempts: (\\d+) match, (\\d+) wrong, (\\d+) uncertain, (\\d+) no-match"));
        const QRegularExpressionMatch m = summary.match(out);
        return m.hasMatch() ? QStringLiteral("%1 / %2 / %3 / %4 of %5")
                                  .arg(m.captured(2), m.captured(3), m.captured(4), m.captured(5), m.captured(1))
                            : QString();
    };
    const Run first = practise(m_session6.mid(0, 3), QStringLiteral("Ben"), {QStringLiteral("--keep")});
    QVERIFY2(first.code == 0, qPrintable(first.text()));
    QVERIFY2(first.out.contains(QLatin1String("earlier sessions of Ben kept in the library: 0")),
             qPrintable(first.out));
    const Run second = practise(m_session6.mid(3, 6), QStringLiteral(" ben "), {QStringLiteral("--keep")});
    QVERIFY2(second.code == 0, qPrintable(second.text()));
    QVERIFY2(second.out.contains(QLatin1String("earlier sessions of ben kept in the library: 1")),
             qPrintable(second.out));
    // Each kept session has its summary beside it, without the attempts: the history reads those.
    // The first session's summary removed, as in a library kept before summaries were written:
    // its whole record is read instead, and the history is the same.
    static const QRegularExpression savedAs(QStringLiteral("saved in the library as practice_session/(\\S+)"));
    const QString firstStamp = savedAs.match(first.out).captured(1);
    QVERIFY2(!firstStamp.isEmpty(), qPrintable(first.out));
    int summaries = -1, sessions = -2, removed = 0;
    qint64 largestSummary = -1, smallestSession = -1;
    QVERIFY(withDatabase(m_library, [&](QSqlDatabase &db) {
        QSqlQuery q(db);
        if (!q.exec(QStringLiteral("SELECT count(*), max(length(value)) FROM meta WHERE key LIKE 'practice_summary/%'"))
            || !q.next())
            return false;
        summaries = q.value(0).toInt();
        largestSummary = q.value(1).toLongLong();
        if (!q.exec(QStringLiteral("SELECT count(*), min(length(value)) FROM meta WHERE key LIKE "
                                   "'practice_session/%'"))
            || !q.next())
            return false;
        sessions = q.value(0).toInt();
        smallestSession = q.value(1).toLongLong();
        if (!q.exec(QStringLiteral("DELETE FROM meta WHERE key = 'practice_summary/%1'").arg(firstStamp)))
            return false;
        removed = q.numRowsAffected();
        return true;
    }));
    QCOMPARE(removed, 1);
    QCOMPARE(summaries, sessions); // Ben's two, and those other tests kept
    QVERIFY(summaries >= 2);
    QVERIFY2(largestSummary > 0 && largestSummary * 4 < smallestSession,
             qPrintable(QStringLiteral("%1 %2").arg(largestSummary).arg(smallestSession)));
    const QString pdf = path(QStringLiteral("ben.pdf"));
    const Run third = practise(m_session6.mid(9, 3), QStringLiteral("BEN"), {QStringLiteral("--pdf"), pdf});
    QVERIFY2(third.code == 0, qPrintable(third.text()));
    QVERIFY2(third.out.contains(QLatin1String("earlier sessions of BEN kept in the library: 2")),
             qPrintable(third.out));
    const int atFirst = int(third.out.indexOf(QLatin1String(": ") + counts(first.out) + QLatin1Char('\n')));
    const int atSecond = int(third.out.indexOf(QLatin1String(": ") + counts(second.out) + QLatin1Char('\n')));
    QVERIFY2(!counts(first.out).isEmpty() && atFirst >= 0 && atSecond > atFirst, qPrintable(third.out)); // oldest first
    const PdfText printed = readPdf(pdf);
    QVERIFY2(printed.error.isEmpty(), qPrintable(printed.error));
    QVERIFY2(printed.text.contains(QLatin1String("Sessions of BEN so far")), qPrintable(printed.text.left(2000)));
    QVERIFY2(hasRow(printed.text, {QStringLiteral("this session"), QStringLiteral("—"), QStringLiteral("3")}),
             qPrintable(printed.text.left(2000)));
    QCOMPARE(
        int(printed.text.count(QRegularExpression(QStringLiteral("^\\s*\\d{4}-\\d\\d-\\d\\d \\d\\d:\\d\\d\\s+—\\s+"),
                                                  QRegularExpression::MultilineOption))),
        2);
    const Run other = practise(m_session6.mid(0, 1), QStringLiteral("Cleo"), {});
    QVERIFY2(other.out.contains(QLatin1String("earlier sessions of Cleo kept in the library: 0")),
             qPrintable(other.out));
}

void TestCliPractice::attemptsAtAnotherSignAreNotAccepted()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/tctodd6"));
    QVERIFY(!m_library.isEmpty());
    // Each session-6 attempt renamed after the next sign: the target it is
    // graded against is a sign the student did not perform.
    QStringList signs;
    for (const QString &file : m_session6) {
        const QString sign = QString::fromStdString(motiondex::labelFromFileName(file.toStdString()));
        if (!signs.contains(sign))
            signs << sign;
    }
    QDir().mkpath(path(QStringLiteral("renamed")));
    QStringList attempts;
    std::map<QString, QString> performed; // renamed file -> the sign it holds
    for (const QString &file : m_session6) {
        const QString name = QFileInfo(file).fileName();
        const QString sign = QString::fromStdString(motiondex::labelFromFileName(file.toStdString()));
        const QString next = signs[(signs.indexOf(sign) + 1) % signs.size()];
        const QString renamed = path(QStringLiteral("renamed/") + next + name.mid(sign.size()));
        QVERIFY(QFile::copy(file, renamed));
        attempts << renamed;
        performed[renamed] = sign;
    }
    const QString csv = path(QStringLiteral("renamed.csv"));
    const Run run = command(QStringList{QStringLiteral("practice"), m_library} + attempts
                            + QStringList{QStringLiteral("--csv"), csv});
    QVERIFY2(run.code == 0, qPrintable(run.text()));
    const auto records = csvRecords(csv);
    QCOMPARE(records.size(), std::size_t(285));
    int accepted = 0, wrong = 0, named = 0;
    for (const auto &r : records) {
        QVERIFY(r.at("target") != performed.at(r.at("file")));
        if (r.at("verdict") == "match")
            ++accepted;
        if (r.at("verdict") == "wrong") {
            ++wrong;
            named += r.at("matched_label") == performed.at(r.at("file")) ? 1 : 0;
        }
    }
    // Accepting an attempt as a sign it was not is the error a teacher cannot
    // afford: the calibration allows 5% of wrong answers at its threshold,
    // and held out it let none through.
    QVERIFY2(accepted <= 0.03 * 285, qPrintable(QStringLiteral("%1 accepted").arg(accepted)));
    // A "wrong" verdict names the sign that was performed.
    QVERIFY2(wrong >= 0.5 * 285, qPrintable(QStringLiteral("%1 wrong").arg(wrong)));
    QVERIFY2(named >= 0.95 * wrong, qPrintable(QStringLiteral("%1 of %2 named right").arg(named).arg(wrong)));
}

void TestCliPractice::unreadableAttemptIsAnErrorRow()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/tctodd6"));
    QVERIFY(!m_library.isEmpty());
    const QString narrow = path(QStringLiteral("narrow-1.csv"));
    {
        QFile f(narrow);
        QVERIFY(f.open(QIODevice::WriteOnly));
        for (int r = 0; r < 40; ++r)
            f.write(QStringLiteral("%1,%2,%3\n").arg(r * 0.1).arg(std::sin(r * 0.2)).arg(std::cos(r * 0.3)).toUtf8());
    }
    const QString missing = path(QStringLiteral("missing-1.tsd"));
    const QString csv = path(QStringLiteral("errors.csv"));
    const Run run = command(
        {QStringLiteral("practice"), m_library, narrow, m_session6.front(), missing, QStringLiteral("--csv"), csv});
    QCOMPARE(run.code, 1); // graded what it could, and says that some could not be
    const auto records = csvRecords(csv);
    QCOMPARE(records.size(), std::size_t(3));
    QCOMPARE(records[0].at("verdict"), QStringLiteral("error"));
    QVERIFY2(records[0].at("reason").contains(narrow) && records[0].at("reason").contains(QLatin1String("3 channels")),
             qPrintable(records[0].at("reason")));
    QVERIFY(records[1].at("verdict") != "error");
    QCOMPARE(records[2].at("verdict"), QStringLiteral("error"));
    QVERIFY2(records[2].at("reason").contains(missing), qPrintable(records[2].at("reason")));
    QVERIFY2(run.err.contains(narrow) && run.err.contains(missing), qPrintable(run.err));
}

// --pdf: the printed report, read back with poppler, says what the CSV says.
void TestCliPractice::sessionReportIsPrinted()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/tctodd6"));
    QVERIFY(!m_library.isEmpty());
    const QString csv = path(QStringLiteral("printed.csv"));
    const QString pdf = path(QStringLiteral("printed.pdf"));
    const Run run = command(QStringList{QStringLiteral("practice"), m_library} + m_session6
                            + QStringList{QStringLiteral("--csv"), csv, QStringLiteral("--pdf"), pdf,
                                          QStringLiteral("--performer"), QStringLiteral("Student Ä")});
    QVERIFY2(run.code == 0, qPrintable(run.text()));
    const PdfText printed = readPdf(pdf);
    QVERIFY2(printed.error.isEmpty(), qPrintable(printed.error));
    QCOMPARE(printed.title, QStringLiteral("Practice session"));
    QVERIFY2(printed.pages >= 3, qPrintable(QString::number(printed.pages))); // summary, 95 signs, 285 attempts

    // The summary and every sign's row, with the counts the CSV gives.
    const auto records = csvRecords(csv);
    std::map<QString, std::map<QString, int>> bySign;
    std::map<QString, int> verdicts;
    for (const auto &r : records) {
        ++bySign[r.at("target")][r.at("verdict")];
        ++bySign[r.at("target")][QStringLiteral("all")];
        ++verdicts[r.at("verdict")];
    }
    const QString &text = printed.text;
    QVERIFY(text.contains(QStringLiteral("Student Ä")));
    QVERIFY2(hasRow(text, {QStringLiteral("Attempts"),
                           QStringLiteral("%1 at %2 sign(s)").arg(records.size()).arg(bySign.size())}),
             qPrintable(text.left(1500)));
    const auto share = [&](const char *verdict) {
        return QStringLiteral("%1 (%2%)")
            .arg(verdicts[verdict])
            .arg(100.0 * verdicts[verdict] / records.size(), 0, 'f', 1);
    };
    QVERIFY2(hasRow(text, {QStringLiteral("Correct"), share("match")}), qPrintable(text.left(1500)));
    QVERIFY(hasRow(text, {QStringLiteral("Wrong sign"), share("wrong")}));
    QVERIFY(hasRow(text, {QStringLiteral("Close, not sure"), share("uncertain")}));
    QVERIFY(hasRow(text, {QStringLiteral("Not recognised"), share("no-match")}));
    for (auto &[sign, counts] : bySign)
        QVERIFY2(hasRow(text, {sign, QString::number(counts["all"]), QString::number(counts["match"]),
                               QString::number(counts["wrong"]), QString::number(counts["uncertain"]),
                               QString::number(counts["no-match"])}),
                 qPrintable(sign));
    // The channels chart counts the attempts not correct: each of their channels has its bar with
    // its count, and a channel among the most different only of correct attempts has none.
    std::map<QString, int> off;
    std::set<QString> onlyInCorrect;
    for (const auto &r : records)
        for (const char *column : {"channel_1", "channel_2", "channel_3"})
            if (r.at(column).isEmpty())
                continue;
            else if (r.at("verdict") == QLatin1String("match"))
                onlyInCorrect.insert(r.at(column));
            else
                ++off[r.at(column)];
    for (const auto &[channel, count] : off)
        onlyInCorrect.erase(channel);
    const qsizetype chartStart = text.indexOf(QLatin1String("Channels most often among the most different"));
    QVERIFY2(chartStart >= 0 && !off.empty(), qPrintable(text.left(3000)));
    const QString chart = text.mid(chartStart, text.indexOf(QLatin1String("Per sign"), chartStart) - chartStart);
    for (const auto &[channel, count] : off)
        QVERIFY2(hasRow(chart, {channel, QString::number(count)}), qPrintable(channel + QLatin1Char('\n') + chart));
    QVERIFY(!onlyInCorrect.empty());
    for (const QString &channel : onlyInCorrect)
        QVERIFY2(!hasRow(chart, {channel}), qPrintable(channel + QLatin1Char('\n') + chart));
    // One row per attempt, numbered, with its file's name and target.
    for (std::size_t i = 0; i < records.size(); ++i)
        QVERIFY2(hasRow(text,
                        {QString::number(i + 1), QFileInfo(records[i].at("file")).fileName(), records[i].at("target")}),
                 qPrintable(records[i].at("file")));

    // A report that cannot be written: exit 1, naming it; the CSV is still written.
    const QString unwritable = path(QStringLiteral("no-such-folder/report.pdf"));
    const QString csv2 = path(QStringLiteral("printed2.csv"));
    const Run refused = command({QStringLiteral("practice"), m_library, m_session6.front(), QStringLiteral("--csv"),
                                 csv2, QStringLiteral("--pdf"), unwritable});
    QCOMPARE(refused.code, 1);
    QVERIFY2(refused.err.contains(unwritable), qPrintable(refused.err));
    QCOMPARE(csvRecords(csv2).size(), std::size_t(1));
    QVERIFY(!QFileInfo::exists(unwritable));
}

void TestCliPractice::usageErrors()
{
    const QString library = m_library.isEmpty() ? path(QStringLiteral("none.motiondex")) : m_library;
    QCOMPARE(command({QStringLiteral("practice"), library, QStringLiteral("a-1.tsd")}).code, 2); // no --csv
    QCOMPARE(command({QStringLiteral("practice"), library, QStringLiteral("--csv"), path("x.csv")}).code, 2);
    QCOMPARE(command({QStringLiteral("practice"), library, QStringLiteral("a-1.tsd"), QStringLiteral("--target-from"),
                      QStringLiteral("colour"), QStringLiteral("--csv"), path("x.csv")})
                 .code,
             2);
    const Run absent = command({QStringLiteral("practice"), path(QStringLiteral("absent.motiondex")),
                                QStringLiteral("a-1.tsd"), QStringLiteral("--csv"), path("x.csv")});
    QCOMPARE(absent.code, 1);
    QVERIFY2(absent.err.contains(QLatin1String("there is no library")), qPrintable(absent.err));
    QVERIFY(!QFileInfo::exists(path(QStringLiteral("absent.motiondex"))));
}

// motiondex-cli segment: session 6 performed sign after sign with pauses (held
// out: the segmenter's speeds were chosen on sessions 1-5), cut in the
// library's channel scale, and each cut graded beside its whole file.
// Measured: 285 of 285 found, none spurious; cut 188 match, whole files 206
// (docs/results.md, "Cutting attempts from a stream").
void TestCliPractice::streamIsCutIntoAttempts()
{
    MOTIONDEX_REQUIRE_SHARED_DATA(QStringLiteral("auslan-hq/tctodd6"));
    const QString json = path(QStringLiteral("segment.json"));
    const Run run = command(QStringList{QStringLiteral("segment")} + m_session6
                            + QStringList{QStringLiteral("--library"), m_library, QStringLiteral("--json"), json});
    QVERIFY2(run.code == 0, qPrintable(run.text()));
    QFile file(json);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonObject result = QJsonDocument::fromJson(file.readAll()).object();
    const QJsonObject cut = result.value("runs").toArray().at(0).toObject();
    QCOMPARE(cut.value("attempts").toInt(), 285);
    QVERIFY2(cut.value("matched").toInt() >= 280, qPrintable(run.out));
    QVERIFY2(cut.value("spurious").toInt() <= 5, qPrintable(run.out));
    const auto total = [](const QJsonObject &o) {
        return o.value("match").toInt() + o.value("wrong").toInt() + o.value("uncertain").toInt()
               + o.value("no_match").toInt();
    };
    const QJsonObject graded = result.value("graded_cut").toObject(), whole = result.value("graded_whole").toObject();
    QCOMPARE(total(graded) + result.value("graded_cut_not_found").toInt(), 285);
    QCOMPARE(total(whole), 285);
    QCOMPARE(graded.value("wrong").toInt(), 0);
    // Cutting loses some matches (a cut is not the file's exact bounds), but not many.
    QVERIFY2(graded.value("match").toInt() >= 0.8 * whole.value("match").toInt(), qPrintable(run.out));

    // Bad input: no file, a speed that is not positive, a take of another layout (named).
    QCOMPARE(command({QStringLiteral("segment")}).code, 2);
    QCOMPARE(
        command({QStringLiteral("segment"), m_session6.front(), QStringLiteral("--onset"), QStringLiteral("-1")}).code,
        2);
    const QString walk = sharedDataPath(QStringLiteral("hugadb/HuGaDB_v1_walking_01_00.txt"));
    const Run mixed = command({QStringLiteral("segment"), m_session6.front(), walk});
    QCOMPARE(mixed.code, 1);
    QVERIFY2(mixed.err.contains(QFileInfo(walk).fileName()) && mixed.err.contains(QLatin1String("38 channels")),
             qPrintable(mixed.err));
}

QTEST_GUILESS_MAIN(TestCliPractice)
#include "tst_cli_practice.moc"
