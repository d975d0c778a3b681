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

// ε, levels, entries, k, the δ estimator and per-level δ overrides; Apply
// sends them to the worker. Below, the sweep charts (the paper's Figures 2, 4, 6, 7).
class TuningPanel : public QWidget
{
    Q_OBJECT

public:
    explicit TuningPanel(QWidget *parent = nullptr);

    IndexParams params() const;
    void setParams(const IndexParams &params);
    void setSummary(const IndexSummary &summary);
    void showSweep(const SweepResult &result);

signals:
    void applyRequested(const motiondex::IndexParams &params);
    void sweepRequested();

private:
    void syncDeltaRows();

    QSlider *m_epsilonSlider = nullptr;
    QDoubleSpinBox *m_epsilon = nullptr;
    QSpinBox *m_levels = nullptr;
    QSpinBox *m_maxEntries = nullptr;
    QSpinBox *m_psiK = nullptr;
    QComboBox *m_estimator = nullptr;
    QDoubleSpinBox *m_quantile = nullptr;
    QTableWidget *m_deltaTable = nullptr;
    QLabel *m_status = nullptr;
    QChart *m_epsilonChart = nullptr;
    QChart *m_levelsChart = nullptr;
    QChart *m_shareChart = nullptr;
    QChart *m_componentChart = nullptr;
    std::vector<double> m_estimatedDelta;
};

} // namespace motiondex
