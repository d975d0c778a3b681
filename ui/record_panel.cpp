// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "record_panel.h"

#include "capture_controller.h"
#include "library_session.h"
#include "live_plot.h"
#include "psi_bar_delegate.h"
#include "setting_names.h"
#include "widget_help.h"

#include <QAction>
#include <QComboBox>
#include <QCompleter>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QStringListModel>
#include <QTableView>
#include <QTime>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

namespace motiondex {

namespace {

// A query time: "0.0 ms" for a 30 µs query said it took nothing.
QString formatQueryTime(double ms)
{
    if (ms < 1.0)
        return QObject::tr("%1 µs").arg(std::max(1, int(std::lround(ms * 1000.0))));
    return QObject::tr("%1 ms").arg(ms, 0, 'f', 1);
}

QToolButton *buttonFor(QAction *action)
{
    auto *button = new QToolButton;
    button->setDefaultAction(action);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    return button;
}

} // namespace

QString describeVerdict(const Verdict &v)
{
    const QString label = QString::fromStdString(v.label).toHtmlEscaped();
    const QString target = QString::fromStdString(v.target).toHtmlEscaped();
    QString head;
    switch (v.kind) {
    case VerdictKind::Match:
        head = target.isEmpty() ? QObject::tr("<font color='#15803d'><b>Match: %1</b></font>").arg(label)
                                : QObject::tr("<font color='#15803d'><b>Yes, this was %1</b></font>").arg(target);
        break;
    case VerdictKind::Uncertain:
        head = QObject::tr("<font color='#a16207'><b>Uncertain</b></font>: it looks most like %1").arg(label);
        break;
    case VerdictKind::NoMatch:
        head = target.isEmpty() || label.isEmpty()
                   ? QObject::tr("<font color='#b91c1c'><b>No match</b></font>")
                   : QObject::tr("<font color='#b91c1c'><b>Not %1</b></font>").arg(target);
        break;
    }
    if (v.matchThreshold <= 0.0)
        return head + QStringLiteral("<br>") + QString::fromStdString(v.reason).toHtmlEscaped();
    const QString parts = verdictScoreParts(v);
    return head
           + QObject::tr("<br>score %1 (match needs %2; %3% of the library's wrong answers score this high)")
                 .arg(v.score, 0, 'f', 2)
                 .arg(v.matchThreshold, 0, 'f', 2)
                 .arg(100.0 * v.falseAcceptRate, 0, 'f', 1)
           + (parts.isEmpty() ? QString() : QStringLiteral("<br>") + parts.toHtmlEscaped());
}

RecordPanel::RecordPanel(CaptureController *capture, QAction *startAction, QAction *recordAction, QWidget *parent)
    : QWidget(parent)
    , m_capture(capture)
{
    m_sourceCombo = new QComboBox;
    m_sourceCombo->setObjectName(QStringLiteral("sourceCombo"));
    describeControl(m_sourceCombo, tr("Source"),
                    tr("Where live frames come from: a demo replay, a take file, or a connected HID glove; F5 "
                       "starts and stops it"),
                    tr("<p>The <b>source</b> of live frames. A <i>demo replay</i> plays a synthetic glove gesture "
                       "in a loop, as if a glove were moving; <i>Replay a take file…</i> asks for a file; a "
                       "connected HID glove appears here by itself when plugged in.</p><p>Start source (F5) starts "
                       "it; each new window of frames is matched against the library.</p>"));
    m_sourceStatus = new QLabel(tr("Source stopped."));
    m_sourceStatus->setObjectName(QStringLiteral("sourceStatus"));
    auto *sourceRow = new QHBoxLayout;
    sourceRow->addWidget(new QLabel(tr("Source:")));
    sourceRow->addWidget(m_sourceCombo, 1);
    sourceRow->addWidget(buttonFor(startAction));
    sourceRow->addWidget(buttonFor(recordAction));
    sourceRow->addWidget(m_sourceStatus, 1);
    connect(capture, &CaptureController::sourcesChanged, this, &RecordPanel::rebuildSources);
    rebuildSources();

    m_livePlot = new LivePlot;
    m_livePlot->setObjectName(QStringLiteral("livePlot"));
    m_livePlot->setTitle(tr("Live channels"));
    m_livePlot->describe(tr("live source"),
                         tr("<p>The newest seconds of the live source, one line per channel. Untick a channel in the "
                            "list to hide it.</p>"));
    connect(capture, &CaptureController::sourceStarted, this,
            [this](const QStringList &channels, double rate, const QString &title) {
                m_livePlot->setChannels(channels, rate);
                m_livePlot->setTitle(tr("Live: %1").arg(title));
            });
    connect(capture, &CaptureController::stateChanged, this,
            [this](bool, const QString &status) { m_sourceStatus->setText(status); });
    connect(capture, &CaptureController::framesArrived, this, [this](const std::vector<TimedFrame> &frames) {
        for (const TimedFrame &f : frames)
            m_livePlot->appendFrame(f.values.data(), int(f.values.size()));
    });
    connect(capture, &CaptureController::windowReady, this, [this](const Eigen::MatrixXd &window, qint64 newestNs) {
        Take live;
        live.frames = window;
        for (const QString &name : m_capture->channelNames())
            live.channelNames.push_back(name.toStdString());
        live.frameRate = m_capture->rate();
        sendQuery(std::move(live), tr("the live window"), newestNs);
    });
    connect(capture, &CaptureController::windowTooShort, this, [this](int frames, int needed) {
        showStatus(tr("Window shorter than %1 frames (%2 so far): no ranking yet.").arg(needed).arg(frames));
    });
    connect(capture, &CaptureController::recordingFinished, this, &RecordPanel::onRecordingFinished);

    // Matching.
    m_windowFrames = new QSpinBox;
    m_windowFrames->setObjectName(QStringLiteral("windowFrames"));
    m_windowFrames->setRange(CaptureController::kMinimumWindow, 5000);
    m_windowFrames->setValue(100);
    m_windowFrames->setSuffix(tr(" frames"));
    describeControl(
        m_windowFrames, tr("Live matching window"),
        tr("How many of the newest frames each live query uses; by default the library's typical take length."));
    connect(m_windowFrames, &QSpinBox::valueChanged, capture, &CaptureController::setWindowFrames);
    connect(m_windowFrames, &QSpinBox::editingFinished, this, [this] { m_windowFromLibrary = false; });
    capture->setWindowFrames(m_windowFrames->value());
    m_topK = new QSpinBox;
    m_topK->setObjectName(QStringLiteral("topK"));
    m_topK->setRange(1, 100);
    m_topK->setValue(5);
    describeControl(m_topK, tr("Matches shown"), tr("How many of the best matches the list shows (top k)"));
    m_mode = new QComboBox;
    m_mode->setObjectName(QStringLiteral("searchMode"));
    describeControl(m_mode, tr("Search mode"),
                    tr("How the library is searched: Exact gives the full scan's answer faster, Tree follows the "
                       "paper's single path (fastest, may miss), Full scan scores every take"));
    m_mode->addItem(tr("Exact (the full scan's answer)"), int(SearchMode::Exact));
    m_mode->addItem(tr("Tree (the paper's one-path search)"), int(SearchMode::Tree));
    m_mode->addItem(tr("Full scan"), int(SearchMode::Scan));
    m_target = new QComboBox;
    m_target->setObjectName(QStringLiteral("targetLabel"));
    describeControl(
        m_target, tr("Expected sign"),
        tr("Ask \"was this an attempt at this label?\": the verdict then compares with that label's references."),
        tr("<p><b>Expected</b>: with <i>any label</i> the verdict says which label the motion is most like. "
           "Choose a label (the sign a student was asked to perform) and the verdict answers \"was this that "
           "sign?\": <i>Yes, this was …</i>, <i>Uncertain</i> or <i>Not …</i>.</p>"));
    m_target->addItem(tr("any label"));
    m_matchView = new QTableView;
    m_matchView->setObjectName(QStringLiteral("matchTable"));
    m_matchView->setItemDelegateForColumn(MatchModel::Psi, new PsiBarDelegate(m_matchView));
    m_matchView->verticalHeader()->hide();
    m_matchView->setSelectionBehavior(QAbstractItemView::SelectRows);
    describeControl(m_matchView, tr("Best matches"),
                    tr("The library's takes most like the motion, best first. Ψ (0 to 1) compares the directions in "
                       "which two takes move (their singular vectors), weighted by how much of the motion each "
                       "direction carries: 1 is the same motion, lower is less alike."),
                    psiExplanation() + verdictExplanation());
    m_verdict = new QLabel(tr("No query yet."));
    m_verdict->setObjectName(QStringLiteral("verdictLabel"));
    m_verdict->setWordWrap(true);
    m_verdict->setTextFormat(Qt::RichText);
    m_verdict->setToolTip(
        tr("Match, uncertain or no match: the score compares the best label's Ψ with the best other label's; "
           "\"match needs\" is the threshold calibrated on this library"));
    m_verdict->setWhatsThis(verdictExplanation() + psiExplanation());
    m_verdict->setAccessibleName(tr("Verdict"));
    m_matchStatus = new QLabel(tr("Start a source or choose Match on a take."));
    m_matchStatus->setObjectName(QStringLiteral("matchStatus"));
    m_matchStatus->setWordWrap(true);
    m_statusThrottle = new QTimer(this);
    m_statusThrottle->setSingleShot(true);
    m_statusThrottle->setInterval(200);
    connect(m_statusThrottle, &QTimer::timeout, this, [this] {
        if (!m_pendingStatus.isEmpty())
            m_matchStatus->setText(std::exchange(m_pendingStatus, QString()));
    });
    auto *matchBox = new QGroupBox(tr("Live matching"));
    auto *matchForm = new QFormLayout(matchBox);
    matchForm->addRow(tr("Window"), m_windowFrames);
    matchForm->addRow(tr("Top k"), m_topK);
    matchForm->addRow(tr("Search"), m_mode);
    matchForm->addRow(tr("Expected"), m_target);
    matchForm->addRow(m_verdict);
    matchForm->addRow(m_matchView);
    m_viewMatch = new QPushButton(tr("View with the query in 3-D"));
    m_viewMatch->setObjectName(QStringLiteral("viewMatchWithQuery"));
    m_viewMatch->setEnabled(false);
    describeControl(m_viewMatch, tr("View the match with the query"),
                    tr("Plays the chosen match (the best one when none is chosen) beside the query, in step; "
                       "double-clicking a match does the same"));
    connect(m_viewMatch, &QPushButton::clicked, this, &RecordPanel::viewSelectedMatch);
    connect(m_matchView, &QTableView::doubleClicked, this, &RecordPanel::viewSelectedMatch);
    matchForm->addRow(m_viewMatch);
    matchForm->addRow(m_matchStatus);
    matchBox->setMinimumWidth(340);

    // Review of the last recording.
    m_reviewPlot = new LivePlot;
    m_reviewPlot->setObjectName(QStringLiteral("reviewPlot"));
    m_reviewPlot->setTitle(tr("Recorded take: drag the dashed lines to trim it"));
    m_reviewPlot->describe(tr("recorded take"),
                           tr("<p>The last recording, whole. Drag the two dashed lines (or set the <i>Trim from</i> "
                              "and <i>to</i> frames) to cut off what is not the motion before you enroll it.</p>"));
    m_trimStart = new QSpinBox;
    m_trimStart->setObjectName(QStringLiteral("trimStart"));
    describeControl(m_trimStart, tr("Trim from frame"),
                    tr("The first frame of the recording that is kept; the left dashed line in the plot"));
    m_trimEnd = new QSpinBox;
    m_trimEnd->setObjectName(QStringLiteral("trimEnd"));
    describeControl(m_trimEnd, tr("Trim to frame"),
                    tr("The last frame of the recording that is kept; the right dashed line in the plot"));
    for (QSpinBox *s : {m_trimStart, m_trimEnd}) {
        s->setRange(0, 0);
        s->setSuffix(tr(" frames"));
        connect(s, &QSpinBox::valueChanged, this, &RecordPanel::updateReviewTrim);
    }
    // Dragging a marker on the plot moves the spin box, which moves the marker back into agreement.
    connect(m_reviewPlot, &LivePlot::trimDragged, this, [this](int first, int last) {
        m_trimStart->setValue(first);
        m_trimEnd->setValue(last);
    });
    m_labelEdit = new QLineEdit;
    m_labelEdit->setObjectName(QStringLiteral("labelEdit"));
    m_labelEdit->setPlaceholderText(tr("label, e.g. wave"));
    describeControl(m_labelEdit, tr("Label of the recording"),
                    tr("The label the recording is enrolled under, e.g. the sign it shows; the library's labels are "
                       "offered as you type"));
    m_labelEdit->setCompleter(new QCompleter(new QStringListModel(this), this));
    m_performerEdit = new QLineEdit;
    m_performerEdit->setObjectName(QStringLiteral("performerEdit"));
    m_performerEdit->setPlaceholderText(tr("performer"));
    describeControl(m_performerEdit, tr("Performer of the recording"),
                    tr("Who performed it (optional): a student's or patient's name or code"));
    m_enrollAction = new QAction(tr("Enroll"), this);
    m_enrollAction->setObjectName(QStringLiteral("enrollAction"));
    m_enrollAction->setToolTip(tr("Store the trimmed recording in the library under its label"));
    m_enrollAction->setEnabled(false);
    connect(m_enrollAction, &QAction::triggered, this, &RecordPanel::enrollReview);
    auto *enrollButton = new QPushButton(tr("Enroll"));
    enrollButton->setObjectName(QStringLiteral("enrollButton"));
    enrollButton->setEnabled(false);
    describeControl(enrollButton, tr("Enroll"),
                    tr("Store the trimmed recording in the library under its label (Edit ▸ Undo takes it back)"),
                    tr("<p><b>Enroll</b> stores the trimmed recording in the library as a reference take of its "
                       "label; the index is rebuilt in the background and the take is found by the next "
                       "queries.</p>"));
    connect(m_enrollAction, &QAction::changed, enrollButton,
            [this, enrollButton] { enrollButton->setEnabled(m_enrollAction->isEnabled()); });
    connect(enrollButton, &QPushButton::clicked, m_enrollAction, &QAction::trigger);
    auto *matchReview = new QPushButton(tr("Match"));
    matchReview->setObjectName(QStringLiteral("matchReview"));
    describeControl(matchReview, tr("Match the recording"),
                    tr("Match the trimmed recording against the library; the verdict and the list on the right "
                       "show the answer"));
    connect(matchReview, &QPushButton::clicked, this, [this] {
        if (m_hasReview) {
            const int a = m_trimStart->value(), b = m_trimEnd->value();
            Take trimmed = m_review;
            trimmed.frames = m_review.frames.middleRows(a, std::max(1, b - a + 1)).eval();
            trimmed.source.clear(); // the player draws the trimmed frames, not the whole file again
            matchTake(trimmed, tr("the recording"));
        }
    });
    m_reviewStatus = new QLabel(tr("Record a take to review it here."));
    m_reviewStatus->setObjectName(QStringLiteral("reviewStatus"));
    auto *reviewRow = new QHBoxLayout;
    reviewRow->addWidget(new QLabel(tr("Trim from")));
    reviewRow->addWidget(m_trimStart);
    reviewRow->addWidget(new QLabel(tr("to")));
    reviewRow->addWidget(m_trimEnd);
    reviewRow->addWidget(m_labelEdit, 1);
    reviewRow->addWidget(m_performerEdit, 1);
    reviewRow->addWidget(matchReview);
    reviewRow->addWidget(enrollButton);
    auto *review = new QWidget;
    auto *reviewLayout = new QVBoxLayout(review);
    reviewLayout->setContentsMargins(0, 0, 0, 0);
    reviewLayout->addWidget(m_reviewPlot, 1);
    reviewLayout->addLayout(reviewRow);
    reviewLayout->addWidget(m_reviewStatus);

    auto *plots = new QSplitter(Qt::Vertical);
    plots->addWidget(m_livePlot);
    plots->addWidget(review);
    auto *split = new QSplitter(Qt::Horizontal);
    split->setObjectName(QStringLiteral("recordSplitter"));
    split->addWidget(plots);
    split->addWidget(matchBox);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 1);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(sourceRow);
    layout->addWidget(split, 1);
}

