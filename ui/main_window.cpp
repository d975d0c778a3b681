// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "main_window.h"

#include "about_dialog.h"
#include "capture_controller.h"
#include "comparison_panel.h"
#include "demo_library.h"
#include "help_browser.h"
#include "import_options_dialog.h"
#include "library_location.h"
#include "library_panel.h"
#include "library_session.h"
#include "message_log.h"
#include "motion_file_dialog.h"
#include "motion_player.h"
#include "practice_panel.h"
#include "record_panel.h"
#include "server_library_dialog.h"
#include "session_manager.h"
#include "trace_panel.h"
#include "tuning_panel.h"
#include "undo_commands.h"
#include "welcome_dialog.h"
#include "widget_help.h"

#include "timed_frame.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QListView>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableView>
#include <QTabWidget>
#include <QtConcurrent>
#include <QUndoGroup>
#include <QUndoStack>
#include <QWhatsThis>

#include <cmath>

namespace motiondex {

namespace {

constexpr int kRecentLibraries = 8;

} // namespace

MainWindow::MainWindow(const MainWindowOptions &options, QWidget *parent)
    : QMainWindow(parent)
    , m_options(options)
{
    setWindowTitle(tr("MotionDex"));
    setObjectName(QStringLiteral("mainWindow"));
    setAcceptDrops(true);
    resize(1280, 820);
    m_demoPool.setMaxThreadCount(1);

    m_sessions = new SessionManager(this);
    m_capture = new CaptureController(this);
    m_log = new MessageLog(this);
    m_undo = new QUndoGroup(this);
    createActions();

    m_library = new LibraryPanel(
        {m_importFiles, m_importFolder, m_export, m_relabel, m_delete, m_match, m_replay, m_view3d});
    m_record = new RecordPanel(m_capture, m_startSource, m_recordAction);
    m_trace = new TracePanel;
    m_practice = new PracticePanel;
    m_comparison = new ComparisonPanel;
    m_tuning = new TuningPanel;
    m_tuning->setObjectName(QStringLiteral("tuningPanel"));
    m_tabs = new QTabWidget;
    m_tabs->setObjectName(QStringLiteral("tabs"));
    m_tabs->addTab(m_library, tr("&Library"));
    m_tabs->addTab(m_record, tr("&Record && match"));
    m_tabs->addTab(m_practice, tr("&Practice"));
    m_tabs->addTab(m_comparison, tr("Co&mpare"));
    m_tabs->addTab(m_trace, tr("&Traversal trace"));
    m_tabs->addTab(m_tuning, tr("T&uning"));
    const QString tabTips[] = {
        tr("The takes of the open library: import, label, select, match and replay them (Alt+L)"),
        tr("A live source (a glove or a replay), the live match list and verdict; record, trim and enroll "
           "takes (Alt+R)"),
        tr("A practice session: a target sign, the student's attempts graded against it (correct, wrong sign, close "
           "but not sure, not recognised) with the channels that were off, and the session's report (Alt+P)"),
        tr("A new recording against one label's reference takes (a patient's reference walks): the verdict over "
           "time and how far each channel lies from the references, and the report (Alt+M)"),
        tr("How the last query went down the index tree: candidates per level and why a take was pruned (Alt+T)"),
        tr("The index parameters of this library (ε, δ, levels, verdict false-accept rate) and the sweeps that "
           "chart their effect (Alt+U)"),
    };
    for (int i = 0; i < m_tabs->count(); ++i) {
        m_tabs->setTabToolTip(i, tabTips[i]);
        m_tabs->setTabWhatsThis(i, tabTips[i]);
    }
    describeControl(m_tabs->tabBar(), tr("Views"), tr("The six views of MotionDex; Ctrl+Tab moves to the next"));
    setCentralWidget(m_tabs);

    connect(m_library, &LibraryPanel::currentTakeChanged, m_trace, &TracePanel::setExplainedTake);
    connect(m_library, &LibraryPanel::currentTakeChanged, this, &MainWindow::updateActions);
    connect(m_library, &LibraryPanel::takeActivated, this, &MainWindow::matchTake);
    connect(m_library, &LibraryPanel::labelEdited, this, [this](qint64 id, const QString &from, const QString &to) {
        if (session() && !session()->isReadOnly())
            undoStack()->push(new RelabelCommand(session(), {id}, {from}, to));
    });
    connect(m_record, &RecordPanel::enrollRequested, this, [this](const Take &take) {
        enrollTakes({take}, tr("Enroll \"%1\"").arg(QString::fromStdString(take.label)));
    });
    connect(m_record, &RecordPanel::viewWithQueryRequested, this,
            [this](const Take &query, qint64 matchId) { viewTakes({matchId}, query); });
    connect(m_tuning, &TuningPanel::applyRequested, this, [this](const IndexParams &params) {
        if (session() && !session()->isReadOnly()) {
            undoStack()->push(new ChangeParamsCommand(session(), session()->intendedParams(), params));
            say(tr("Parameters stored in the library; rebuilding its index."));
        }
    });
    connect(m_tuning, &TuningPanel::sweepRequested, this, &MainWindow::runSweep);
    connect(m_tuning, &TuningPanel::recallTuningRequested, this, [this](double target) {
        if (session()) {
            say(tr("Trying δ and ε on the library for %1% recall…").arg(100.0 * target, 0, 'f', 1));
            session()->chooseForRecall(target);
        }
    });

    connect(m_capture, &CaptureController::stateChanged, this, &MainWindow::updateSourceAction);
    connect(m_capture, &CaptureController::recordingChanged, this, [this](bool on) {
        const QSignalBlocker block(m_recordAction);
        m_recordAction->setChecked(on);
        m_recordAction->setText(on ? tr("■ Stop recording") : tr("● Record"));
    });
    // A recording made on the Practice tab is the student's attempt, on the Compare tab the patient's new
    // walk; elsewhere it is a take to trim and enroll.
    connect(m_capture, &CaptureController::recordingFinished, this, [this](const Take &take) {
        if (m_tabs->currentWidget() == m_practice && m_practice->gradesRecordings())
            return m_practice->gradeTake(take, tr("recording %1").arg(++m_tabRecordings));
        if (m_tabs->currentWidget() == m_comparison && m_comparison->comparesRecordings())
            return m_comparison->compareTake(take, tr("recording %1").arg(++m_tabRecordings));
        showTab(RecordTab);
    });
    const auto reportWritten = [this](bool ok, const QString &message) {
        say(ok ? tr("Written.") : message, ok ? Notification::Severity::Info : Notification::Severity::Error);
    };
    connect(m_practice, &PracticePanel::exportFinished, this, reportWritten);
    connect(m_practice, &PracticePanel::cutByMotionToggled, this, &MainWindow::updateCuttingByMotion);
    connect(m_practice, &PracticePanel::cutSettingsChanged, this, &MainWindow::updateCuttingByMotion);
    connect(m_tabs, &QTabWidget::currentChanged, this, &MainWindow::updateCuttingByMotion);
    connect(m_capture, &CaptureController::motionChanged, m_practice, &PracticePanel::showMotion);
    connect(m_comparison, &ComparisonPanel::exportFinished, this, reportWritten);
    connect(m_capture, &CaptureController::message, this,
            [this](const QString &text) { say(text, Notification::Severity::Warning); });

    connect(m_sessions, &SessionManager::currentSessionChanged, this, &MainWindow::bindSession);
    connect(m_log, &MessageLog::added, this, [this](const Notification &n) { statusBar()->showMessage(n.text, 8000); });

    m_indexStatus = new QLabel(tr("No library"));
    m_indexStatus->setObjectName(QStringLiteral("indexStatus"));
    statusBar()->addPermanentWidget(m_indexStatus);
    auto *messages = new QListView;
    messages->setObjectName(QStringLiteral("messageLog"));
    messages->setModel(m_log);
    describeControl(messages, tr("Messages"),
                    tr("What MotionDex did and what went wrong, newest last (View ▸ Messages, Ctrl+Shift+M)"));
    connect(m_log, &QAbstractItemModel::rowsInserted, messages, &QListView::scrollToBottom);
    auto *dock = new QDockWidget(tr("Messages"), this);
    dock->setObjectName(QStringLiteral("messagesDock"));
    dock->setWidget(messages);
    addDockWidget(Qt::BottomDockWidgetArea, dock);
    dock->hide();
    m_messagesAction = dock->toggleViewAction();
    m_messagesAction->setObjectName(QStringLiteral("messagesAction"));
    m_messagesAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M));
    m_messagesAction->setToolTip(tr("Show or hide the message log (Ctrl+Shift+M)"));
    m_messagesAction->setStatusTip(tr("Show or hide the message log"));
    describeAction(m_messagesAction);
    createMenus();
    restoreSettings();

    QString path = options.libraryPath;
    if (path.isEmpty() && options.useSettings)
        path = QSettings().value(QStringLiteral("library/last")).toString();
    if (path.isEmpty())
        path = defaultLibraryPath();
    openLibrary(path);

    // Only with real settings: tests, the benchmark and the screenshots run without them and never see it.
    if (options.useSettings && options.welcomeOnFirstStart
        && !QSettings().value(QLatin1String(WelcomeDialog::kShownKey), false).toBool()) {
        QSettings().setValue(QLatin1String(WelcomeDialog::kShownKey), true);
        // After the window is on screen, so that the welcome opens above it.
        QMetaObject::invokeMethod(this, &MainWindow::showWelcome, Qt::QueuedConnection);
    }
}

