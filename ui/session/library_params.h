// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "library_types.h"

#include <QJsonObject>

#include <optional>

namespace motiondex {

// What a library stores about itself, one JSON serializer per struct. Each
// reader accepts what its writer wrote (doubles round-trip exactly: Qt writes
// the shortest representation that reads back to the same value) and
// reports the first field it cannot use; unknown fields are ignored so that
// a newer file of the same schema still opens.

QJsonObject toJson(const DeltaOptions &options);
std::optional<DeltaOptions> deltaOptionsFromJson(const QJsonObject &json, QString *error);

QJsonObject toJson(const VerdictParams &params);
std::optional<VerdictParams> verdictParamsFromJson(const QJsonObject &json, QString *error);

// Missing fields take the defaults, so a library stores only what it was given.
QJsonObject toJson(const IndexParams &params);
std::optional<IndexParams> indexParamsFromJson(const QJsonObject &json, QString *error);

QJsonObject toJson(const InputNormalisation &normalisation);
std::optional<InputNormalisation> normalisationFromJson(const QJsonObject &json, QString *error);

QJsonObject toJson(const LibraryLayout &layout);
std::optional<LibraryLayout> libraryLayoutFromJson(const QJsonObject &json, QString *error);

// What one derivation of the index found, kept with the library so that it
// can be shown, exported and checked (`motiondex-cli library check`): the
// takes it saw (count and a fingerprint of their contents and labels), the
// parameters, the normalisation's statistics, Z's first r columns, the ranges,
// δ and the verdict's thresholds.
struct DerivationRecord
{
    quint64 fingerprint = 0;
    std::size_t takes = 0;
    IndexParams params;
    InputNormalisation normalisation;
    Eigen::MatrixXd basis;                  // n×r
    std::vector<LevelPartition> partitions; // xᵢ, entry widths and counts of every level
    std::vector<double> delta;
    double matchThreshold = 0.0; // pooled
    double uncertainThreshold = 0.0;
    std::vector<std::tuple<QString, double, double>> labelThresholds; // label, match, uncertain
    QDateTime derivedAt;

    static DerivationRecord of(const MotionIndex &index, quint64 fingerprint, std::size_t takes);
    // Equal within `tolerance` (relative, per number); on a difference says which.
    bool agreesWith(const DerivationRecord &other, double tolerance, QString *difference) const;
};

QJsonObject toJson(const DerivationRecord &record);
std::optional<DerivationRecord> derivationFromJson(const QJsonObject &json, QString *error);

} // namespace motiondex
