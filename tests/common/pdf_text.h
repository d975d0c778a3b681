// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

// Reads a PDF the way a reader's viewer would, independently of the code that
// painted it: poppler's pdfinfo (is it a PDF, how many pages) and pdftotext
// -layout (its text, each table row on one line). poppler-utils is installed
// by packaging/install-deps.sh.
#include <QProcess>
#include <QRegularExpression>
#include <QString>
#include <QStringList>

struct PdfText
{
    int pages = 0;
    QString title;
    QString text;  // the pages' text, laid out
    QString error; // why it could not be read; empty when it was
};

inline PdfText readPdf(const QString &path)
{
    PdfText pdf;
    const auto run = [&](const QString &program, const QStringList &arguments, QString *output) {
        QProcess process;
        process.start(program, arguments);
        if (!process.waitForFinished(60000) || process.exitStatus() != QProcess::NormalExit
            || process.exitCode() != 0) {
            pdf.error = QStringLiteral("%1 %2: %3 %4 (poppler-utils, from packaging/install-deps.sh)")
                            .arg(program, arguments.join(QLatin1Char(' ')), process.errorString(),
                                 QString::fromUtf8(process.readAllStandardError()));
            return false;
        }
        *output = QString::fromUtf8(process.readAllStandardOutput());
        return true;
    };
    QString info;
    if (!run(QStringLiteral("pdfinfo"), {path}, &info)
        || !run(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), path, QStringLiteral("-")}, &pdf.text))
        return pdf;
    const auto field = [&](const char *name) {
        const QRegularExpression line(QStringLiteral("^%1:\\s*(.*)$").arg(QLatin1String(name)),
                                      QRegularExpression::MultilineOption);
        return line.match(info).captured(1).trimmed();
    };
    pdf.pages = field("Pages").toInt();
    pdf.title = field("Title");
    return pdf;
}

// A line of the laid-out text that begins with `cells`, in this order,
// separated by spaces only (later columns may follow); a cell "*" is any one word.
inline bool hasRow(const QString &text, const QStringList &cells)
{
    QStringList escaped;
    for (const QString &cell : cells)
        escaped << (cell == QLatin1String("*") ? QStringLiteral("\\S+") : QRegularExpression::escape(cell));
    const QRegularExpression row(QStringLiteral("^\\s*%1(\\s|$)").arg(escaped.join(QStringLiteral("\\s+"))),
                                 QRegularExpression::MultilineOption);
    return row.match(text).hasMatch();
}
