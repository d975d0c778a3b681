// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

// A real, throw-away PostgreSQL server for the tests: initdb and pg_ctl (Debian's
// `postgresql` package, installed by packaging/install-deps.sh) in a temporary
// folder, listening on 127.0.0.1 on a free port, stopped and deleted at the end.
//
// PostgreSQL refuses to run as root, and CI runs as root: the server then runs
// as the unprivileged `postgres` user the package creates (runuser), and the
// temporary folder is handed to it. The superuser role is `admin` with trust
// authentication on loopback only; tests make further roles with SQL.
#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QUuid>
#include <QVariant>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <pwd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>

class PostgresServer
{
public:
    PostgresServer() = default;
    PostgresServer(const PostgresServer &) = delete;
    PostgresServer &operator=(const PostgresServer &) = delete;
    ~PostgresServer() { stop(); }

    // The folder of initdb and pg_ctl (the newest version installed); empty when there is none.
    static QString binDir()
    {
        QStringList versions = QDir(QStringLiteral("/usr/lib/postgresql")).entryList(QDir::Dirs | QDir::NoDotAndDotDot);
        std::sort(versions.begin(), versions.end(),
                  [](const QString &a, const QString &b) { return a.toInt() > b.toInt(); });
        for (const QString &v : versions) {
            const QString dir = QStringLiteral("/usr/lib/postgresql/%1/bin").arg(v);
            if (QFileInfo::exists(dir + QStringLiteral("/initdb"))
                && QFileInfo::exists(dir + QStringLiteral("/pg_ctl")))
                return dir;
        }
        return {};
    }

    bool start(QString *error)
    {
        if (binDir().isEmpty()) {
            *error = QStringLiteral(
                "no PostgreSQL server binaries in /usr/lib/postgresql/*/bin (the Debian package "
                "postgresql; packaging/install-deps.sh installs it)");
            return false;
        }
        if (!m_dir.isValid()) {
            *error = QStringLiteral("no temporary folder: %1").arg(m_dir.errorString());
            return false;
        }
        if (::geteuid() == 0 && !handOver(m_dir.path(), error))
            return false;
        if (!run(QStringLiteral("initdb"),
                 {QStringLiteral("-D"), dataDir(), QStringLiteral("-U"), QStringLiteral("admin"),
                  QStringLiteral("--auth=trust"), QStringLiteral("-E"), QStringLiteral("UTF8"),
                  QStringLiteral("--no-sync")},
                 error))
            return false;
        // A port nobody listens on now; should another program take it meanwhile, start again.
        for (int attempt = 0; attempt < 5; ++attempt) {
            m_port = freePort();
            if (m_port > 0 && pgCtl(QStringLiteral("start"), error)) {
                m_running = true;
                return true;
            }
        }
        return false;
    }

    // pg_ctl restart -m fast: every client's connection is cut, as when a server is restarted for real.
    bool restart(QString *error) { return pgCtl(QStringLiteral("restart"), error); }

    void stop()
    {
        if (!m_running)
            return;
        QString ignored;
        run(QStringLiteral("pg_ctl"),
            {QStringLiteral("-D"), dataDir(), QStringLiteral("-m"), QStringLiteral("immediate"), QStringLiteral("-w"),
             QStringLiteral("stop")},
            &ignored);
        m_running = false;
    }

    int port() const { return m_port; }

    // postgresql://user@127.0.0.1:port/database
    QString url(const QString &database, const QString &user = QStringLiteral("admin")) const
    {
        return QStringLiteral("postgresql://%1@127.0.0.1:%2/%3").arg(user).arg(m_port).arg(database);
    }

    // Runs SQL as the superuser in `database`; the first column of the last row in `result`.
    bool sql(const QString &database, const QString &statement, QString *error, QVariant *result = nullptr) const
    {
        const QString name = QStringLiteral("test-admin-%1").arg(QUuid::createUuid().toString(QUuid::Id128));
        bool ok = false;
        {
            QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), name);
            db.setHostName(QStringLiteral("127.0.0.1"));
            db.setPort(m_port);
            db.setDatabaseName(database);
            db.setUserName(QStringLiteral("admin"));
            if (!db.open()) {
                *error = db.lastError().text();
            } else {
                QSqlQuery q(db);
                ok = q.exec(statement);
                if (!ok)
                    *error = QStringLiteral("%1: %2").arg(statement, q.lastError().text());
                while (ok && q.next())
                    if (result)
                        *result = q.value(0);
            }
            db.close();
        }
        QSqlDatabase::removeDatabase(name);
        return ok;
    }

    // A new, empty database; its name.
    QString createDatabase(QString *error)
    {
        const QString name = QStringLiteral("library_%1").arg(++m_databases);
        return sql(QStringLiteral("postgres"), QStringLiteral("CREATE DATABASE %1").arg(name), error) ? name
                                                                                                      : QString();
    }

