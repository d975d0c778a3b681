// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "comparison.h"

#include <QWidget>

#include <functional>
#include <optional>

class QChart;
class QCheckBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace motiondex {

class BackgroundWriter;
class LabelCombo;
class LibrarySession;
struct LoadOptions;

// The Compare tab, the therapist's comparison: a new recording (a walk made
// on this tab, or a file) against the takes of one label (a patient's
// reference walks), computed on the session's worker thread: the verdict of
// each window over time against the match threshold (a chart), and how far
// each channel's level and range lie from the references' (a table, most
// different first), exported as CSV or as the printed report, both written
// off the GUI thread.
class ComparisonPanel : public QWidget
{
    Q_OBJECT

public:
    explicit ComparisonPanel(QWidget *parent = nullptr);

    void setSession(LibrarySession *session);

    QString referenceLabel() const;
    bool setReferenceLabel(const QString &label);
    // Windows of `window` frames every `hop` (0: the whole recording), from now
    // on for every library, as when the user sets them.
    void setWindow(int window, int hop);
    // The last answer, if any.
    const std::optional<Comparison> &comparison() const { return m_comparison; }
    bool comparesRecordings() const;

    void compareFile(const QString &file, const LoadOptions &options);
    void compareTake(const Take &take, const QString &name);
    // Written on a pool thread; `exportFinished` says how it went.
    void exportCsv(const QString &file);
    void saveReport(const QString &file);

signals:
    void compared(const motiondex::Comparison &comparison);
    void exportFinished(bool ok, const QString &message);

private:
    void onCompared(quint64 request, const Comparison &comparison);
    void display(const Comparison &comparison);
    void showTrend(const Comparison &comparison);
    static QString matchedText(const ComparisonSummary &summary); // the trend's "Matched" cell
    ComparisonQuestion question() const;
    void writeInBackground(const QString &file, std::function<QString()> write);
    void updateButtons();
    void followLibrary();

    // Until the user sets a window: when the library's typical take spans at
    // least two windows of this many frames, recordings are cut into them;
    // otherwise they are compared whole.
    static constexpr int kLibraryWindow = 128;
    bool m_windowFromLibrary = true;
    LibrarySession *m_session = nullptr;
    quint64 m_request = 0; // the newest request; an older answer is dropped
    std::optional<Comparison> m_comparison;
    LabelCombo *m_label = nullptr;
    QSpinBox *m_window = nullptr;
    QSpinBox *m_hop = nullptr;
    QCheckBox *m_cycles = nullptr;
    QCheckBox *m_compareRecordings = nullptr;
    QPushButton *m_compareFile = nullptr;
    QLabel *m_summary = nullptr;
    QLabel *m_calibration = nullptr;
    QLabel *m_history = nullptr;
    QTableWidget *m_trend = nullptr;
    QChart *m_chart = nullptr;
    QTableWidget *m_channels = nullptr;
    QPushButton *m_exportCsv = nullptr;
    QPushButton *m_saveReport = nullptr;
    BackgroundWriter *m_writer = nullptr; // exports: a file is never written on the GUI thread
};

} // namespace motiondex
