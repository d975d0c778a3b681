// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "comparison_panel.h"

#include "result_table.h"

#include "background_writer.h"
#include "chart_format.h"
#include "label_combo.h"
#include "library_session.h"
#include "motion_file_dialog.h"
#include "pdf_report.h"
#include "setting_names.h"
#include "widget_help.h"

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <numeric>

namespace motiondex {

namespace {

// Within the references' usual spread, up to twice it, beyond (as the printed profile).
QColor deviationColour(double deviations)
{
    if (deviations <= 1.0)
        return QColor(0x1e, 0x7a, 0x34);
    if (deviations <= 2.0)
        return QColor(0x9a, 0x5b, 0x00);
    return QColor(0xb0, 0x2a, 0x1e);
}

} // namespace

ComparisonPanel::ComparisonPanel(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("comparisonPanel"));
    m_writer = new BackgroundWriter(this);

    // Mnemonics: none of the tabs' (L, R, P, M, T, U) or the menus' (F, E, C, I, V, H).
    m_label = new LabelCombo;
    m_label->setObjectName(QStringLiteral("comparisonReferences"));
    describeControl(
        m_label, tr("References"),
        tr("The label of the reference takes the recording is compared with (a patient's reference walks)"));
    m_window = new QSpinBox;
    m_window->setObjectName(QStringLiteral("comparisonWindow"));
    m_window->setRange(0, 100000);
    m_window->setValue(kLibraryWindow);
    m_window->setSpecialValueText(tr("whole recording"));
    m_window->setSuffix(tr(" frames"));
    describeControl(
        m_window, tr("Window"),
        tr("The recording is judged in windows of this many frames (0: as a whole), as the CLI's --window"));
    m_hop = new QSpinBox;
    m_hop->setObjectName(QStringLiteral("comparisonHop"));
    m_hop->setRange(1, 100000);
    m_hop->setValue(kLibraryWindow / 2);
    m_hop->setSuffix(tr(" frames"));
    describeControl(m_hop, tr("Hop"), tr("Frames between the starts of two windows"));
    m_cycles = new QCheckBox(tr("By gait c&ycle"));
    m_cycles->setObjectName(QStringLiteral("comparisonByCycle"));
    describeControl(m_cycles, tr("By gait cycle"),
                    tr("The recording is cut into its strides, where it repeats like a walk, and judged stride by "
                       "stride instead of in windows, as the CLI's --cycles"));
    // A hop means something only between windows: not for strides or a whole recording.
    auto enableCut = [this] {
        m_window->setEnabled(!m_cycles->isChecked());
        m_hop->setEnabled(!m_cycles->isChecked() && m_window->value() > 0);
    };
    connect(m_cycles, &QCheckBox::toggled, this, enableCut);
    connect(m_window, &QSpinBox::valueChanged, this, enableCut);
    for (QSpinBox *box : {m_window, m_hop})
        connect(box, &QSpinBox::editingFinished, this, [this] { m_windowFromLibrary = false; });
    auto *labelText = new QLabel(tr("Refere&nces:"));
    labelText->setBuddy(m_label);
    auto *windowText = new QLabel(tr("&Window:"));
    windowText->setBuddy(m_window);
    auto *hopText = new QLabel(tr("Hop:"));
    hopText->setBuddy(m_hop);
    auto *top = new QHBoxLayout;
    top->addWidget(labelText);
    top->addWidget(m_label, 2);
    top->addSpacing(12);
    top->addWidget(windowText);
    top->addWidget(m_window);
    top->addWidget(hopText);
    top->addWidget(m_hop);
    top->addWidget(m_cycles);
    top->addStretch(1);

    m_compareRecordings = new QCheckBox(tr("Compare each recording made on this tab"));
    m_compareRecordings->setChecked(true);
    describeControl(m_compareRecordings, tr("Compare recordings"),
                    tr("A recording made while this tab is shown (Capture ▸ Record) is compared with the references"));
    m_compareFile = new QPushButton(tr("Compare a recordin&g file…"));
    describeControl(m_compareFile, tr("Compare a recording file"),
                    tr("Compares a take file (a walk recorded elsewhere) with the references"));
    auto *second = new QHBoxLayout;
    second->addWidget(m_compareRecordings);
    second->addStretch(1);
    second->addWidget(m_compareFile);

