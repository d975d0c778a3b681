// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "library_types.h"
#include "sweep.h"

#include <QWidget>

class QChart;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;
class QTableWidget;

namespace motiondex {

class LibrarySession;

// The current library's index parameters: normalisation, search mode, the DTW
// second opinion (how many matches, its band and its rates), ε, levels,
// entries, k, the δ estimator and per-level overrides, and the verdict's
// false-accept rate. The fields start at the parameters the library
// applies; editing them shows "edited, not applied" until Apply sends them to
// the session, which stores them in the library and rebuilds. Below, the sweep
// charts (the paper's Figures 2, 4, 6, 7) with the applied setting marked.
class TuningPanel : public QWidget
{
    Q_OBJECT

public:
    explicit TuningPanel(QWidget *parent = nullptr);

    void setSession(LibrarySession *session);
    IndexParams params() const; // as edited
    void setParams(const IndexParams &params);
    bool isEdited() const;
    void showSweep(const SweepResult &result);
    QLabel *stateLabel() const { return m_state; }

signals:
    void applyRequested(const motiondex::IndexParams &params);
    void sweepRequested();
    void recallTuningRequested(double targetRecall);

private:
    void syncDeltaRows();
    void setSummary(const IndexSummary &summary);
    void updateState();
    void showRecallChoice(const RecallChoice &choice);

    QSlider *m_epsilonSlider = nullptr;
    QDoubleSpinBox *m_epsilon = nullptr;
    QSpinBox *m_levels = nullptr;
    QSpinBox *m_maxEntries = nullptr;
    QSpinBox *m_psiK = nullptr;
    QComboBox *m_estimator = nullptr;
    QDoubleSpinBox *m_quantile = nullptr;
    QTableWidget *m_deltaTable = nullptr;
    QComboBox *m_normalisation = nullptr;
    QComboBox *m_search = nullptr;
    QSpinBox *m_dtwRerank = nullptr;
    QDoubleSpinBox *m_dtwBand = nullptr;
    QDoubleSpinBox *m_dtwRates = nullptr;
    QDoubleSpinBox *m_far = nullptr;
    QDoubleSpinBox *m_targetRecall = nullptr;
    QPushButton *m_apply = nullptr;
    QLabel *m_state = nullptr;
    QLabel *m_status = nullptr;
    LibrarySession *m_session = nullptr;
    IndexParams m_applied;
    QChart *m_epsilonChart = nullptr;
    QChart *m_levelsChart = nullptr;
    QChart *m_shareChart = nullptr;
    QChart *m_componentChart = nullptr;
    std::vector<double> m_estimatedDelta;
};

} // namespace motiondex
