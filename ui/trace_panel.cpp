// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "trace_panel.h"

#include "chart_format.h"
#include "library_session.h"
#include "setting_names.h"
#include "widget_help.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QHeaderView>
#include <QLabel>
#include <QTableView>
#include <QTime>
#include <QValueAxis>
#include <QVBoxLayout>

namespace motiondex {

TracePanel::TracePanel(QWidget *parent)
    : QWidget(parent)
{
    m_chart = new QChart;
    m_chart->setTitle(tr("Candidates remaining per level"));
    m_chart->legend()->hide();
    auto *view = new QChartView(m_chart);
    view->setMinimumHeight(220);
    view->setRenderHint(QPainter::Antialiasing);
    m_table = new QTableView;
    m_table->setObjectName(QStringLiteral("traceTable"));
    m_table->verticalHeader()->hide();
    describeControl(m_table, tr("Tree path of the last query"),
                    tr("One row per tree level: the query's feature value there, the entry it fell in, and how many "
                       "candidates were left; the level where the selected take was pruned is highlighted"));
    describeControl(view, tr("Candidates per level"),
                    tr("How many library takes were still reachable at each level of the index tree for the last "
                       "query"));
    m_status = new QLabel(tr("No query yet: start a source or choose Match on a take."));
    m_status->setObjectName(QStringLiteral("traceStatus"));
    m_search = new QLabel;
    m_search->setObjectName(QStringLiteral("searchStats"));
    m_search->setWordWrap(true);
    m_explanation = new QLabel(tr("Select a take in the library to see where this query pruned it."));
    m_explanation->setObjectName(QStringLiteral("explanation"));
    m_explanation->setWordWrap(true);
    m_explanation->setTextFormat(Qt::RichText);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_status);
    layout->addWidget(m_search);
    layout->addWidget(view, 1);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_explanation);
}

void TracePanel::setSession(LibrarySession *session)
{
    if (m_session)
        disconnect(m_session, nullptr, this, nullptr);
    m_session = session;
    m_take = 0;
    m_table->setModel(session ? session->trace() : nullptr);
    if (session) {
        m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
        connect(session, &LibrarySession::queryFinished, this, [this] {
            m_dirty = true;
            if (isVisible())
                refresh();
        });
    }
    m_dirty = true;
    refresh();
}

void TracePanel::setExplainedTake(qint64 id)
{
    m_take = id;
    if (isVisible())
        updateExplanation();
    else
        m_dirty = true;
}

void TracePanel::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    if (m_dirty)
        refresh();
}

