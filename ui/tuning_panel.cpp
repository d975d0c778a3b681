// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "tuning_panel.h"

#include "chart_format.h"
#include "library_session.h"
#include "widget_help.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QPen>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTableWidget>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace motiondex {

namespace {

QChart *makeChart(const QString &title)
{
    auto *chart = new QChart;
    chart->setTitle(title);
    chart->setMargins(QMargins(2, 2, 2, 2));
    return chart;
}

void plotSweep(QChart *chart, const std::vector<SweepPoint> &points, const QString &xTitle, bool integerX,
               double current)
{
    clearChart(chart);
    auto *pruning = new QLineSeries;
    pruning->setName(QObject::tr("pruning rate"));
    auto *recall = new QLineSeries;
    recall->setName(QObject::tr("recall"));
    for (const SweepPoint &p : points) {
        pruning->append(p.x, p.pruningRate);
        recall->append(p.x, p.recall);
    }
    // The applied setting, as a vertical line: where the library's index stands on the curve.
    auto *marker = new QLineSeries;
    marker->setName(QObject::tr("applied (%1)").arg(current));
    marker->append(current, 0.0);
    marker->append(current, 1.0);
    chart->addSeries(pruning);
    chart->addSeries(recall);
    chart->addSeries(marker);
    // After addSeries (the chart's theme colours a series as it is added): the
    // channel palette, which has 4.5:1 contrast on the white plot, and a grey
    // (#5a5a5a, 6.9:1) for the marker.
    pruning->setColor(channelColor(0));
    recall->setColor(channelColor(1));
    QPen pen(QColor(90, 90, 90));
    pen.setStyle(Qt::DashLine);
    marker->setPen(pen);
    auto *x = new QValueAxis;
    x->setTitleText(xTitle);
    auto *y = new QValueAxis;
    y->setRange(0, 1);
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    for (auto *s : {pruning, recall}) {
        s->setPointsVisible(true);
        s->attachAxis(x);
        s->attachAxis(y);
    }
    marker->attachAxis(x);
    marker->attachAxis(y);
    if (points.empty())
        return;
    if (integerX) {
        // One tick per tree level: fractional levels mean nothing.
        const double first = std::min(points.front().x, current), last = std::max(points.back().x, current);
        x->setRange(first, last);
        x->setTickCount(std::clamp(int(last - first) + 1, 2, 12));
        x->setLabelFormat(QStringLiteral("%d"));
    } else {
        x->setRange(std::min(points.front().x, current), std::max(points.back().x, current));
        x->applyNiceNumbers();
    }
}

// A histogram as a line per series (bars for several series overlap unreadably).
void plotHistograms(QChart *chart, const std::vector<std::vector<double>> &samples, const QStringList &names, int bins)
{
    clearChart(chart);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto &s : samples)
        for (double v : s) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    if (!(hi > lo))
        return;
    auto *x = new QValueAxis;
    auto *y = new QValueAxis;
    y->setTitleText(QObject::tr("takes"));
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    double top = 1;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        std::vector<int> counts(bins, 0);
        for (double v : samples[i])
            ++counts[std::min(bins - 1, int((v - lo) / (hi - lo) * bins))];
        auto *series = new QLineSeries;
        series->setName(names.value(int(i)));
        for (int b = 0; b < bins; ++b) {
            series->append(lo + (b + 0.5) * (hi - lo) / bins, counts[b]);
            top = std::max<double>(top, counts[b]);
        }
        chart->addSeries(series);
        series->setColor(channelColor(int(i)));
        series->attachAxis(x);
        series->attachAxis(y);
    }
    x->setRange(lo, hi);
    x->applyNiceNumbers();
    y->setRange(0, top);
    y->applyNiceNumbers();
    y->setLabelFormat(QStringLiteral("%d"));
}

// A field shows `applied` × `scale` rounded to its decimals (QDoubleSpinBox
// rounds this way). While it still shows that, the value is the applied one:
// a library set more finely (the CLI's `--epsilon 0.123`) is neither marked
// edited nor rounded by an Apply of another field.
double fieldValue(const QDoubleSpinBox *field, double applied, double scale = 1.0)
{
    const double shown = QString::number(applied * scale, 'f', field->decimals()).toDouble();
    return field->value() == shown ? applied : field->value() / scale;
}

} // namespace

