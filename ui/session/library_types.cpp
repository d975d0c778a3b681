// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "library_types.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace motiondex {

QString LibraryLayout::describe() const
{
    QStringList shown = names.mid(0, 3);
    if (names.size() > 3)
        shown << QStringLiteral("…");
    return QCoreApplication::translate("LibraryLayout", "%n channel(s) (%1)", nullptr, count())
        .arg(shown.join(QStringLiteral(", ")));
}

QString LibraryLayout::name(qsizetype index) const
{
    return index >= 0 && index < names.size() ? names.at(index) : QStringLiteral("channel %1").arg(index + 1);
}

namespace {

bool unnamed(const QString &name, qsizetype index)
{
    return name == QStringLiteral("channel %1").arg(index + 1);
}

} // namespace

bool LibraryLayout::accepts(const LibraryLayout &other) const
{
    if (count() != other.count())
        return false;
    for (qsizetype i = 0; i < names.size(); ++i)
        if (names[i] != other.names[i] && !unnamed(names[i], i) && !unnamed(other.names[i], i))
            return false;
    return true;
}

LibraryLayout LibraryLayout::namedBy(const LibraryLayout &other) const
{
    LibraryLayout named = *this;
    for (qsizetype i = 0; i < names.size() && i < other.names.size(); ++i)
        if (unnamed(names[i], i))
            named.names[i] = other.names[i];
    return named;
}

LibraryLayout LibraryLayout::of(const Take &take)
{
    LibraryLayout layout;
    for (Eigen::Index c = 0; c < take.attributeCount(); ++c)
        layout.names << (std::size_t(c) < take.channelNames.size() && !take.channelNames[std::size_t(c)].empty()
                             ? QString::fromStdString(take.channelNames[std::size_t(c)])
                             : QStringLiteral("channel %1").arg(c + 1));
    return layout;
}

QString IndexSummary::stateText() const
{
    switch (state) {
    case State::Empty: return QCoreApplication::translate("IndexSummary", "library empty");
    case State::UpToDate: return QCoreApplication::translate("IndexSummary", "index up to date");
    case State::Rebuilding: return QCoreApplication::translate("IndexSummary", "rebuilding the index…");
    case State::Pending:
        return QCoreApplication::translate("IndexSummary", "%n take(s) changed since the last rebuild", nullptr,
                                           int(changesSinceDerivation));
    }
    return {};
}

QList<qint64> ImportReport::importedIds() const
{
    QList<qint64> ids;
    for (const ImportItem &item : items)
        if (item.status == ImportItem::Status::Imported)
            ids << item.id;
    return ids;
}

int ImportReport::count(ImportItem::Status status) const
{
    return int(std::count_if(items.begin(), items.end(), [status](const ImportItem &i) { return i.status == status; }));
}

QString ImportReport::summary() const
{
    const int imported = count(ImportItem::Status::Imported);
    const int refused = count(ImportItem::Status::Refused);
    const int failed = count(ImportItem::Status::Failed);
    QString text = QCoreApplication::translate("ImportReport", "%n take(s) imported", nullptr, imported);
    if (refused)
        text += QCoreApplication::translate("ImportReport", ", %n refused", nullptr, refused);
    if (failed)
        text += QCoreApplication::translate("ImportReport", ", %n not stored", nullptr, failed);
    if (cancelled)
        text += QCoreApplication::translate("ImportReport", " (cancelled)");
    QStringList lines;
    for (const ImportItem &item : items)
        if (item.status != ImportItem::Status::Imported)
            lines << QStringLiteral("%1: %2").arg(QFileInfo(item.file).fileName(), item.reason);
    return lines.isEmpty() ? text : text + QLatin1Char('\n') + lines.join(QLatin1Char('\n'));
}

} // namespace motiondex