    m_summary = new QLabel(tr("No comparison yet."));
    m_summary->setObjectName(QStringLiteral("comparisonSummary"));
    m_summary->setWordWrap(true);
    QFont bold = m_summary->font();
    bold.setBold(true);
    m_summary->setFont(bold);
    describeControl(m_summary, tr("Comparison summary"),
                    tr("The recording, its references, and how many windows moved like them"), verdictExplanation());

    m_calibration = new QLabel;
    m_calibration->setObjectName(QStringLiteral("comparisonCalibration"));
    m_calibration->setWordWrap(true);
    describeControl(m_calibration, tr("How the windows are judged"),
                    tr("The windows' thresholds are calibrated on windows of the same length cut from the library's "
                       "other takes; the share of the references' own windows that reach them says what a new "
                       "recording of the same person may expect"));

    m_chart = new QChart;
    m_chart->setTitle(tr("Score of each window against the references"));
    m_chart->legend()->setAlignment(Qt::AlignBottom);
    auto *view = new QChartView(m_chart);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumHeight(220);
    describeControl(view, tr("Score over time"),
                    tr("Each window's score against the references, and the threshold a match needs (dashed)"));

    m_channels = makeResultTable({tr("Channel"), tr("Deviations"), tr("Difference"), tr("Usual spread")},
                                 QStringLiteral("comparisonChannels"));
    describeControl(m_channels, tr("Difference profile"),
                    tr("Each channel, most different first: how far its level and range (mean and standard deviation) "
                       "lie from the references', in its own units and in the references' usual spread"));

    m_trend = makeResultTable({tr("When"), tr("Matched"), tr("Median deviations"), tr("Recording")},
                              QStringLiteral("comparisonTrend"));
    // The recording's name is elided (its tooltip has the path): the counts and deviations stay in view.
    m_trend->horizontalHeader()->setSectionResizeMode(3, QHeaderView::Stretch);
    describeControl(m_trend, tr("Trend"),
                    tr("The earlier comparisons with these references, kept in the library, oldest first, and this "
                       "one last: how many windows moved like the references, and the profile's median deviations"));
    m_history = new QLabel;
    m_history->setObjectName(QStringLiteral("comparisonHistory"));
    m_history->setWordWrap(true);

    m_exportCsv = new QPushButton(tr("E&xport CSV…"));
    describeControl(m_exportCsv, tr("Export CSV"),
                    tr("The profile, one row per channel, as motiondex-cli compare "
                       "writes it"));
    m_saveReport = new QPushButton(tr("Save rep&ort (PDF)…"));
    describeControl(m_saveReport, tr("Save report"),
                    tr("The printable report: verdicts, the score over time and the difference profile"));
    auto *buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(m_exportCsv);
    buttons->addWidget(m_saveReport);

    auto *chartBox = new QGroupBox(tr("Verdict over time"));
    auto *chartLayout = new QVBoxLayout(chartBox);
    chartLayout->addWidget(m_summary);
    chartLayout->addWidget(m_calibration);
    chartLayout->addWidget(view, 1);
    auto *profileBox = new QGroupBox(tr("Difference profile"));
    auto *profileLayout = new QVBoxLayout(profileBox);
    profileLayout->addWidget(m_channels, 2);
    auto *trendTitle = new QLabel(tr("Trend over this patient's comparisons:"));
    trendTitle->setBuddy(m_trend);
    profileLayout->addWidget(trendTitle);
    profileLayout->addWidget(m_trend, 1);
    profileLayout->addWidget(m_history);
    // Half and half at first: the trend's four columns need the room; the user can move the split.
    auto *panes = new QSplitter(Qt::Horizontal);
    panes->setChildrenCollapsible(false);
    panes->addWidget(chartBox);
    panes->addWidget(profileBox);
    panes->setStretchFactor(0, 1);
    panes->setStretchFactor(1, 1);
    panes->setSizes({600, 600});
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addLayout(second);
    layout->addWidget(panes, 1);
    layout->addLayout(buttons);