void RecordPanel::rebuildSources()
{
    // The choice survives a hot-plug rescan; the first time, the first entry (a demo replay).
    const bool chosen = m_sourceCombo->count() > 0;
    const QString current = m_sourceCombo->currentData().toString();
    const QSignalBlocker block(m_sourceCombo);
    m_sourceCombo->clear();
    for (const auto &item : m_capture->sources())
        m_sourceCombo->addItem(item.title, item.key);
    const int index = chosen ? m_sourceCombo->findData(current) : -1;
    m_sourceCombo->setCurrentIndex(index >= 0 ? index : 0);
}

QString RecordPanel::selectedSourceKey() const
{
    return m_sourceCombo->currentData().toString();
}

QueryOptions RecordPanel::queryOptions() const
{
    QueryOptions options;
    options.topK = m_topK->value();
    options.mode = SearchMode(m_mode->currentData().toInt());
    if (m_target->currentIndex() > 0)
        options.targetLabel = m_target->currentText().toStdString();
    return options;
}

void RecordPanel::setSession(LibrarySession *session)
{
    if (m_session)
        disconnect(m_session, nullptr, this, nullptr);
    m_session = session;
    m_matchView->setModel(session ? session->matches() : nullptr);
    if (session) {
        auto *header = m_matchView->horizontalHeader();
        header->setSectionResizeMode(MatchModel::Psi, QHeaderView::Stretch);
        header->setSectionResizeMode(MatchModel::Rank, QHeaderView::ResizeToContents);
        header->setSectionResizeMode(MatchModel::Label, QHeaderView::ResizeToContents);
        header->setSectionResizeMode(MatchModel::Dtw, QHeaderView::ResizeToContents);
        header->setSectionResizeMode(MatchModel::Take, QHeaderView::ResizeToContents);
        connect(session, &LibrarySession::queryFinished, this, &RecordPanel::onQueryFinished);
        connect(session->takes(), &TakeTableModel::labelsChanged, this, &RecordPanel::updateLabels);
        connect(session, &LibrarySession::indexChanged, this, [this] {
            const int typical = m_session->takes()->typicalFrames();
            if (m_windowFromLibrary && typical > 0)
                m_windowFrames->setValue(std::max(typical, CaptureController::kMinimumWindow));
        });
    }
    m_sentQuery = m_shownQuery = Take{}; // another library's matches are not this query's
    m_viewMatch->setEnabled(false);
    m_verdict->setText(tr("No query yet."));
    m_matchStatus->setText(tr("Start a source or choose Match on a take."));
    updateLabels();
}