MainWindow::~MainWindow()
{
    m_capture->stop();
    m_sessions->close();
    m_demoPool.waitForDone();
}

QString MainWindow::defaultLibraryPath()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("library.motiondex"));
}

bool MainWindow::isLibraryFile(const QString &path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("motiondex") || suffix == QLatin1String("sqlite") || suffix == QLatin1String("db"))
        return true;
    QFile file(path);
    return file.open(QIODevice::ReadOnly) && file.read(16) == QByteArray("SQLite format 3\0", 16);
}

LibrarySession *MainWindow::session() const
{
    return m_sessions->current();
}

// The library is as it was before a refused edit, so the edit leaves the undo
// stack: now if it is the last one done (an obsolete command is removed without
// its undo), else as soon as an undo or redo reaches it. (An edit inside a
// macro, a rename with its lessons, stays: the stack lists only the macro.)
void MainWindow::dropRefusedEdit(QUndoStack *stack, quint64 request)
{
    for (int i = stack->count() - 1; i >= 0; --i) {
        // The stack hands out its commands as const; they are ours, made non-const.
        auto *edit = dynamic_cast<LibraryEdit *>(const_cast<QUndoCommand *>(stack->command(i)));
        if (!edit || !edit->dropIfRefused(request))
            continue;
        if (i == stack->index() - 1)
            stack->undo();
        return;
    }
}

QUndoStack *MainWindow::undoStack() const
{
    return m_undo->activeStack();
}

bool MainWindow::isLibraryReady() const
{
    return session() && session()->isReady();
}

// ---- actions and menus ------------------------------------------------------------

QAction *MainWindow::makeAction(const QString &name, const QString &text, const QKeySequence &shortcut,
                                const QString &tip)
{
    auto *action = new QAction(text, this);
    action->setObjectName(name);
    if (!shortcut.isEmpty()) {
        action->setShortcut(shortcut);
        // On the window, so it works whichever tab (or widget) has the focus.
        action->setShortcutContext(Qt::WindowShortcut);
        addAction(action);
    }
    action->setToolTip(
        shortcut.isEmpty() ? tip : QStringLiteral("%1 (%2)").arg(tip, shortcut.toString(QKeySequence::NativeText)));
    action->setStatusTip(tip);
    describeAction(action);
    return action;
}