    connect(m_label, &LabelCombo::labelsChanged, this, [this](int count) { m_compareFile->setEnabled(count > 0); });
    connect(m_compareFile, &QPushButton::clicked, this, [this] {
        const QString file = chooseMotionFile(this, tr("Compare a recording"));
        if (!file.isEmpty())
            compareFile(file, LoadOptions{});
    });
    connect(m_exportCsv, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getSaveFileName(this, tr("Export the profile"), QStringLiteral("profile.csv"),
                                                          tr("CSV (*.csv)"));
        if (!file.isEmpty())
            exportCsv(file);
    });
    connect(m_saveReport, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getSaveFileName(this, tr("Save the comparison report"),
                                                          QStringLiteral("comparison.pdf"), tr("PDF (*.pdf)"));
        if (!file.isEmpty())
            saveReport(file);
    });
    connect(m_writer, &BackgroundWriter::finished, this, [this](const QString &error) {
        updateButtons();
        emit exportFinished(error.isEmpty(), error.isEmpty() ? tr("Written.") : error);
    });
    updateButtons();
}

void ComparisonPanel::setSession(LibrarySession *session)
{
    if (m_session)
        disconnect(m_session, nullptr, this, nullptr);
    m_session = session;
    m_request = 0;
    m_comparison.reset(); // it was made against the other library's references
    m_summary->setText(tr("No comparison yet."));
    m_calibration->clear();
    m_history->clear();
    m_trend->setRowCount(0);
    clearChart(m_chart);
    m_channels->setRowCount(0);
    if (session) {
        connect(session, &LibrarySession::compared, this, &ComparisonPanel::onCompared);
        connect(session, &LibrarySession::indexChanged, this, &ComparisonPanel::followLibrary);
    }
    m_label->setSession(session);
    updateButtons();
}

QString ComparisonPanel::referenceLabel() const
{
    return m_label->currentText();
}

bool ComparisonPanel::setReferenceLabel(const QString &label)
{
    return m_label->select(label);
}

void ComparisonPanel::followLibrary()
{
    // A sign library's takes (about 55 frames) are shorter than two windows: a
    // student's attempt is compared whole. A walk of thousands of frames is cut.
    const int typical = m_session ? m_session->takes()->typicalFrames() : 0;
    if (!m_windowFromLibrary || typical <= 0)
        return;
    m_window->setValue(typical >= 2 * kLibraryWindow ? kLibraryWindow : 0);
    m_hop->setValue(kLibraryWindow / 2);
}

void ComparisonPanel::setWindow(int window, int hop)
{
    m_windowFromLibrary = false;
    m_cycles->setChecked(false);
    m_window->setValue(window);
    m_hop->setValue(hop);
}

bool ComparisonPanel::comparesRecordings() const
{
    return m_compareRecordings->isChecked() && m_session && !referenceLabel().isEmpty();
}

ComparisonQuestion ComparisonPanel::question() const
{
    // Every comparison made here is kept: the trend is built from them.
    return {referenceLabel(), m_window->value(), m_hop->value(), true, m_cycles->isChecked()};
}

void ComparisonPanel::compareFile(const QString &file, const LoadOptions &options)
{
    if (!m_session || referenceLabel().isEmpty())
        return;
    m_request = m_session->compareRecording(file, options, question());
    m_summary->setText(tr("Comparing %1…").arg(QFileInfo(file).fileName()));
}

void ComparisonPanel::compareTake(const Take &take, const QString &name)
{
    if (!m_session || referenceLabel().isEmpty())
        return;
    m_request = m_session->compareRecording(take, name, question());
    m_summary->setText(tr("Comparing %1…").arg(name));
}

