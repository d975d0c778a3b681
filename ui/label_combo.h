// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QComboBox>

#include <optional>

namespace motiondex {

class LibrarySession;

// The labels of an open library's takes (sorted, each once) to choose from:
// the Practice tab's target sign, the Compare tab's references. Follows the
// library as takes come, go and are relabelled, keeping the choice while its
// label still exists.
class LabelCombo : public QComboBox
{
    Q_OBJECT

public:
    explicit LabelCombo(QWidget *parent = nullptr);

    void setSession(LibrarySession *session);
    // Selects `label` when the library has it (and the filter lets it through); false otherwise.
    bool select(const QString &label);
    // Only labels that begin with `prefix` (case-insensitive; empty: all): a
    // teacher's lesson, when its signs are labelled "lesson3_…"; and, when
    // `only` holds a list, only its labels (a saved lesson's signs; those
    // without a take are not shown). One call, so the choice is kept when it
    // is in both the old and the new filter.
    void setFilter(const QString &prefix, std::optional<QStringList> only = std::nullopt);

signals:
    void labelsChanged(int count);

private:
    void refresh();

    LibrarySession *m_session = nullptr;
    QString m_prefix;
    std::optional<QStringList> m_only;
};

} // namespace motiondex
