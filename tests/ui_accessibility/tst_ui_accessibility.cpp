// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// Help and accessibility of the whole interface: every control a user can
// operate has an accessible name, a tooltip and a What's This text; every
// menu action explains itself; the channel colours are legible on the plot;
// the user guide is built in with its pictures; the welcome appears once, and
// only with real settings.

#include "about_dialog.h"
#include "chart_format.h"
#include "help_browser.h"
#include "import_options_dialog.h"
#include "library_session.h"
#include "live_plot.h"
#include "main_window.h"
#include "motion_file_dialog.h"
#include "motion_segmenter.h"
#include "practice_panel.h"
#include "server_library_dialog.h"
#include "setting_names.h"
#include "translations.h"
#include "welcome_dialog.h"
#include "window_options.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QAction>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGraphicsView>
#include <QHeaderView>
#include <QLineEdit>
#include <QLineSeries>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QScopeGuard>
#include <QScrollBar>
#include <QSet>
#include <QSettings>
#include <QStandardPaths>
#include <QTabBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextDocument>
#include <QTextFormat>
#include <QTimer>
#include <QTranslator>

using namespace motiondex;

namespace {

// The controls a user operates, not the parts Qt builds inside them (a spin
// box's line edit, a view's scroll bars and headers, a line edit's clear
// button, a dock's title buttons), which Qt names itself.
bool isInteractive(const QWidget *w)
{
    const QWidget *parent = w->parentWidget();
    if (qobject_cast<const QScrollBar *>(w) || qobject_cast<const QHeaderView *>(w))
        return false;
    if (qobject_cast<const QMenuBar *>(parent))
        return false; // the menu bar's overflow button; the menus' actions are checked on their own
    if (parent
        && (qobject_cast<const QAbstractSpinBox *>(parent) || qobject_cast<const QComboBox *>(parent)
            || qobject_cast<const QLineEdit *>(parent) || qobject_cast<const QAbstractItemView *>(parent)
            || qobject_cast<const QTabBar *>(parent)))
        return false;
    if (qobject_cast<const QDockWidget *>(parent) && qobject_cast<const QAbstractButton *>(w))
        return false; // a dock's float and close buttons
    // The popup list of a combo box lives in a private container of the combo.
    for (const QWidget *p = parent; p; p = p->parentWidget())
        if (qobject_cast<const QComboBox *>(p) || qobject_cast<const QAbstractItemView *>(p))
            return false;
    return qobject_cast<const QAbstractButton *>(w) || qobject_cast<const QAbstractSpinBox *>(w)
           || qobject_cast<const QComboBox *>(w) || qobject_cast<const QAbstractItemView *>(w)
           || qobject_cast<const QAbstractSlider *>(w) || qobject_cast<const QLineEdit *>(w)
           || qobject_cast<const QTextBrowser *>(w) || qobject_cast<const QTabBar *>(w)
           || qobject_cast<const QGraphicsView *>(w);
}

QString describe(const QWidget *w)
{
    QStringList path;
    for (const QObject *o = w; o; o = o->parent())
        path.prepend(o->objectName().isEmpty() ? QString::fromLatin1(o->metaObject()->className()) : o->objectName());
    QString text;
    if (auto *button = qobject_cast<const QAbstractButton *>(w))
        text = QStringLiteral(" \"%1\"").arg(button->text());
    return path.join(QLatin1Char('/')) + text;
}

// A screen reader reads the accessible name; a button without one reads its text.
bool hasAccessibleName(const QWidget *w)
{
    if (!w->accessibleName().trimmed().isEmpty())
        return true;
    auto *button = qobject_cast<const QAbstractButton *>(w);
    return button && !button->text().remove(QLatin1Char('&')).trimmed().isEmpty();
}

bool hasToolTip(const QWidget *w)
{
    if (auto *tabs = qobject_cast<const QTabBar *>(w)) {
        for (int i = 0; i < tabs->count(); ++i)
            if (tabs->tabToolTip(i).isEmpty() || tabs->tabWhatsThis(i).isEmpty())
                return false;
    }
    return !w->toolTip().trimmed().isEmpty();
}

// Every missing name, tooltip and What's This of the controls under `root`, one line each.
QStringList problemsUnder(const QWidget *root, int *checked)
{
    QStringList problems;
    QList<const QWidget *> widgets{root};
    for (const QWidget *w : root->findChildren<QWidget *>())
        widgets << w;
    for (const QWidget *w : widgets) {
        if (!isInteractive(w))
            continue;
        ++*checked;
        if (!hasAccessibleName(w))
            problems << QStringLiteral("no accessible name: ") + describe(w);
        if (!hasToolTip(w))
            problems << QStringLiteral("no tooltip: ") + describe(w);
        if (w->whatsThis().trimmed().isEmpty())
            problems << QStringLiteral("no What's This: ") + describe(w);
    }
    return problems;
}

void collectActions(const QMenu *menu, QList<QAction *> &actions)
{
    for (QAction *a : menu->actions()) {
        if (a->isSeparator())
            continue;
        actions << a;
        if (a->menu())
            collectActions(a->menu(), actions);
    }
}

} // namespace