void TracePanel::refresh()
{
    m_dirty = false;
    clearChart(m_chart);
    updateExplanation();
    const QueryOutcome *outcome = m_session ? &m_session->lastOutcome() : nullptr;
    if (!outcome || !outcome->hasResult()) {
        m_status->setText(outcome && !outcome->error.isEmpty()
                              ? outcome->error
                              : tr("No query yet: start a source or choose Match on a take."));
        m_search->clear();
        return;
    }
    const QueryResult &r = outcome->result;
    const SearchStats &s = r.search;
    m_status->setText(tr("Query at %1 (%2 search, ε = %3).")
                          .arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss")), searchModeText(s.mode))
                          .arg(outcome->index->params().epsilon));
    switch (s.mode) {
    case SearchMode::Exact:
        m_search->setText(
            tr("Exact search: a first bound of each of the %1 takes, refined with the other singular vectors "
               "for %2 of them, then Ψ bin by bin from the highest bounds: %3 takes Ψ-scored (%4%). %5")
                .arg(s.considered)
                .arg(s.refined)
                .arg(s.psiEvaluated)
                .arg(100.0 * double(s.psiEvaluated) / double(std::max<std::size_t>(1, s.libraryTakes)), 0, 'f', 1)
                .arg(s.stoppedByBound
                         ? tr("It stopped when the highest bound left (%1) fell below the k-th best Ψ (%2): "
                              "no unscored take could enter the top-k; %3 were never scored.")
                               .arg(s.stopBound, 0, 'f', 4)
                               .arg(s.kthBest, 0, 'f', 4)
                               .arg(s.bounded)
                         : tr("It looked at every take.")));
        break;
    case SearchMode::Tree:
        m_search->setText(tr("Tree search: %1 of %2 takes survived the path below and were Ψ-scored.")
                              .arg(s.psiEvaluated)
                              .arg(s.libraryTakes));
        break;
    case SearchMode::Scan: m_search->setText(tr("Full scan: all %1 takes Ψ-scored.").arg(s.psiEvaluated)); break;
    }
    if (r.dtwReordered > 0 && !r.matches.empty()) {
        const QString first = QString::fromStdString(r.matches.front().label);
        const QString psiFirst = QString::fromStdString(r.psiTopLabel);
        m_search->setText(
            m_search->text() + QLatin1Char(' ')
            + (!r.dtwChangedFirst()
                   ? tr("Second opinion: DTW compared the %1 best matches frame by frame and agrees with Ψ on "
                        "\"%2\".")
                         .arg(r.dtwReordered)
                         .arg(first)
                   : tr("Second opinion: DTW compared the %1 best matches frame by frame and puts \"%2\" first, "
                        "where Ψ put \"%3\"; the verdict judges \"%2\".")
                         .arg(r.dtwReordered)
                         .arg(first, psiFirst)));
    }
    if (r.trace.empty())
        return;
    auto *set = new QBarSet(tr("candidates"));
    QStringList categories;
    double top = 1;
    for (const TraceStep &step : r.trace) {
        *set << double(step.reachable);
        categories << QString::number(step.level);
        top = std::max(top, double(step.reachable));
    }
    auto *series = new QBarSeries;
    series->append(set);
    series->setLabelsVisible(true);
    m_chart->addSeries(series);
    auto *x = new QBarCategoryAxis;
    x->append(categories);
    x->setTitleText(tr("level"));
    auto *y = new QValueAxis;
    // Whole-number ticks: an axis of 0..top*1.1 in five steps labelled "%d" showed 0, 6, 12, 18, 25 for 0..25.3.
    const double step = niceStep(top / 5.0, 1.0);
    y->setTickType(QValueAxis::TicksDynamic);
    y->setTickAnchor(0);
    y->setTickInterval(step);
    y->setRange(0, std::ceil(top * 1.05 / step) * step);
    y->setTitleText(tr("takes reachable"));
    y->setLabelFormat(QStringLiteral("%d"));
    m_chart->addAxis(x, Qt::AlignBottom);
    m_chart->addAxis(y, Qt::AlignLeft);
    series->attachAxis(x);
    series->attachAxis(y);
}

void TracePanel::updateExplanation()
{
    int highlight = 0;
    const QueryOutcome *outcome = m_session ? &m_session->lastOutcome() : nullptr;
    if (!outcome || !outcome->hasResult()) {
        m_explanation->setText(tr("No query yet: start a source or choose Match on a take."));
    } else if (m_take == 0) {
        m_explanation->setText(tr("Select a take in the library to see where this query pruned it."));
    } else {
        const QString label = m_session->takes()->labelOf(m_take).toHtmlEscaped();
        const auto why = outcome->index->explain(m_take, outcome->profile);
        if (!why) {
            m_explanation->setText(tr("Take %1 (\"%2\") is not in the index this query used.").arg(m_take).arg(label));
        } else {
            const QString exact = tr("<br>Exact search: feature distance %1, so Ψ ≤ %2; its Ψ is %3.")
                                      .arg(why->featureDistance, 0, 'f', 4)
                                      .arg(why->psiBound, 0, 'f', 4)
                                      .arg(why->psi, 0, 'f', 4);
            if (why->level == 0) {
                m_explanation->setText(
                    tr("Take %1 (\"%2\") <b>survived</b> every level of the tree: it is a candidate of this "
                       "query.")
                        .arg(m_take)
                        .arg(label)
                    + exact);
            } else {
                highlight = why->level;
                m_explanation->setText(tr("Take %1 (\"%2\") was <b>pruned at level %3</b>: its component %4 was "
                                          "inserted into entries %5–%6 "
                                          "(range [%7, %8]), but the query's value %9 took entry %10 [%11, %12].")
                                           .arg(m_take)
                                           .arg(label)
                                           .arg(why->level)
                                           .arg(why->takeValue, 0, 'f', 4)
                                           .arg(why->takeFirstEntry)
                                           .arg(why->takeLastEntry)
                                           .arg(why->takeLower, 0, 'f', 4)
                                           .arg(why->takeUpper, 0, 'f', 4)
                                           .arg(why->queryValue, 0, 'f', 4)
                                           .arg(why->queryEntry)
                                           .arg(why->queryLower, 0, 'f', 4)
                                           .arg(why->queryUpper, 0, 'f', 4)
                                       + exact);
            }
        }
    }
    if (m_session)
        m_session->trace()->setTrace(outcome && outcome->hasResult() ? outcome->result.trace : std::vector<TraceStep>{},
                                     highlight);
}

} // namespace motiondex
