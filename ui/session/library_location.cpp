// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "library_location.h"

#include <QFileInfo>
#include <QSet>
#include <QStringList>
#include <QUrl>
#include <QUrlQuery>

namespace motiondex {

namespace {

// The libpq connection keywords a library URI may carry. Anything else is a
// typing mistake or a credential (password) and is refused, not passed on.
const QSet<QString> &allowedKeywords()
{
    static const QSet<QString> keywords = {
        QStringLiteral("sslmode"),
        QStringLiteral("sslrootcert"),
        QStringLiteral("sslcert"),
        QStringLiteral("sslkey"),
        QStringLiteral("sslcrl"),
        QStringLiteral("sslcompression"),
        QStringLiteral("connect_timeout"),
        QStringLiteral("application_name"),
        QStringLiteral("host"),
        QStringLiteral("hostaddr"),
        QStringLiteral("target_session_attrs"),
        QStringLiteral("service"),
        QStringLiteral("passfile"),
        QStringLiteral("gssencmode"),
        QStringLiteral("keepalives"),
        QStringLiteral("keepalives_idle"),
        QStringLiteral("keepalives_interval"),
        QStringLiteral("keepalives_count"),
        QStringLiteral("tcp_user_timeout"),
    };
    return keywords;
}

// A libpq conninfo value in single quotes (Qt's driver joins the options with spaces).
QString quoted(QString value)
{
    value.replace(QLatin1Char('\\'), QStringLiteral("\\\\"));
    value.replace(QLatin1Char('\''), QStringLiteral("\\'"));
    return QLatin1Char('\'') + value + QLatin1Char('\'');
}

} // namespace

bool isServerLocation(const QString &location)
{
    return location.startsWith(QLatin1String("postgresql://"), Qt::CaseInsensitive)
           || location.startsWith(QLatin1String("postgres://"), Qt::CaseInsensitive);
}

std::optional<ServerLocation> parseServerLocation(const QString &location, QString *error)
{
    const QUrl url(location, QUrl::StrictMode);
    if (!isServerLocation(location) || !url.isValid()) {
        *error = QStringLiteral("\"%1\" is not a PostgreSQL address (postgresql://user@host:port/database): %2")
                     .arg(location, url.errorString());
        return std::nullopt;
    }
    if (!url.password().isEmpty()) {
        *error = QStringLiteral(
            "The address of the server library holds a password. MotionDex does not keep "
            "passwords: remove it from the address and give it to PostgreSQL in ~/.pgpass or "
            "PGPASSWORD.");
        return std::nullopt;
    }
    ServerLocation server;
    server.host = url.host();
    server.port = url.port(-1);
    server.user = url.userName();
    server.database = url.path().mid(1);
    if (server.database.isEmpty() || server.database.contains(QLatin1Char('/'))) {
        *error = QStringLiteral(
                     "The address \"%1\" names no database: it ends in /database (for example "
                     "postgresql://%2/motiondex).")
                     .arg(location, server.host.isEmpty() ? QStringLiteral("localhost") : server.host);
        return std::nullopt;
    }
    QStringList options;
    bool hasTimeout = false;
    for (const auto &[key, value] : QUrlQuery(url).queryItems(QUrl::FullyDecoded)) {
        if (!allowedKeywords().contains(key)) {
            *error = key == QLatin1String("password")
                         ? QStringLiteral(
                             "The address of the server library holds a password. MotionDex does not "
                             "keep passwords: give it to PostgreSQL in ~/.pgpass or PGPASSWORD.")
                         : QStringLiteral(
                               "The address \"%1\" has the option \"%2\", which is not a libpq connection "
                               "setting MotionDex passes on (for example sslmode or connect_timeout).")
                               .arg(location, key);
            return std::nullopt;
        }
        if (key == QLatin1String("host") && server.host.isEmpty()) {
            server.host = value; // a socket directory: postgresql:///db?host=/run/postgresql
            continue;
        }
        hasTimeout = hasTimeout || key == QLatin1String("connect_timeout");
        options << key + QLatin1Char('=') + quoted(value);
    }
    // A server that does not answer is reported, not waited for.
    if (!hasTimeout)
        options << QStringLiteral("connect_timeout=5");
    server.options = options.join(QLatin1Char(';'));
    return server;
}

QString serverLocationUri(const ServerLocation &location)
{
    QUrl url;
    url.setScheme(QStringLiteral("postgresql"));
    url.setUserName(location.user);
    url.setHost(location.host);
    url.setPort(location.port);
    url.setPath(QLatin1Char('/') + location.database);
    return url.toString();
}

QString locationDisplayName(const QString &location)
{
    if (!isServerLocation(location))
        return QFileInfo(location).fileName();
    QString error;
    const auto server = parseServerLocation(location, &error);
    if (!server)
        return location;
    return QStringLiteral("%1 on %2")
        .arg(server->database, server->host.isEmpty() ? QStringLiteral("localhost") : server->host);
}

} // namespace motiondex