TuningPanel::TuningPanel(QWidget *parent)
    : QWidget(parent)
{
    auto *paramsBox = new QGroupBox(tr("Index parameters of this library"), this);
    auto *form = new QFormLayout(paramsBox);

    m_normalisation = new QComboBox;
    m_normalisation->setObjectName(QStringLiteral("normalisationCombo"));
    m_normalisation->addItem(tr("Centred on each take, library scale (default for gloves and sensors)"),
                             int(Normalisation::Centred));
    m_normalisation->addItem(tr("Centred, and each channel scaled by how much it moves in the take"),
                             int(Normalisation::CentredScaled));
    m_normalisation->addItem(tr("Channels standardised over the library"), int(Normalisation::Channels));
    m_normalisation->addItem(tr("None: raw values (the paper; default for body capture)"), int(Normalisation::None));
    describeControl(
        m_normalisation, tr("Input normalisation"),
        tr("How takes are prepared before their SVD; the same for the library and every query. A new library "
           "takes the default of its first import: none for BVH, ASF/AMC and C3D, centred otherwise."));
    form->addRow(tr("Input"), m_normalisation);
    m_search = new QComboBox;
    m_search->setObjectName(QStringLiteral("searchCombo"));
    m_search->addItem(tr("Exact (the full scan's answer)"), int(SearchMode::Exact));
    m_search->addItem(tr("Tree (the paper's one path)"), int(SearchMode::Tree));
    m_search->addItem(tr("Full scan"), int(SearchMode::Scan));
    describeControl(m_search, tr("Default search mode"),
                    tr("How the library's queries search: Exact returns the full scan's top-k using a proven bound "
                       "of Ψ; Tree follows the paper's single path (fastest, may miss takes); Full scan scores every "
                       "take"));
    form->addRow(tr("Search"), m_search);
    m_dtwRerank = new QSpinBox;
    m_dtwRerank->setObjectName(QStringLiteral("dtwRerankSpin"));
    m_dtwRerank->setRange(0, IndexParams::kMaxDtwRerank);
    m_dtwRerank->setSpecialValueText(tr("off (Ψ's order)"));
    m_dtwRerank->setPrefix(tr("best "));
    describeControl(
        m_dtwRerank, tr("Second opinion by DTW"),
        tr("Compare this many of Ψ's best matches with the motion frame by frame (dynamic time warping) and put "
           "the nearest first. The verdict then judges that label, and its score also reads DTW over Ψ's ten best "
           "(docs/verdict.md). Five was chosen on a signer's earlier sessions, where it gained about a point of "
           "right answers, and gained about three on a later session (docs/results.md). Five DTWs cost well under "
           "a millisecond per query for gloves, a few milliseconds for long body-capture takes."));
    form->addRow(tr("Second opinion"), m_dtwRerank);
    m_dtwBand = new QDoubleSpinBox;
    m_dtwBand->setObjectName(QStringLiteral("dtwBandSpin"));
    m_dtwBand->setRange(0.0, 100.0); // a share of the longer take
    m_dtwBand->setDecimals(0);
    m_dtwBand->setSingleStep(5.0);
    m_dtwBand->setSuffix(tr(" % of the longer take"));
    describeControl(m_dtwBand, tr("DTW band"),
                    tr("How far DTW may shift one take's frames against the other's (a Sakoe–Chiba band; it always "
                       "reaches the difference of their lengths). 10% was chosen on a signer's earlier sessions: "
                       "5% lost right answers, 20% and 30% gained none and cost more time (docs/results.md)."));
    form->addRow(tr("DTW band"), m_dtwBand);
    m_dtwRates = new QDoubleSpinBox;
    m_dtwRates->setObjectName(QStringLiteral("dtwRatesSpin"));
    m_dtwRates->setRange(0.0, IndexParams::kMaxDtwRateWeight);
    m_dtwRates->setDecimals(2);
    m_dtwRates->setSingleStep(0.5);
    m_dtwRates->setSpecialValueText(tr("off (values alone)"));
    m_dtwRates->setPrefix(tr("rates × "));
    describeControl(m_dtwRates, tr("DTW on rates of change"),
                    tr("With a weight above 0, DTW also compares how fast each channel changes, the rates scaled to "
                       "the library's spread of them times this weight. Off by default: on a signer's earlier "
                       "sessions weight 1 gained under a point of right answers but cost the Practice tab's grades "
                       "of cut attempts (docs/results.md, \"DTW on values and rates\"); DTW takes about twice as "
                       "long."));
    form->addRow(tr("DTW rates"), m_dtwRates);
    // Band and rates shape the DTW of the second opinion; off, there is none.
    const auto enableDtwFields = [this](int n) {
        IndexParams edited;
        edited.dtwRerank = n;
        const bool dtw = edited.secondOpinionReadsFrames();
        m_dtwBand->setEnabled(dtw);
        m_dtwRates->setEnabled(dtw);
    };
    connect(m_dtwRerank, &QSpinBox::valueChanged, this, enableDtwFields);
    enableDtwFields(m_dtwRerank->value());
    m_far = new QDoubleSpinBox;
    m_far->setObjectName(QStringLiteral("farSpin"));
    m_far->setRange(0.0, 50.0);
    m_far->setDecimals(1);
    m_far->setSingleStep(1.0);
    m_far->setSuffix(tr(" %"));
    describeControl(m_far, tr("Verdict false-accept rate"),
                    tr("A \"match\" needs a score that at most this share of the library's wrong answers reach "
                       "(calibrated leaving each take and its session out)."),
                    verdictExplanation()
                        + tr("<p>Lower: fewer wrong labels called a match, more right ones only "
                             "\"uncertain\". Higher: the reverse.</p>"));
    form->addRow(tr("Verdict false-accept rate"), m_far);

    m_epsilonSlider = new QSlider(Qt::Horizontal);
    m_epsilonSlider->setObjectName(QStringLiteral("epsilonSlider"));
    m_epsilonSlider->setRange(1, 100); // ε = value / 20
    m_epsilon = new QDoubleSpinBox;
    m_epsilon->setObjectName(QStringLiteral("epsilonSpin"));
    m_epsilon->setRange(0.05, 5.0);
    m_epsilon->setSingleStep(0.05);
    m_epsilon->setDecimals(2);
    const QString epsilonTip = tr(
        "ε scales the interval each take is inserted into at every level (its value ± εδ): larger keeps more "
        "candidates (higher recall, less pruning), smaller prunes more");
    describeControl(m_epsilonSlider, tr("ε, entry interval factor (slider)"), epsilonTip);
    describeControl(m_epsilon, tr("ε, entry interval factor"), epsilonTip);
    connect(m_epsilonSlider, &QSlider::valueChanged, this, [this](int v) {
        if (std::lround(m_epsilon->value() * 20) != v)
            m_epsilon->setValue(v / 20.0);
    });
    connect(m_epsilon, &QDoubleSpinBox::valueChanged, this, [this](double e) {
        const QSignalBlocker block(m_epsilonSlider);
        m_epsilonSlider->setValue(int(std::lround(e * 20)));
    });
    auto *epsilonRow = new QHBoxLayout;
    epsilonRow->addWidget(m_epsilonSlider, 1);
    epsilonRow->addWidget(m_epsilon);
    form->addRow(tr("ε (entry interval factor)"), epsilonRow);

    m_levels = new QSpinBox;
    m_levels->setObjectName(QStringLiteral("levelsSpin"));
    m_levels->setRange(1, 30);
    describeControl(m_levels, tr("Tree levels"),
                    tr("How many feature components the interval tree uses, one level each; more levels prune more "
                       "but a take that strays at any level is lost to the tree search"));
    form->addRow(tr("Tree levels"), m_levels);
    m_maxEntries = new QSpinBox;
    m_maxEntries->setRange(1, 4096);
    m_maxEntries->setObjectName(QStringLiteral("maxEntriesSpin"));
    describeControl(m_maxEntries, tr("Max entries per node"),
                    tr("The most intervals one tree node is cut into; caps the memory of a small δ"));
    form->addRow(tr("Max entries per node"), m_maxEntries);
    m_psiK = new QSpinBox;
    m_psiK->setRange(1, 30);
    m_psiK->setObjectName(QStringLiteral("psiKSpin"));
    describeControl(m_psiK, tr("k for Psi"),
                    tr("How many singular vectors of each take Ψ compares; the first ones carry most of the motion"),
                    psiExplanation());
    form->addRow(tr("k for Psi"), m_psiK);
    m_estimator = new QComboBox;
    m_estimator->addItem(tr("Largest spread (paper)"));
    m_estimator->addItem(tr("Quantile of label spreads"));
    m_quantile = new QDoubleSpinBox;
    m_quantile->setRange(0.0, 1.0);
    m_quantile->setSingleStep(0.05);
    m_estimator->setObjectName(QStringLiteral("deltaEstimator"));
    m_quantile->setObjectName(QStringLiteral("deltaQuantile"));
    describeControl(m_estimator, tr("δ estimator"),
                    tr("δ of a level is how far takes of one label spread there. Largest spread (the paper) takes the "
                       "widest label; a quantile of the labels' spreads ignores a few outliers"));
    describeControl(m_quantile, tr("δ quantile"),
                    tr("Which quantile of the labels' spreads is δ (with the quantile estimator): 1 is the largest"));
    auto *deltaRow = new QHBoxLayout;
    deltaRow->addWidget(m_estimator, 1);
    deltaRow->addWidget(new QLabel(tr("q")));
    deltaRow->addWidget(m_quantile);
    form->addRow(tr("δ estimator"), deltaRow);
    connect(m_estimator, &QComboBox::currentIndexChanged, this, [this](int i) { m_quantile->setEnabled(i == 1); });
    connect(m_levels, &QSpinBox::valueChanged, this, &TuningPanel::syncDeltaRows);

    m_deltaTable = new QTableWidget(0, 3);
    m_deltaTable->setObjectName(QStringLiteral("deltaTable"));
    m_deltaTable->setHorizontalHeaderLabels({tr("Level"), tr("Estimated δ"), tr("Override δ")});
    m_deltaTable->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_deltaTable->verticalHeader()->hide();
    describeControl(
        m_deltaTable, tr("Per-level δ"),
        tr("Type a value in Override δ to replace the estimate for that level; clear it to use the estimate."));
    form->addRow(tr("Per-level δ"), m_deltaTable);

    m_apply = new QPushButton(tr("Apply and rebuild"));
    m_apply->setObjectName(QStringLiteral("applyParams"));
    describeControl(m_apply, tr("Apply and rebuild"),
                    tr("Store these parameters in the library and rebuild its index"));
    connect(m_apply, &QPushButton::clicked, this, [this] { emit applyRequested(params()); });
    auto *revert = new QPushButton(tr("Revert"));
    revert->setObjectName(QStringLiteral("revertParams"));
    describeControl(revert, tr("Revert"), tr("Undo the edits above: show the parameters the library applies"));
    connect(revert, &QPushButton::clicked, this, [this] { setParams(m_applied); });
    auto *sweep = new QPushButton(tr("Run sweep…"));
    sweep->setObjectName(QStringLiteral("runSweep"));
    describeControl(sweep, tr("Run sweep"),
                    tr("Rebuild the index for a range of ε and of levels and chart pruning and recall (the library "
                       "itself is not changed)"));
    connect(sweep, &QPushButton::clicked, this, &TuningPanel::sweepRequested);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_apply);
    buttons->addWidget(revert);
    buttons->addWidget(sweep);
    form->addRow(buttons);
    m_targetRecall = new QDoubleSpinBox;
    m_targetRecall->setObjectName(QStringLiteral("targetRecall"));
    m_targetRecall->setRange(50.0, 100.0);
    m_targetRecall->setDecimals(1);
    m_targetRecall->setValue(99.0);
    m_targetRecall->setSuffix(tr(" % recall"));
    describeControl(m_targetRecall, tr("Target recall"),
                    tr("The share of the true best matches the tree search must keep when δ and ε are chosen"));
    auto *choose = new QPushButton(tr("Choose δ and ε"));
    choose->setObjectName(QStringLiteral("chooseForRecall"));
    describeControl(choose, tr("Choose δ and ε"),
                    tr("Try δ estimators and ε on the library itself (each take left out with its session) and fill in "
                       "the setting that prunes most while keeping this recall; Apply to use it"));
    connect(choose, &QPushButton::clicked, this,
            [this] { emit recallTuningRequested(m_targetRecall->value() / 100.0); });
    auto *recallRow = new QHBoxLayout;
    recallRow->addWidget(m_targetRecall);
    recallRow->addWidget(choose);
    form->addRow(tr("Tune for"), recallRow);
    m_state = new QLabel;
    m_state->setObjectName(QStringLiteral("paramsState"));
    form->addRow(m_state);
    m_status = new QLabel;
    m_status->setWordWrap(true);
    form->addRow(m_status);
    // Any edit marks the fields as not applied.
    connect(m_epsilon, &QDoubleSpinBox::valueChanged, this, &TuningPanel::updateState);
    for (QSpinBox *spin : {m_levels, m_maxEntries, m_psiK, m_dtwRerank})
        connect(spin, &QSpinBox::valueChanged, this, &TuningPanel::updateState);
    for (QComboBox *combo : {m_estimator, m_normalisation, m_search})
        connect(combo, &QComboBox::currentIndexChanged, this, &TuningPanel::updateState);
    connect(m_quantile, &QDoubleSpinBox::valueChanged, this, &TuningPanel::updateState);
    for (QDoubleSpinBox *spin : {m_far, m_dtwBand, m_dtwRates})
        connect(spin, &QDoubleSpinBox::valueChanged, this, &TuningPanel::updateState);
    connect(m_deltaTable, &QTableWidget::itemChanged, this, &TuningPanel::updateState);

    m_epsilonChart = makeChart(tr("Pruning and recall against ε (Fig. 7)"));
    m_levelsChart = makeChart(tr("Pruning and recall against levels (Fig. 6)"));
    m_shareChart = makeChart(tr("Share of the first singular value (Fig. 2)"));
    m_componentChart = makeChart(tr("Feature components (Fig. 4)"));
    auto *charts = new QGridLayout;
    int i = 0;
    const QString chartTips[] = {
        tr("After a sweep: the share of takes pruned and the recall of the tree search for each ε; the dashed line is "
           "the applied ε"),
        tr("After a sweep: pruning and recall for each number of tree levels; the dashed line is the applied count"),
        tr("After a sweep: how much of each take's motion its first singular vector carries"),
        tr("After a sweep: how the takes' feature components spread, one line per component"),
    };
    for (QChart *c : {m_epsilonChart, m_levelsChart, m_shareChart, m_componentChart}) {
        auto *view = new QChartView(c);
        describeControl(view, c->title(), chartTips[i]);
        view->setMinimumSize(280, 200);
        view->setRenderHint(QPainter::Antialiasing);
        charts->addWidget(view, i / 2, i % 2);
        ++i;
    }

    auto *layout = new QHBoxLayout(this);
    paramsBox->setMaximumWidth(440);
    layout->addWidget(paramsBox);
    layout->addLayout(charts, 1);
    setParams(IndexParams{});
    setEnabled(false);
}

