#include "main_window.h"

#include "about_dialog.h"
#include "demo_library.h"
#include "import_options_dialog.h"
#include "index_worker.h"
#include "live_plot.h"
#include "match_model.h"
#include "psi_bar_delegate.h"
#include "sweep.h"
#include "take_table_model.h"
#include "tuning_panel.h"

#include "hidapi_transport.h"
#include "readers/reader_registry.h"
#include "hid_glove_source.h"
#include "replay_source.h"
#include "timed_frame.h"

#include <QAction>
#include <QApplication>
#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QCloseEvent>
#include <QComboBox>
#include <QCompleter>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStringListModel>
#include <QTabWidget>
#include <QTableView>
#include <QTime>
#include <QTimer>
#include <QToolBar>
#include <QUndoCommand>
#include <QUndoStack>
#include <QValueAxis>
#include <QVBoxLayout>
#include <QtConcurrent>

#include <algorithm>
#include <cmath>

namespace motiondex {

namespace {

class RelabelCommand : public QUndoCommand
{
public:
    RelabelCommand(std::function<void(qint64, const QString &)> apply, qint64 id, QString oldLabel, QString newLabel)
        : QUndoCommand(QObject::tr("Rename \"%1\" to \"%2\"").arg(oldLabel, newLabel))
        , m_apply(std::move(apply)), m_id(id), m_old(std::move(oldLabel)), m_new(std::move(newLabel))
    {
    }
    void redo() override { m_apply(m_id, m_new); }
    void undo() override { m_apply(m_id, m_old); }

private:
    std::function<void(qint64, const QString &)> m_apply;
    qint64 m_id;
    QString m_old;
    QString m_new;
};

// A query time: "0.0 ms" for a 30 µs query said it took nothing.
QString formatQueryTime(double ms)
{
    if (ms < 1.0)
        return QObject::tr("%1 µs").arg(std::max(1, int(std::lround(ms * 1000.0))));
    return QObject::tr("%1 ms").arg(ms, 0, 'f', 1);
}

QString importFilter()
{
    QStringList patterns;
    for (const auto &reader : ReaderRegistry::instance().readers())
        for (const std::string &ext : reader->extensions())
            patterns << QStringLiteral("*") + QString::fromStdString(ext);
    patterns.removeDuplicates();
    return QObject::tr("Motion takes (%1);;All files (*)").arg(patterns.join(QLatin1Char(' ')));
}

} // namespace

MainWindow::MainWindow(const MainWindowOptions &options, QWidget *parent)
    : QMainWindow(parent)
    , m_options(options)
{
    setWindowTitle(tr("MotionDex"));
    setObjectName(QStringLiteral("mainWindow"));
    setAcceptDrops(true);
    resize(1280, 820);

    m_worker = new IndexWorker;
    m_worker->moveToThread(&m_thread);
    connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    m_thread.setObjectName(QStringLiteral("index worker"));
    // Deliberately not at a lower priority: measured under competing load, a
    // niced worker made the GUI thread wait longer (priority inversion on the
    // locks both take: malloc arenas, event queues, the snapshot mutex).
    m_thread.start();
    IndexWorker *worker = m_worker;
    m_sweepPool = new QThreadPool(this);
    m_sweepPool->setMaxThreadCount(1);
    m_sweepPool->setObjectName(QStringLiteral("sweep"));
    m_runner = new QueryRunner([worker] { return worker->snapshot(); }, this);
    connect(m_runner, &QueryRunner::finished, this, &MainWindow::onQueryFinished);
    m_statusThrottle = new QTimer(this);
    m_statusThrottle->setSingleShot(true);
    m_statusThrottle->setInterval(200);
    connect(m_statusThrottle, &QTimer::timeout, this, &MainWindow::showPendingStatus);

    m_takes = new TakeTableModel(this);
    m_filter = new TakeFilterModel(this);
    m_filter->setSourceModel(m_takes);
    m_matches = new MatchModel(this);
    m_trace = new TraceModel(this);
    m_undo = new QUndoStack(this);
    connect(m_takes, &TakeTableModel::labelsChanged, this, &MainWindow::updateCompleter);
    connect(m_takes, &TakeTableModel::labelEditRequested, this, [this](qint64 id, const QString &from, const QString &to) {
        m_undo->push(new RelabelCommand([this](qint64 i, const QString &l) { applyLabel(i, l); }, id, from, to));
    });

    m_tabs = new QTabWidget;
    m_tabs->setObjectName(QStringLiteral("tabs"));
    m_tabs->addTab(createLibraryTab(), tr("&Library"));
    m_tabs->addTab(createRecordTab(), tr("&Record && match"));
    m_tabs->addTab(createTraceTab(), tr("&Traversal trace"));
    m_tuning = new TuningPanel;
    m_tuning->setObjectName(QStringLiteral("tuningPanel"));
    m_tabs->addTab(m_tuning, tr("T&uning"));
    connect(m_tuning, &TuningPanel::applyRequested, this, &MainWindow::applyParams);
    connect(m_tuning, &TuningPanel::sweepRequested, this, &MainWindow::runSweep);
    connect(m_tabs, &QTabWidget::currentChanged, this, [this](int tab) {
        if (tab == TraceTab && m_traceDirty)
            updateTraceChart();
    });
    setCentralWidget(m_tabs);
    createMenus();
    connectWorker();
    restoreSettings();

    QString path = options.libraryPath;
    if (path.isEmpty() && options.useSettings)
        path = QSettings().value(QStringLiteral("library/last")).toString();
    if (path.isEmpty())
        path = defaultLibraryPath();
    openLibrary(path);
}

MainWindow::~MainWindow()
{
    if (m_source)
        m_source->stop();
    m_worker->cancelImport();
    for (auto *sweep : findChildren<QFutureWatcher<SweepResult> *>())
        sweep->cancel();
    m_thread.quit();
    m_thread.wait();
}

QString MainWindow::defaultLibraryPath()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(QStringLiteral("library.motiondex"));
}