class TestUiAccessibility : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void everyControlIsNamedAndExplained();
    void everyMenuActionIsExplained();
    void problemsAreFound();
    void channelColoursMeetContrast();
    void contrastRatioIsWcags();
    void tuningChartsMeetContrast();
    void guideIsBuiltInWithItsPictures();
    void userGuideOpensOnceOnF1();
    void welcomeOnlyOnFirstStartWithSettings();
    void cutSettingsAreRemembered();
    void motionDialogsOpenWhereTheLastLeftOff();
    void germanWindowIsTranslatedWithDistinctKeys();
    void aboutStatesTheLicences();
};

void TestUiAccessibility::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true); // QSettings and app data in the test locations
    QCoreApplication::setOrganizationName(QStringLiteral("MotionDexTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_ui_accessibility"));
}

void TestUiAccessibility::everyControlIsNamedAndExplained()
{
    QTemporaryDir dir;
    MainWindow window(testWindowOptions(dir.filePath(QStringLiteral("a11y.motiondex"))));
    window.show();
    QTRY_VERIFY_WITH_TIMEOUT(window.isLibraryReady(), 20000);
    window.showUserGuide();
    window.showWelcome();
    ImportOptionsDialog options(LoadOptions{}, &window);
    ServerLibraryDialog server(&window);
    QMessageBox *about = createAboutDialog(&window);

    int checked = 0;
    QStringList problems = problemsUnder(&window, &checked); // the panels, the guide and the welcome are children
    problems += problemsUnder(&options, &checked);
    problems += problemsUnder(&server, &checked);
    problems += problemsUnder(about, &checked);
    // What the walk must have met, so that a panel dropped from the tree cannot pass unseen.
    for (const char *name : {"takeTable", "searchEdit", "sourceCombo", "matchTable", "windowFrames", "epsilonSlider",
                             "deltaTable", "applyParams", "traceTable", "guideText", "welcomeText", "labelSource",
                             "c3dContent", "channelList", "serverDatabase", "serverTls"})
        QVERIFY2(window.findChild<QWidget *>(QLatin1String(name)) || options.findChild<QWidget *>(QLatin1String(name))
                     || server.findChild<QWidget *>(QLatin1String(name)),
                 name);
    QVERIFY2(checked > 60, qPrintable(QStringLiteral("only %1 controls walked").arg(checked)));
    QVERIFY2(problems.isEmpty(),
             qPrintable(QStringLiteral("%1 of %2 controls lack help:\n  ").arg(problems.size()).arg(checked)
                        + problems.join(QStringLiteral("\n  "))));
    delete about;
}

