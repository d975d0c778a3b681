// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "about_dialog.h"

#include "widget_help.h"

#include <QAbstractButton>
#include <QCoreApplication>
#include <QMessageBox>
#include <QtGlobal>

#include <Eigen/Core>

namespace motiondex {

QString aboutText()
{
    return QCoreApplication::translate(
               "About",
               "<h3>MotionDex %1</h3>"
               "<p>Capture, label and search motion: data-glove gestures and body motion capture.</p>"
               "<p>Indexing and similarity follow C. Li and B. Prabhakaran, <i>A Novel Indexing Approach for Efficient "
               "and Fast Similarity Search of Captured Motions</i> (interval-tree index over SVD feature vectors), and "
               "the Ψ (Psi) similarity measure of Li &amp; Prabhakaran (2005).</p>"
               "<p><b>Licence:</b> MotionDex is free software under the MIT licence "
               "(<a href='https://opensource.org/license/mit'>opensource.org/license/mit</a>; the full text is the "
               "file LICENSE of the sources). Copyright 2026 MotionDex developers.</p>"
               "<p>Built with:</p><ul>"
               "<li>Qt %2 — GNU LGPL version 3 — widgets, Qt Charts, Qt SQL, Qt Concurrent</li>"
               "<li>Eigen %3.%4.%5 — Mozilla Public License 2.0 — linear algebra</li>"
               "<li>hidapi — BSD-style licence (one of its three licence options) — HID data gloves</li>"
               "<li>SQLite — public domain — the take library</li>"
               "</ul>")
        .arg(QStringLiteral(MOTIONDEX_VERSION), QString::fromLatin1(qVersion()))
        .arg(EIGEN_WORLD_VERSION)
        .arg(EIGEN_MAJOR_VERSION)
        .arg(EIGEN_MINOR_VERSION);
}

QMessageBox *createAboutDialog(QWidget *parent)
{
    auto *box = new QMessageBox(QMessageBox::NoIcon, QCoreApplication::translate("About", "About MotionDex"),
                                aboutText(), QMessageBox::Ok, parent);
    box->setObjectName(QStringLiteral("aboutDialog"));
    box->setTextFormat(Qt::RichText);
    box->setTextInteractionFlags(Qt::TextBrowserInteraction);
    QAbstractButton *ok = box->button(QMessageBox::Ok);
    describeControl(ok, QCoreApplication::translate("About", "Close"),
                    QCoreApplication::translate("About", "Close the About box (Esc)"));
    return box;
}

void showAboutDialog(QWidget *parent)
{
    QMessageBox *box = createAboutDialog(parent);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open(); // not exec(): no nested event loop
}

} // namespace motiondex
