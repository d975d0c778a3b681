// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QString>

#include <optional>

namespace motiondex {

// Where a library lives: an SQLite file (any path) or a PostgreSQL database,
// written as a libpq connection URI:
//   postgresql://[user@][host][:port]/dbname[?sslmode=require&connect_timeout=10&…]
// Credentials are libpq's business (~/.pgpass, PGPASSWORD, peer or certificate
// authentication): a URI with a password is refused, so no password ever
// reaches the recent-libraries list, the settings or a log line.
struct ServerLocation
{
    QString host; // empty: libpq's default (the local Unix socket)
    int port = -1;
    QString database;
    QString user;    // empty: libpq's default (PGUSER, then the login name)
    QString options; // libpq keywords for QSqlDatabase::setConnectOptions, "key=value;key=value"
};

bool isServerLocation(const QString &location);

// Parses a postgresql:// (or postgres://) URI; nothing, with `error` naming the
// part that is wrong, when it is not one MotionDex can use.
std::optional<ServerLocation> parseServerLocation(const QString &location, QString *error);

// The URI of a location, as parseServerLocation reads it back.
QString serverLocationUri(const ServerLocation &location);

// What a window title or message calls the library: a file's name, or "dbname on host".
QString locationDisplayName(const QString &location);

} // namespace motiondex
