#pragma once

#include "library_types.h"
#include "query_runner.h"
#include "take_loader.h"

#include <QMainWindow>
#include <QThread>
#include <QThreadPool>

#include <deque>
#include <memory>

class QChart;
class QComboBox;
class QLabel;
class QLineEdit;
class QProgressDialog;
class QPushButton;
class QSpinBox;
class QTabWidget;
class QTimer;
class QTableView;
class QUndoStack;

namespace motiondex {

class IndexWorker;
class LivePlot;
class MatchModel;
class MotionSource;
class TakeFilterModel;
class TakeTableModel;
class TraceModel;
class TuningPanel;

struct MainWindowOptions
{
    QString libraryPath;        // empty: the last library, else the default file
    bool seedDemoLibrary = true; // a new, empty default library gets the demo takes
    bool useSettings = true;    // tests and the benchmark keep QSettings untouched
};

class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    enum Tab { LibraryTab, RecordTab, TraceTab, TuningTab };

    explicit MainWindow(const MainWindowOptions &options = {}, QWidget *parent = nullptr);
    ~MainWindow() override;

    static QString defaultLibraryPath();

    void openLibrary(const QString &path);
    void importPaths(const QStringList &paths);
    void editImportOptions();
    // Moved to the index worker: the GUI thread never copies the frames.
    void enrollTakes(std::vector<Take> takes);
    void applyParams(const IndexParams &params);
    void startReplay(const Take &take, bool loop);
    void stopSource();
    void setRecording(bool on);
    void enrollReview();
    void matchTake(qint64 id);
    void showTab(Tab tab);
    void runSweep();

    IndexWorker *worker() const { return m_worker; }
    TakeTableModel *takeModel() const { return m_takes; }
    MatchModel *matchModel() const { return m_matches; }
    TraceModel *traceModel() const { return m_trace; }
    QUndoStack *undoStack() const { return m_undo; }
    QTableView *takeView() const { return m_takeView; }
    const QueryOutcome &lastOutcome() const { return m_lastOutcome; }
    QString lastImportReport() const { return m_lastImportReport; }
    QString libraryPath() const { return m_libraryPath; }
    const IndexSummary &indexSummary() const { return m_summary; }
    bool isLibraryReady() const { return m_libraryReady; }
    // For the benchmark: rankings shown and the last sample-to-display latency.
    quint64 rankingUpdates() const { return m_rankingUpdates; }
    double lastLatencyMs() const { return m_lastLatencyMs; }

signals:
    void libraryReady();
    void libraryFailedToOpen(const QString &message);
    void indexUpdated();
    void matchesUpdated();
    void importDone();
    void reviewReady();

protected:
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    enum FetchPurpose { FetchForMatch, FetchForReplay };

    QWidget *createLibraryTab();
    QWidget *createRecordTab();
    QWidget *createTraceTab();
    void createMenus();
    void connectWorker();
    void restoreSettings();
    void saveSettings();

    void onLibraryOpened(const QString &path, const QList<TakeInfo> &takes);
    void onLibraryFailed(const QString &path, const QString &message);
    void onIndexChanged(const IndexSummary &summary);
    void onImportFinished(int imported, const QList<ImportFailure> &failures, bool cancelled);
    void onQueryFinished(const QueryOutcome &outcome);
    void onFramesAvailable();
    void onSourceStateChanged();
    void onTakeFetched(qint64 id, int purpose, const Take &take);
    void finishRecording();
    void updateReviewTrim();
    void updateTraceChart();
    void showPendingStatus();
    void updateExplanation();
    void updateCompleter();
    void startSelectedSource();
    void chooseLibrary(bool create);
    void importDialog(bool folder);
    void exportSelected();
    void deleteSelected();
    QList<qint64> selectedIds() const;
    void applyLabel(qint64 id, const QString &label);
    void setStatus(const QString &text);
    void updateLibraryLabel();

    MainWindowOptions m_options;
    QThread m_thread;
    QThreadPool *m_sweepPool = nullptr;
    IndexWorker *m_worker = nullptr;
    QueryRunner *m_runner = nullptr;
    TakeTableModel *m_takes = nullptr;
    TakeFilterModel *m_filter = nullptr;
    MatchModel *m_matches = nullptr;
    TraceModel *m_trace = nullptr;
    QUndoStack *m_undo = nullptr;

    QTabWidget *m_tabs = nullptr;
    QTableView *m_takeView = nullptr;
    QLineEdit *m_search = nullptr;
    QLabel *m_stats = nullptr;
    QLabel *m_libraryLabel = nullptr;
    QProgressDialog *m_importProgress = nullptr;

    QComboBox *m_sourceCombo = nullptr;
    QPushButton *m_startButton = nullptr;
    QPushButton *m_recordButton = nullptr;
    LivePlot *m_livePlot = nullptr;
    QLabel *m_sourceStatus = nullptr;
    QSpinBox *m_windowFrames = nullptr;
    LoadOptions m_importOptions; // reader options of the next import
    QSpinBox *m_topK = nullptr;
    QTableView *m_matchView = nullptr;
    QLabel *m_matchStatus = nullptr;

    LivePlot *m_reviewPlot = nullptr;
    QSpinBox *m_trimStart = nullptr;
    QSpinBox *m_trimEnd = nullptr;
    QLineEdit *m_labelEdit = nullptr;
    QLineEdit *m_performerEdit = nullptr;
    QPushButton *m_enrollButton = nullptr;
    QLabel *m_reviewStatus = nullptr;

    QChart *m_traceChart = nullptr;
    QTableView *m_traceView = nullptr;
    QLabel *m_explanation = nullptr;
    QLabel *m_traceStatus = nullptr;
    TuningPanel *m_tuning = nullptr;

    std::unique_ptr<MotionSource> m_source;
    QStringList m_sourceChannels;
    double m_sourceRate = 100.0;
    std::deque<std::vector<double>> m_matchWindow;
    std::vector<std::vector<double>> m_recorded;
    bool m_recording = false;
    Take m_review;
    bool m_hasReview = false;

    QString m_libraryPath;
    bool m_libraryReady = false;
    bool m_seedDemo = false;
    bool m_windowFramesFromLibrary = true;
    IndexSummary m_summary;
    QueryOutcome m_lastOutcome;
    QTimer *m_statusThrottle = nullptr;
    QString m_pendingMatchStatus;
    QString m_pendingTraceStatus;
    bool m_traceDirty = false;
    QString m_lastImportReport;
    quint64 m_rankingUpdates = 0;
    double m_lastLatencyMs = 0.0;
};

} // namespace motiondex
