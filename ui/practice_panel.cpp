// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "practice_panel.h"

#include "result_table.h"

#include "session_records.h"

#include "background_writer.h"
#include "label_combo.h"
#include "library_session.h"
#include "motion_file_dialog.h"
#include "pdf_report.h"
#include "setting_names.h"
#include "widget_help.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRandomGenerator>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace motiondex {

namespace {

constexpr int kChannelsShown = 5;

QString verdictWords(const QString &outcome)
{
    if (outcome == QLatin1String("match"))
        return PracticePanel::tr("correct");
    if (outcome == QLatin1String("wrong"))
        return PracticePanel::tr("wrong sign");
    if (outcome == QLatin1String("uncertain"))
        return PracticePanel::tr("close, not sure");
    if (outcome == QLatin1String("no-match"))
        return PracticePanel::tr("not recognised");
    return PracticePanel::tr("not graded");
}

QColor verdictColour(const QString &outcome)
{
    if (outcome == QLatin1String("match"))
        return QColor(0x1e, 0x7a, 0x34);
    if (outcome == QLatin1String("wrong"))
        return QColor(0xb0, 0x2a, 0x1e);
    if (outcome == QLatin1String("uncertain"))
        return QColor(0xa1, 0x62, 0x07); // the Record tab's "uncertain"
    return QColor(0x55, 0x55, 0x55);
}

} // namespace