void MainWindow::createActions()
{
    m_newLibrary = makeAction(QStringLiteral("newLibraryAction"), tr("&New library…"), QKeySequence::New,
                              tr("Create an empty library"));
    connect(m_newLibrary, &QAction::triggered, this, [this] { chooseLibrary(true); });
    m_openLibrary = makeAction(QStringLiteral("openLibraryAction"), tr("&Open library…"), QKeySequence::Open,
                               tr("Open another library"));
    connect(m_openLibrary, &QAction::triggered, this, [this] { chooseLibrary(false); });
    m_openServerLibrary = makeAction(QStringLiteral("openServerLibraryAction"), tr("Open &server library…"), {},
                                     tr("Open a library shared on a PostgreSQL server"));
    connect(m_openServerLibrary, &QAction::triggered, this, [this] {
        ServerLibraryDialog dialog(this);
        if (dialog.exec() == QDialog::Accepted)
            openLibrary(dialog.location());
    });
    m_importFiles = makeAction(QStringLiteral("importFilesAction"), tr("Import files…"),
                               QKeySequence(Qt::CTRL | Qt::Key_I), tr("Import take files into the library"));
    connect(m_importFiles, &QAction::triggered, this, [this] { importDialog(false); });
    m_importFolder = makeAction(QStringLiteral("importFolderAction"), tr("Import folder…"),
                                QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_I),
                                tr("Import every take file in a folder"));
    connect(m_importFolder, &QAction::triggered, this, [this] { importDialog(true); });
    m_importOptions = makeAction(QStringLiteral("importOptionsAction"), tr("Import &options…"), {},
                                 tr("Reader options of the next imports"));
    connect(m_importOptions, &QAction::triggered, this, &MainWindow::editImportOptions);
    m_export = makeAction(QStringLiteral("exportAction"), tr("Export…"), QKeySequence(Qt::CTRL | Qt::Key_E),
                          tr("Export the selected takes as CSV or JSON"));
    connect(m_export, &QAction::triggered, this, &MainWindow::exportSelected);
    m_exportMatches = makeAction(QStringLiteral("exportMatchesAction"), tr("Export &matches…"), {},
                                 tr("Save the current matches, their Ψ and the verdict as CSV or JSON"));
    connect(m_exportMatches, &QAction::triggered, this,
            [this] { exportQuery(QueryExport::Matches, QStringLiteral("matches.csv")); });
    m_exportTrace = makeAction(QStringLiteral("exportTraceAction"), tr("Export &trace…"), {},
                               tr("Save the current query's per-level tree trace as CSV or JSON"));
    connect(m_exportTrace, &QAction::triggered, this,
            [this] { exportQuery(QueryExport::Trace, QStringLiteral("trace.csv")); });
    m_quit = makeAction(QStringLiteral("quitAction"), tr("&Quit"), QKeySequence::Quit, tr("Quit MotionDex"));
    connect(m_quit, &QAction::triggered, this, &QWidget::close);

    m_relabel = makeAction(QStringLiteral("relabelAction"), tr("Relabel…"), QKeySequence(Qt::Key_F2),
                           tr("Give the selected takes one label"));
    connect(m_relabel, &QAction::triggered, this, &MainWindow::relabelSelected);
    m_renameLabel = makeAction(QStringLiteral("renameLabelAction"), tr("Rename a &label…"), {},
                               tr("Give every take of a label another one (merge two spellings)"));
    connect(m_renameLabel, &QAction::triggered, this, &MainWindow::renameLabel);
    m_addToLesson = makeAction(QStringLiteral("addToLessonAction"), tr("Add to a le&sson…"),
                               QKeySequence(Qt::CTRL | Qt::Key_L),
                               tr("Put the signs of the selected takes in a lesson (the Practice tab's lessons)"));
    connect(m_addToLesson, &QAction::triggered, this, &MainWindow::addSelectedToLesson);
    m_removeFromLesson = makeAction(QStringLiteral("removeFromLessonAction"), tr("Remove from a lesso&n…"), {},
                                    tr("Take the signs of the selected takes out of a lesson"));
    connect(m_removeFromLesson, &QAction::triggered, this, &MainWindow::removeSelectedFromLesson);
    m_delete = makeAction(QStringLiteral("deleteAction"), tr("Delete"), QKeySequence::Delete,
                          tr("Delete the selected takes (undoable)"));
    connect(m_delete, &QAction::triggered, this, &MainWindow::deleteSelected);
    m_find = makeAction(QStringLiteral("findAction"), tr("&Find"), QKeySequence::Find, tr("Search the library"));
    connect(m_find, &QAction::triggered, this, [this] {
        showTab(LibraryTab);
        m_library->focusSearch();
    });

    m_startSource = makeAction(QStringLiteral("startSourceAction"), tr("Start source"), QKeySequence(Qt::Key_F5),
                               tr("Start or stop the source"));
    connect(m_startSource, &QAction::triggered, this, &MainWindow::toggleSource);
    m_recordAction = makeAction(QStringLiteral("recordAction"), tr("● Record"), QKeySequence(Qt::CTRL | Qt::Key_R),
                                tr("Start or stop recording"));
    m_recordAction->setCheckable(true);
    connect(m_recordAction, &QAction::toggled, this, &MainWindow::setRecording);
    m_match = makeAction(QStringLiteral("matchAction"), tr("Match"), QKeySequence(Qt::CTRL | Qt::Key_M),
                         tr("Match the selected take against the library"));
    connect(m_match, &QAction::triggered, this, [this] {
        if (const qint64 id = m_library->currentTakeId())
            matchTake(id);
    });
    m_replay = makeAction(QStringLiteral("replayAction"), tr("Replay"), QKeySequence(Qt::CTRL | Qt::Key_P),
                          tr("Replay the selected take as a live source"));
    connect(m_replay, &QAction::triggered, this, [this] {
        if (const qint64 id = m_library->currentTakeId())
            replayTake(id);
    });

    m_view3d = makeAction(QStringLiteral("view3dAction"), tr("View in 3-D"), QKeySequence(Qt::CTRL | Qt::Key_3),
                          tr("Play the selected takes in 3-D, side by side and in step"));
    connect(m_view3d, &QAction::triggered, this, [this] { viewTakes(m_library->selectedIds()); });

    m_rebuild = makeAction(QStringLiteral("rebuildAction"), tr("&Rebuild"),
                           QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_B),
                           tr("Derive the index again from every take"));
    connect(m_rebuild, &QAction::triggered, this, [this] {
        if (session())
            session()->rebuild();
    });
    m_sweep = makeAction(QStringLiteral("sweepAction"), tr("Run &sweep…"), {},
                         tr("Chart pruning and recall against ε and levels"));
    connect(m_sweep, &QAction::triggered, this, &MainWindow::runSweep);

    m_guideAction = makeAction(QStringLiteral("userGuideAction"), tr("&User guide"), QKeySequence::HelpContents,
                               tr("Open the user guide: a first session, step by step, and what Ψ and the verdict "
                                  "mean"));
    connect(m_guideAction, &QAction::triggered, this, &MainWindow::showUserGuide);
    m_whatsThisAction = QWhatsThis::createAction(this);
    m_whatsThisAction->setObjectName(QStringLiteral("whatsThisAction"));
    m_whatsThisAction->setShortcutContext(Qt::WindowShortcut);
    addAction(m_whatsThisAction);
    m_whatsThisAction->setToolTip(tr("Click a control to see what it does (%1)")
                                      .arg(m_whatsThisAction->shortcut().toString(QKeySequence::NativeText)));
    m_whatsThisAction->setStatusTip(tr("Click a control to see what it does"));
    describeAction(m_whatsThisAction);
    m_welcomeAction = makeAction(QStringLiteral("welcomeAction"), tr("&Welcome"), {},
                                 tr("Show the first-start welcome again: the demo library and your own"));
    connect(m_welcomeAction, &QAction::triggered, this, &MainWindow::showWelcome);
    m_aboutAction = makeAction(QStringLiteral("aboutAction"), tr("&About MotionDex"), {},
                               tr("Version, method, licence (MIT) and the libraries MotionDex uses"));
    connect(m_aboutAction, &QAction::triggered, this, &MainWindow::showAbout);
    m_aboutQtAction = makeAction(QStringLiteral("aboutQtAction"), tr("About &Qt"), {},
                                 tr("The version and licence of Qt"));
    connect(m_aboutQtAction, &QAction::triggered, qApp, &QApplication::aboutQt);
}

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(m_newLibrary);
    file->addAction(m_openLibrary);
    file->addAction(m_openServerLibrary);
    m_recentMenu = file->addMenu(tr("Open &recent"));
    m_recentMenu->menuAction()->setObjectName(QStringLiteral("recentMenuAction"));
    m_recentMenu->menuAction()->setToolTip(tr("Open one of the libraries opened last"));
    m_recentMenu->menuAction()->setStatusTip(tr("Open one of the libraries opened last"));
    describeAction(m_recentMenu->menuAction());
    rebuildRecentMenu();
    file->addSeparator();
    file->addAction(m_importFiles);
    file->addAction(m_importFolder);
    file->addAction(m_importOptions);
    file->addAction(m_export);
    file->addAction(m_exportMatches);
    file->addAction(m_exportTrace);
    file->addSeparator();
    file->addAction(m_quit);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    QAction *undo = m_undo->createUndoAction(this, tr("&Undo"));
    undo->setObjectName(QStringLiteral("undoAction"));
    undo->setShortcut(QKeySequence::Undo);
    QAction *redo = m_undo->createRedoAction(this, tr("&Redo"));
    redo->setObjectName(QStringLiteral("redoAction"));
    redo->setShortcut(QKeySequence::Redo);
    // The undo group rewrites the texts ("Undo Delete 3 takes"), not the tips.
    undo->setToolTip(
        tr("Undo the last change to the library (%1)").arg(undo->shortcut().toString(QKeySequence::NativeText)));
    undo->setWhatsThis(
        tr("Undo the last change to the library: an import, an enroll, a relabel, a delete or a lesson's signs"));
    redo->setToolTip(tr("Redo the change just undone (%1)").arg(redo->shortcut().toString(QKeySequence::NativeText)));
    redo->setWhatsThis(tr("Redo the change just undone"));
    addAction(undo);
    addAction(redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    edit->addAction(m_relabel);
    edit->addAction(m_renameLabel);
    edit->addAction(m_addToLesson);
    edit->addAction(m_removeFromLesson);
    edit->addAction(m_delete);
    edit->addAction(m_find);

    QMenu *capture = menuBar()->addMenu(tr("&Capture"));
    capture->addAction(m_startSource);
    capture->addAction(m_recordAction);
    capture->addAction(m_match);
    capture->addAction(m_replay);

    QMenu *index = menuBar()->addMenu(tr("&Index"));
    index->addAction(m_rebuild);
    index->addAction(m_sweep);

    QMenu *view = menuBar()->addMenu(tr("&View"));
    view->addAction(m_view3d);
    view->addAction(m_messagesAction);

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(m_guideAction);
    help->addAction(m_whatsThisAction);
    help->addAction(m_welcomeAction);
    help->addSeparator();
    help->addAction(m_aboutAction);
    help->addAction(m_aboutQtAction);
}