IndexParams TuningPanel::params() const
{
    IndexParams p = m_applied; // what the panel does not show (memory budgets, verdict score) stays
    p.delta.overrides.clear();
    p.normalisation = Normalisation(m_normalisation->currentData().toInt());
    p.search = SearchMode(m_search->currentData().toInt());
    p.dtwRerank = m_dtwRerank->value();
    p.dtwBand = fieldValue(m_dtwBand, m_applied.dtwBand, 100.0);
    p.dtwRateWeight = fieldValue(m_dtwRates, m_applied.dtwRateWeight);
    p.verdict.falseAcceptRate = fieldValue(m_far, m_applied.verdict.falseAcceptRate, 100.0);
    p.verdict.uncertainRate = std::max(p.verdict.uncertainRate, p.verdict.falseAcceptRate);
    p.epsilon = fieldValue(m_epsilon, m_applied.epsilon);
    p.levels = m_levels->value();
    p.maxEntriesPerNode = m_maxEntries->value();
    p.psiK = m_psiK->value();
    p.delta.estimator = m_estimator->currentIndex() == 1 ? DeltaEstimator::Quantile : DeltaEstimator::LargestSpread;
    p.delta.quantile = fieldValue(m_quantile, m_applied.delta.quantile);
    for (int row = 0; row < m_deltaTable->rowCount(); ++row) {
        const QTableWidgetItem *item = m_deltaTable->item(row, 2);
        bool ok = false;
        const double v = item ? item->text().toDouble(&ok) : 0.0;
        if (ok && v >= 0)
            p.delta.overrides[row] = v;
    }
    return p;
}

