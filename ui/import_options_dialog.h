// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include "take_loader.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;

namespace motiondex {

// The reader options of an import (the same ones motiondex-cli takes): where
// labels come from, joint positions or angles, the body normalisations, gap
// filling, what a C3D file gives (points or analog channels), resampling and
// the columns of delimited text.
class ImportOptionsDialog : public QDialog
{
    Q_OBJECT

public:
    explicit ImportOptionsDialog(const LoadOptions &options, QWidget *parent = nullptr);

    LoadOptions options() const;

    static LoadOptions fromSettings();
    static void toSettings(const LoadOptions &options);

private:
    QComboBox *m_labelSource = nullptr;
    QComboBox *m_attributes = nullptr;
    QCheckBox *m_rootRelative = nullptr;
    QCheckBox *m_alignHeading = nullptr;
    QCheckBox *m_scaleByHeight = nullptr;
    QCheckBox *m_fillGaps = nullptr;
    QComboBox *m_c3dContent = nullptr;
    QDoubleSpinBox *m_resample = nullptr;
    QDoubleSpinBox *m_textRate = nullptr;
    QLineEdit *m_columns = nullptr;
};

} // namespace motiondex
