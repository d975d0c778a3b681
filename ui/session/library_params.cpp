// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "library_params.h"

#include <QJsonArray>

#include <cmath>

namespace motiondex {

namespace {

QJsonArray toArray(const Eigen::VectorXd &v)
{
    QJsonArray a;
    for (Eigen::Index i = 0; i < v.size(); ++i)
        a.append(v(i));
    return a;
}

QJsonArray toArray(const std::vector<double> &v)
{
    QJsonArray a;
    for (double x : v)
        a.append(x);
    return a;
}

// Reads an array of finite numbers; on failure names the field.
bool numbers(const QJsonObject &json, const char *key, std::vector<double> &out, QString *error)
{
    out.clear();
    const QJsonValue value = json.value(QLatin1String(key));
    if (value.isUndefined())
        return true;
    if (!value.isArray()) {
        *error = QStringLiteral("\"%1\" is not a list of numbers").arg(QLatin1String(key));
        return false;
    }
    for (const QJsonValue &v : value.toArray()) {
        if (!v.isDouble() || !std::isfinite(v.toDouble())) {
            *error = QStringLiteral("\"%1\" holds something that is not a finite number").arg(QLatin1String(key));
            return false;
        }
        out.push_back(v.toDouble());
    }
    return true;
}

Eigen::VectorXd toVector(const std::vector<double> &v)
{
    return Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
}

template<typename T>
bool readNumber(const QJsonObject &json, const char *key, T &out, double low, double high, QString *error)
{
    const QJsonValue value = json.value(QLatin1String(key));
    if (value.isUndefined())
        return true; // the default stays
    const double d = value.toDouble(std::nan(""));
    if (!value.isDouble() || !(d >= low && d <= high)) {
        *error = QStringLiteral("\"%1\" must be a number from %2 to %3").arg(QLatin1String(key)).arg(low).arg(high);
        return false;
    }
    out = T(d);
    return true;
}

} // namespace

QJsonObject toJson(const DeltaOptions &options)
{
    QJsonObject o;
    o[QStringLiteral("estimator")] = options.estimator == DeltaEstimator::Quantile ? QStringLiteral("quantile")
                                                                                   : QStringLiteral("max");
    o[QStringLiteral("quantile")] = options.quantile;
    QJsonObject overrides;
    for (const auto &[level, value] : options.overrides)
        overrides[QString::number(level + 1)] = value; // levels from 1, as the interface shows them
    o[QStringLiteral("overrides")] = overrides;
    return o;
}

std::optional<DeltaOptions> deltaOptionsFromJson(const QJsonObject &json, QString *error)
{
    DeltaOptions options;
    const QString estimator = json.value(QStringLiteral("estimator")).toString(QStringLiteral("max"));
    if (estimator == QLatin1String("quantile"))
        options.estimator = DeltaEstimator::Quantile;
    else if (estimator != QLatin1String("max")) {
        *error = QStringLiteral("the δ estimator \"%1\" is unknown").arg(estimator);
        return std::nullopt;
    }
    if (!readNumber(json, "quantile", options.quantile, 0.0, 1.0, error))
        return std::nullopt;
    const QJsonObject overrides = json.value(QStringLiteral("overrides")).toObject();
    for (auto it = overrides.begin(); it != overrides.end(); ++it) {
        bool ok = false;
        const int level = it.key().toInt(&ok);
        const double value = it.value().toDouble(-1.0);
        if (!ok || level < 1 || level > 1000 || !(value >= 0) || !std::isfinite(value)) {
            *error = QStringLiteral("the δ override \"%1\" is not a level from 1 with a value ≥ 0").arg(it.key());
            return std::nullopt;
        }
        options.overrides[level - 1] = value;
    }
    return options;
}

QJsonObject toJson(const VerdictParams &params)
{
    QJsonObject o;
    o[QStringLiteral("score")] = QString::fromUtf8(verdictScoreName(params.score));
    o[QStringLiteral("false_accept_rate")] = params.falseAcceptRate;
    o[QStringLiteral("uncertain_rate")] = params.uncertainRate;
    o[QStringLiteral("min_label_samples")] = params.minLabelSamples;
    o[QStringLiteral("max_calibration_queries")] = params.maxCalibrationQueries;
    return o;
}

std::optional<VerdictParams> verdictParamsFromJson(const QJsonObject &json, QString *error)
{
    VerdictParams params;
    const QString score =
        json.value(QStringLiteral("score")).toString(QString::fromUtf8(verdictScoreName(params.score)));
    if (!parseVerdictScore(score.toStdString(), params.score)) {
        *error = QStringLiteral("the verdict score \"%1\" is unknown").arg(score);
        return std::nullopt;
    }
    if (!readNumber(json, "false_accept_rate", params.falseAcceptRate, 0.0, 1.0, error)
        || !readNumber(json, "uncertain_rate", params.uncertainRate, 0.0, 1.0, error)
        || !readNumber(json, "min_label_samples", params.minLabelSamples, 1, 1e6, error)
        || !readNumber(json, "max_calibration_queries", params.maxCalibrationQueries, 1, 1e9, error))
        return std::nullopt;
    return params;
}

QJsonObject toJson(const IndexParams &params)
{
    QJsonObject o;
    o[QStringLiteral("levels")] = params.levels;
    o[QStringLiteral("epsilon")] = params.epsilon;
    o[QStringLiteral("max_entries")] = params.maxEntriesPerNode;
    o[QStringLiteral("delta")] = toJson(params.delta);
    o[QStringLiteral("psi_k")] = params.psiK;
    o[QStringLiteral("normalise")] = QString::fromUtf8(normalisationName(params.normalisation));
    o[QStringLiteral("search")] = QString::fromUtf8(searchModeName(params.search));
    o[QStringLiteral("bound_vectors")] = params.boundVectors;
    o[QStringLiteral("bound_components")] = params.boundComponents;
    o[QStringLiteral("dtw_rerank")] = params.dtwRerank;
    o[QStringLiteral("dtw_band")] = params.dtwBand;
    o[QStringLiteral("dtw_rate_weight")] = params.dtwRateWeight;
    o[QStringLiteral("verdict")] = toJson(params.verdict);
    o[QStringLiteral("memory_per_take")] = double(params.memoryBudgetPerTake);
    o[QStringLiteral("memory_base")] = double(params.memoryBudgetBase);
    o[QStringLiteral("replication_cap")] = params.maxMeanReplication;
    return o;
}

std::optional<IndexParams> indexParamsFromJson(const QJsonObject &json, QString *error)
{
    IndexParams p;
    if (!readNumber(json, "levels", p.levels, 1, 1000, error)
        || !readNumber(json, "epsilon", p.epsilon, 1e-9, 1e9, error)
        || !readNumber(json, "max_entries", p.maxEntriesPerNode, 1, 65535, error)
        || !readNumber(json, "psi_k", p.psiK, 1, 1000, error)
        || !readNumber(json, "bound_vectors", p.boundVectors, 1, 8, error)
        || !readNumber(json, "bound_components", p.boundComponents, 1, 1000, error)
        || !readNumber(json, "dtw_rerank", p.dtwRerank, 0, IndexParams::kMaxDtwRerank, error)
        || !readNumber(json, "dtw_band", p.dtwBand, 0.0, 1.0, error)
        || !readNumber(json, "dtw_rate_weight", p.dtwRateWeight, 0.0, IndexParams::kMaxDtwRateWeight, error)
        || !readNumber(json, "memory_per_take", p.memoryBudgetPerTake, 0, 1e15, error)
        || !readNumber(json, "memory_base", p.memoryBudgetBase, 0, 1e15, error)
        || !readNumber(json, "replication_cap", p.maxMeanReplication, 1, 1e300, error))
        return std::nullopt;
    if (json.contains(QStringLiteral("delta"))) {
        const auto delta = deltaOptionsFromJson(json.value(QStringLiteral("delta")).toObject(), error);
        if (!delta)
            return std::nullopt;
        p.delta = *delta;
    }
    if (json.contains(QStringLiteral("verdict"))) {
        const auto verdict = verdictParamsFromJson(json.value(QStringLiteral("verdict")).toObject(), error);
        if (!verdict)
            return std::nullopt;
        p.verdict = *verdict;
    }
    if (json.contains(QStringLiteral("normalise"))) {
        const auto n = parseNormalisation(json.value(QStringLiteral("normalise")).toString().toStdString());
        if (!n) {
            *error = QStringLiteral("the normalisation \"%1\" is unknown")
                         .arg(json.value(QStringLiteral("normalise")).toString());
            return std::nullopt;
        }
        p.normalisation = *n;
    }
    if (json.contains(QStringLiteral("search"))) {
        const auto mode = parseSearchMode(json.value(QStringLiteral("search")).toString().toStdString());
        if (!mode) {
            *error = QStringLiteral("the search mode \"%1\" is unknown")
                         .arg(json.value(QStringLiteral("search")).toString());
            return std::nullopt;
        }
        p.search = *mode;
    }
    try {
        checkIndexParams(p);
    } catch (const std::invalid_argument &e) {
        *error = QString::fromUtf8(e.what());
        return std::nullopt;
    }
    return p;
}

QJsonObject toJson(const InputNormalisation &normalisation)
{
    QJsonObject o;
    o[QStringLiteral("kind")] = QString::fromUtf8(normalisationName(normalisation.kind()));
    o[QStringLiteral("offset")] = toArray(normalisation.offset());
    o[QStringLiteral("scale")] = toArray(normalisation.scale());
    return o;
}

std::optional<InputNormalisation> normalisationFromJson(const QJsonObject &json, QString *error)
{
    const auto kind = parseNormalisation(json.value(QStringLiteral("kind")).toString().toStdString());
    if (!kind) {
        *error =
            QStringLiteral("the normalisation \"%1\" is unknown").arg(json.value(QStringLiteral("kind")).toString());
        return std::nullopt;
    }
    std::vector<double> offset, scale;
    if (!numbers(json, "offset", offset, error) || !numbers(json, "scale", scale, error))
        return std::nullopt;
    try {
        return InputNormalisation::fromParts(*kind, toVector(offset), toVector(scale));
    } catch (const std::invalid_argument &e) {
        *error = QString::fromUtf8(e.what());
        return std::nullopt;
    }
}

QJsonObject toJson(const LibraryLayout &layout)
{
    return QJsonObject{{QStringLiteral("names"), QJsonArray::fromStringList(layout.names)}};
}

std::optional<LibraryLayout> libraryLayoutFromJson(const QJsonObject &json, QString *error)
{
    LibraryLayout layout;
    for (const QJsonValue &v : json.value(QStringLiteral("names")).toArray()) {
        if (!v.isString()) {
            *error = QStringLiteral("a channel name is not text");
            return std::nullopt;
        }
        layout.names << v.toString();
    }
    return layout;
}

DerivationRecord DerivationRecord::of(const MotionIndex &index, quint64 fingerprint, std::size_t takes)
{
    DerivationRecord r;
    r.fingerprint = fingerprint;
    r.takes = takes;
    r.params = index.params();
    r.normalisation = index.normalisation();
    const FeatureSpace &space = index.featureSpace();
    if (!space.isEmpty())
        r.basis = space.basis().leftCols(space.components());
    r.partitions = index.partitions();
    r.delta = index.stats().delta;
    const VerdictCalibration &c = index.calibration();
    r.matchThreshold = c.pooledMatchThreshold();
    r.uncertainThreshold = c.pooledUncertainThreshold();
    for (const auto &t : c.perLabel())
        r.labelThresholds.emplace_back(QString::fromStdString(t.label), t.match, t.uncertain);
    r.derivedAt = QDateTime::currentDateTimeUtc();
    return r;
}

bool DerivationRecord::agreesWith(const DerivationRecord &o, double tolerance, QString *difference) const
{
    auto close = [tolerance](double a, double b) {
        return std::abs(a - b) <= tolerance * std::max({1.0, std::abs(a), std::abs(b)});
    };
    auto closeAll = [&](const auto &a, const auto &b) {
        if (a.size() != b.size())
            return false;
        for (Eigen::Index i = 0; i < Eigen::Index(a.size()); ++i)
            if (!close(a[i], b[i]))
                return false;
        return true;
    };
    auto fail = [difference](const QString &what) {
        if (difference)
            *difference = what;
        return false;
    };
    if (takes != o.takes)
        return fail(QStringLiteral("it covers %1 takes, the library holds %2").arg(o.takes).arg(takes));
    if (fingerprint != o.fingerprint)
        return fail(QStringLiteral("the takes' contents or labels differ from the ones it was derived from"));
    if (!(params == o.params))
        return fail(QStringLiteral("its parameters differ"));
    if (normalisation.kind() != o.normalisation.kind() || !closeAll(normalisation.offset(), o.normalisation.offset())
        || !closeAll(normalisation.scale(), o.normalisation.scale()))
        return fail(QStringLiteral("its normalisation statistics differ"));
    // Z's columns are defined up to sign; the derivation fixes the sign, so compare as stored.
    if (basis.rows() != o.basis.rows() || basis.cols() != o.basis.cols()
        || !closeAll(Eigen::VectorXd(basis.reshaped()), Eigen::VectorXd(o.basis.reshaped())))
        return fail(QStringLiteral("its feature space Z differs"));
    if (!closeAll(delta, o.delta))
        return fail(QStringLiteral("its δ differs"));
    if (partitions.size() != o.partitions.size())
        return fail(QStringLiteral("its tree has another number of levels"));
    for (std::size_t i = 0; i < partitions.size(); ++i)
        if (!close(partitions[i].start, o.partitions[i].start) || !close(partitions[i].width, o.partitions[i].width)
            || partitions[i].entries != o.partitions[i].entries)
            return fail(QStringLiteral("its partition of level %1 differs").arg(i + 1));
    if (!close(matchThreshold, o.matchThreshold) || !close(uncertainThreshold, o.uncertainThreshold)
        || labelThresholds.size() != o.labelThresholds.size())
        return fail(QStringLiteral("its verdict thresholds differ"));
    return true;
}

QJsonObject toJson(const DerivationRecord &r)
{
    QJsonObject o;
    o[QStringLiteral("fingerprint")] = QString::number(r.fingerprint, 16);
    o[QStringLiteral("takes")] = double(r.takes);
    o[QStringLiteral("params")] = toJson(r.params);
    o[QStringLiteral("normalisation")] = toJson(r.normalisation);
    o[QStringLiteral("basis_rows")] = int(r.basis.rows());
    o[QStringLiteral("basis")] = toArray(Eigen::VectorXd(r.basis.reshaped()));
    QJsonArray partitions;
    for (const LevelPartition &p : r.partitions)
        partitions.append(QJsonObject{{QStringLiteral("start"), p.start},
                                      {QStringLiteral("width"), p.width},
                                      {QStringLiteral("entries"), p.entries},
                                      {QStringLiteral("half_width"), p.halfWidth}});
    o[QStringLiteral("partitions")] = partitions;
    o[QStringLiteral("delta")] = toArray(r.delta);
    o[QStringLiteral("match_threshold")] = r.matchThreshold;
    o[QStringLiteral("uncertain_threshold")] = r.uncertainThreshold;
    QJsonArray labels;
    for (const auto &[label, match, uncertain] : r.labelThresholds)
        labels.append(QJsonArray{label, match, uncertain});
    o[QStringLiteral("label_thresholds")] = labels;
    o[QStringLiteral("derived_at")] = r.derivedAt.toString(Qt::ISODateWithMs);
    return o;
}

std::optional<DerivationRecord> derivationFromJson(const QJsonObject &json, QString *error)
{
    DerivationRecord r;
    bool ok = false;
    r.fingerprint = json.value(QStringLiteral("fingerprint")).toString().toULongLong(&ok, 16);
    if (!ok) {
        *error = QStringLiteral("the derivation's fingerprint is unreadable");
        return std::nullopt;
    }
    if (!readNumber(json, "takes", r.takes, 0, 1e12, error))
        return std::nullopt;
    const auto params = indexParamsFromJson(json.value(QStringLiteral("params")).toObject(), error);
    if (!params)
        return std::nullopt;
    r.params = *params;
    const auto normalisation = normalisationFromJson(json.value(QStringLiteral("normalisation")).toObject(), error);
    if (!normalisation)
        return std::nullopt;
    r.normalisation = *normalisation;
    std::vector<double> basis;
    int rows = 0;
    if (!numbers(json, "basis", basis, error) || !readNumber(json, "basis_rows", rows, 0, 1e6, error))
        return std::nullopt;
    if (rows > 0) {
        if (basis.size() % std::size_t(rows) != 0) {
            *error = QStringLiteral("the stored Z is not a matrix of %1 rows").arg(rows);
            return std::nullopt;
        }
        r.basis = Eigen::Map<const Eigen::MatrixXd>(basis.data(), rows, Eigen::Index(basis.size()) / rows);
    }
    for (const QJsonValue &v : json.value(QStringLiteral("partitions")).toArray()) {
        const QJsonObject p = v.toObject();
        LevelPartition level;
        level.start = p.value(QStringLiteral("start")).toDouble();
        level.width = p.value(QStringLiteral("width")).toDouble();
        level.entries = p.value(QStringLiteral("entries")).toInt();
        level.halfWidth = p.value(QStringLiteral("half_width")).toDouble();
        r.partitions.push_back(level);
    }
    if (!numbers(json, "delta", r.delta, error))
        return std::nullopt;
    r.matchThreshold = json.value(QStringLiteral("match_threshold")).toDouble();
    r.uncertainThreshold = json.value(QStringLiteral("uncertain_threshold")).toDouble();
    for (const QJsonValue &v : json.value(QStringLiteral("label_thresholds")).toArray()) {
        const QJsonArray a = v.toArray();
        r.labelThresholds.emplace_back(a.at(0).toString(), a.at(1).toDouble(), a.at(2).toDouble());
    }
    r.derivedAt = QDateTime::fromString(json.value(QStringLiteral("derived_at")).toString(), Qt::ISODateWithMs);
    return r;
}

} // namespace motiondex