void TuningPanel::setParams(const IndexParams &p)
{
    m_normalisation->setCurrentIndex(std::max(0, m_normalisation->findData(int(p.normalisation))));
    m_search->setCurrentIndex(std::max(0, m_search->findData(int(p.search))));
    m_dtwRerank->setValue(p.dtwRerank);
    m_dtwBand->setValue(100.0 * p.dtwBand);
    m_dtwRates->setValue(p.dtwRateWeight);
    m_far->setValue(100.0 * p.verdict.falseAcceptRate);
    m_epsilon->setValue(p.epsilon);
    m_levels->setValue(p.levels);
    m_maxEntries->setValue(p.maxEntriesPerNode);
    m_psiK->setValue(p.psiK);
    m_estimator->setCurrentIndex(p.delta.estimator == DeltaEstimator::Quantile ? 1 : 0);
    m_quantile->setValue(p.delta.quantile);
    m_quantile->setEnabled(p.delta.estimator == DeltaEstimator::Quantile);
    syncDeltaRows();
    for (int row = 0; row < m_deltaTable->rowCount(); ++row) {
        const auto it = p.delta.overrides.find(row);
        m_deltaTable->item(row, 2)->setText(it == p.delta.overrides.end() ? QString() : QString::number(it->second));
    }
    updateState();
}

