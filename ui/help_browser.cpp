// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "help_browser.h"

#include "widget_help.h"

#include <QDialogButtonBox>
#include <QImage>
#include <QPushButton>
#include <QScrollBar>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextCursor>
#include <QTextFragment>
#include <QVBoxLayout>

namespace motiondex {

namespace {

// GitHub's anchor of a heading ("6. What Ψ means" is "6-what-ψ-means"), so
// that the guide's links to its sections work here as they do on GitHub.
QString headingAnchor(const QString &heading)
{
    QString anchor;
    for (const QChar c : heading.toLower())
        if (c.isLetterOrNumber() || c == QLatin1Char('-') || c == QLatin1Char('_'))
            anchor += c;
        else if (c == QLatin1Char(' '))
            anchor += QLatin1Char('-');
    return anchor;
}

// Qt's Markdown reader gives headings no anchors: name each after its text.
void anchorHeadings(QTextDocument *document)
{
    for (QTextBlock block = document->begin(); block.isValid(); block = block.next()) {
        if (block.blockFormat().headingLevel() == 0)
            continue;
        QTextCursor cursor(block);
        cursor.movePosition(QTextCursor::EndOfBlock, QTextCursor::KeepAnchor);
        QTextCharFormat format;
        format.setAnchor(true);
        format.setAnchorNames({headingAnchor(block.text())});
        cursor.mergeCharFormat(format);
    }
}

// Screenshots are as wide as the main window; shown at most this wide, so that
// the guide reads without scrolling sideways.
constexpr int kMaxImageWidth = 760;

void fitImages(QTextBrowser *browser)
{
    QTextDocument *document = browser->document();
    for (QTextBlock block = document->begin(); block.isValid(); block = block.next())
        for (auto it = block.begin(); !it.atEnd(); ++it) {
            const QTextFragment fragment = it.fragment();
            QTextImageFormat image = fragment.charFormat().toImageFormat();
            if (!image.isValid())
                continue;
            const QUrl url = browser->source().resolved(QUrl(image.name()));
            // A resource comes back as the file's bytes, not as an image.
            const QVariant data = browser->loadResource(QTextDocument::ImageResource, url);
            const QImage picture = data.canConvert<QImage>() && data.typeId() != QMetaType::QByteArray
                                       ? data.value<QImage>()
                                       : QImage::fromData(data.toByteArray());
            if (picture.width() <= kMaxImageWidth)
                continue;
            image.setWidth(kMaxImageWidth);
            image.setHeight(double(picture.height()) * kMaxImageWidth / picture.width());
            QTextCursor cursor(document);
            cursor.setPosition(fragment.position());
            cursor.setPosition(fragment.position() + fragment.length(), QTextCursor::KeepAnchor);
            cursor.setCharFormat(image);
        }
}

} // namespace

HelpBrowser::HelpBrowser(QWidget *parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("helpBrowser"));
    setWindowTitle(tr("MotionDex user guide"));
    resize(900, 760);
    m_browser = new QTextBrowser;
    m_browser->setObjectName(QStringLiteral("guideText"));
    m_browser->setOpenExternalLinks(true);
    describeControl(m_browser, tr("User guide"),
                    tr("The MotionDex user guide: links jump to sections; Alt+Left goes back"));
    // A resource inside the application: loading it is no file work on the GUI thread.
    connect(m_browser, &QTextBrowser::sourceChanged, this, [this] {
        anchorHeadings(m_browser->document());
        fitImages(m_browser);
    });
    m_browser->setSource(guideUrl(), QTextDocument::MarkdownResource);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    QPushButton *close = buttons->button(QDialogButtonBox::Close);
    describeControl(close, tr("Close the user guide"), tr("Close the user guide (Esc); F1 opens it again"));
    auto *back = buttons->addButton(tr("&Back"), QDialogButtonBox::ActionRole);
    back->setObjectName(QStringLiteral("guideBack"));
    describeControl(back, tr("Back"), tr("Back to the previous place in the guide (Alt+Left)"));
    back->setEnabled(false);
    auto *top = buttons->addButton(tr("&Contents"), QDialogButtonBox::ActionRole);
    top->setObjectName(QStringLiteral("guideContents"));
    describeControl(top, tr("Contents"), tr("Back to the top of the guide and its contents"));
    connect(m_browser, &QTextBrowser::backwardAvailable, back, &QWidget::setEnabled);
    connect(back, &QPushButton::clicked, m_browser, &QTextBrowser::backward);
    connect(top, &QPushButton::clicked, this, [this] { showTop(); });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_browser, 1);
    layout->addWidget(buttons);
}

QUrl HelpBrowser::guideUrl()
{
    return QUrl(QStringLiteral("qrc:/help/user-guide.md"));
}

void HelpBrowser::showTop()
{
    m_browser->verticalScrollBar()->setValue(0);
}

} // namespace motiondex