QWidget *MainWindow::createLibraryTab()
{
    auto *page = new QWidget;
    m_libraryLabel = new QLabel;
    m_libraryLabel->setObjectName(QStringLiteral("libraryLabel"));
    m_libraryLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_search = new QLineEdit;
    m_search->setObjectName(QStringLiteral("searchEdit"));
    m_search->setPlaceholderText(tr("Search label, performer, source…"));
    m_search->setClearButtonEnabled(true);
    connect(m_search, &QLineEdit::textChanged, m_filter, &QSortFilterProxyModel::setFilterFixedString);

    m_takeView = new QTableView;
    m_takeView->setObjectName(QStringLiteral("takeTable"));
    m_takeView->setModel(m_filter);
    m_takeView->setSortingEnabled(true);
    m_takeView->sortByColumn(TakeTableModel::Created, Qt::AscendingOrder);
    m_takeView->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_takeView->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_takeView->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    // Fixed widths: ResizeToContents measures every row, which stalls the GUI on a 10,000-take library.
    m_takeView->horizontalHeader()->resizeSection(TakeTableModel::Performer, 140);
    m_takeView->horizontalHeader()->resizeSection(TakeTableModel::Created, 150);
    m_takeView->horizontalHeader()->setSectionResizeMode(TakeTableModel::Source, QHeaderView::Stretch);
    m_takeView->verticalHeader()->setDefaultSectionSize(22);
    m_takeView->verticalHeader()->hide();
    m_takeView->setAlternatingRowColors(true);
    connect(m_takeView->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &MainWindow::updateExplanation);
    connect(m_takeView, &QTableView::activated, this, [this](const QModelIndex &index) {
        if (index.column() != TakeTableModel::Label)
            matchTake(index.data(TakeTableModel::IdRole).toLongLong());
    });

    auto *toolbar = new QHBoxLayout;
    auto addButton = [&](const QString &text, const QString &name, auto slot) {
        auto *b = new QPushButton(text);
        b->setObjectName(name);
        connect(b, &QPushButton::clicked, this, slot);
        toolbar->addWidget(b);
        return b;
    };
    addButton(tr("Import files…"), QStringLiteral("importFiles"), [this] { importDialog(false); });
    addButton(tr("Import folder…"), QStringLiteral("importFolder"), [this] { importDialog(true); });
    addButton(tr("Export…"), QStringLiteral("exportButton"), &MainWindow::exportSelected);
    addButton(tr("Delete"), QStringLiteral("deleteButton"), &MainWindow::deleteSelected);
    addButton(tr("Match"), QStringLiteral("matchButton"), [this] {
        const auto ids = selectedIds();
        if (!ids.isEmpty())
            matchTake(ids.first());
    });
    addButton(tr("Replay"), QStringLiteral("replayButton"), [this] {
        const auto ids = selectedIds();
        if (!ids.isEmpty())
            QMetaObject::invokeMethod(m_worker, [w = m_worker, id = ids.first()] { w->fetchTake(id, FetchForReplay); });
    });
    toolbar->addStretch();
    toolbar->addWidget(m_search, 1);

    m_stats = new QLabel(tr("No index yet."));
    m_stats->setObjectName(QStringLiteral("statsLabel"));
    m_stats->setWordWrap(true);
    m_stats->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto *statsBox = new QGroupBox(tr("Index"));
    auto *statsLayout = new QVBoxLayout(statsBox);
    statsLayout->addWidget(m_stats);
    statsLayout->addStretch();
    statsBox->setMinimumWidth(260);
    statsBox->setMaximumWidth(340);

    auto *center = new QHBoxLayout;
    center->addWidget(m_takeView, 1);
    center->addWidget(statsBox);
    auto *layout = new QVBoxLayout(page);
    layout->addWidget(m_libraryLabel);
    layout->addLayout(toolbar);
    layout->addLayout(center, 1);
    return page;
}