void TuningPanel::setSession(LibrarySession *session)
{
    if (m_session)
        disconnect(m_session, nullptr, this, nullptr);
    m_session = session;
    for (QChart *c : {m_epsilonChart, m_levelsChart, m_shareChart, m_componentChart})
        clearChart(c);
    m_status->clear();
    if (!session) {
        setEnabled(false);
        return;
    }
    setEnabled(true);
    m_applied = session->params();
    setParams(m_applied);
    setSummary(session->summary());
    connect(session, &LibrarySession::paramsChanged, this, [this](const IndexParams &p) {
        // A change the panel did not make (another window, the CLI, an undo) replaces unedited fields only.
        const bool edited = isEdited();
        m_applied = p;
        if (!edited)
            setParams(p);
        updateState();
    });
    connect(session, &LibrarySession::indexChanged, this, &TuningPanel::setSummary);
    connect(session, &LibrarySession::sweepFinished, this, &TuningPanel::showSweep);
    connect(session, &LibrarySession::recallChoiceFinished, this, &TuningPanel::showRecallChoice);
    if (!session->lastSweep().byEpsilon.empty())
        showSweep(session->lastSweep());
}

bool TuningPanel::isEdited() const
{
    return !(params() == m_applied);
}

void TuningPanel::updateState()
{
    if (!m_state)
        return;
    const bool edited = isEdited();
    m_state->setText(
        edited ? tr(
            "<font color='#a16207'><b>Edited, not applied</b></font>: the index still uses the library's parameters.")
               : tr("<b>Applied</b>: the library's index uses these parameters."));
    if (m_apply)
        m_apply->setEnabled(edited && (!m_session || !m_session->isReadOnly()));
}

