// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "welcome_dialog.h"

#include "widget_help.h"

#include <QDialogButtonBox>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace motiondex {

QString WelcomeDialog::welcomeText()
{
    return tr(
        "<h2>Welcome to MotionDex</h2>"
        "<p>MotionDex keeps <b>takes</b> (recordings of a data glove or of body motion capture) in a "
        "<b>library</b>, each with a label such as the sign it shows, and tells you which enrolled motion a "
        "new attempt is most like.</p>"
        "<p><b>The demo library</b>, the default library at the first start, holds 48 synthetic glove gestures "
        "(six takes each of wave, point, fist, pinch, thumbs-up, ok, open and grab), made on this computer at "
        "the first start. Try it: on the <i>Record &amp; match</i> tab "
        "press <b>F5</b> to replay a demo gesture as if a glove were moving, and watch the match list and the "
        "verdict. In the <i>Library</i> tab, select a take and press <b>Ctrl+M</b> to match it.</p>"
        "<p><b>Your own library</b>: <i>File ▸ New library…</i> (Ctrl+N) creates an empty one. Import your "
        "recordings with <i>File ▸ Import files…</i> (Ctrl+I) or <i>Import folder…</i>: the label comes from "
        "the file name (or the folder, see <i>File ▸ Import options…</i>). Or record with a glove on the "
        "<i>Record &amp; match</i> tab, trim, label and <b>Enroll</b>.</p>"
        "<p>The <b>user guide</b> (F1) walks through a first session. <b>Shift+F1</b> and a click on any "
        "control explains it.</p>");
}

WelcomeDialog::WelcomeDialog(QWidget *parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("welcomeDialog"));
    setWindowTitle(tr("Welcome to MotionDex"));
    setModal(false);
    resize(620, 500);
    auto *text = new QTextBrowser;
    text->setObjectName(QStringLiteral("welcomeText"));
    text->setHtml(welcomeText());
    describeControl(text, tr("Welcome"), tr("What the demo library is and how to make your own"));

    auto *buttons = new QDialogButtonBox;
    auto *guide = buttons->addButton(tr("Open the &user guide"), QDialogButtonBox::ActionRole);
    guide->setObjectName(QStringLiteral("welcomeGuide"));
    describeControl(guide, tr("Open the user guide"),
                    tr("Open the user guide, which walks through a first session (F1)"));
    auto *create = buttons->addButton(tr("&New library…"), QDialogButtonBox::ActionRole);
    create->setObjectName(QStringLiteral("welcomeNewLibrary"));
    describeControl(create, tr("New library"), tr("Create an empty library of your own (Ctrl+N)"));
    auto *import = buttons->addButton(tr("&Import takes…"), QDialogButtonBox::ActionRole);
    import->setObjectName(QStringLiteral("welcomeImport"));
    describeControl(import, tr("Import takes"), tr("Import take files into the open library (Ctrl+I)"));
    auto *start = buttons->addButton(tr("&Start with the demo"), QDialogButtonBox::RejectRole);
    start->setObjectName(QStringLiteral("welcomeClose"));
    start->setDefault(true);
    describeControl(start, tr("Start with the demo"),
                    tr("Close this welcome and try the demo library; Help ▸ Welcome shows it again"));
    connect(guide, &QPushButton::clicked, this, &WelcomeDialog::guideRequested);
    connect(create, &QPushButton::clicked, this, [this] {
        close();
        emit newLibraryRequested();
    });
    connect(import, &QPushButton::clicked, this, [this] {
        close();
        emit importRequested();
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(text, 1);
    layout->addWidget(buttons);
}

} // namespace motiondex
