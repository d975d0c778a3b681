// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "setting_names.h"

#include <QCoreApplication>

#include <cmath>

namespace motiondex {

QString normalisationText(Normalisation kind)
{
    switch (kind) {
    case Normalisation::None: return QCoreApplication::translate("motiondex::SettingNames", "none");
    case Normalisation::Channels: return QCoreApplication::translate("motiondex::SettingNames", "channels");
    case Normalisation::CentredScaled:
        return QCoreApplication::translate("motiondex::SettingNames", "centred, scaled per take");
    case Normalisation::Centred: break;
    }
    return QCoreApplication::translate("motiondex::SettingNames", "centred");
}

QString searchModeText(SearchMode mode)
{
    switch (mode) {
    case SearchMode::Tree: return QCoreApplication::translate("motiondex::SettingNames", "tree");
    case SearchMode::Scan: return QCoreApplication::translate("motiondex::SettingNames", "scan");
    case SearchMode::Exact: break;
    }
    return QCoreApplication::translate("motiondex::SettingNames", "exact");
}

QString verdictKindText(VerdictKind kind)
{
    switch (kind) {
    case VerdictKind::Match: return QCoreApplication::translate("motiondex::SettingNames", "match");
    case VerdictKind::Uncertain: return QCoreApplication::translate("motiondex::SettingNames", "uncertain");
    case VerdictKind::NoMatch: break;
    }
    return QCoreApplication::translate("motiondex::SettingNames", "no match");
}

QString verdictScoreParts(const Verdict &verdict)
{
    if (!std::isfinite(verdict.dtwRatio))
        return {};
    return QCoreApplication::translate("motiondex::SettingNames", "the lesser of Ψ's ratio %1 and DTW's %2")
        .arg(verdict.psiRatio, 0, 'f', 2)
        .arg(verdict.dtwRatio, 0, 'f', 2);
}

} // namespace motiondex