void TuningPanel::showRecallChoice(const RecallChoice &choice)
{
    setParams(choice.params);
    m_status->setText(tr("For %1% recall: δ %2, ε = %3 prunes %4% (recall %5%) on this library. Apply to use it.")
                          .arg(m_targetRecall->value(), 0, 'f', 1)
                          .arg(choice.params.delta.estimator == DeltaEstimator::Quantile
                                   ? tr("quantile %1").arg(choice.params.delta.quantile)
                                   : tr("largest spread"))
                          .arg(choice.params.epsilon)
                          .arg(100.0 * choice.pruningRate, 0, 'f', 1)
                          .arg(100.0 * choice.recall, 0, 'f', 1));
}

void TuningPanel::syncDeltaRows()
{
    const int levels = m_levels->value();
    const int old = m_deltaTable->rowCount();
    m_deltaTable->setRowCount(levels);
    for (int row = old; row < levels; ++row) {
        auto *level = new QTableWidgetItem(QString::number(row + 1));
        level->setFlags(Qt::ItemIsEnabled);
        m_deltaTable->setItem(row, 0, level);
        auto *estimate = new QTableWidgetItem;
        estimate->setFlags(Qt::ItemIsEnabled);
        m_deltaTable->setItem(row, 1, estimate);
        m_deltaTable->setItem(row, 2, new QTableWidgetItem);
    }
    for (int row = 0; row < levels; ++row)
        m_deltaTable->item(row, 1)->setText(
            row < int(m_estimatedDelta.size()) ? QString::number(m_estimatedDelta[row], 'g', 4) : tr("–"));
}

void TuningPanel::setSummary(const IndexSummary &summary)
{
    m_estimatedDelta = summary.stats.delta;
    syncDeltaRows();
    if (!summary.error.isEmpty())
        m_status->setText(tr("The last rebuild failed: %1").arg(summary.error));
}

void TuningPanel::showSweep(const SweepResult &result)
{
    plotSweep(m_epsilonChart, result.byEpsilon, tr("ε"), false, result.params.epsilon);
    plotSweep(m_levelsChart, result.byLevels, tr("levels"), true, result.params.levels);
    plotHistograms(m_shareChart, {result.firstShare}, {tr("σ₁/Σσ")}, 20);
    QStringList names;
    for (std::size_t c = 0; c < result.components.size(); ++c)
        names << tr("z%1").arg(c + 1); // component i lies along z_i of the library's SVD
    plotHistograms(m_componentChart, result.components, names, 24);
    if (result.cancelled)
        m_status->setText(tr("Sweep cancelled: the charts show what was measured."));
}

} // namespace motiondex