void ComparisonPanel::onCompared(quint64 request, const Comparison &comparison)
{
    if (request != m_request)
        return; // an older request's (a newer one replaced it), or another panel's
    m_comparison = comparison;
    display(comparison);
    updateButtons();
    emit compared(comparison);
}

void ComparisonPanel::display(const Comparison &c)
{
    clearChart(m_chart);
    m_channels->setRowCount(0);
    m_calibration->setText(c.calibrationNote);
    m_history->setText(c.historyNote);
    showTrend(c);
    if (!c.error.isEmpty()) {
        m_summary->setText(tr("Not compared: %1").arg(c.error));
        return;
    }
    const QString take = QFileInfo(c.take).fileName();
    if (c.windows.size() == 1)
        m_summary->setText(
            tr("%1 against %n reference take(s) labelled \"%2\": %3 (score %4, threshold %5)", nullptr, c.references)
                .arg(take, c.referenceLabel, verdictKindText(c.windows.front().verdict.kind))
                .arg(c.windows.front().verdict.score, 0, 'f', 3)
                .arg(c.windows.front().verdict.matchThreshold, 0, 'f', 3));
    else
        m_summary->setText((c.gaitCycles ? tr("%1 against %n reference take(s) labelled \"%2\": %3 stride(s), %4 "
                                              "match, %5 uncertain, %6 no match",
                                              nullptr, c.references)
                                         : tr("%1 against %n reference take(s) labelled \"%2\": %3 window(s), %4 "
                                              "match, %5 uncertain, %6 no match",
                                              nullptr, c.references))
                               .arg(take, c.referenceLabel)
                               .arg(c.windows.size())
                               .arg(c.count(VerdictKind::Match))
                               .arg(c.count(VerdictKind::Uncertain))
                               .arg(c.count(VerdictKind::NoMatch)));

    auto *score = new QLineSeries;
    score->setName(tr("score"));
    auto *threshold = new QLineSeries;
    threshold->setName(tr("match threshold"));
    QPen dashed(QColor(0xb0, 0x2a, 0x1e));
    dashed.setStyle(Qt::DashLine);
    dashed.setWidthF(1.5);
    threshold->setPen(dashed);
    double low = 0.0, high = 1.0;
    for (const ComparisonWindow &w : c.windows) {
        score->append(w.firstFrame, w.verdict.score);
        threshold->append(w.firstFrame, w.verdict.matchThreshold);
        low = std::min({low, w.verdict.score, w.verdict.matchThreshold});
        high = std::max({high, w.verdict.score, w.verdict.matchThreshold});
    }
    if (c.windows.size() == 1) { // one point: a flat line across the recording
        score->append(c.windows.front().lastFrame, c.windows.front().verdict.score);
        threshold->append(c.windows.front().lastFrame, c.windows.front().verdict.matchThreshold);
    }
    m_chart->addSeries(score);
    m_chart->addSeries(threshold);
    auto *x = new QValueAxis;
    const bool whole = !c.gaitCycles && c.window == 0; // one verdict, drawn across the recording
    m_chart->setTitle(whole          ? tr("Score of the whole recording against the references")
                      : c.gaitCycles ? tr("Score of each stride against the references")
                                     : tr("Score of each window against the references"));
    x->setTitleText(whole          ? tr("frame")
                    : c.gaitCycles ? tr("first frame of the stride")
                                   : tr("first frame of the window"));
    x->setLabelFormat(QStringLiteral("%d"));
    x->setRange(c.windows.front().firstFrame, std::max(c.windows.back().firstFrame, c.windows.front().lastFrame));
    auto *y = new QValueAxis;
    y->setTitleText(tr("score"));
    y->setRange(low, high * 1.05);
    m_chart->addAxis(x, Qt::AlignBottom);
    m_chart->addAxis(y, Qt::AlignLeft);
    for (QLineSeries *s : {score, threshold}) {
        s->attachAxis(x);
        s->attachAxis(y);
    }

    std::vector<std::size_t> order(c.profile.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return c.profile[a].deviations > c.profile[b].deviations; });
    m_channels->setRowCount(int(order.size()));
    for (int r = 0; r < int(order.size()); ++r) {
        const ChannelDifference &d = c.profile[order[std::size_t(r)]];
        m_channels->setItem(r, 0, resultCell(c.channelNames.value(int(order[std::size_t(r)]))));
        QTableWidgetItem *deviations = resultCell(QString::number(d.deviations, 'f', 2));
        deviations->setForeground(deviationColour(d.deviations));
        m_channels->setItem(r, 1, deviations);
        m_channels->setItem(r, 2, resultCell(QString::number(d.difference, 'g', 4)));
        m_channels->setItem(r, 3, resultCell(QString::number(d.spread, 'g', 4)));
    }
}