void MainWindow::showUserGuide()
{
    if (!m_guide)
        m_guide = new HelpBrowser(this); // kept: a second F1 raises the same window at the same place
    m_guide->show();
    m_guide->raise();
    m_guide->activateWindow();
}

void MainWindow::showWelcome()
{
    if (!m_welcome) {
        m_welcome = new WelcomeDialog(this);
        connect(m_welcome, &WelcomeDialog::guideRequested, this, &MainWindow::showUserGuide);
        connect(m_welcome, &WelcomeDialog::newLibraryRequested, this, [this] { chooseLibrary(true); });
        connect(m_welcome, &WelcomeDialog::importRequested, this, [this] { importDialog(false); });
    }
    m_welcome->show(); // not modal: the window behind it stays usable
    m_welcome->raise();
    m_welcome->activateWindow();
}

HelpBrowser *MainWindow::helpBrowser() const
{
    return m_guide;
}

WelcomeDialog *MainWindow::welcomeDialog() const
{
    return m_welcome;
}

void MainWindow::showAbout()
{
    showAboutDialog(this);
}

void MainWindow::updateActions()
{
    LibrarySession *s = session();
    const bool ready = s && s->isReady();
    const bool writable = ready && !s->isReadOnly();
    // A disabled edit says why: the file's permissions or the server role's (readOnlyReason).
    const QString marker = QStringLiteral(" — ");
    const QString readOnly = ready && s->isReadOnly() ? marker + s->readOnlyReason() : QString();
    for (QAction *a : {m_importFiles, m_importFolder, m_export, m_relabel, m_renameLabel, m_addToLesson,
                       m_removeFromLesson, m_delete}) {
        a->setEnabled(a == m_export ? ready : writable);
        a->setStatusTip(a->statusTip().section(marker, 0, 0) + (a == m_export ? QString() : readOnly));
        a->setToolTip(a->toolTip().section(marker, 0, 0) + (a == m_export ? QString() : readOnly));
    }
    const bool answered = ready && s->lastOutcome().hasResult();
    m_exportMatches->setEnabled(answered);
    m_exportTrace->setEnabled(answered);
    const bool hasTake = ready && m_library->currentTakeId() != 0;
    m_match->setEnabled(hasTake);
    m_replay->setEnabled(hasTake);
    m_view3d->setEnabled(hasTake);
    m_rebuild->setEnabled(ready);
    m_sweep->setEnabled(ready);
}

void MainWindow::updateSourceAction()
{
    const bool running = m_capture->isRunning() || m_capture->isStarting();
    // An action's text change keeps its shortcut (a button's setText does not).
    m_startSource->setText(running ? tr("Stop source") : tr("Start source"));
}

