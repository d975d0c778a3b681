#pragma once

#include "motion_index.h"
#include "take.h"

#include <QDateTime>
#include <QList>
#include <QMetaType>
#include <QString>
#include <QStringList>

namespace motiondex {

// What the library table shows of a take; the frames stay in the store.
struct TakeInfo
{
    qint64 id = 0;
    QString label;
    QString performer;
    QString source;
    QDateTime created;
    int frames = 0;
    int attributes = 0;
    double frameRate = 0.0;

    double durationSeconds() const { return frameRate > 0 ? frames / frameRate : 0.0; }
};

// The index the worker just published, for the statistics panel.
struct IndexSummary
{
    IndexStats stats;
    IndexParams params;
    double buildMs = 0.0;
    QDateTime builtAt;
    QString error; // non-empty when the build failed (the previous index stays)
};

struct ImportFailure
{
    QString file;
    QString reason;
};

QString formatBytes(std::size_t bytes);

// An axis tick interval: 1, 2 or 5 times a power of ten, at least `raw` and at least `minimum`.
double niceStep(double raw, double minimum = 0.0);
// The printf format that labels ticks `step` apart without noise digits ("%.1f" for 0.5).
QString tickLabelFormat(double step);

} // namespace motiondex

Q_DECLARE_METATYPE(motiondex::TakeInfo)
Q_DECLARE_METATYPE(motiondex::IndexSummary)
Q_DECLARE_METATYPE(motiondex::Take)
Q_DECLARE_METATYPE(motiondex::IndexParams)
Q_DECLARE_METATYPE(motiondex::ImportFailure)