private:
    QString dataDir() const { return m_dir.filePath(QStringLiteral("data")); }

    bool pgCtl(const QString &action, QString *error)
    {
        // Unix sockets in the temporary folder (never /run/postgresql, which may not exist or be another server's).
        const QString options =
            QStringLiteral("-p %1 -k %2 -c listen_addresses=127.0.0.1 -c fsync=off").arg(m_port).arg(m_dir.path());
        return run(QStringLiteral("pg_ctl"),
                   {QStringLiteral("-D"), dataDir(), QStringLiteral("-o"), options, QStringLiteral("-l"),
                    m_dir.filePath(QStringLiteral("server.log")), QStringLiteral("-m"), QStringLiteral("fast"),
                    QStringLiteral("-w"), QStringLiteral("-t"), QStringLiteral("60"), action},
                   error);
    }

    // A loopback port the kernel just handed out, released for the server to take.
    static int freePort()
    {
        const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
        if (fd < 0)
            return -1;
        sockaddr_in address{};
        address.sin_family = AF_INET;
        address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        socklen_t length = sizeof address;
        int port = -1;
        if (::bind(fd, reinterpret_cast<sockaddr *>(&address), sizeof address) == 0
            && ::getsockname(fd, reinterpret_cast<sockaddr *>(&address), &length) == 0)
            port = ntohs(address.sin_port);
        ::close(fd);
        return port;
    }

    // Gives `path` to the postgres user, which the server runs as when we are root.
    static bool handOver(const QString &path, QString *error)
    {
        const passwd *user = ::getpwnam("postgres");
        if (!user) {
            *error = QStringLiteral(
                "running as root, and there is no postgres user to run the server as (the "
                "postgresql package creates it)");
            return false;
        }
        if (::chown(QFile::encodeName(path).constData(), user->pw_uid, user->pw_gid) != 0) {
            *error = QStringLiteral("cannot give %1 to the postgres user").arg(path);
            return false;
        }
        return true;
    }

    bool run(const QString &tool, const QStringList &arguments, QString *error) const
    {
        QProcess process;
        const QString program = binDir() + QLatin1Char('/') + tool;
        if (::geteuid() == 0) {
            process.setProgram(QStringLiteral("runuser"));
            process.setArguments(
                QStringList{QStringLiteral("-u"), QStringLiteral("postgres"), QStringLiteral("--"), program}
                + arguments);
        } else {
            process.setProgram(program);
            process.setArguments(arguments);
        }
        process.setProcessChannelMode(QProcess::MergedChannels);
        process.setWorkingDirectory(m_dir.path()); // one the postgres user may enter
        process.start();
        if (!process.waitForFinished(120000) || process.exitStatus() != QProcess::NormalExit
            || process.exitCode() != 0) {
            QFile log(m_dir.filePath(QStringLiteral("server.log")));
            *error = QStringLiteral("%1 %2 failed: %3\n%4")
                         .arg(tool, arguments.join(QLatin1Char(' ')), QString::fromLocal8Bit(process.readAll()),
                              log.open(QIODevice::ReadOnly) ? QString::fromLocal8Bit(log.readAll().right(2000))
                                                            : QString());
            return false;
        }
        return true;
    }

    QTemporaryDir m_dir;
    int m_port = -1;
    int m_databases = 0;
    bool m_running = false;
};

// The tests need the server: without one they skip with the reason, except
// under CI (CI=true), where its absence is a failure.
#define MOTIONDEX_REQUIRE_POSTGRES(server)                                                                             \
    do {                                                                                                               \
        QString why;                                                                                                   \
        if (!(server).start(&why)) {                                                                                   \
            if (qEnvironmentVariable("CI") == QLatin1String("true"))                                                   \
                QFAIL(qPrintable(QStringLiteral("no PostgreSQL server under CI: ") + why));                            \
            QSKIP(qPrintable(QStringLiteral("no PostgreSQL server: ") + why));                                         \
        }                                                                                                              \
    } while (false)