void TestUiAccessibility::everyMenuActionIsExplained()
{
    QTemporaryDir dir;
    MainWindow window(testWindowOptions(dir.filePath(QStringLiteral("menus.motiondex"))));
    QList<QAction *> actions;
    for (QAction *top : window.menuBar()->actions())
        if (top->menu())
            collectActions(top->menu(), actions);
    QVERIFY(actions.size() > 20);
    QStringList problems;
    for (QAction *a : actions) {
        const QString name = a->objectName().isEmpty() ? a->text() : a->objectName();
        // QAction::toolTip() falls back to the text: a tip must say more than the menu entry.
        if (a->toolTip().remove(QLatin1Char('&')) == a->text().remove(QLatin1Char('&')))
            problems << QStringLiteral("no tooltip: ") + name;
        if (a->whatsThis().trimmed().isEmpty())
            problems << QStringLiteral("no What's This: ") + name;
    }
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QStringLiteral("\n  "))));
    // Shift+F1 and F1 are there, window-wide.
    bool whatsThis = false, guide = false;
    for (QAction *a : window.actions()) {
        whatsThis |= a->shortcut() == QKeySequence(Qt::SHIFT | Qt::Key_F1);
        guide |= a->shortcut() == QKeySequence(Qt::Key_F1);
    }
    QVERIFY(whatsThis);
    QVERIFY(guide);
}

void TestUiAccessibility::problemsAreFound()
{
    // The walk itself must see a control that lacks help.
    QWidget root;
    auto *bare = new QComboBox(&root);
    bare->setObjectName(QStringLiteral("bare"));
    auto *named = new QComboBox(&root);
    named->setAccessibleName(QStringLiteral("named"));
    int checked = 0;
    const QStringList problems = problemsUnder(&root, &checked);
    QCOMPARE(checked, 2);
    QCOMPARE(problems.size(), 5); // bare: name, tip, What's This; named: tip, What's This
    QVERIFY(problems.first().contains(QLatin1String("bare")));
}

void TestUiAccessibility::channelColoursMeetContrast()
{
    LivePlot plot;
    plot.setChannels({QStringLiteral("a"), QStringLiteral("b")}, 100.0);
    plot.show();
    QList<QColor> backgrounds = plot.plotBackgrounds();
    QVERIFY(!backgrounds.isEmpty());
    backgrounds << plot.listBackground();
    QStringList problems;
    for (const QColor &background : backgrounds)
        for (int i = 0; i < channelColorCount(); ++i) {
            const double ratio = contrastRatio(channelColor(i), background);
            if (ratio < 4.5)
                problems << QStringLiteral("channel %1 (%2) on %3: %4:1")
                                .arg(i)
                                .arg(channelColor(i).name(), background.name())
                                .arg(ratio, 0, 'f', 2);
        }
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QStringLiteral("\n  "))));
    // Distinguishable: no two channels share a colour.
    for (int i = 0; i < channelColorCount(); ++i)
        for (int j = i + 1; j < channelColorCount(); ++j)
            QVERIFY(channelColor(i) != channelColor(j));
    QCOMPARE(channelColor(channelColorCount()), channelColor(0));
}

// The tuning panel's charts, after a sweep of the demo library, in colours
// that read on their plot (Qt's chart theme alone gives a light green).
void TestUiAccessibility::tuningChartsMeetContrast()
{
    QTemporaryDir dir;
    MainWindowOptions options = testWindowOptions(dir.filePath(QStringLiteral("charts.motiondex")));
    options.seedDemoLibrary = true;
    MainWindow window(options);
    window.show();
    window.showTab(MainWindow::TuningTab);
    auto seriesOf = [&window] {
        QList<QPair<QChart *, QLineSeries *>> all;
        for (QChartView *view : window.findChildren<QChartView *>())
            for (QAbstractSeries *series : view->chart()->series())
                if (auto *line = qobject_cast<QLineSeries *>(series))
                    all.append({view->chart(), line});
        return all;
    };
    // The demo takes imported and indexed (the screenshot mode waits the same way).
    auto indexed = [&window] {
        const LibrarySession *session = window.session();
        return session && session->summary().state == IndexSummary::State::UpToDate
               && session->summary().stats.takes > 0;
    };
    QTRY_VERIFY_WITH_TIMEOUT(indexed(), 60000);
    window.runSweep();
    // Two sweep charts of three series (pruning, recall, the applied setting)
    // and the two histograms: one series and four.
    QTRY_VERIFY_WITH_TIMEOUT(seriesOf().size() >= 11, 60000);
    QStringList problems;
    for (const auto &[chart, series] : seriesOf())
        for (const QColor &background : chartBackgrounds(*chart)) {
            const double ratio = contrastRatio(series->color(), background);
            if (ratio < 4.5)
                problems << QStringLiteral("%1 / %2 (%3) on %4: %5:1")
                                .arg(chart->title(), series->name(), series->color().name(), background.name())
                                .arg(ratio, 0, 'f', 2);
        }
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QStringLiteral("\n  "))));
}