PracticePanel::PracticePanel(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("practicePanel"));
    m_writer = new BackgroundWriter(this);

    m_target = new LabelCombo;
    m_target->setObjectName(QStringLiteral("practiceTarget"));
    describeControl(m_target, tr("Target sign"),
                    tr("The sign the student is asked to perform: each attempt is graded against its references"));
    // Mnemonics: none of the tabs' (L, R, P, M, T, U) or the menus' (F, E, C, I, V, H).
    m_random = new QPushButton(tr("Ran&dom target"));
    m_random->setObjectName(QStringLiteral("practiceRandom"));
    describeControl(m_random, tr("Random target"), tr("Picks another sign of the library at random (a quiz)"));
    m_lesson = new QComboBox;
    m_lesson->setObjectName(QStringLiteral("practiceLesson"));
    m_lesson->setEditable(true);
    m_lesson->setInsertPolicy(QComboBox::NoInsert); // typing a prefix does not make a lesson
    m_lesson->setMinimumContentsLength(12);
    m_lesson->lineEdit()->setPlaceholderText(tr("all signs"));
    m_lesson->lineEdit()->setClearButtonEnabled(true);
    describeControl(m_lesson, tr("Lesson"),
                    tr("A lesson of the library (Edit ▸ Add to a lesson, Ctrl+L), or the beginning of its signs' "
                       "labels (\"lesson3_\"): the targets and the random quiz keep to its signs"));
    m_performer = new QLineEdit;
    m_performer->setObjectName(QStringLiteral("practicePerformer"));
    m_performer->setPlaceholderText(tr("student's name"));
    describeControl(m_performer, tr("Performer"),
                    tr("Who performs the attempts; printed on the session report, with their earlier sessions kept "
                       "in the library"));
    connect(m_performer, &QLineEdit::editingFinished, this, &PracticePanel::readHistory);
    auto *targetRow = new QHBoxLayout;
    auto *targetLabel = new QLabel(tr("T&arget:"));
    targetLabel->setBuddy(m_target);
    auto *performerLabel = new QLabel(tr("Performer:"));
    performerLabel->setBuddy(m_performer);
    auto *lessonLabel = new QLabel(tr("Lesson or label &beginning:"));
    lessonLabel->setBuddy(m_lesson);
    targetRow->addWidget(lessonLabel);
    targetRow->addWidget(m_lesson);
    targetRow->addWidget(targetLabel);
    targetRow->addWidget(m_target, 1);
    targetRow->addWidget(m_random);
    targetRow->addSpacing(12);
    targetRow->addWidget(performerLabel);
    targetRow->addWidget(m_performer, 1);

    m_gradeRecordings = new QCheckBox(tr("&Grade each recording made on this tab"));
    m_gradeRecordings->setChecked(true);
    describeControl(m_gradeRecordings, tr("Grade recordings"),
                    tr("A recording made while this tab is shown (Capture ▸ Record) is graded as an attempt at the "
                       "target"));
    m_gradeFile = new QPushButton(tr("Grade attempt file&s…"));
    describeControl(m_gradeFile, tr("Grade attempt files"),
                    tr("Grades take files (a replayed session, a student's recordings) against the target"));
    m_cutByMotion = new QCheckBox(tr("Cut attempts from the live source by &motion"));
    m_cutByMotion->setObjectName(QStringLiteral("practiceCutByMotion"));
    describeControl(m_cutByMotion, tr("Cut attempts by motion"),
                    tr("While this tab is shown, each movement of the live source between pauses is an attempt "
                       "and is graded, without pressing Record"),
                    tr("<p><b>Cut attempts by motion</b>: an attempt starts when the source moves faster than six "
                       "of the library's channel spreads a second for 50 ms, and ends after a quarter of a second "
                       "below half that. The speeds were chosen on Auslan sessions 1–5; on session 6, performed "
                       "sign after sign with pauses, all 285 signs were found and nothing else "
                       "(docs/results.md).</p>"));
    connect(m_cutByMotion, &QCheckBox::toggled, this, [this](bool on) {
        if (!on)
            m_motion->clear();
        emit cutByMotionToggled(on);
    });
    connect(m_gradeRecordings, &QCheckBox::toggled, m_cutByMotion, &QCheckBox::setEnabled);
    m_motion = new QLabel;
    m_motion->setObjectName(QStringLiteral("practiceMotion"));
    // The cut's two settings a teacher may need to change: a student who moves
    // little between signs, or who pauses within one. The defaults are the tuned ones.
    const SegmenterOptions defaults;
    m_onsetSpeed = new QDoubleSpinBox;
    m_onsetSpeed->setObjectName(QStringLiteral("practiceOnset"));
    m_onsetSpeed->setRange(1.0, 50.0);
    m_onsetSpeed->setSingleStep(0.5);
    m_onsetSpeed->setDecimals(1);
    m_onsetSpeed->setValue(defaults.onsetSpeed);
    m_onsetSpeed->setSuffix(tr(" spreads/s"));
    describeControl(m_onsetSpeed, tr("Speed that starts an attempt"),
                    tr("An attempt starts when the source moves faster than this many of the library's channel "
                       "spreads a second, and ends below half of it (lower: smaller movements count)"));
    m_pauseSeconds = new QDoubleSpinBox;
    m_pauseSeconds->setObjectName(QStringLiteral("practicePause"));
    m_pauseSeconds->setRange(0.1, 3.0);
    m_pauseSeconds->setSingleStep(0.05);
    m_pauseSeconds->setDecimals(2);
    m_pauseSeconds->setValue(defaults.quietSeconds);
    m_pauseSeconds->setSuffix(tr(" s"));
    describeControl(m_pauseSeconds, tr("Pause that ends an attempt"),
                    tr("An attempt ends once the source has been still this long (longer: a pause within a sign "
                       "does not cut it in two)"));
    for (QDoubleSpinBox *box : {m_onsetSpeed, m_pauseSeconds}) {
        box->setEnabled(false);
        connect(m_cutByMotion, &QCheckBox::toggled, box, &QWidget::setEnabled);
        connect(box, &QDoubleSpinBox::valueChanged, this, &PracticePanel::cutSettingsChanged);
    }
    auto *onsetLabel = new QLabel(tr("starts above"));
    onsetLabel->setBuddy(m_onsetSpeed);
    auto *pauseLabel = new QLabel(tr("ends after"));
    pauseLabel->setBuddy(m_pauseSeconds);
    auto *pauseUnit = new QLabel(tr("&quiet"));
    pauseUnit->setBuddy(m_pauseSeconds);
    auto *attemptRow = new QHBoxLayout;
    attemptRow->addWidget(m_gradeRecordings);
    attemptRow->addWidget(m_cutByMotion);
    attemptRow->addWidget(onsetLabel);
    attemptRow->addWidget(m_onsetSpeed);
    attemptRow->addWidget(pauseLabel);
    attemptRow->addWidget(m_pauseSeconds);
    attemptRow->addWidget(pauseUnit);
    attemptRow->addWidget(m_motion);
    attemptRow->addStretch(1);
    attemptRow->addWidget(m_gradeFile);

    // The last attempt.
    m_verdict = new QLabel(tr("No attempt yet."));
    m_verdict->setObjectName(QStringLiteral("practiceVerdict"));
    QFont big = m_verdict->font();
    big.setPointSizeF(big.pointSizeF() * 1.6);
    big.setBold(true);
    m_verdict->setFont(big);
    m_verdict->setWordWrap(true); // a long sign name must not widen the window
    describeControl(m_verdict, tr("Verdict of the attempt"),
                    tr("Correct, wrong sign (and the sign it looked like), close but not sure (the score reaches "
                       "the target's \"uncertain\" threshold, not its match threshold) or not recognised"),
                    verdictExplanation());
    m_details = new QLabel;
    m_details->setObjectName(QStringLiteral("practiceDetails"));
    m_details->setWordWrap(true);
    m_details->setTextInteractionFlags(Qt::TextSelectableByMouse);
    describeControl(m_details, tr("Score against the threshold"),
                    tr("The attempt's score against the target's references, the threshold a match needs and the "
                       "false-accept rate at that score"));
    m_nearest = new QLabel;
    m_nearest->setWordWrap(true);
    describeControl(m_nearest, tr("Nearest references"), tr("The library takes most similar to the attempt"));
    m_channels = makeResultTable({tr("Channel"), tr("Deviations"), tr("Difference"), tr("Usual spread")},
                                 QStringLiteral("practiceChannels"));
    describeControl(m_channels, tr("Channels that differed most"),
                    tr("How far each channel lay from the target's references, in their usual spread (1 = as far as "
                       "a reference usually lies)"));
    m_shownBox = new QGroupBox(tr("Last attempt"));
    m_shownBox->setObjectName(QStringLiteral("practiceShown"));
    auto *lastLayout = new QVBoxLayout(m_shownBox);
    lastLayout->addWidget(m_verdict);
    lastLayout->addWidget(m_details);
    lastLayout->addWidget(m_nearest);
    lastLayout->addWidget(m_channels, 1);

    // The session so far.
    m_table = makeResultTable(
        {tr("#"), tr("Attempt"), tr("Target"), tr("Verdict"), tr("Score"), tr("Threshold"), tr("Most different")},
        QStringLiteral("practiceAttempts"));
    describeControl(m_table, tr("Attempts of this session"),
                    tr("Every attempt graded since the session began; choose one to see its verdict and channels"));
    connect(m_table, &QTableWidget::currentCellChanged, this, [this](int row) {
        if (row >= 0 && row < int(m_attempts.size()))
            showAttempt(m_attempts[std::size_t(row)], row);
    });
    m_summary = new QLabel;
    m_summary->setObjectName(QStringLiteral("practiceSummary"));
    m_summary->setWordWrap(true); // so that the attempt's pane beside can be widened
    describeControl(m_summary, tr("Session summary"),
                    tr("Attempts, correct, wrong sign, close but not sure, not recognised"));
    m_exportCsv = new QPushButton(tr("E&xport CSV…"));
    describeControl(m_exportCsv, tr("Export CSV"), tr("One row per attempt, as motiondex-cli practice writes it"));
    m_saveReport = new QPushButton(tr("Save rep&ort (PDF)…"));
    describeControl(m_saveReport, tr("Save report"),
                    tr("The printable session report: summary, plots, a table per sign and per attempt"));
    m_history = new QLabel;
    m_history->setObjectName(QStringLiteral("practiceHistory"));
    m_history->setWordWrap(true);
    describeControl(m_history, tr("Earlier sessions"),
                    tr("The performer's earlier sessions kept in this library, the latest last; the session report "
                       "lists them all beside this one"));
    m_kept = new QLabel;
    m_kept->setObjectName(QStringLiteral("practiceKept"));
    m_kept->setWordWrap(true); // a long reason (a read-only server library) must not widen the window
    describeControl(m_kept, tr("Kept in the library"),
                    tr("Each session is saved in the library with its date and performer, after every attempt"));
    m_clear = new QPushButton(tr("&New session"));
    describeControl(m_clear, tr("New session"),
                    tr("Starts a new session; this one stays saved in the library (export it for a CSV or a report)"));
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_summary, 1);
    buttons->addWidget(m_clear);
    buttons->addWidget(m_exportCsv);
    buttons->addWidget(m_saveReport);
    auto *sessionBox = new QGroupBox(tr("This session"));
    auto *sessionLayout = new QVBoxLayout(sessionBox);
    sessionLayout->addWidget(m_table, 1);
    sessionLayout->addWidget(m_history);
    sessionLayout->addWidget(m_kept);
    sessionLayout->addLayout(buttons);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(targetRow);
    layout->addLayout(attemptRow);
    // The attempt's channel table needs its four columns; the user can move the split.
    auto *panes = new QSplitter(Qt::Horizontal);
    panes->setChildrenCollapsible(false);
    panes->addWidget(m_shownBox);
    panes->addWidget(sessionBox);
    panes->setStretchFactor(0, 2);
    panes->setStretchFactor(1, 3);
    panes->setSizes({500, 750});
    layout->addWidget(panes, 1);

    connect(m_random, &QPushButton::clicked, this, &PracticePanel::chooseRandomTarget);
    connect(m_lesson, &QComboBox::currentTextChanged, this, &PracticePanel::applyLesson);
    connect(m_target, &LabelCombo::labelsChanged, this, [this](int count) {
        m_random->setEnabled(count > 1);
        m_gradeFile->setEnabled(count > 0);
    });
    connect(m_gradeFile, &QPushButton::clicked, this, [this] {
        const QStringList files = chooseMotionFiles(this, tr("Grade attempt files"));
        if (!files.isEmpty())
            gradeFiles(files, LoadOptions{});
    });
    connect(m_clear, &QPushButton::clicked, this, &PracticePanel::clearAttempts);
    connect(m_exportCsv, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getSaveFileName(this, tr("Export the session"),
                                                          QStringLiteral("practice.csv"), tr("CSV (*.csv)"));
        if (!file.isEmpty())
            exportCsv(file);
    });
    connect(m_saveReport, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getSaveFileName(this, tr("Save the session report"),
                                                          QStringLiteral("practice.pdf"), tr("PDF (*.pdf)"));
        if (!file.isEmpty())
            saveReport(file);
    });
    connect(m_writer, &BackgroundWriter::finished, this, [this](const QString &error) {
        updateSummary();
        emit exportFinished(error.isEmpty(), error.isEmpty() ? tr("Written.") : error);
    });
    updateSummary();
}