void RecordPanel::updateLabels()
{
    const QStringList labels = m_session ? m_session->takes()->labels() : QStringList();
    if (auto *model = qobject_cast<QStringListModel *>(m_labelEdit->completer()->model()))
        model->setStringList(labels);
    const QString current = m_target->currentIndex() > 0 ? m_target->currentText() : QString();
    const QSignalBlocker block(m_target);
    m_target->clear();
    m_target->addItem(tr("any label"));
    m_target->addItems(labels);
    const int index = current.isEmpty() ? 0 : m_target->findText(current);
    m_target->setCurrentIndex(std::max(0, index));
}

void RecordPanel::matchTake(const Take &query, const QString &what)
{
    if (m_session)
        showStatus(tr("Matching %1…").arg(what));
    sendQuery(query, what, 0);
}

void RecordPanel::sendQuery(Take query, const QString &what, qint64 newestSampleNs)
{
    if (!m_session)
        return;
    QueryOptions options = queryOptions();
    options.dtwInVerdict = newestSampleNs == 0; // a live window is not aligned with a sign's start
    m_session->query(query.frames, options, newestSampleNs);
    query.label = tr("query (%1)").arg(what).toStdString();
    m_sentQuery = std::move(query);
}

void RecordPanel::viewSelectedMatch()
{
    const QModelIndex current = m_matchView->currentIndex();
    const int row = current.isValid() ? current.row() : 0; // the best match when none is chosen
    const auto &matches = m_session ? m_session->matches()->matches() : std::vector<Match>{};
    if (row < int(matches.size()) && m_shownQuery.frames.rows() > 0)
        emit viewWithQueryRequested(m_shownQuery, matches[std::size_t(row)].id);
}