void TestUiAccessibility::contrastRatioIsWcags()
{
    QCOMPARE(contrastRatio(Qt::black, Qt::white), 21.0);
    QCOMPARE(contrastRatio(Qt::white, Qt::white), 1.0);
    // WCAG's own example: #777777 on white is 4.48:1, just below AA.
    QVERIFY(qAbs(contrastRatio(QColor(0x77, 0x77, 0x77), Qt::white) - 4.48) < 0.01);
    // The palette before issue 11: Tableau orange #f28e2b was 2.42:1.
    QVERIFY(contrastRatio(QColor(0xf28e2b), Qt::white) < 2.5);
}

void TestUiAccessibility::guideIsBuiltInWithItsPictures()
{
    HelpBrowser help;
    QTextDocument *doc = help.browser()->document();
    const QString text = doc->toPlainText();
    QVERIFY2(text.contains(QStringLiteral("Ψ")), qPrintable(text.left(200)));
    QVERIFY(text.contains(QLatin1String("verdict")));
    int images = 0;
    for (QTextBlock block = doc->begin(); block.isValid(); block = block.next())
        for (auto it = block.begin(); !it.atEnd(); ++it) {
            const QTextImageFormat image = it.fragment().charFormat().toImageFormat();
            if (!image.isValid())
                continue;
            ++images;
            const QUrl url = help.browser()->source().resolved(QUrl(image.name()));
            QVERIFY2(!doc->resource(QTextDocument::ImageResource, QUrl(image.name())).isNull()
                         || !help.browser()->loadResource(QTextDocument::ImageResource, url).isNull(),
                     qPrintable(image.name()));
        }
    QVERIFY2(images >= 4, qPrintable(QString::number(images)));
}

void TestUiAccessibility::userGuideOpensOnceOnF1()
{
    QTemporaryDir dir;
    MainWindow window(testWindowOptions(dir.filePath(QStringLiteral("f1.motiondex"))));
    window.show();
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QTest::keyClick(&window, Qt::Key_F1);
    QTRY_VERIFY(window.helpBrowser() && window.helpBrowser()->isVisible());
    HelpBrowser *first = window.helpBrowser();
    first->close();
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QTest::keyClick(&window, Qt::Key_F1);
    QTRY_VERIFY(first->isVisible());
    QCOMPARE(window.helpBrowser(), first);
    QCOMPARE(window.findChildren<HelpBrowser *>().size(), 1);
}

void TestUiAccessibility::welcomeOnlyOnFirstStartWithSettings()
{
    QSettings().remove(QLatin1String(WelcomeDialog::kShownKey));
    QTemporaryDir dir;
    {
        // Tests, the benchmark and the screenshots run without settings: no welcome.
        MainWindow window(testWindowOptions(dir.filePath(QStringLiteral("w0.motiondex"))));
        window.show();
        QTest::qWait(50);
        QVERIFY(!window.welcomeDialog());
    }
    MainWindowOptions options = testWindowOptions(dir.filePath(QStringLiteral("w1.motiondex")));
    options.useSettings = true;
    {
        MainWindow window(options);
        window.show();
        QTRY_VERIFY(window.welcomeDialog() && window.welcomeDialog()->isVisible());
        QVERIFY(!window.welcomeDialog()->isModal()); // a first start under a test or script is never blocked
        QVERIFY(QSettings().value(QLatin1String(WelcomeDialog::kShownKey)).toBool());
    }
    {
        MainWindow window(options);
        window.show();
        QTest::qWait(50);
        QVERIFY(!window.welcomeDialog()); // once only
        window.showWelcome();             // Help ▸ Welcome
        QVERIFY(window.welcomeDialog()->isVisible());
    }
    QSettings().clear();
}

