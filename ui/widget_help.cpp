// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "widget_help.h"

#include <QAction>
#include <QCoreApplication>
#include <QWidget>

namespace motiondex {

void describeControl(QWidget *widget, const QString &name, const QString &toolTip, const QString &whatsThis)
{
    widget->setAccessibleName(name);
    widget->setToolTip(toolTip);
    widget->setWhatsThis(whatsThis.isEmpty() ? toolTip : whatsThis);
    // A screen reader reads the description after the name: the longer text when there is one.
    if (!whatsThis.isEmpty())
        widget->setAccessibleDescription(toolTip);
}

void describeAction(QAction *action, const QString &whatsThis)
{
    action->setWhatsThis(whatsThis.isEmpty() ? action->toolTip() : whatsThis);
}

QString psiExplanation()
{
    return QCoreApplication::translate(
        "Help",
        "<p><b>Ψ (Psi)</b> measures how alike two motions are, from 0 to 1. Each take is summarised by the directions "
        "in which its channels move together (the singular vectors of its SVD) and by how much of the motion each "
        "direction carries. Ψ compares these directions, weighted by their share of the motion: <b>1</b> is the same "
        "motion, values near 0 are unrelated motions. The bar in the Ψ column shows it.</p>"
        "<p>Ψ alone does not say \"match\": a library of similar signs gives every take a high Ψ. The verdict "
        "compares the best label with the next best one against thresholds calibrated on the library itself.</p>");
}

QString verdictExplanation()
{
    return QCoreApplication::translate(
        "Help",
        "<p>The <b>verdict</b> answers \"which sign was this?\" (or, with an expected label, \"was this that "
        "sign?\"): <font color='#15803d'><b>match</b></font>, <font color='#a16207'><b>uncertain</b></font> or "
        "<font color='#b91c1c'><b>no match</b></font>.</p>"
        "<p>Its <i>score</i> is by default how many times closer the best label is than the best other label: "
        "(1 − Ψ of the best other label) ÷ (1 − Ψ of the best match). The thresholds are calibrated on the "
        "library by leaving each take (with its session) out: <i>match needs</i> the score that at most the chosen "
        "false-accept rate (Tuning tab, 5% by default) of the library's wrong answers reach; below the uncertain "
        "threshold (30% of the wrong answers) it is no match. The percentage shown is the share of wrong answers "
        "that scored this high: the lower, the safer.</p>");
}

} // namespace motiondex