void MainWindow::say(const QString &text, Notification::Severity severity)
{
    m_log->add({severity, text});
}

void MainWindow::notify(const Notification &notification)
{
    m_log->add(notification);
}

// ---- sessions ------------------------------------------------------------------

void MainWindow::openLibrary(const QString &path)
{
    // A new library gets the extension its file dialog and the desktop know it by.
    QString file = path;
    if (!isServerLocation(file) && !QFileInfo::exists(file) && QFileInfo(file).suffix().isEmpty())
        file += QStringLiteral(".motiondex");
    m_seedDemo = m_options.seedDemoLibrary && !QFileInfo::exists(file)
                 && (file == defaultLibraryPath() || file == m_options.libraryPath);
    m_capture->stop();
    m_sessions->open(file);
}

void MainWindow::bindSession(LibrarySession *s)
{
    // Everything of the previous library goes: panels first, then its undo stack with it.
    m_imports.clear();
    m_enrolls.clear();
    m_fetches.clear();
    m_library->setSession(s);
    m_record->setSession(s);
    m_trace->setSession(s);
    m_practice->setSession(s);
    m_comparison->setSession(s);
    m_tuning->setSession(s);
    if (m_sweepProgress)
        m_sweepProgress->close();
    if (!s) {
        m_indexStatus->setText(tr("No library"));
        updateActions();
        return;
    }
    auto *stack = new QUndoStack(s); // dies with the session
    m_undo->addStack(stack);
    m_undo->setActiveStack(stack);
    setWindowTitle(tr("%1 — MotionDex").arg(s->displayName()));
    m_indexStatus->setText(tr("Opening…"));
    connect(s, &LibrarySession::opened, this, &MainWindow::onOpened);
    connect(s, &LibrarySession::openFailed, this, &MainWindow::onOpenFailed);
    connect(s, &LibrarySession::indexChanged, this, [this](const IndexSummary &summary) {
        m_indexStatus->setText(summary.error.isEmpty() ? summary.stateText() : tr("index rebuild failed"));
        m_indexStatus->setToolTip(summary.error);
        updateCuttingByMotion(); // the library's channel scale may have changed
        emit indexUpdated();
    });
    connect(s, &LibrarySession::notify, this, &MainWindow::notify);
    connect(
        s, &LibrarySession::importProgress, this, [this](quint64 request, int done, int total, const QString &file) {
            QProgressDialog *progress = m_imports.value(request);
            if (!progress)
                return;
            progress->setMaximum(std::max(1, total));
            progress->setValue(done);
            progress->setLabelText(file.isEmpty() ? tr("Storing…") : tr("Reading %1").arg(QFileInfo(file).fileName()));
        });
    connect(s, &LibrarySession::importFinished, this, &MainWindow::onImportFinished);
    connect(s, &LibrarySession::requestFinished, this, [this, stack](quint64 request, bool ok, const QString &error) {
        if (ok)
            return;
        say(error, Notification::Severity::Error);
        dropRefusedEdit(stack, request);
    });
    connect(s, &LibrarySession::takeFetched, this, [this](quint64 request, qint64, const Take &take) {
        if (!m_fetches.contains(request))
            return;
        const Fetch purpose = m_fetches.take(request);
        if (purpose == Fetch::View) {
            showFetchedForView(request, take);
            return;
        }
        showTab(RecordTab);
        if (purpose == Fetch::Match)
            m_record->matchTake(take, tr("take \"%1\"").arg(QString::fromStdString(take.label)));
        else
            startReplay(take, false);
    });
    connect(s, &LibrarySession::queryFinished, this, &MainWindow::onQueryFinished);
    connect(s, &LibrarySession::sweepProgress, this, [this](int done, int total) {
        if (m_sweepProgress) {
            m_sweepProgress->setMaximum(std::max(1, total));
            m_sweepProgress->setValue(done);
        }
    });
    connect(s, &LibrarySession::sweepFinished, this, [this] {
        if (m_sweepProgress)
            m_sweepProgress->close();
    });
    connect(s, &LibrarySession::recallChoiceFinished, this, [this] {
        if (m_sweepProgress)
            m_sweepProgress->close();
        showTab(TuningTab);
    });
    updateActions();
    emit sessionChanged(s);
}

void MainWindow::onOpened()
{
    LibrarySession *s = session();
    if (!s)
        return;
    rememberRecent(s->path());
    updateActions();
    say(tr("Opened %1 (%n take(s))", nullptr, s->takes()->totalCount()).arg(QDir::toNativeSeparators(s->path())));
    if (m_seedDemo && s->takes()->totalCount() == 0) {
        m_seedDemo = false;
        say(tr("First start: creating the demo library of synthetic glove gestures."));
        // Synthesised on a pool thread: the GUI thread only hands the takes over.
        auto *watcher = new QFutureWatcher<std::vector<Take>>(this);
        QPointer<LibrarySession> target = s;
        connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, target] {
            if (target && target == session()) {
                target->enroll(watcher->result());
                for (const auto &[name, labels] : demoLessons())
                    target->setLesson(name, labels);
            }
            watcher->deleteLater();
        });
        watcher->setFuture(QtConcurrent::run(&m_demoPool, [] { return demoLibraryTakes(); }));
    }
    if (!m_pendingImports.isEmpty())
        importPaths(std::exchange(m_pendingImports, {}));
    emit libraryReady();
}