void TestUiAccessibility::cutSettingsAreRemembered()
{
    QSettings().clear();
    QTemporaryDir dir;
    MainWindowOptions options = testWindowOptions(dir.filePath(QStringLiteral("c.motiondex")));
    options.useSettings = true;
    const SegmenterOptions tuned;
    {
        MainWindow window(options);
        QCOMPARE(window.practicePanel()->segmenterOptions(), tuned); // nothing remembered yet
        auto *onset = window.findChild<QDoubleSpinBox *>(QStringLiteral("practiceOnset"));
        auto *pause = window.findChild<QDoubleSpinBox *>(QStringLiteral("practicePause"));
        QVERIFY(onset && pause);
        onset->setValue(4.5);
        pause->setValue(1.5);
        window.close(); // the window keeps its settings as it closes
    }
    {
        MainWindow window(options);
        const SegmenterOptions cut = window.practicePanel()->segmenterOptions();
        QCOMPARE(cut.onsetSpeed, 4.5);
        QCOMPARE(cut.offsetSpeed, 4.5 * tuned.offsetSpeed / tuned.onsetSpeed); // the end stays at half
        QCOMPARE(cut.quietSeconds, 1.5);
    }
    // Settings edited by hand: not a number keeps the default, out of range is clamped.
    QSettings().setValue(QStringLiteral("practice/onsetSpeed"), QStringLiteral("fast"));
    QSettings().setValue(QStringLiteral("practice/pauseSeconds"), 1e9);
    {
        MainWindow window(options);
        const SegmenterOptions cut = window.practicePanel()->segmenterOptions();
        QCOMPARE(cut.onsetSpeed, tuned.onsetSpeed);
        QCOMPARE(cut.quietSeconds, 3.0);
    }
    QSettings().clear();
}

namespace {

// Answers the file dialog that `open` shows: chooses `choice`, or cancels when
// it is empty. Returns the folder the dialog opened in.
QString answerFileDialog(const QString &choice, const std::function<void()> &open)
{
    QString openedIn;
    QTimer poll;
    poll.setInterval(20);
    QObject::connect(&poll, &QTimer::timeout, [&] {
        auto *dialog = qobject_cast<QFileDialog *>(QApplication::activeModalWidget());
        if (!dialog)
            return;
        poll.stop();
        openedIn = dialog->directory().absolutePath();
        if (choice.isEmpty()) {
            dialog->reject();
        } else {
            // Typed, as a user may: selectFile() waits for the folder to be listed.
            auto *name = dialog->findChild<QLineEdit *>(QStringLiteral("fileNameEdit"));
            if (!name) { // then nothing is chosen, which the caller sees
                dialog->reject();
                return;
            }
            name->setText(choice);
            QMetaObject::invokeMethod(dialog, "accept"); // protected in QFileDialog, a slot of QDialog
        }
    });
    poll.start();
    open();
    return openedIn;
}

} // namespace

void TestUiAccessibility::motionDialogsOpenWhereTheLastLeftOff()
{
    QSettings().clear();
    QTemporaryDir dir;
    const QString root = QFileInfo(dir.path()).canonicalFilePath();
    QVERIFY(QDir(root).mkpath(QStringLiteral("tctodd1")) && QDir(root).mkpath(QStringLiteral("tctodd2")));
    const QString session = root + QStringLiteral("/tctodd1");
    const QString attempt = session + QStringLiteral("/alive-1.tsd");
    QFile file(attempt);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.close();

    // Nothing chosen yet: the working directory. A cancelled dialog changes nothing.
    QCOMPARE(answerFileDialog({}, [] { chooseMotionFile(nullptr, QStringLiteral("Replay a take")); }),
             QDir::currentPath());
    QVERIFY(lastMotionFolder().isEmpty());
    // A file chosen in one dialog: the others open in its folder.
    QString chosen;
    answerFileDialog(attempt, [&] { chosen = chooseMotionFile(nullptr, QStringLiteral("Compare a recording")); });
    QCOMPARE(chosen, attempt);
    QCOMPARE(answerFileDialog({}, [] { chooseMotionFiles(nullptr, QStringLiteral("Grade attempt files")); }), session);
    QCOMPARE(answerFileDialog({}, [] { chooseMotionFolder(nullptr, QStringLiteral("Import folder")); }), session);
    // A folder imported: the next dialog opens beside it, where its siblings are.
    answerFileDialog(session, [&] { chosen = chooseMotionFolder(nullptr, QStringLiteral("Import folder")); });
    QCOMPARE(chosen, session);
    QCOMPARE(answerFileDialog({}, [] { chooseMotionFiles(nullptr, QStringLiteral("Import takes")); }), root);
    QCOMPARE(lastMotionFolder(), root); // in the settings: the next run opens there too
    QSettings().clear();
}