void PracticePanel::setSession(LibrarySession *session)
{
    if (m_session)
        disconnect(m_session, nullptr, this, nullptr);
    m_session = session;
    m_pending.clear();
    clearAttempts(); // the attempts were graded against the other library's references
    if (session) {
        connect(session, &LibrarySession::attemptGraded, this, &PracticePanel::onGraded);
        connect(
            session, &LibrarySession::requestFinished, this, [this](quint64 request, bool ok, const QString &error) {
                if (request == m_keepRequest)
                    m_kept->setText(ok ? tr("Saved in the library (session of %1).")
                                             .arg(m_started.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")))
                                       : tr("Not saved in the library: %1").arg(error));
            });
        connect(session, &LibrarySession::lessonsChanged, this, &PracticePanel::listLessons);
        connect(session, &LibrarySession::practiceHistoryRead, this,
                [this](quint64 request, const PracticeHistory &history) {
                    if (request == m_historyRequest)
                        showHistory(history);
                });
    }
    m_target->setSession(session);
    listLessons();
}

void PracticePanel::readHistory()
{
    m_earlier.clear();
    m_history->clear();
    const QString performer = m_performer->text().trimmed();
    m_historyRequest = m_session && !performer.isEmpty() ? m_session->readPracticeHistory(performer, m_started) : 0;
}

void PracticePanel::showHistory(const PracticeHistory &history)
{
    m_earlier = history.sessions;
    const QString who = history.performer.trimmed();
    if (!history.error.isEmpty()) {
        m_history->setText(tr("The earlier sessions of %1 could not be read: %2").arg(who, history.error));
        return;
    }
    if (m_earlier.empty()) {
        m_history->setText(tr("No earlier session of %1 in this library.").arg(who));
        return;
    }
    constexpr std::size_t kShown = 3;
    QStringList latest;
    for (std::size_t i = m_earlier.size() > kShown ? m_earlier.size() - kShown : 0; i < m_earlier.size(); ++i) {
        const PracticeSessionSummary &s = m_earlier[i];
        latest << tr("%1: %2 of %3 correct")
                      .arg(s.started.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")))
                      .arg(s.outcomes.value(QStringLiteral("match")))
                      .arg(s.attempts);
    }
    m_history->setText(tr("%n earlier session(s) of %1 in this library: %2", nullptr, int(m_earlier.size()))
                           .arg(who, latest.join(QStringLiteral("; "))));
}

void PracticePanel::listLessons()
{
    const QStringList names = m_session ? m_session->lessonNames() : QStringList();
    const QString text = m_lesson->currentText();
    {
        const QSignalBlocker block(m_lesson);
        m_lesson->clear();
        m_lesson->addItems(names);
        m_lesson->setEditText(text); // what was typed or chosen stays
    }
    applyLesson();
}

QString PracticePanel::lessonName() const
{
    const QString text = m_lesson->currentText().trimmed();
    return m_session && m_session->lesson(text) ? text : QString();
}

void PracticePanel::applyLesson()
{
    const QString text = m_lesson->currentText().trimmed();
    const std::optional<Lesson> lesson = m_session ? m_session->lesson(text) : std::nullopt;
    m_target->setFilter(lesson ? QString() : text, lesson ? std::optional<QStringList>(lesson->labels) : std::nullopt);
    QString tip = tr("Targets: every sign of the library whose label begins with \"%1\"").arg(text);
    if (text.isEmpty())
        tip = tr("Targets: every sign of the library");
    if (lesson) {
        QStringList missing;
        for (const QString &label : lesson->labels)
            if (m_target->findText(label) < 0)
                missing << label;
        tip = tr("Targets: the %n sign(s) of the lesson \"%1\"", nullptr, int(lesson->labels.size())).arg(text);
        if (!missing.isEmpty())
            tip += tr("; without a take in the library: %1").arg(missing.join(QStringLiteral(", ")));
    }
    m_lesson->setToolTip(m_lesson->whatsThis() + QStringLiteral(".\n") + tip); // what it does, then what it holds now
}

QString PracticePanel::target() const
{
    return m_target->currentText();
}

bool PracticePanel::setTarget(const QString &label)
{
    return m_target->select(label);
}

bool PracticePanel::gradesRecordings() const
{
    return m_gradeRecordings->isChecked() && m_session && !target().isEmpty();
}

bool PracticePanel::cutsByMotion() const
{
    return gradesRecordings() && m_cutByMotion->isChecked();
}

SegmenterOptions PracticePanel::segmenterOptions() const
{
    SegmenterOptions o;
    const double ratio = o.offsetSpeed / o.onsetSpeed;
    o.onsetSpeed = m_onsetSpeed->value();
    o.offsetSpeed = ratio * o.onsetSpeed;
    o.quietSeconds = m_pauseSeconds->value();
    o.tailSeconds = std::min(o.tailSeconds, o.quietSeconds); // the tail is kept from the quiet end
    return o;
}

void PracticePanel::setCutSettings(double onsetSpeed, double pauseSeconds)
{
    m_onsetSpeed->setValue(onsetSpeed);
    m_pauseSeconds->setValue(pauseSeconds);
}

void PracticePanel::showMotion(bool moving)
{
    m_motion->setText(moving ? tr("<b>attempt under way…</b>") : tr("waiting for motion"));
}

void PracticePanel::chooseRandomTarget()
{
    const int count = m_target->count();
    if (count < 2)
        return;
    int next = int(QRandomGenerator::global()->bounded(count - 1));
    if (next >= m_target->currentIndex())
        ++next; // never the same sign twice in a row
    m_target->setCurrentIndex(next);
}

void PracticePanel::gradeFiles(const QStringList &files, const LoadOptions &options)
{
    if (!m_session || target().isEmpty())
        return;
    for (const QString &file : files)
        m_pending.insert(m_session->gradeAttempt(file, options, target()));
    m_verdict->setText(tr("Grading…"));
}

void PracticePanel::gradeTake(const Take &take, const QString &name)
{
    if (!m_session || target().isEmpty())
        return;
    m_pending.insert(m_session->gradeAttempt(take, name, target()));
    m_verdict->setText(tr("Grading…"));
}

void PracticePanel::onGraded(quint64 request, const PracticeAttempt &attempt)
{
    if (!m_pending.erase(request))
        return; // another panel's, or a session's before a New session
    m_attempts.push_back(attempt);
    appendRow(attempt);
    m_table->setCurrentCell(-1, -1); // so that choosing the attempt shown before shows it again
    showAttempt(attempt);
    updateSummary();
    keepSession();
    emit attemptGraded(attempt);
}

void PracticePanel::keepSession()
{
    if (m_session->isReadOnly()) {
        m_kept->setText(tr("Not saved in the library: %1").arg(m_session->readOnlyReason()));
        return;
    }
    // The whole session under one key, rewritten after each attempt: a session
    // ended by closing the window is kept up to its last attempt.
    const QDateTime now = QDateTime::currentDateTimeUtc();
    if (!m_started.isValid())
        m_started = now;
    m_kept->setText(tr("Saving in the library…"));
    m_keepRequest = m_session->saveRecords(
        practiceSessionRecords(m_attempts, m_performer->text().trimmed(), m_started, now, lessonName()));
}

void PracticePanel::showAttempt(const PracticeAttempt &a, int row)
{
    m_shownBox->setTitle(row < 0 ? tr("Last attempt") : tr("Attempt %1").arg(row + 1));
    const QString outcome = a.outcome();
    QString headline;
    if (outcome == QLatin1String("match"))
        headline = tr("Correct: %1").arg(a.target);
    else if (outcome == QLatin1String("wrong"))
        headline = tr("Wrong sign: it looked like %1").arg(QString::fromStdString(a.grade->matchedLabel));
    else if (outcome == QLatin1String("uncertain"))
        headline = tr("Close to %1, but not sure").arg(a.target);
    else if (outcome == QLatin1String("no-match"))
        headline = tr("Not recognised as %1").arg(a.target);
    else
        headline = tr("Not graded");
    m_verdict->setText(headline);
    QPalette palette = m_verdict->palette();
    palette.setColor(QPalette::WindowText, verdictColour(outcome));
    m_verdict->setPalette(palette);

    m_channels->setRowCount(0);
    if (!a.grade) {
        m_details->setText(a.reason);
        m_nearest->clear();
        return;
    }
    const Verdict &v = a.grade->targeted;
    const QString parts = verdictScoreParts(v);
    const QString score = QString::number(v.score, 'f', 3) + (parts.isEmpty() ? QString() : " (" + parts + ")");
    m_details->setText(
        tr("Score %1 against the threshold %2 of \"%3\" (%4); false-accept rate at this score %5%.")
            .arg(score)
            .arg(v.matchThreshold, 0, 'f', 3)
            .arg(a.target, verdictKindText(v.kind))
            .arg(100.0 * v.falseAcceptRate, 0, 'f', 1)
        + (v.kind == VerdictKind::Uncertain
               ? QLatin1Char(' ') + tr("\"Uncertain\" begins at %1.").arg(v.uncertainThreshold, 0, 'f', 3)
               : QString()));
    QStringList nearest;
    for (const Match &m : a.grade->nearest)
        nearest << (m.dtw ? tr("%1 (Ψ %2, DTW %3)")
                                .arg(QString::fromStdString(m.label))
                                .arg(m.psi, 0, 'f', 3)
                                .arg(*m.dtw, 0, 'f', 2)
                          : tr("%1 (Ψ %2)").arg(QString::fromStdString(m.label)).arg(m.psi, 0, 'f', 3));
    m_nearest->setText(tr("Nearest references: %1").arg(nearest.join(QStringLiteral(", "))));
    const int shown = std::min<int>(kChannelsShown, int(a.channels.size()));
    m_channels->setRowCount(shown);
    for (int r = 0; r < shown; ++r) {
        const ChannelDifference &c = a.channels[std::size_t(r)];
        m_channels->setItem(r, 0, resultCell(a.channelNames.value(r)));
        QTableWidgetItem *deviations = resultCell(QString::number(c.deviations, 'f', 2));
        QTableWidgetItem *spread = resultCell(QString::number(c.spread, 'g', 4));
        if (c.stillInReferences) {
            spread->setText(tr("%1 (still)").arg(QString::number(c.spread, 'g', 4)));
            for (QTableWidgetItem *item : {deviations, spread})
                item->setToolTip(
                    tr("The references hold this channel (nearly) still, so its deviations are "
                       "counted against a tenth of the median channel's spread instead"));
        }
        m_channels->setItem(r, 1, deviations);
        m_channels->setItem(r, 2, resultCell(QString::number(c.difference, 'g', 4)));
        m_channels->setItem(r, 3, spread);
    }
}

void PracticePanel::appendRow(const PracticeAttempt &a)
{
    const int row = m_table->rowCount();
    m_table->insertRow(row);
    QString verdict = verdictWords(a.outcome());
    if (a.grade && a.grade->outcome == PracticeOutcome::Wrong)
        verdict += QStringLiteral(" (%1)").arg(QString::fromStdString(a.grade->matchedLabel));
    QStringList off;
    for (int i = 0; i < std::min<int>(3, int(a.channelNames.size())); ++i)
        off << a.channelNames[i];
    const QStringList cells{QString::number(row + 1),
                            QFileInfo(a.file).fileName(),
                            a.target,
                            verdict,
                            a.grade ? QString::number(a.grade->targeted.score, 'f', 3) : QString(),
                            a.grade ? QString::number(a.grade->targeted.matchThreshold, 'f', 3) : QString(),
                            a.grade ? off.join(QStringLiteral(", ")) : a.reason};
    for (int c = 0; c < int(cells.size()); ++c) {
        QTableWidgetItem *item = resultCell(cells[c]);
        if (c == 3)
            item->setForeground(verdictColour(a.outcome()));
        m_table->setItem(row, c, item);
    }
    m_table->scrollToBottom();
}

void PracticePanel::updateSummary()
{
    const QMap<QString, int> n = outcomeCounts(m_attempts);
    m_summary->setText(
        tr("%n attempt(s): %1 correct, %2 wrong sign, %3 close but not sure, %4 not recognised, %5 not graded", nullptr,
           int(m_attempts.size()))
            .arg(n.value("match"))
            .arg(n.value("wrong"))
            .arg(n.value("uncertain"))
            .arg(n.value("no-match"))
            .arg(n.value("error")));
    const bool idle = !m_writer->isRunning();
    m_exportCsv->setEnabled(idle && !m_attempts.empty());
    m_saveReport->setEnabled(idle && !m_attempts.empty());
    m_clear->setEnabled(!m_attempts.empty());
}

void PracticePanel::clearAttempts()
{
    m_attempts.clear();
    m_pending.clear();
    m_started = {};
    m_keepRequest = 0;
    m_kept->clear();
    m_table->setRowCount(0);
    m_shownBox->setTitle(tr("Last attempt"));
    m_channels->setRowCount(0);
    m_verdict->setText(tr("No attempt yet."));
    m_verdict->setPalette(QPalette());
    m_details->clear();
    m_nearest->clear();
    updateSummary();
    readHistory(); // the session just ended is now an earlier one
}

void PracticePanel::writeInBackground(const QString &file, std::function<QString()> write)
{
    if (!m_writer->start(std::move(write))) {
        emit exportFinished(false, tr("%1: another export is still being written").arg(file));
        return;
    }
    updateSummary();
}

void PracticePanel::exportCsv(const QString &file)
{
    const QByteArray bytes = practiceCsv(m_attempts);
    writeInBackground(file, [file, bytes] { return BackgroundWriter::writeFile(file, bytes); });
}

void PracticePanel::saveReport(const QString &file)
{
    const report::PracticeReport printed = practiceReport(m_attempts, m_session ? m_session->displayName() : QString(),
                                                          m_performer->text().trimmed(), lessonName(), m_earlier);
    writeInBackground(file, [file, printed] {
        return report::writePdf(file, tr("Practice session"),
                                [&](QPagedPaintDevice &device) { report::paintPracticeReport(device, printed); });
    });
}

} // namespace motiondex