QString ComparisonPanel::matchedText(const ComparisonSummary &s)
{
    if (s.isWholeRecording())
        return s.matched ? tr("whole recording: match") : tr("whole recording: not a match");
    return (s.gaitCycles ? tr("%1 of %2 strides (%3%)") : tr("%1 of %2 windows (%3%)"))
        .arg(s.matched)
        .arg(s.windows)
        .arg(100.0 * s.matchedShare(), 0, 'f', 0);
}

// The earlier comparisons with these references, then this one ("now"); a
// refused comparison adds no row, but the earlier ones stay listed.
void ComparisonPanel::showTrend(const Comparison &c)
{
    const bool refused = !c.error.isEmpty();
    const std::vector<ComparisonSummary> trend = refused ? c.history : c.trend(QDateTime::currentDateTimeUtc());
    m_trend->setRowCount(0);
    m_trend->setRowCount(int(trend.size()));
    for (int r = 0; r < int(trend.size()); ++r) {
        const ComparisonSummary &s = trend[std::size_t(r)];
        const bool current = !refused && r + 1 == int(trend.size());
        m_trend->setItem(
            r, 0, resultCell(current ? tr("now") : s.when.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"))));
        m_trend->setItem(r, 1, resultCell(matchedText(s)));
        QTableWidgetItem *deviations = resultCell(QString::number(s.medianDeviations, 'f', 2));
        deviations->setForeground(deviationColour(s.medianDeviations));
        m_trend->setItem(r, 2, deviations);
        QTableWidgetItem *recording = resultCell(QFileInfo(s.take).fileName());
        recording->setToolTip(s.take);
        m_trend->setItem(r, 3, recording);
    }
    m_trend->scrollToBottom();
}

void ComparisonPanel::updateButtons()
{
    const bool ready = !m_writer->isRunning() && m_comparison && m_comparison->error.isEmpty();
    m_exportCsv->setEnabled(ready);
    m_saveReport->setEnabled(ready);
}

void ComparisonPanel::writeInBackground(const QString &file, std::function<QString()> write)
{
    if (!m_comparison || !m_comparison->error.isEmpty()) {
        emit exportFinished(false, tr("%1: there is no comparison to write yet").arg(file));
        return;
    }
    if (!m_writer->start(std::move(write))) {
        emit exportFinished(false, tr("%1: another export is still being written").arg(file));
        return;
    }
    updateButtons();
}

void ComparisonPanel::exportCsv(const QString &file)
{
    const QByteArray bytes = m_comparison ? comparisonCsv(*m_comparison) : QByteArray();
    writeInBackground(file, [file, bytes] { return BackgroundWriter::writeFile(file, bytes); });
}

void ComparisonPanel::saveReport(const QString &file)
{
    if (!m_comparison)
        return writeInBackground(file, {});
    const report::ComparisonReport printed = comparisonReport(*m_comparison,
                                                              m_session ? m_session->displayName() : QString());
    writeInBackground(file, [file, printed] {
        return report::writePdf(file, tr("Comparison with the references"),
                                [&](QPagedPaintDevice &device) { report::paintComparisonReport(device, printed); });
    });
}

} // namespace motiondex