namespace {

// The Alt keys of the menu bar and of the main tabs, which are all reachable at once.
QStringList topLevelMnemonics(MainWindow &window)
{
    QStringList texts;
    for (const QAction *action : window.menuBar()->actions())
        texts << action->text();
    auto *tabs = qobject_cast<QTabWidget *>(window.centralWidget());
    for (int i = 0; tabs && i < tabs->count(); ++i)
        texts << tabs->tabText(i);
    QStringList keys;
    for (const QString &text : texts) {
        for (qsizetype i = 0; i + 1 < text.size(); ++i) {
            if (text[i] != QLatin1Char('&'))
                continue;
            if (text[i + 1] != QLatin1Char('&')) {
                keys << text.mid(i + 1, 1).toLower() + QStringLiteral(" (") + text + QLatin1Char(')');
                break;
            }
            ++i; // "&&" is a literal ampersand
        }
    }
    return keys;
}

} // namespace

void TestUiAccessibility::germanWindowIsTranslatedWithDistinctKeys()
{
    auto distinct = [](const QStringList &keys) { // each key is its letter, then the text it is in
        QSet<QChar> letters;
        for (const QString &key : keys)
            letters.insert(key.front());
        return letters.size() == keys.size();
    };
    QTemporaryDir dir;
    {
        MainWindow window(testWindowOptions(dir.filePath(QStringLiteral("en.motiondex"))));
        const QStringList keys = topLevelMnemonics(window);
        QCOMPARE(keys.size(), 12); // six menus, six tabs
        QVERIFY2(distinct(keys), qPrintable(keys.join(QStringLiteral(", "))));
    }
    const QLocale before;
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    const auto backToEnglish = qScopeGuard([&before] { // also when a check below fails
        for (QTranslator *translator : QCoreApplication::instance()->findChildren<QTranslator *>()) {
            QCoreApplication::removeTranslator(translator);
            delete translator;
        }
        QLocale::setDefault(before);
    });
    QVERIFY(installTranslations(*QCoreApplication::instance()) >= 1); // MotionDex's own, built in
    {
        MainWindow window(testWindowOptions(dir.filePath(QStringLiteral("de.motiondex"))));
        const QStringList keys = topLevelMnemonics(window);
        QVERIFY2(keys.contains(QStringLiteral("d (&Datei)")), qPrintable(keys.join(QStringLiteral(", "))));
        QCOMPARE(keys.size(), 12);
        QVERIFY2(distinct(keys), qPrintable(keys.join(QStringLiteral(", "))));
        // The settings' values and the verdict's kinds inside the window's sentences, not core's names.
        QCOMPARE(normalisationText(Normalisation::Centred), QStringLiteral("zentriert"));
        QCOMPARE(searchModeText(SearchMode::Exact), QStringLiteral("exakt"));
        QCOMPARE(verdictKindText(VerdictKind::NoMatch), QStringLiteral("kein Treffer"));
    }
}

void TestUiAccessibility::aboutStatesTheLicences()
{
    const QString text = aboutText();
    for (const char *expected : {"MIT", "LGPL", "Mozilla Public License 2.0", "hidapi", "SQLite", "public domain"})
        QVERIFY2(text.contains(QLatin1String(expected)), expected);
}

QTEST_MAIN(TestUiAccessibility)
#include "tst_ui_accessibility.moc"