void RecordPanel::showStatus(const QString &text)
{
    // Word-wrapped labels re-lay out the page on every change: at most 5 a second.
    m_pendingStatus = text;
    if (!m_statusThrottle->isActive()) {
        m_matchStatus->setText(std::exchange(m_pendingStatus, QString()));
        m_statusThrottle->start();
    }
}

void RecordPanel::onQueryFinished(const QueryOutcome &outcome)
{
    const QString time = QTime::currentTime().toString(QStringLiteral("HH:mm:ss.zzz"));
    if (!outcome.hasResult()) {
        m_viewMatch->setEnabled(false);
        if (outcome.motionRefused) {
            m_verdict->setText(
                tr("<font color='#b91c1c'><b>No match</b></font><br>%1").arg(outcome.error.toHtmlEscaped()));
            showStatus(tr("Updated %1 · not ranked").arg(time));
        } else {
            m_verdict->setText(tr("<b>No ranking</b>"));
            showStatus(outcome.error);
        }
        return;
    }
    // Live queries may be coalesced, so this is the newest query sent: for a live
    // source a window a few frames newer than the one ranked.
    m_shownQuery = m_sentQuery;
    m_viewMatch->setEnabled(!outcome.result.matches.empty());
    m_verdict->setText(describeVerdict(outcome.result.verdict));
    const QueryResult &r = outcome.result;
    const SearchStats &s = r.search;
    showStatus(tr("Updated %1 · %2 of %3 takes Ψ-scored (%4 search) · query %5")
                   .arg(time)
                   .arg(s.psiEvaluated)
                   .arg(s.libraryTakes)
                   .arg(searchModeText(s.mode))
                   .arg(formatQueryTime(outcome.elapsedMs))
               + (r.dtwChangedFirst()
                      ? tr(" · DTW put \"%1\" before Ψ's \"%2\"")
                            .arg(QString::fromStdString(r.matches.front().label), QString::fromStdString(r.psiTopLabel))
                      : QString()));
}