QWidget *MainWindow::createRecordTab()
{
    auto *page = new QWidget;
    m_sourceCombo = new QComboBox;
    m_sourceCombo->setObjectName(QStringLiteral("sourceCombo"));
    for (int c = 0; c < demoClassCount(); ++c)
        m_sourceCombo->addItem(tr("Demo replay: %1").arg(QString::fromStdString(syntheticGestureName(c))), QStringLiteral("demo:%1").arg(c));
    m_sourceCombo->addItem(tr("Replay a take file…"), QStringLiteral("file"));
    QString hidError;
    const auto devices = HidapiTransport::enumerate(&hidError);
    for (const HidDeviceInfo &info : devices)
        m_sourceCombo->addItem(tr("HID: %1").arg(info.displayName()), QStringLiteral("hid:") + HidDeviceAddress::fromInfo(info).toString());
    if (devices.empty())
        m_sourceCombo->addItem(tr("HID glove: none connected"), QString());

    m_startButton = new QPushButton(tr("Start source"));
    m_startButton->setObjectName(QStringLiteral("startSource"));
    m_startButton->setShortcut(QKeySequence(Qt::Key_F5));
    m_startButton->setToolTip(tr("Start or stop the source (F5)"));
    connect(m_startButton, &QPushButton::clicked, this, [this] {
        if (m_source && m_source->state() == MotionSource::State::Running)
            stopSource();
        else
            startSelectedSource();
    });
    m_recordButton = new QPushButton(tr("● Record"));
    m_recordButton->setObjectName(QStringLiteral("recordButton"));
    m_recordButton->setCheckable(true);
    m_recordButton->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    m_recordButton->setToolTip(tr("Start or stop recording (Ctrl+R)"));
    connect(m_recordButton, &QPushButton::toggled, this, &MainWindow::setRecording);
    m_sourceStatus = new QLabel(tr("Source stopped."));
    m_sourceStatus->setObjectName(QStringLiteral("sourceStatus"));

    auto *sourceRow = new QHBoxLayout;
    sourceRow->addWidget(new QLabel(tr("Source:")));
    sourceRow->addWidget(m_sourceCombo, 1);
    sourceRow->addWidget(m_startButton);
    sourceRow->addWidget(m_recordButton);
    sourceRow->addWidget(m_sourceStatus, 1);

    m_livePlot = new LivePlot;
    m_livePlot->setObjectName(QStringLiteral("livePlot"));
    m_livePlot->setTitle(tr("Live channels"));

    // Matching panel.
    m_windowFrames = new QSpinBox;
    m_windowFrames->setObjectName(QStringLiteral("windowFrames"));
    m_windowFrames->setRange(10, 5000);
    m_windowFrames->setValue(100);
    m_windowFrames->setSuffix(tr(" frames"));
    connect(m_windowFrames, &QSpinBox::editingFinished, this, [this] { m_windowFramesFromLibrary = false; });
    m_topK = new QSpinBox;
    m_topK->setObjectName(QStringLiteral("topK"));
    m_topK->setRange(1, 100);
    m_topK->setValue(5);
    m_matchView = new QTableView;
    m_matchView->setObjectName(QStringLiteral("matchTable"));
    m_matchView->setModel(m_matches);
    m_matchView->setItemDelegateForColumn(MatchModel::Psi, new PsiBarDelegate(m_matchView));
    m_matchView->horizontalHeader()->setSectionResizeMode(MatchModel::Psi, QHeaderView::Stretch);
    m_matchView->horizontalHeader()->setSectionResizeMode(MatchModel::Rank, QHeaderView::ResizeToContents);
    m_matchView->horizontalHeader()->setSectionResizeMode(MatchModel::Label, QHeaderView::ResizeToContents);
    m_matchView->horizontalHeader()->setSectionResizeMode(MatchModel::Take, QHeaderView::ResizeToContents);
    m_matchView->verticalHeader()->hide();
    m_matchView->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_matchStatus = new QLabel(tr("Start a source or choose Match on a take."));
    m_matchStatus->setObjectName(QStringLiteral("matchStatus"));
    m_matchStatus->setWordWrap(true);
    auto *matchBox = new QGroupBox(tr("Live matching"));
    auto *matchForm = new QFormLayout(matchBox);
    matchForm->addRow(tr("Window"), m_windowFrames);
    matchForm->addRow(tr("Top k"), m_topK);
    matchForm->addRow(m_matchView);
    matchForm->addRow(m_matchStatus);
    matchBox->setMinimumWidth(330);

    // Review of the last recording.
    m_reviewPlot = new LivePlot;
    m_reviewPlot->setObjectName(QStringLiteral("reviewPlot"));
    m_reviewPlot->setTitle(tr("Recorded take: drag the dashed lines to trim it"));
    m_trimStart = new QSpinBox;
    m_trimStart->setObjectName(QStringLiteral("trimStart"));
    m_trimEnd = new QSpinBox;
    m_trimEnd->setObjectName(QStringLiteral("trimEnd"));
    for (QSpinBox *s : {m_trimStart, m_trimEnd}) {
        s->setRange(0, 0);
        s->setSuffix(tr(" frames"));
        connect(s, &QSpinBox::valueChanged, this, &MainWindow::updateReviewTrim);
    }
    // Dragging a marker on the plot moves the spin box, which moves the marker back into agreement.
    connect(m_reviewPlot, &LivePlot::trimDragged, this, [this](int first, int last) {
        m_trimStart->setValue(first);
        m_trimEnd->setValue(last);
    });
    m_labelEdit = new QLineEdit;
    m_labelEdit->setObjectName(QStringLiteral("labelEdit"));
    m_labelEdit->setPlaceholderText(tr("label, e.g. wave"));
    m_labelEdit->setCompleter(new QCompleter(new QStringListModel(this), this));
    m_performerEdit = new QLineEdit;
    m_performerEdit->setObjectName(QStringLiteral("performerEdit"));
    m_performerEdit->setPlaceholderText(tr("performer"));
    m_enrollButton = new QPushButton(tr("Enroll"));
    m_enrollButton->setObjectName(QStringLiteral("enrollButton"));
    m_enrollButton->setEnabled(false);
    connect(m_enrollButton, &QPushButton::clicked, this, &MainWindow::enrollReview);
    auto *matchReview = new QPushButton(tr("Match"));
    matchReview->setObjectName(QStringLiteral("matchReview"));
    connect(matchReview, &QPushButton::clicked, this, [this] {
        if (m_hasReview) {
            const int a = m_trimStart->value(), b = m_trimEnd->value();
            m_runner->submit(m_review.frames.middleRows(a, std::max(1, b - a + 1)), m_topK->value());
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
    reviewRow->addWidget(m_enrollButton);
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

    auto *layout = new QVBoxLayout(page);
    layout->addLayout(sourceRow);
    layout->addWidget(split, 1);
    return page;
}

QWidget *MainWindow::createTraceTab()
{
    auto *page = new QWidget;
    m_traceChart = new QChart;
    m_traceChart->setTitle(tr("Candidates remaining per level"));
    m_traceChart->legend()->hide();
    auto *view = new QChartView(m_traceChart);
    view->setMinimumHeight(240);
    view->setRenderHint(QPainter::Antialiasing);
    m_traceView = new QTableView;
    m_traceView->setObjectName(QStringLiteral("traceTable"));
    m_traceView->setModel(m_trace);
    m_traceView->verticalHeader()->hide();
    m_traceView->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_traceStatus = new QLabel(tr("No query yet: start a source or choose Match on a take."));
    m_traceStatus->setObjectName(QStringLiteral("traceStatus"));
    m_explanation = new QLabel(tr("Select a take in the library to see where this query pruned it."));
    m_explanation->setObjectName(QStringLiteral("explanation"));
    m_explanation->setWordWrap(true);
    m_explanation->setTextFormat(Qt::RichText);
    auto *layout = new QVBoxLayout(page);
    layout->addWidget(m_traceStatus);
    layout->addWidget(view, 1);
    layout->addWidget(m_traceView, 1);
    layout->addWidget(m_explanation);
    return page;
}

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&New library…"), QKeySequence::New, this, [this] { chooseLibrary(true); });
    file->addAction(tr("&Open library…"), QKeySequence::Open, this, [this] { chooseLibrary(false); });
    file->addSeparator();
    file->addAction(tr("&Import files…"), QKeySequence(Qt::CTRL | Qt::Key_I), this, [this] { importDialog(false); });
    file->addAction(tr("Import &folder…"), this, [this] { importDialog(true); });
    file->addAction(tr("Import &options…"), this, &MainWindow::editImportOptions);
    file->addAction(tr("&Export selected…"), QKeySequence(Qt::CTRL | Qt::Key_E), this, &MainWindow::exportSelected);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    QAction *undo = m_undo->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction *redo = m_undo->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    edit->addAction(tr("&Delete selected takes"), QKeySequence::Delete, this, &MainWindow::deleteSelected);
    edit->addAction(tr("&Find"), QKeySequence::Find, this, [this] {
        showTab(LibraryTab);
        m_search->setFocus();
    });

    QMenu *index = menuBar()->addMenu(tr("&Index"));
    index->addAction(tr("&Rebuild"), this, [this] { QMetaObject::invokeMethod(m_worker, &IndexWorker::rebuild); });
    index->addAction(tr("Run &sweep…"), this, &MainWindow::runSweep);

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About MotionDex"), this, [this] { showAboutDialog(this); });
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::connectWorker()
{
    connect(m_worker, &IndexWorker::libraryOpened, this, &MainWindow::onLibraryOpened);
    connect(m_worker, &IndexWorker::libraryFailed, this, &MainWindow::onLibraryFailed);
    connect(m_worker, &IndexWorker::indexChanged, this, &MainWindow::onIndexChanged);
    connect(m_worker, &IndexWorker::takesAdded, this, [this](const QList<TakeInfo> &takes) {
        m_takes->add(takes); // labelsChanged() updates the completer when a label is new
        updateLibraryLabel();
    });
    connect(m_worker, &IndexWorker::takesRemoved, this, [this](const QList<qint64> &ids) {
        m_takes->remove(ids);
        updateLibraryLabel();
    });
    connect(m_worker, &IndexWorker::labelChanged, m_takes, &TakeTableModel::setLabel);
    connect(m_worker, &IndexWorker::importProgress, this, [this](int done, int total, const QString &file) {
        if (!m_importProgress)
            return;
        m_importProgress->setMaximum(std::max(1, total));
        m_importProgress->setValue(done);
        m_importProgress->setLabelText(file.isEmpty() ? tr("Finishing…") : tr("Reading %1").arg(QFileInfo(file).fileName()));
    });
    connect(m_worker, &IndexWorker::importFinished, this, &MainWindow::onImportFinished);
    connect(m_worker, &IndexWorker::takeFetched, this, &MainWindow::onTakeFetched);
    connect(m_worker, &IndexWorker::exportFinished, this, [this](const QString &file, int count, const QString &error) {
        if (error.isEmpty())
            setStatus(tr("Exported %n take(s) to %1", nullptr, count).arg(QDir::toNativeSeparators(file)));
        else
            QMessageBox::warning(this, tr("Export failed"), tr("%1 could not be written: %2").arg(file, error));
    });
    connect(m_worker, &IndexWorker::errorOccurred, this, [this](const QString &message) {
        setStatus(message);
        statusBar()->setToolTip(message);
    });
    connect(m_worker, &IndexWorker::busyChanged, this, [this](bool busy, const QString &what) {
        if (busy)
            statusBar()->showMessage(what + QStringLiteral("…"));
        else
            statusBar()->clearMessage();
    });
}

void MainWindow::restoreSettings()
{
    if (!m_options.useSettings)
        return;
    QSettings s;
    restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(s.value(QStringLiteral("window/state")).toByteArray());
    m_tabs->setCurrentIndex(s.value(QStringLiteral("window/tab"), 0).toInt());
    IndexParams p;
    p.epsilon = s.value(QStringLiteral("index/epsilon"), p.epsilon).toDouble();
    p.levels = s.value(QStringLiteral("index/levels"), p.levels).toInt();
    p.maxEntriesPerNode = s.value(QStringLiteral("index/maxEntries"), p.maxEntriesPerNode).toInt();
    p.psiK = s.value(QStringLiteral("index/psiK"), p.psiK).toInt();
    p.delta.estimator = s.value(QStringLiteral("index/quantileDelta"), false).toBool() ? DeltaEstimator::Quantile : DeltaEstimator::LargestSpread;
    p.delta.quantile = s.value(QStringLiteral("index/quantile"), p.delta.quantile).toDouble();
    const QVariantMap overrides = s.value(QStringLiteral("index/deltaOverrides")).toMap();
    for (auto it = overrides.begin(); it != overrides.end(); ++it)
        p.delta.overrides[it.key().toInt()] = it.value().toDouble();
    m_tuning->setParams(p);
    QMetaObject::invokeMethod(m_worker, [w = m_worker, p] { w->setParams(p); });
    m_importOptions = ImportOptionsDialog::fromSettings();
    m_topK->setValue(s.value(QStringLiteral("match/topK"), m_topK->value()).toInt());
    if (s.contains(QStringLiteral("match/window"))) {
        m_windowFrames->setValue(s.value(QStringLiteral("match/window")).toInt());
        m_windowFramesFromLibrary = false;
    }
}

void MainWindow::saveSettings()
{
    if (!m_options.useSettings)
        return;
    QSettings s;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    s.setValue(QStringLiteral("window/state"), saveState());
    s.setValue(QStringLiteral("window/tab"), m_tabs->currentIndex());
    if (m_libraryReady)
        s.setValue(QStringLiteral("library/last"), m_libraryPath);
    const IndexParams p = m_tuning->params();
    s.setValue(QStringLiteral("index/epsilon"), p.epsilon);
    s.setValue(QStringLiteral("index/levels"), p.levels);
    s.setValue(QStringLiteral("index/maxEntries"), p.maxEntriesPerNode);
    s.setValue(QStringLiteral("index/psiK"), p.psiK);
    s.setValue(QStringLiteral("index/quantileDelta"), p.delta.estimator == DeltaEstimator::Quantile);
    s.setValue(QStringLiteral("index/quantile"), p.delta.quantile);
    QVariantMap overrides;
    for (const auto &[level, delta] : p.delta.overrides)
        overrides.insert(QString::number(level), delta);
    s.setValue(QStringLiteral("index/deltaOverrides"), overrides);
    s.setValue(QStringLiteral("match/topK"), m_topK->value());
    if (!m_windowFramesFromLibrary)
        s.setValue(QStringLiteral("match/window"), m_windowFrames->value());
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
        importPaths(paths);
        event->acceptProposedAction();
    }
}

void MainWindow::showTab(Tab tab)
{
    m_tabs->setCurrentIndex(tab);
}

void MainWindow::updateLibraryLabel()
{
    m_libraryLabel->setText(tr("Library: <b>%1</b> — %n take(s)", nullptr, m_takes->totalCount())
                                .arg(QDir::toNativeSeparators(m_libraryPath).toHtmlEscaped()));
}

void MainWindow::setStatus(const QString &text)
{
    statusBar()->showMessage(text, 8000);
}

void MainWindow::openLibrary(const QString &path)
{
    m_libraryReady = false;
    m_seedDemo = m_options.seedDemoLibrary && !QFileInfo::exists(path)
                 && (path == defaultLibraryPath() || path == m_options.libraryPath);
    m_libraryLabel->setText(tr("Opening %1…").arg(QDir::toNativeSeparators(path)));
    QMetaObject::invokeMethod(m_worker, [w = m_worker, path] { w->openLibrary(path); });
}

void MainWindow::onLibraryOpened(const QString &path, const QList<TakeInfo> &takes)
{
    m_libraryPath = path;
    m_libraryReady = true;
    m_takes->reset(takes);
    m_undo->clear();
    updateLibraryLabel();
    setWindowTitle(tr("%1 — MotionDex").arg(QFileInfo(path).fileName()));
    if (m_seedDemo && takes.isEmpty()) {
        m_seedDemo = false;
        setStatus(tr("First start: creating the demo library of synthetic glove gestures."));
        enrollTakes(demoLibraryTakes());
    }
    emit libraryReady();
}

void MainWindow::onLibraryFailed(const QString &path, const QString &message)
{
    m_libraryLabel->setText(tr("No library open: %1").arg(message.toHtmlEscaped()));
    emit libraryFailedToOpen(message);
    auto *box = new QMessageBox(QMessageBox::Warning, tr("Library cannot be opened"), message, QMessageBox::NoButton, this);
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
    const QString dir = QFileInfo(m_libraryPath.isEmpty() ? defaultLibraryPath() : m_libraryPath).absolutePath();
    const QString filter = tr("MotionDex libraries (*.motiondex *.sqlite *.db);;All files (*)");
    const QString path = create ? QFileDialog::getSaveFileName(this, tr("New library"), dir, filter)
                                : QFileDialog::getOpenFileName(this, tr("Open library"), dir, filter);
    if (!path.isEmpty())
        openLibrary(path);
}

void MainWindow::onIndexChanged(const IndexSummary &summary)
{
    m_summary = summary;
    const IndexStats &s = summary.stats;
    QStringList entries;
    for (int e : s.entriesPerLevel)
        entries << QString::number(e);
    QString text;
    if (s.takes == 0) {
        text = tr("The library is empty: import or record takes to build an index.");
    } else {
        text = tr("<b>%1</b> takes indexed<br>%2 levels, ε = %3<br>Entries per level: %4<br>"
                  "%5<br>Memory: %6<br>Build: %7 ms (SVD %8 ms, insert %9 ms)<br>at %10")
                   .arg(s.takes)
                   .arg(s.levels)
                   .arg(summary.params.epsilon)
                   .arg(entries.join(QStringLiteral(" · ")))
                   .arg(tr("Tree: %1 of %2 levels built as nodes, %3 nodes, %4 leaves; a take is in %5 leaves on average")
                            .arg(s.materialisedLevels).arg(s.levels).arg(s.treeNodes).arg(s.treeLeaves)
                            .arg(s.meanReplication, 0, 'f', 1))
                   .arg(formatBytes(s.treeBytes + s.signatureBytes))
                   .arg(summary.buildMs, 0, 'f', 1)
                   .arg(s.featureSpaceMs, 0, 'f', 1)
                   .arg(s.insertMs, 0, 'f', 1)
                   .arg(QLocale().toString(summary.builtAt.time(), QStringLiteral("HH:mm:ss")));
    }
    if (!summary.error.isEmpty())
        text += tr("<br><font color='#b00'>Last rebuild failed: %1</font>").arg(summary.error.toHtmlEscaped());
    m_stats->setText(text);
    m_tuning->setSummary(summary);
    if (m_windowFramesFromLibrary && m_takes->typicalFrames() > 0)
        m_windowFrames->setValue(m_takes->typicalFrames());
    emit indexUpdated();
}

void MainWindow::importDialog(bool folder)
{
    QStringList paths;
    if (folder) {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Import folder"));
        if (!dir.isEmpty())
            paths << dir;
    } else {
        paths = QFileDialog::getOpenFileNames(this, tr("Import takes"), QString(), importFilter());
    }
    if (!paths.isEmpty())
        importPaths(paths);
}

void MainWindow::editImportOptions()
{
    ImportOptionsDialog dialog(m_importOptions, this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    m_importOptions = dialog.options();
    if (m_options.useSettings)
        ImportOptionsDialog::toSettings(m_importOptions);
}

void MainWindow::importPaths(const QStringList &paths)
{
    if (!m_importProgress) {
        m_importProgress = new QProgressDialog(tr("Importing…"), tr("Cancel"), 0, 1, this);
        m_importProgress->setObjectName(QStringLiteral("importProgress"));
        m_importProgress->setWindowTitle(tr("Import"));
        m_importProgress->setAutoClose(false);
        m_importProgress->setAutoReset(false);
        m_importProgress->setMinimumDuration(300);
        // cancelImport() is an atomic flag: the worker sees it between files.
        connect(m_importProgress, &QProgressDialog::canceled, this, [this] { m_worker->cancelImport(); });
    }
    m_importProgress->reset();
    m_importProgress->setValue(0);
    QMetaObject::invokeMethod(m_worker, [w = m_worker, paths, options = m_importOptions] { w->importPaths(paths, options); });
}

void MainWindow::onImportFinished(int imported, const QList<ImportFailure> &failures, bool cancelled)
{
    if (m_importProgress)
        m_importProgress->hide();
    QString summary = cancelled ? tr("Import cancelled: %n take(s) imported.", nullptr, imported)
                                : tr("%n take(s) imported.", nullptr, imported);
    QStringList lines;
    for (const ImportFailure &f : failures)
        lines << QStringLiteral("%1: %2").arg(QDir::toNativeSeparators(f.file), f.reason);
    m_lastImportReport = lines.join(QLatin1Char('\n'));
    if (!failures.isEmpty()) {
        summary += QLatin1Char(' ') + tr("%n file(s) could not be read.", nullptr, int(failures.size()));
        auto *box = new QMessageBox(QMessageBox::Warning, tr("Import report"), summary, QMessageBox::Ok, this);
        box->setObjectName(QStringLiteral("importReport"));
        box->setDetailedText(m_lastImportReport);
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->open();
    }
    setStatus(summary);
    updateLibraryLabel();
    emit importDone();
}

void MainWindow::enrollTakes(std::vector<Take> takes)
{
    QMetaObject::invokeMethod(m_worker, [w = m_worker, takes = std::move(takes)]() mutable { w->addTakes(std::move(takes)); });
}

void MainWindow::applyParams(const IndexParams &params)
{
    m_tuning->setParams(params);
    QMetaObject::invokeMethod(m_worker, [w = m_worker, params] { w->setParams(params); });
}

void MainWindow::applyLabel(qint64 id, const QString &label)
{
    m_takes->setLabel(id, label);
    QMetaObject::invokeMethod(m_worker, [w = m_worker, id, label] { w->setLabel(id, label); });
}

void MainWindow::updateCompleter()
{
    if (!m_labelEdit)
        return;
    if (auto *model = qobject_cast<QStringListModel *>(m_labelEdit->completer()->model()))
        model->setStringList(m_takes->labels());
}

QList<qint64> MainWindow::selectedIds() const
{
    QList<qint64> ids;
    for (const QModelIndex &index : m_takeView->selectionModel()->selectedRows())
        ids << index.data(TakeTableModel::IdRole).toLongLong();
    return ids;
}

void MainWindow::deleteSelected()
{
    const QList<qint64> ids = selectedIds();
    if (ids.isEmpty())
        return;
    if (QMessageBox::question(this, tr("Delete takes"), tr("Delete %n take(s) from the library? This cannot be undone.", nullptr, int(ids.size())))
        != QMessageBox::Yes)
        return;
    QMetaObject::invokeMethod(m_worker, [w = m_worker, ids] { w->removeTakes(ids); });
}

void MainWindow::exportSelected()
{
    const QList<qint64> ids = selectedIds();
    if (ids.isEmpty()) {
        setStatus(tr("Select the takes to export first."));
        return;
    }
    const QString file = QFileDialog::getSaveFileName(this, tr("Export takes"), QStringLiteral("takes.csv"),
                                                      tr("CSV (*.csv);;JSON (*.json)"));
    if (!file.isEmpty())
        QMetaObject::invokeMethod(m_worker, [w = m_worker, ids, file] { w->exportTakes(ids, file); });
}

void MainWindow::matchTake(qint64 id)
{
    QMetaObject::invokeMethod(m_worker, [w = m_worker, id] { w->fetchTake(id, FetchForMatch); });
}

void MainWindow::onTakeFetched(qint64, int purpose, const Take &take)
{
    if (purpose == FetchForMatch) {
        showTab(RecordTab);
        m_matchStatus->setText(tr("Matching %1…").arg(QString::fromStdString(take.label)));
        m_runner->submit(take.frames, m_topK->value());
    } else {
        showTab(RecordTab);
        startReplay(take, false);
    }
}

void MainWindow::startSelectedSource()
{
    const QString key = m_sourceCombo->currentData().toString();
    if (key.startsWith(QLatin1String("demo:"))) {
        startReplay(demoReplayTake(key.mid(5).toInt()), true);
    } else if (key == QLatin1String("file")) {
        const QString file = QFileDialog::getOpenFileName(this, tr("Replay a take"), QString(), importFilter());
        if (file.isEmpty())
            return;
        stopSource();
        m_source = std::make_unique<ReplaySource>(file);
        auto *replay = static_cast<ReplaySource *>(m_source.get());
        connect(replay, &ReplaySource::loaded, this, [this] {
            m_sourceChannels = m_source->channelNames();
            m_sourceRate = m_source->nominalRate();
            m_livePlot->setChannels(m_sourceChannels, m_sourceRate);
        });
        connect(m_source.get(), &MotionSource::framesAvailable, this, &MainWindow::onFramesAvailable);
        connect(m_source.get(), &MotionSource::stateChanged, this, &MainWindow::onSourceStateChanged);
        connect(m_source.get(), &MotionSource::errorOccurred, this, [this](const QString &m) { m_sourceStatus->setText(m); });
        m_matchWindow.clear();
        m_source->start();
    } else if (key.startsWith(QLatin1String("hid:"))) {
        const auto address = HidDeviceAddress::parse(key.mid(4));
        if (!address)
            return;
        stopSource();
        auto hid = std::make_unique<HidGloveSource>(*address);
        if (!hid->open()) {
            m_sourceStatus->setText(hid->errorString());
            return;
        }
        m_source = std::move(hid);
        m_sourceChannels = m_source->channelNames();
        m_sourceRate = m_source->nominalRate() > 0 ? m_source->nominalRate() : 100.0;
        m_livePlot->setChannels(m_sourceChannels, m_sourceRate);
        connect(m_source.get(), &MotionSource::framesAvailable, this, &MainWindow::onFramesAvailable);
        connect(m_source.get(), &MotionSource::stateChanged, this, &MainWindow::onSourceStateChanged);
        connect(m_source.get(), &MotionSource::errorOccurred, this, [this](const QString &m) { m_sourceStatus->setText(m); });
        m_matchWindow.clear();
        m_source->start();
    }
}

void MainWindow::startReplay(const Take &take, bool loop)
{
    stopSource();
    auto replay = std::make_unique<ReplaySource>(take);
    replay->setLooping(loop);
    m_source = std::move(replay);
    m_sourceChannels = m_source->channelNames();
    m_sourceRate = m_source->nominalRate() > 0 ? m_source->nominalRate() : 100.0;
    m_livePlot->setChannels(m_sourceChannels, m_sourceRate);
    m_livePlot->setTitle(tr("Live: replay of \"%1\"").arg(QString::fromStdString(take.label)));
    connect(m_source.get(), &MotionSource::framesAvailable, this, &MainWindow::onFramesAvailable);
    connect(m_source.get(), &MotionSource::stateChanged, this, &MainWindow::onSourceStateChanged);
    connect(m_source.get(), &MotionSource::errorOccurred, this, [this](const QString &m) { m_sourceStatus->setText(m); });
    m_matchWindow.clear();
    m_source->start();
    onSourceStateChanged();
}

void MainWindow::stopSource()
{
    if (!m_source)
        return;
    m_source->stop();
    onFramesAvailable(); // what was produced before the stop
    if (m_recording)
        setRecording(false);
    m_source.reset();
    m_startButton->setText(tr("Start source"));
    m_sourceStatus->setText(tr("Source stopped."));
}

void MainWindow::onSourceStateChanged()
{
    if (!m_source)
        return;
    const auto state = m_source->state();
    const bool running = state == MotionSource::State::Running;
    m_startButton->setText(running ? tr("Stop source") : tr("Start source"));
    switch (state) {
    case MotionSource::State::Running:
        m_sourceStatus->setText(tr("%1 — %2 channels at %3 Hz").arg(m_source->name()).arg(m_sourceChannels.size()).arg(m_sourceRate));
        break;
    case MotionSource::State::Stopped:
        m_sourceStatus->setText(tr("%1 ended.").arg(m_source->name()));
        break;
    case MotionSource::State::Disconnected:
        m_sourceStatus->setText(tr("%1 disconnected; the recording so far is kept.").arg(m_source->name()));
        break;
    case MotionSource::State::Error:
        m_sourceStatus->setText(m_source->errorString());
        break;
    }
    // A source that ends or drops out mid-recording: keep the take so far.
    if (!running && m_recording) {
        onFramesAvailable();
        setRecording(false);
    }
}

void MainWindow::onFramesAvailable()
{
    if (!m_source)
        return;
    const std::vector<TimedFrame> frames = m_source->drain();
    if (frames.empty())
        return;
    const int window = m_windowFrames->value();
    for (const TimedFrame &f : frames) {
        m_livePlot->appendFrame(f.values.data(), int(f.values.size()));
        m_matchWindow.push_back(f.values);
        if (m_recording)
            m_recorded.push_back(f.values);
    }
    while (int(m_matchWindow.size()) > window)
        m_matchWindow.pop_front();
    if (m_matchWindow.size() < std::min<std::size_t>(window, 10))
        return;
    const Eigen::Index cols = Eigen::Index(m_matchWindow.front().size());
    Eigen::MatrixXd w(Eigen::Index(m_matchWindow.size()), cols);
    for (std::size_t r = 0; r < m_matchWindow.size(); ++r)
        for (Eigen::Index c = 0; c < cols && c < Eigen::Index(m_matchWindow[r].size()); ++c)
            w(Eigen::Index(r), c) = m_matchWindow[r][c];
    m_runner->submit(std::move(w), m_topK->value(), frames.back().timestampNs);
}

void MainWindow::setRecording(bool on)
{
    if (on == m_recording)
        return;
    if (on) {
        // A source still starting up (its state is posted asynchronously) is kept.
        if (!m_source) {
            startSelectedSource();
            if (!m_source) {
                const QSignalBlocker block(m_recordButton);
                m_recordButton->setChecked(false);
                return;
            }
        }
        m_recorded.clear();
        m_recording = true;
        const QSignalBlocker block(m_recordButton);
        m_recordButton->setChecked(true);
        m_recordButton->setText(tr("■ Stop recording"));
        return;
    }
    m_recording = false;
    m_recordButton->setText(tr("● Record"));
    {
        const QSignalBlocker block(m_recordButton);
        m_recordButton->setChecked(false);
    }
    finishRecording();
}

void MainWindow::finishRecording()
{
    if (m_recorded.empty()) {
        m_reviewStatus->setText(tr("Nothing was recorded."));
        return;
    }
    m_review = Take{};
    const Eigen::Index cols = Eigen::Index(m_recorded.front().size());
    m_review.frames.resize(Eigen::Index(m_recorded.size()), cols);
    for (std::size_t r = 0; r < m_recorded.size(); ++r)
        for (Eigen::Index c = 0; c < cols; ++c)
            m_review.frames(Eigen::Index(r), c) = c < Eigen::Index(m_recorded[r].size()) ? m_recorded[r][c] : 0.0;
    for (const QString &n : m_sourceChannels)
        m_review.channelNames.push_back(n.toStdString());
    m_review.frameRate = m_sourceRate;
    m_review.source = m_source ? m_source->name().toStdString() : std::string("recording");
    m_recorded.clear();
    m_hasReview = true;
    const int last = int(m_review.frames.rows()) - 1;
    m_trimStart->setRange(0, last);
    m_trimEnd->setRange(0, last);
    m_trimStart->setValue(0);
    m_trimEnd->setValue(last);
    m_reviewPlot->setChannels(m_sourceChannels, m_sourceRate);
    m_reviewPlot->showTake(m_review.frames, m_sourceRate);
    updateReviewTrim();
    m_enrollButton->setEnabled(true);
    m_reviewStatus->setText(tr("Recorded %1 frames (%2 s). Trim, label and enroll it.").arg(last + 1).arg((last + 1) / m_sourceRate, 0, 'f', 2));
    emit reviewReady();
}

void MainWindow::updateReviewTrim()
{
    if (!m_hasReview)
        return;
    if (m_trimEnd->value() < m_trimStart->value())
        m_trimEnd->setValue(m_trimStart->value());
    m_reviewPlot->setTrim(m_trimStart->value(), m_trimEnd->value());
}

void MainWindow::enrollReview()
{
    if (!m_hasReview)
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
    std::vector<Take> batch;
    batch.push_back(std::move(take));
    enrollTakes(std::move(batch));
    m_hasReview = false;
    m_enrollButton->setEnabled(false);
    m_reviewStatus->setText(done);
}

void MainWindow::onQueryFinished(const QueryOutcome &outcome)
{
    m_lastOutcome = outcome;
    ++m_rankingUpdates;
    if (outcome.newestSampleNs > 0)
        m_lastLatencyMs = (monotonicNowNs() - outcome.newestSampleNs) / 1e6;
    const QString time = QTime::currentTime().toString(QStringLiteral("HH:mm:ss.zzz"));
    if (!outcome.error.isEmpty()) {
        m_matches->setMatches({});
        m_pendingMatchStatus = outcome.error;
        m_pendingTraceStatus = outcome.error;
        m_trace->setTrace({});
    } else {
        m_matches->setMatches(outcome.result.matches);
        m_pendingMatchStatus = tr("Updated %1 · %2 of %3 takes were candidates · query %4")
                                   .arg(time)
                                   .arg(outcome.result.candidateCount)
                                   .arg(outcome.index->size())
                                   .arg(formatQueryTime(outcome.elapsedMs));
        m_pendingTraceStatus = tr("Query at %1: %2 candidates after %3 levels (ε = %4).")
                                   .arg(time)
                                   .arg(outcome.result.candidateCount)
                                   .arg(outcome.result.trace.size())
                                   .arg(outcome.index->params().epsilon);
    }
    // The ranking table follows every query; the status lines (word-wrapped
    // labels, whose every change re-lays out the page) at most 5 times a second.
    if (!m_statusThrottle->isActive()) {
        showPendingStatus();
        m_statusThrottle->start();
    }
    m_traceDirty = true;
    // Trace chart and explanation are only redrawn while visible: at 20+ rankings/s they cost more than the table.
    if (m_tabs->currentIndex() == TraceTab)
        updateTraceChart();
    emit matchesUpdated();
}

void MainWindow::showPendingStatus()
{
    if (!m_pendingMatchStatus.isEmpty())
        m_matchStatus->setText(std::exchange(m_pendingMatchStatus, QString()));
    if (!m_pendingTraceStatus.isEmpty())
        m_traceStatus->setText(std::exchange(m_pendingTraceStatus, QString()));
}

void MainWindow::updateTraceChart()
{
    m_traceDirty = false;
    updateExplanation(); // also sets the trace rows with the highlight
    m_traceChart->removeAllSeries();
    for (QAbstractAxis *axis : m_traceChart->axes()) {
        m_traceChart->removeAxis(axis);
        delete axis;
    }
    const auto &trace = m_lastOutcome.result.trace;
    if (!m_lastOutcome.error.isEmpty() || trace.empty())
        return;
    auto *set = new QBarSet(tr("candidates"));
    QStringList categories;
    double top = 1;
    for (const TraceStep &s : trace) {
        *set << double(s.reachable);
        categories << QString::number(s.level);
        top = std::max(top, double(s.reachable));
    }
    auto *series = new QBarSeries;
    series->append(set);
    series->setLabelsVisible(true);
    m_traceChart->addSeries(series);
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
    m_traceChart->addAxis(x, Qt::AlignBottom);
    m_traceChart->addAxis(y, Qt::AlignLeft);
    series->attachAxis(x);
    series->attachAxis(y);
}

void MainWindow::updateExplanation()
{
    const QModelIndex current = m_takeView->currentIndex();
    int highlight = 0;
    if (!m_lastOutcome.index || !m_lastOutcome.error.isEmpty()) {
        m_explanation->setText(tr("No query yet: start a source or choose Match on a take."));
    } else if (!current.isValid()) {
        m_explanation->setText(tr("Select a take in the library to see where this query pruned it."));
    } else {
        const qint64 id = current.data(TakeTableModel::IdRole).toLongLong();
        const QString label = m_takes->labelOf(id).toHtmlEscaped();
        const auto why = m_lastOutcome.index->explain(id, m_lastOutcome.result.feature);
        if (!why) {
            m_explanation->setText(tr("Take %1 (\"%2\") is not in the index this query used.").arg(id).arg(label));
        } else if (why->level == 0) {
            m_explanation->setText(tr("Take %1 (\"%2\") <b>survived</b> every level: it is a candidate of this query.").arg(id).arg(label));
        } else {
            highlight = why->level;
            m_explanation->setText(
                tr("Take %1 (\"%2\") was <b>pruned at level %3</b>: its component %4 was inserted into entries %5–%6 "
                   "(range [%7, %8]), but the query's value %9 took entry %10 [%11, %12].")
                    .arg(id).arg(label).arg(why->level)
                    .arg(why->takeValue, 0, 'f', 4).arg(why->takeFirstEntry).arg(why->takeLastEntry)
                    .arg(why->takeLower, 0, 'f', 4).arg(why->takeUpper, 0, 'f', 4)
                    .arg(why->queryValue, 0, 'f', 4).arg(why->queryEntry)
                    .arg(why->queryLower, 0, 'f', 4).arg(why->queryUpper, 0, 'f', 4));
        }
    }
    m_trace->setTrace(m_lastOutcome.error.isEmpty() ? m_lastOutcome.result.trace : std::vector<TraceStep>{}, highlight);
}

void MainWindow::runSweep()
{
    auto inputs = m_worker->inputs();
    if (!inputs || inputs->size() < 2) {
        setStatus(tr("The sweep needs a library of at least two takes."));
        return;
    }
    showTab(TuningTab);
    auto *watcher = new QFutureWatcher<SweepResult>(this);
    auto *progress = new QProgressDialog(tr("Rebuilding the index for each ε and level count…"), tr("Cancel"), 0, 1, this);
    progress->setObjectName(QStringLiteral("sweepProgress"));
    progress->setWindowTitle(tr("Sweep"));
    progress->setAttribute(Qt::WA_DeleteOnClose);
    progress->setMinimumDuration(200);
    connect(watcher, &QFutureWatcherBase::progressRangeChanged, progress, &QProgressDialog::setRange);
    connect(watcher, &QFutureWatcherBase::progressValueChanged, progress, &QProgressDialog::setValue);
    connect(progress, &QProgressDialog::canceled, watcher, &QFutureWatcherBase::cancel);
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, progress] {
        if (watcher->future().resultCount() > 0)
            m_tuning->showSweep(watcher->result());
        progress->close();
        watcher->deleteLater();
    });
    // Its own pool, never the global one that Qt's painting waits on.
    watcher->setFuture(QtConcurrent::run(m_sweepPool, &motiondex::runSweep, inputs, m_tuning->params()));
}

} // namespace motiondex
