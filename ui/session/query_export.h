// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "motion_index.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <functional>

namespace motiondex {

// One query's answer as a user keeps it: what the GUI's Export matches… and
// Export trace… write, and what `motiondex-cli library query --json` writes.
// `sourceOf` names a take's file (empty when unknown).
using TakeSource = std::function<QString(qint64 id)>;

// The ranking (id, label, source, Ψ), the verdict with its thresholds, how the
// search went (bounded, Ψ-scored, why it stopped) and the tree trace.
QJsonObject queryResultJson(const QueryResult &result, const TakeSource &sourceOf);
// One row per match: rank,id,label,source,psi, then the verdict on each row
// (verdict,verdict_label,score,match_threshold,false_accept_rate) so that a
// spreadsheet filter keeps it.
QByteArray matchesCsv(const QueryResult &result, const TakeSource &sourceOf);
// One row per tree level: level,value,entry,lower,upper,entries,reachable.
QByteArray traceCsv(const QueryResult &result);

// One CSV field, quoted as RFC 4180 asks when it holds a comma, a quote or a line break.
QString csvField(const QString &text);

} // namespace motiondex
