// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "library_types.h"
#include "take_loader.h"

#include <QHash>
#include <QMainWindow>
#include <QPointer>
#include <QThreadPool>

#include <optional>

class QAction;
class QLabel;
class QListView;
class QMenu;
class QProgressDialog;
class QTabWidget;
class QUndoGroup;
class QUndoStack;

namespace motiondex {

class MotionPlayer;

class CaptureController;
class HelpBrowser;
class LibraryPanel;
class LibrarySession;
class MessageLog;
class RecordPanel;
class SessionManager;
class ComparisonPanel;
class PracticePanel;
class TracePanel;
class TuningPanel;
class WelcomeDialog;
struct QueryOutcome;

struct MainWindowOptions
{
    QString libraryPath;         // empty: the last library, else the default file
    bool seedDemoLibrary = true; // a new, empty default library gets the demo takes
    bool useSettings = true;     // tests and the benchmark keep QSettings untouched
    // The first-start welcome, when QSettings does not yet say it was shown (never without settings).
    bool welcomeOnFirstStart = true;
};

// The shell of the application: menus and their actions (which carry every
// shortcut, window-wide), the tabs, the status bar and the message log. What
// belongs to a library lives in its LibrarySession (SessionManager::current());
// what belongs to capture lives in the CaptureController; the panels show them.
class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    enum Tab { LibraryTab, RecordTab, PracticeTab, CompareTab, TraceTab, TuningTab };

    explicit MainWindow(const MainWindowOptions &options = {}, QWidget *parent = nullptr);
    ~MainWindow() override;

    static QString defaultLibraryPath();
    // A .motiondex (or any SQLite) file is a library; anything else is a take file.
    static bool isLibraryFile(const QString &path);

    void openLibrary(const QString &path);
    // `motiondex FILE…` and drops: the first library opens, take files are imported into it.
    void openFiles(const QStringList &files);
    void importPaths(const QStringList &paths);
    void enrollTakes(std::vector<Take> takes, const QString &what);
    void startReplay(const Take &take, bool loop);
    void stopSource();
    void setRecording(bool on);
    void matchTake(qint64 id);
    void replayTake(qint64 id);
    // Opens the 3-D player on up to four library takes (the first selected first),
    // after `shownFirst` when given (a query beside the library take it matched).
    void viewTakes(QList<qint64> ids, const std::optional<Take> &shownFirst = std::nullopt);
    MotionPlayer *motionPlayer() const { return m_player; }
    void showTab(Tab tab);
    void runSweep();
    void editImportOptions();
    // Help: the guide (F1; a second F1 raises the same window), the welcome, the About box.
    void showUserGuide();
    void showWelcome();
    void showAbout();
    HelpBrowser *helpBrowser() const;
    WelcomeDialog *welcomeDialog() const;

    LibrarySession *session() const;
    SessionManager *sessions() const { return m_sessions; }
    CaptureController *capture() const { return m_capture; }
    LibraryPanel *libraryPanel() const { return m_library; }
    RecordPanel *recordPanel() const { return m_record; }
    TracePanel *tracePanel() const { return m_trace; }
    PracticePanel *practicePanel() const { return m_practice; }
    ComparisonPanel *comparisonPanel() const { return m_comparison; }
    TuningPanel *tuningPanel() const { return m_tuning; }
    QUndoStack *undoStack() const;
    MessageLog *messages() const { return m_log; }
    QString lastImportReport() const { return m_lastImportReport; }
    bool isLibraryReady() const;
    // For the benchmark: rankings shown and the last sample-to-display latency.
    quint64 rankingUpdates() const { return m_rankingUpdates; }
    double lastLatencyMs() const { return m_lastLatencyMs; }

signals:
    void sessionChanged(motiondex::LibrarySession *session);
    void libraryReady();
    void libraryFailedToOpen(const QString &message);
    void importDone(const motiondex::ImportReport &report);
    void indexUpdated();
    void matchesUpdated();

protected:
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void showFetchedForView(quint64 request, const Take &take);
    enum class Fetch { Match, Replay, View };

