// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

// Reads the CSV files motiondex-cli writes, independently of the code that writes them.
#include <QFile>
#include <QString>
#include <QStringList>

#include <map>
#include <vector>

// RFC 4180 rows: quoted fields may hold commas and doubled quotes.
inline std::vector<QStringList> readCsv(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    std::vector<QStringList> rows;
    const QString text = QString::fromUtf8(file.readAll());
    QStringList row;
    QString field;
    bool quoted = false;
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar c = text[i];
        if (quoted) {
            if (c == QLatin1Char('"') && i + 1 < text.size() && text[i + 1] == QLatin1Char('"'))
                field += c, ++i;
            else if (c == QLatin1Char('"'))
                quoted = false;
            else
                field += c;
        } else if (c == QLatin1Char('"')) {
            quoted = true;
        } else if (c == QLatin1Char(',')) {
            row << field;
            field.clear();
        } else if (c == QLatin1Char('\n')) {
            row << field;
            field.clear();
            rows.push_back(row);
            row.clear();
        } else {
            field += c;
        }
    }
    return rows;
}

// Column name -> value, for each data row.
inline std::vector<std::map<QString, QString>> csvRecords(const QString &path)
{
    const std::vector<QStringList> rows = readCsv(path);
    std::vector<std::map<QString, QString>> records;
    for (std::size_t r = 1; r < rows.size(); ++r) {
        std::map<QString, QString> record;
        for (qsizetype c = 0; c < rows[0].size() && c < rows[r].size(); ++c)
            record[rows[0][c]] = rows[r][c];
        records.push_back(record);
    }
    return records;
}
