// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "input_normalisation.h"
#include "motion_index.h"
#include "verdict.h"

#include <QString>

namespace motiondex {

// The settings' values and the verdict's kinds as the window shows them, in the
// user's language. The files, the CLI and the printed reports keep the names of
// core (normalisationName, searchModeName, verdictKindName), which do not change
// with the language.
QString normalisationText(Normalisation kind); // "none", "channels", "centred", "centred, scaled per take"
QString searchModeText(SearchMode mode);       // "exact", "tree", "scan"
QString verdictKindText(VerdictKind kind);     // "match", "uncertain", "no match"
// The two parts of a ratio-dtw score ("the lesser of Ψ's ratio 3.10 and DTW's
// 2.61"), or nothing when DTW's was not measured.
QString verdictScoreParts(const Verdict &verdict);

} // namespace motiondex