    QAction *makeAction(const QString &name, const QString &text, const QKeySequence &shortcut, const QString &tip);
    void createActions();
    void createMenus();
    void bindSession(LibrarySession *session);
    void dropRefusedEdit(QUndoStack *stack, quint64 request);
    void onOpened();
    void onOpenFailed(const QString &message);
    void onQueryFinished(const QueryOutcome &outcome);
    void onImportFinished(quint64 request, const ImportReport &report);
    void updateActions();
    void updateSourceAction();
    // Attempts are cut by motion while the Practice tab is shown and asks for it.
    void updateCuttingByMotion();
    void notify(const Notification &notification);
    void say(const QString &text, Notification::Severity severity = Notification::Severity::Info);
    void chooseLibrary(bool create);
    void importDialog(bool folder);
    void exportSelected();
    // The last query's matches or trace, to a file the user picks (written by the session's worker).
    void exportQuery(QueryExport what, const QString &suggested);
    void deleteSelected();
    void relabelSelected();
    void renameLabel();
    void addSelectedToLesson();
    void removeSelectedFromLesson();
    // The distinct labels of the selected takes, sorted.
    QStringList selectedLabels() const;
    void toggleSource();
    void restoreSettings();
    void saveSettings();
    void rememberRecent(const QString &path);
    void rebuildRecentMenu();

    MainWindowOptions m_options;
    SessionManager *m_sessions = nullptr;
    CaptureController *m_capture = nullptr;
    MessageLog *m_log = nullptr;
    QUndoGroup *m_undo = nullptr;
    QTabWidget *m_tabs = nullptr;
    LibraryPanel *m_library = nullptr;
    RecordPanel *m_record = nullptr;
    TracePanel *m_trace = nullptr;
    PracticePanel *m_practice = nullptr;
    ComparisonPanel *m_comparison = nullptr;
    int m_tabRecordings = 0; // names the recordings graded or compared on the Practice and Compare tabs
    TuningPanel *m_tuning = nullptr;
    QLabel *m_indexStatus = nullptr;
    QMenu *m_recentMenu = nullptr;
    QPointer<QProgressDialog> m_sweepProgress;

    // Actions (object names in parentheses in createActions()).
    QAction *m_newLibrary = nullptr;
    QAction *m_openLibrary = nullptr;
    QAction *m_openServerLibrary = nullptr;
    QAction *m_importFiles = nullptr;
    QAction *m_importFolder = nullptr;
    QAction *m_importOptions = nullptr;
    QAction *m_export = nullptr;
    QAction *m_exportMatches = nullptr;
    QAction *m_exportTrace = nullptr;
    QAction *m_quit = nullptr;
    QAction *m_relabel = nullptr;
    QAction *m_renameLabel = nullptr;
    QAction *m_addToLesson = nullptr;
    QAction *m_removeFromLesson = nullptr;
    QAction *m_delete = nullptr;
    QAction *m_find = nullptr;
    QAction *m_startSource = nullptr;
    QAction *m_recordAction = nullptr;
    QAction *m_match = nullptr;
    QAction *m_replay = nullptr;
    QAction *m_view3d = nullptr;
    MotionPlayer *m_player = nullptr;    // made on first use
    std::vector<Take> m_viewTakes;       // for the player, in the order shown
    std::vector<quint64> m_viewRequests; // their fetches; 0 once answered
    QAction *m_rebuild = nullptr;
    QAction *m_sweep = nullptr;
    QAction *m_messagesAction = nullptr;
    QAction *m_guideAction = nullptr;
    QAction *m_whatsThisAction = nullptr;
    QAction *m_welcomeAction = nullptr;
    QAction *m_aboutAction = nullptr;
    QAction *m_aboutQtAction = nullptr;
    QPointer<HelpBrowser> m_guide;
    QPointer<WelcomeDialog> m_welcome;

    LoadOptions m_loadOptions; // reader options of the next import
    QHash<quint64, QPointer<QProgressDialog>> m_imports;
    QHash<quint64, QString> m_enrolls; // enroll requests and what they were
    QHash<quint64, Fetch> m_fetches;
    QStringList m_pendingImports; // files to import once the library opening now is ready
    bool m_seedDemo = false;
    QThreadPool m_demoPool;
    QString m_lastImportReport;
    quint64 m_rankingUpdates = 0;
    double m_lastLatencyMs = 0.0;
};

} // namespace motiondex
