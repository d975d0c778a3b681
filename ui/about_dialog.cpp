// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "about_dialog.h"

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
               "and "
               "Fast Similarity Search of Captured Motions</i> (interval-tree index over SVD feature vectors), and the "
               "Psi "
               "similarity measure of Li &amp; Prabhakaran (2005).</p>"
               "<p>Built with:</p><ul>"
               "<li>Qt %2 (LGPLv3) — widgets, Qt Charts, Qt SQL, Qt Concurrent</li>"
               "<li>Eigen %3.%4.%5 (MPL 2.0) — linear algebra</li>"
               "<li>hidapi (BSD/GPLv3) — HID data gloves</li>"
               "<li>SQLite (public domain) — the take library</li>"
               "</ul>")
        .arg(QStringLiteral(MOTIONDEX_VERSION), QString::fromLatin1(qVersion()))
        .arg(EIGEN_WORLD_VERSION)
        .arg(EIGEN_MAJOR_VERSION)
        .arg(EIGEN_MINOR_VERSION);
}

void showAboutDialog(QWidget *parent)
{
    QMessageBox::about(parent, QCoreApplication::translate("About", "About MotionDex"), aboutText());
}

} // namespace motiondex