void RecordPanel::onRecordingFinished(const Take &take)
{
    m_review = take;
    m_hasReview = true;
    const int last = int(m_review.frames.rows()) - 1;
    m_trimStart->setRange(0, last);
    m_trimEnd->setRange(0, last);
    m_trimStart->setValue(0);
    m_trimEnd->setValue(last);
    QStringList names;
    for (const auto &n : take.channelNames)
        names << QString::fromStdString(n);
    m_reviewPlot->setChannels(names, take.frameRate);
    m_reviewPlot->showTake(m_review.frames, take.frameRate);
    updateReviewTrim();
    m_enrollAction->setEnabled(true);
    m_reviewStatus->setText(tr("Recorded %1 frames (%2 s). Trim, label and enroll it.")
                                .arg(last + 1)
                                .arg((last + 1) / std::max(1.0, take.frameRate), 0, 'f', 2));
}

void RecordPanel::updateReviewTrim()
{
    if (!m_hasReview)
        return;
    if (m_trimEnd->value() < m_trimStart->value())
        m_trimEnd->setValue(m_trimStart->value());
    m_reviewPlot->setTrim(m_trimStart->value(), m_trimEnd->value());
}

void RecordPanel::enrollReview()
{
    if (!m_hasReview || !m_session)
        return;
    const QString label = m_labelEdit->text().trimmed();
    if (label.isEmpty()) {
        m_reviewStatus->setText(tr("Give the take a label before enrolling it."));
        m_labelEdit->setFocus();
        return;
    }
    Take take = m_review;
    const int a = m_trimStart->value(), b = m_trimEnd->value();
    take.frames = m_review.frames.middleRows(a, b - a + 1).eval();
    take.label = label.toStdString();
    take.performer = m_performerEdit->text().trimmed().toStdString();
    const QString done = tr("Enrolled \"%1\" (%2 frames).").arg(label).arg(take.frames.rows());
    m_hasReview = false;
    m_enrollAction->setEnabled(false);
    m_reviewStatus->setText(done);
    emit enrollRequested(take);
}

} // namespace motiondex
