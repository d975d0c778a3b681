// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

// Direct access to a library file (or a server library's database, by its
// postgresql:// address) for tests that damage, inspect or forge it behind
// the store's back.
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>
#include <QtGlobal>
#include <QUrl>

#include <functional>

// Runs `body` on a connection of its own to `path`, then closes it.
inline bool withDatabase(const QString &path, const std::function<bool(QSqlDatabase &)> &body)
{
    static int counter = 0;
    const QString name = QStringLiteral("tst-sqlite-%1").arg(++counter);
    bool ok = false;
    {
        const QUrl server(path);
        const bool onServer = server.scheme() == QLatin1String("postgresql");
        QSqlDatabase db = QSqlDatabase::addDatabase(onServer ? QStringLiteral("QPSQL") : QStringLiteral("QSQLITE"),
                                                    name);
        if (onServer) {
            db.setHostName(server.host());
            db.setPort(server.port(-1));
            db.setUserName(server.userName());
            db.setDatabaseName(server.path().mid(1));
        } else {
            db.setDatabaseName(path);
        }
        ok = db.open() && body(db);
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return ok;
}

inline bool exec(QSqlDatabase &db, const QString &sql)
{
    QSqlQuery q(db);
    if (!q.exec(sql)) {
        qWarning("%s: %s", qPrintable(sql), qPrintable(q.lastError().text()));
        return false;
    }
    return true;
}