void MainWindow::onOpenFailed(const QString &message)
{
    updateActions();
    m_indexStatus->setText(tr("No library"));
    say(message, Notification::Severity::Error);
    emit libraryFailedToOpen(message);
    const QString path = session() ? session()->path() : QString();
    auto *box = new QMessageBox(QMessageBox::Warning, tr("Library cannot be opened"), message, QMessageBox::NoButton,
                                this);
    box->setObjectName(QStringLiteral("libraryErrorBox"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    QPushButton *other = box->addButton(tr("Open another…"), QMessageBox::AcceptRole);
    QPushButton *create = box->addButton(tr("Create new…"), QMessageBox::ActionRole);
    QPushButton *fallback = nullptr;
    if (path != defaultLibraryPath())
        fallback = box->addButton(tr("Use default library"), QMessageBox::ActionRole);
    box->addButton(QMessageBox::Cancel);
    // Non-modal: the window stays usable (and tests are not blocked by a nested loop).
    connect(box, &QMessageBox::buttonClicked, this, [this, other, create, fallback](QAbstractButton *button) {
        if (button == other)
            chooseLibrary(false);
        else if (button == create)
            chooseLibrary(true);
        else if (button && button == fallback)
            openLibrary(defaultLibraryPath());
    });
    box->open();
}

void MainWindow::chooseLibrary(bool create)
{
    const QString current = session() && !isServerLocation(session()->path()) ? session()->path()
                                                                              : defaultLibraryPath();
    const QString dir = QFileInfo(current).absolutePath();
    const QString filter = tr("MotionDex libraries (*.motiondex *.sqlite *.db);;All files (*)");
    QString path;
    if (create) {
        QFileDialog dialog(this, tr("New library"), dir, filter);
        dialog.setAcceptMode(QFileDialog::AcceptSave);
        dialog.setDefaultSuffix(QStringLiteral("motiondex"));
        if (dialog.exec() == QDialog::Accepted && !dialog.selectedFiles().isEmpty())
            path = dialog.selectedFiles().first();
    } else {
        path = QFileDialog::getOpenFileName(this, tr("Open library"), dir, filter);
    }
    if (!path.isEmpty())
        openLibrary(path);
}

void MainWindow::openFiles(const QStringList &files)
{
    QStringList takes;
    QString library;
    for (const QString &f : files) {
        if (library.isEmpty() && isLibraryFile(f))
            library = f;
        else
            takes << f;
    }
    if (!library.isEmpty()) {
        m_pendingImports = takes;
        openLibrary(library);
    } else if (!takes.isEmpty()) {
        importPaths(takes);
    }
}

void MainWindow::rememberRecent(const QString &path)
{
    if (!m_options.useSettings)
        return;
    QSettings settings;
    QStringList recent = settings.value(QStringLiteral("library/recent")).toStringList();
    recent.removeAll(path);
    recent.prepend(path);
    settings.setValue(QStringLiteral("library/recent"), recent.mid(0, kRecentLibraries));
    settings.setValue(QStringLiteral("library/last"), path);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu()
{
    m_recentMenu->clear();
    const QStringList recent = m_options.useSettings
                                   ? QSettings().value(QStringLiteral("library/recent")).toStringList()
                                   : QStringList();
    for (const QString &path : recent) {
        QAction *entry = m_recentMenu->addAction(QDir::toNativeSeparators(path), this,
                                                 [this, path] { openLibrary(path); });
        entry->setToolTip(tr("Open the library %1").arg(QDir::toNativeSeparators(path)));
        describeAction(entry);
    }
    m_recentMenu->setEnabled(!recent.isEmpty());
}

// ---- library edits -------------------------------------------------------------

void MainWindow::importDialog(bool folder)
{
    QStringList paths;
    if (folder) {
        const QString dir = chooseMotionFolder(this, tr("Import folder"));
        if (!dir.isEmpty())
            paths << dir;
    } else {
        paths = chooseMotionFiles(this, tr("Import takes"));
    }
    if (!paths.isEmpty())
        importPaths(paths);
}

void MainWindow::editImportOptions()
{
    ImportOptionsDialog dialog(m_loadOptions, this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    m_loadOptions = dialog.options();
    if (m_options.useSettings)
        ImportOptionsDialog::toSettings(m_loadOptions);
}

void MainWindow::importPaths(const QStringList &paths)
{
    LibrarySession *s = session();
    if (!s || s->state() == LibrarySession::State::Opening) {
        m_pendingImports += paths; // imported once the library is open
        return;
    }
    if (!s->isReady() || s->isReadOnly()) {
        say(s->isReady() ? tr("The library is read-only: nothing can be imported into it.") : tr("No library is open."),
            Notification::Severity::Warning);
        return;
    }
    const auto request = s->importPaths(paths, m_loadOptions);
    auto *progress = new QProgressDialog(tr("Importing…"), tr("Cancel"), 0, 1, this);
    progress->setObjectName(QStringLiteral("importProgress"));
    progress->setWindowTitle(tr("Import"));
    progress->setAttribute(Qt::WA_DeleteOnClose);
    progress->setAutoClose(false);
    progress->setAutoReset(false);
    progress->setMinimumDuration(300);
    progress->setWindowModality(Qt::WindowModal);
    // The request's own token: a cancel reaches this import even while it still waits in the queue.
    const CancelToken cancel = request.cancel;
    connect(progress, &QProgressDialog::canceled, this, [cancel] { cancel->store(true); });
    m_imports.insert(request.id, progress);
}

void MainWindow::enrollTakes(std::vector<Take> takes, const QString &what)
{
    LibrarySession *s = session();
    if (!s || !s->isReady() || s->isReadOnly()) {
        say(tr("No writable library is open: the take was not enrolled."), Notification::Severity::Warning);
        return;
    }
    m_enrolls.insert(s->enroll(std::move(takes)), what);
}

void MainWindow::onImportFinished(quint64 request, const ImportReport &report)
{
    const bool isImport = m_imports.contains(request);
    const bool isEnroll = m_enrolls.contains(request);
    if (QProgressDialog *progress = m_imports.take(request))
        progress->close();
    const QString what = m_enrolls.take(request);
    const QList<qint64> ids = report.importedIds();
    if (!ids.isEmpty() && (isImport || isEnroll) && undoStack())
        undoStack()->push(
            new ImportCommand(session(), ids, isEnroll ? what : tr("Import %n take(s)", nullptr, int(ids.size()))));
    const bool problems = report.count(ImportItem::Status::Refused) + report.count(ImportItem::Status::Failed) > 0;
    const QStringList lines = report.summary().split(QLatin1Char('\n'));
    m_lastImportReport = lines.mid(1).join(QLatin1Char('\n'));
    notify(
        {problems ? Notification::Severity::Warning : Notification::Severity::Info, lines.first(), m_lastImportReport});
    if (problems && isImport) {
        auto *box = new QMessageBox(QMessageBox::Warning, tr("Import report"), lines.first(), QMessageBox::Ok, this);
        box->setObjectName(QStringLiteral("importReport"));
        // The first file's reason in the box itself (one refused file is the common case); all of them below.
        const QStringList reasons = lines.mid(1);
        box->setInformativeText(
            reasons.size() > 1
                ? tr("%1\n… and %n more (Show Details).", nullptr, int(reasons.size()) - 1).arg(reasons.first())
                : reasons.value(0));
        box->setDetailedText(m_lastImportReport);
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->open();
    }
    emit importDone(report);
}

void MainWindow::exportSelected()
{
    const QList<qint64> ids = m_library->selectedIds();
    if (ids.isEmpty()) {
        say(tr("Select the takes to export first."));
        return;
    }
    const QString file = QFileDialog::getSaveFileName(this, tr("Export takes"), QStringLiteral("takes.csv"),
                                                      tr("CSV (*.csv);;JSON (*.json)"));
    if (!file.isEmpty() && session())
        session()->exportTakes(ids, file);
}

void MainWindow::exportQuery(QueryExport what, const QString &suggested)
{
    if (!session() || !session()->lastOutcome().hasResult()) {
        say(tr("Match a take or start a source first: there is no query result to export."));
        return;
    }
    const QString file = QFileDialog::getSaveFileName(this, tr("Export"), suggested, tr("CSV (*.csv);;JSON (*.json)"));
    if (!file.isEmpty() && session())
        session()->exportQuery(what, file);
}

void MainWindow::deleteSelected()
{
    const QList<qint64> ids = m_library->selectedIds();
    if (ids.isEmpty() || !session() || session()->isReadOnly())
        return;
    undoStack()->push(new DeleteTakesCommand(session(), ids));
    say(tr("Deleted %n take(s); Edit ▸ Undo brings them back.", nullptr, int(ids.size())));
}

void MainWindow::relabelSelected()
{
    const QList<qint64> ids = m_library->selectedIds();
    LibrarySession *s = session();
    if (ids.isEmpty() || !s || s->isReadOnly())
        return;
    QStringList old;
    for (qint64 id : ids)
        old << s->takes()->labelOf(id);
    bool ok = false;
    const QString label = QInputDialog::getItem(this, tr("Relabel"),
                                                tr("Label for %n take(s):", nullptr, int(ids.size())),
                                                s->takes()->labels(),
                                                std::max(0, int(s->takes()->labels().indexOf(old.first()))), true, &ok)
                              .trimmed();
    if (ok && !label.isEmpty())
        undoStack()->push(new RelabelCommand(s, ids, old, label));
}

void MainWindow::renameLabel()
{
    LibrarySession *s = session();
    if (!s || s->isReadOnly() || s->takes()->labels().isEmpty())
        return;
    bool ok = false;
    const QString from = QInputDialog::getItem(this, tr("Rename a label"), tr("Label:"), s->takes()->labels(), 0, false,
                                               &ok);
    if (!ok)
        return;
    const QString to = QInputDialog::getText(this, tr("Rename a label"), tr("Every take of \"%1\" becomes:").arg(from),
                                             QLineEdit::Normal, from, &ok)
                           .trimmed();
    if (!ok || to.isEmpty() || to == from)
        return;
    const QList<qint64> ids = s->takes()->idsWithLabel(from);
    const QStringList old(QList<QString>(ids.size(), from));
    // The sign's lessons follow it, in the same undo step.
    undoStack()->beginMacro(tr("Rename \"%1\" to \"%2\"").arg(from, to));
    undoStack()->push(new RelabelCommand(s, ids, old, to));
    for (const Lesson &l : s->lessons())
        if (l.labels.contains(from)) {
            QStringList now = l.labels;
            now.removeAll(from);
            undoStack()->push(new SetLessonCommand(s, l.name, l.labels, lessonLabels(now << to), {}));
        }
    undoStack()->endMacro();
}

QStringList MainWindow::selectedLabels() const
{
    QStringList labels;
    if (LibrarySession *s = session())
        for (qint64 id : m_library->selectedIds())
            labels << s->takes()->labelOf(id);
    return lessonLabels(labels);
}

void MainWindow::addSelectedToLesson()
{
    LibrarySession *s = session();
    const QStringList labels = selectedLabels();
    if (!s || s->isReadOnly())
        return;
    if (labels.isEmpty()) {
        say(tr("Select the takes of the signs to put in a lesson first (Library tab)."));
        return;
    }
    bool ok = false;
    const QString name = QInputDialog::getItem(this, tr("Add to a lesson"),
                                               tr("Lesson for %n sign(s): %1", nullptr, int(labels.size()))
                                                   .arg(QLocale().createSeparatedList(labels.mid(0, 8))
                                                        + (labels.size() > 8 ? tr(" …") : QString())),
                                               s->lessonNames(), 0, true, &ok)
                             .trimmed();
    if (!ok)
        return;
    if (const QString problem = lessonNameProblem(name); !problem.isEmpty()) {
        say(tr("Not added: %1.").arg(problem));
        return;
    }
    const QStringList old = s->labelsOfLesson(name);
    const QStringList now = lessonLabels(old + labels);
    if (now == old) {
        say(tr("The lesson \"%1\" has these signs already.").arg(name));
        return;
    }
    undoStack()->push(new SetLessonCommand(
        s, name, old, now, tr("Add %n sign(s) to the lesson \"%1\"", nullptr, int(now.size() - old.size())).arg(name)));
    say(tr("The lesson \"%1\" has %n sign(s); choose it on the Practice tab.", nullptr, int(now.size())).arg(name));
}

void MainWindow::removeSelectedFromLesson()
{
    LibrarySession *s = session();
    const QStringList labels = selectedLabels();
    if (!s || s->isReadOnly() || labels.isEmpty())
        return;
    QStringList names;
    for (const Lesson &l : s->lessons())
        if (std::any_of(labels.begin(), labels.end(), [&](const QString &label) { return l.labels.contains(label); }))
            names << l.name;
    if (names.isEmpty()) {
        say(tr("None of the selected takes' signs is in a lesson."));
        return;
    }
    bool ok = false;
    const QString name = QInputDialog::getItem(this, tr("Remove from a lesson"),
                                               tr("Take %n sign(s) out of the lesson:", nullptr, int(labels.size())),
                                               names, 0, false, &ok);
    if (!ok)
        return;
    const QStringList old = s->labelsOfLesson(name);
    QStringList now = old;
    for (const QString &label : labels)
        now.removeAll(label);
    undoStack()->push(new SetLessonCommand(
        s, name, old, now,
        now.isEmpty()
            ? tr("Remove the lesson \"%1\"").arg(name)
            : tr("Take %n sign(s) out of the lesson \"%1\"", nullptr, int(old.size() - now.size())).arg(name)));
    say(now.isEmpty() ? tr("The lesson \"%1\" had no other sign and is gone; Edit ▸ Undo brings it back.").arg(name)
                      : tr("The lesson \"%1\" has %n sign(s) left.", nullptr, int(now.size())).arg(name));
}

// ---- capture and matching --------------------------------------------------------

void MainWindow::toggleSource()
{
    if (m_capture->isRunning() || m_capture->isStarting()) {
        stopSource();
        return;
    }
    const QString key = m_record->selectedSourceKey();
    if (key == QLatin1String("file")) {
        const QString file = chooseMotionFile(this, tr("Replay a take"));
        if (!file.isEmpty())
            m_capture->startFile(file, m_loadOptions.read);
    } else {
        m_capture->start(key);
    }
    updateSourceAction();
}

void MainWindow::startReplay(const Take &take, bool loop)
{
    m_capture->startReplay(take, loop);
    updateSourceAction();
}

void MainWindow::stopSource()
{
    m_capture->stop();
    updateSourceAction();
}

void MainWindow::setRecording(bool on)
{
    if (on && !m_capture->source() && !m_capture->isStarting())
        toggleSource(); // recording starts the chosen source first
    m_capture->setRecording(on);
}

void MainWindow::updateCuttingByMotion()
{
    const bool on = m_tabs->currentWidget() == m_practice && m_practice->cutsByMotion();
    Eigen::VectorXd weights; // the library's centred scale: speeds in its channel spreads
    if (const auto index = session() ? session()->snapshot() : nullptr)
        weights = index->normalisation().scale();
    m_capture->setCuttingByMotion(on, weights, m_practice->segmenterOptions());
    if (on)
        m_practice->showMotion(false);
}

void MainWindow::matchTake(qint64 id)
{
    if (session())
        m_fetches.insert(session()->fetchTake(id), Fetch::Match);
}

void MainWindow::viewTakes(QList<qint64> ids, const std::optional<Take> &shownFirst)
{
    constexpr int kMostSideBySide = 4;
    if (!session() || ids.isEmpty())
        return;
    if (ids.size() > kMostSideBySide) {
        say(tr("%1 takes are selected; the first %2 are shown side by side.").arg(ids.size()).arg(kMostSideBySide),
            Notification::Severity::Info);
        ids = ids.mid(0, kMostSideBySide);
    }
    m_viewRequests.clear();
    m_viewTakes.clear();
    if (shownFirst) {
        m_viewTakes.push_back(*shownFirst);
        m_viewRequests.push_back(0); // already here
    }
    for (const qint64 id : ids) {
        m_viewTakes.emplace_back();
        m_viewRequests.push_back(session()->fetchTake(id));
        m_fetches.insert(m_viewRequests.back(), Fetch::View);
    }
}

void MainWindow::showFetchedForView(quint64 request, const Take &take)
{
    // Each take fills its place (an answer to an earlier selection has none); the last opens the player.
    const auto at = std::find(m_viewRequests.begin(), m_viewRequests.end(), request);
    if (at == m_viewRequests.end())
        return;
    m_viewTakes[std::size_t(at - m_viewRequests.begin())] = take;
    *at = 0;
    if (std::any_of(m_viewRequests.begin(), m_viewRequests.end(), [](quint64 r) { return r != 0; }))
        return;
    if (!m_player)
        m_player = new MotionPlayer(this);
    m_player->showTakes(m_viewTakes);
    m_player->show();
    m_player->raise();
}

void MainWindow::replayTake(qint64 id)
{
    if (session())
        m_fetches.insert(session()->fetchTake(id), Fetch::Replay);
}

void MainWindow::onQueryFinished(const QueryOutcome &outcome)
{
    ++m_rankingUpdates;
    if (outcome.newestSampleNs > 0)
        m_lastLatencyMs = double(monotonicNowNs() - outcome.newestSampleNs) / 1e6;
    const bool answered = outcome.hasResult();
    m_exportMatches->setEnabled(answered);
    m_exportTrace->setEnabled(answered);
    emit matchesUpdated();
}

void MainWindow::showTab(Tab tab)
{
    m_tabs->setCurrentIndex(tab);
}

void MainWindow::runSweep()
{
    LibrarySession *s = session();
    if (!s || s->takes()->totalCount() < 2) {
        say(tr("The sweep needs a library of at least two takes."));
        return;
    }
    showTab(TuningTab);
    if (!m_sweepProgress) {
        m_sweepProgress = new QProgressDialog(tr("Rebuilding the index for each ε and level count…"), tr("Cancel"), 0,
                                              1, this);
        m_sweepProgress->setObjectName(QStringLiteral("sweepProgress"));
        m_sweepProgress->setWindowTitle(tr("Sweep"));
        m_sweepProgress->setAttribute(Qt::WA_DeleteOnClose);
        m_sweepProgress->setMinimumDuration(200);
        connect(m_sweepProgress, &QProgressDialog::canceled, this, [this] {
            if (session())
                session()->cancelBackgroundWork();
        });
    }
    s->runSweep();
}

// ---- window ------------------------------------------------------------------

void MainWindow::restoreSettings()
{
    if (!m_options.useSettings)
        return;
    QSettings s;
    restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(s.value(QStringLiteral("window/state")).toByteArray());
    m_tabs->setCurrentIndex(s.value(QStringLiteral("window/tab"), 0).toInt());
    m_loadOptions = ImportOptionsDialog::fromSettings();
    // A teacher who changed the cut for a student keeps it; a value that is not a number keeps the default.
    const SegmenterOptions cut = m_practice->segmenterOptions();
    const auto number = [&s](const QString &key, double fallback) {
        bool ok = false;
        const double value = s.value(key).toDouble(&ok);
        return ok && std::isfinite(value) ? value : fallback;
    };
    m_practice->setCutSettings(number(QStringLiteral("practice/onsetSpeed"), cut.onsetSpeed),
                               number(QStringLiteral("practice/pauseSeconds"), cut.quietSeconds));
}

void MainWindow::saveSettings()
{
    if (!m_options.useSettings)
        return;
    QSettings s;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    s.setValue(QStringLiteral("window/state"), saveState());
    s.setValue(QStringLiteral("window/tab"), m_tabs->currentIndex());
    const SegmenterOptions cut = m_practice->segmenterOptions();
    s.setValue(QStringLiteral("practice/onsetSpeed"), cut.onsetSpeed);
    s.setValue(QStringLiteral("practice/pauseSeconds"), cut.quietSeconds);
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    saveSettings();
    stopSource();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    QStringList paths;
    for (const QUrl &url : event->mimeData()->urls())
        if (url.isLocalFile())
            paths << url.toLocalFile();
    if (!paths.isEmpty()) {
        openFiles(paths);
        event->acceptProposedAction();
    }
}

} // namespace motiondex
