// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "import_options_dialog.h"

#include "widget_help.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpressionValidator>
#include <QSettings>

namespace motiondex {

ImportOptionsDialog::ImportOptionsDialog(const LoadOptions &options, QWidget *parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Import options"));
    m_labelSource = new QComboBox;
    m_labelSource->setObjectName(QStringLiteral("labelSource"));
    m_labelSource->addItems({tr("File name without its take number"), tr("Parent folder")});
    m_labelSource->setCurrentIndex(options.labelSource == LabelSource::Folder ? 1 : 0);
    describeControl(m_labelSource, tr("Label from"),
                    tr("Where an imported take's label comes from: its file name without the take number "
                       "(wave-3.csv is \"wave\") or the folder it is in (wave/3.csv is \"wave\")"));

    m_attributes = new QComboBox;
    m_attributes->setObjectName(QStringLiteral("skeletalAttributes"));
    m_attributes->addItems({tr("Joint positions"), tr("Joint angles")});
    m_attributes->setCurrentIndex(options.read.skeletal == SkeletalAttributes::JointAngles ? 1 : 0);
    describeControl(m_attributes, tr("Skeletal takes"),
                    tr("What a skeleton file (BVH, ASF/AMC) becomes: the joints' positions, or their angles"));

    m_rootRelative = new QCheckBox(tr("Positions relative to the root (C3D: to the markers' centre)"));
    m_rootRelative->setChecked(options.read.rootRelative);
    m_rootRelative->setObjectName(QStringLiteral("rootRelative"));
    describeControl(m_rootRelative, tr("Positions relative to the root"),
                    tr("Joint positions relative to the body's root (C3D: to the markers' centre), so that where "
                       "in the room the motion happened does not count"));
    m_alignHeading = new QCheckBox(tr("Turn the first frame's heading to zero"));
    m_alignHeading->setChecked(options.read.alignHeading);
    m_alignHeading->setObjectName(QStringLiteral("alignHeading"));
    describeControl(m_alignHeading, tr("Turn the first frame's heading to zero"),
                    tr("Turn each take so that the body faces the same way in its first frame, so that the walking "
                       "direction does not count"));
    m_scaleByHeight = new QCheckBox(tr("Divide positions by the body's height"));
    m_scaleByHeight->setChecked(options.read.scaleByHeight);
    m_scaleByHeight->setObjectName(QStringLiteral("scaleByHeight"));
    describeControl(m_scaleByHeight, tr("Divide positions by the body's height"),
                    tr("Divide positions by the body's height, so that a tall and a short performer compare"));
    m_fillGaps = new QCheckBox(tr("Interpolate missing markers (C3D)"));
    m_fillGaps->setChecked(options.read.fillGaps);
    m_fillGaps->setObjectName(QStringLiteral("fillGaps"));
    describeControl(m_fillGaps, tr("Interpolate missing markers"),
                    tr("Fill the frames where a C3D marker was not seen by interpolating between its neighbours"));

    m_c3dContent = new QComboBox;
    m_c3dContent->setObjectName(QStringLiteral("c3dContent"));
    m_c3dContent->addItems({tr("3D points (markers)"), tr("Analog channels")});
    describeControl(m_c3dContent, tr("C3D content: points or analog channels"),
                    tr("What a C3D file gives: its markers' positions, or its analog channels (force "
                       "plates, EMG) at their own sample rate. A file with only analog channels needs "
                       "\"Analog channels\"."));
    m_c3dContent->setCurrentIndex(options.read.c3dContent == C3dContent::Analog ? 1 : 0);

    m_resample = new QDoubleSpinBox;
    m_resample->setRange(0, 10000);
    m_resample->setDecimals(1);
    m_resample->setSuffix(tr(" Hz"));
    m_resample->setSpecialValueText(tr("keep the file's rate"));
    m_resample->setValue(options.read.resampleRate);
    m_resample->setObjectName(QStringLiteral("resampleRate"));
    describeControl(m_resample, tr("Resample to"),
                    tr("Resample every imported take to this frame rate; 0 keeps each file's own rate"));

    m_textRate = new QDoubleSpinBox;
    m_textRate->setRange(0.1, 10000);
    m_textRate->setDecimals(1);
    m_textRate->setSuffix(tr(" Hz"));
    m_textRate->setValue(options.read.defaultFrameRate);
    m_textRate->setObjectName(QStringLiteral("textRate"));
    describeControl(m_textRate, tr("Rate of delimited text"),
                    tr("The frame rate of CSV and other delimited text files that have no time column"));

    m_columns = new QLineEdit;
    m_columns->setPlaceholderText(tr("all but a label column, or e.g. 0,1,5"));
    m_columns->setObjectName(QStringLiteral("columns"));
    describeControl(m_columns, tr("Columns of delimited text"),
                    tr("Which columns of a delimited text file are channels, counted from 0 (e.g. 0,1,5); empty "
                       "takes every numeric column but a label column"));
    m_columns->setValidator(new QRegularExpressionValidator(QRegularExpression(QStringLiteral("[0-9, ]*")), m_columns));
    QStringList columns;
    for (int c : options.read.columns)
        columns << QString::number(c);
    m_columns->setText(columns.join(QStringLiteral(",")));

    auto *form = new QFormLayout;
    form->addRow(tr("Label from"), m_labelSource);
    form->addRow(tr("Skeletal takes (BVH, ASF/AMC)"), m_attributes);
    form->addRow(QString(), m_rootRelative);
    form->addRow(QString(), m_alignHeading);
    form->addRow(QString(), m_scaleByHeight);
    form->addRow(QString(), m_fillGaps);
    form->addRow(tr("C3D"), m_c3dContent);
    form->addRow(tr("Resample to"), m_resample);
    form->addRow(tr("Rate of delimited text"), m_textRate);
    form->addRow(tr("Columns of delimited text"), m_columns);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    describeControl(buttons->button(QDialogButtonBox::Ok), tr("OK"), tr("Use these options for the next imports"));
    describeControl(buttons->button(QDialogButtonBox::Cancel), tr("Cancel"), tr("Keep the previous options"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
    setLayout(form);
}

LoadOptions ImportOptionsDialog::options() const
{
    LoadOptions options;
    options.labelSource = m_labelSource->currentIndex() == 1 ? LabelSource::Folder : LabelSource::FileName;
    options.read.skeletal = m_attributes->currentIndex() == 1 ? SkeletalAttributes::JointAngles
                                                              : SkeletalAttributes::JointPositions;
    options.read.rootRelative = m_rootRelative->isChecked();
    options.read.alignHeading = m_alignHeading->isChecked();
    options.read.scaleByHeight = m_scaleByHeight->isChecked();
    options.read.fillGaps = m_fillGaps->isChecked();
    options.read.c3dContent = m_c3dContent->currentIndex() == 1 ? C3dContent::Analog : C3dContent::Points;
    options.read.resampleRate = m_resample->value();
    options.read.defaultFrameRate = m_textRate->value();
    for (const QString &part : m_columns->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        const int column = part.trimmed().toInt(&ok);
        if (ok)
            options.read.columns.push_back(column);
    }
    return options;
}

LoadOptions ImportOptionsDialog::fromSettings()
{
    QSettings s;
    LoadOptions o;
    o.labelSource = s.value(QStringLiteral("import/labelFromFolder"), false).toBool() ? LabelSource::Folder
                                                                                      : LabelSource::FileName;
    o.read.skeletal = s.value(QStringLiteral("import/jointAngles"), false).toBool()
                          ? SkeletalAttributes::JointAngles
                          : SkeletalAttributes::JointPositions;
    o.read.rootRelative = s.value(QStringLiteral("import/rootRelative"), o.read.rootRelative).toBool();
    o.read.alignHeading = s.value(QStringLiteral("import/alignHeading"), o.read.alignHeading).toBool();
    o.read.scaleByHeight = s.value(QStringLiteral("import/scaleByHeight"), o.read.scaleByHeight).toBool();
    o.read.fillGaps = s.value(QStringLiteral("import/fillGaps"), o.read.fillGaps).toBool();
    o.read.c3dContent = s.value(QStringLiteral("import/c3dAnalog"), false).toBool() ? C3dContent::Analog
                                                                                    : C3dContent::Points;
    o.read.resampleRate = s.value(QStringLiteral("import/resampleRate"), o.read.resampleRate).toDouble();
    o.read.defaultFrameRate = s.value(QStringLiteral("import/textRate"), o.read.defaultFrameRate).toDouble();
    for (const QVariant &c : s.value(QStringLiteral("import/columns")).toList())
        o.read.columns.push_back(c.toInt());
    return o;
}

void ImportOptionsDialog::toSettings(const LoadOptions &o)
{
    QSettings s;
    s.setValue(QStringLiteral("import/labelFromFolder"), o.labelSource == LabelSource::Folder);
    s.setValue(QStringLiteral("import/jointAngles"), o.read.skeletal == SkeletalAttributes::JointAngles);
    s.setValue(QStringLiteral("import/rootRelative"), o.read.rootRelative);
    s.setValue(QStringLiteral("import/alignHeading"), o.read.alignHeading);
    s.setValue(QStringLiteral("import/scaleByHeight"), o.read.scaleByHeight);
    s.setValue(QStringLiteral("import/fillGaps"), o.read.fillGaps);
    s.setValue(QStringLiteral("import/c3dAnalog"), o.read.c3dContent == C3dContent::Analog);
    s.setValue(QStringLiteral("import/resampleRate"), o.read.resampleRate);
    s.setValue(QStringLiteral("import/textRate"), o.read.defaultFrameRate);
    QVariantList columns;
    for (int c : o.read.columns)
        columns << c;
    s.setValue(QStringLiteral("import/columns"), columns);
}

} // namespace motiondex
