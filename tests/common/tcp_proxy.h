// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

// A loopback TCP relay between clients and a server, for dropping the network
// under a client: cut() closes every relayed connection at once (what a
// client sees when a cable is pulled or a VPN drops), and while refusing()
// new connections are closed as soon as they arrive. It runs on the test's
// event loop, so wait for a client with QTRY_*, not with a blocking wait.
#include <QHostAddress>
#include <QObject>
#include <QPointer>
#include <QTcpServer>
#include <QTcpSocket>

#include <vector>

class TcpProxy : public QObject
{
public:
    explicit TcpProxy(quint16 targetPort)
        : m_targetPort(targetPort)
    {
        QObject::connect(&m_server, &QTcpServer::newConnection, this, [this] { accept(); });
        m_server.listen(QHostAddress::LocalHost, 0);
    }

    quint16 port() const { return m_server.serverPort(); }
    void setRefusing(bool refusing) { m_refusing = refusing; }

    void cut()
    {
        for (const auto &[client, server] : m_pairs) {
            if (client)
                client->abort();
            if (server)
                server->abort();
        }
        m_pairs.clear();
    }

private:
    void accept()
    {
        while (QTcpSocket *client = m_server.nextPendingConnection()) {
            client->setParent(this);
            if (m_refusing) {
                client->abort();
                client->deleteLater();
                continue;
            }
            auto *server = new QTcpSocket(this);
            server->connectToHost(QHostAddress::LocalHost, m_targetPort);
            QObject::connect(client, &QTcpSocket::readyRead, server,
                             [client, server] { server->write(client->readAll()); });
            QObject::connect(server, &QTcpSocket::readyRead, client,
                             [client, server] { client->write(server->readAll()); });
            QObject::connect(client, &QTcpSocket::disconnected, server, &QTcpSocket::disconnectFromHost);
            QObject::connect(server, &QTcpSocket::disconnected, client, &QTcpSocket::disconnectFromHost);
            m_pairs.push_back({client, server});
        }
    }

    QTcpServer m_server;
    quint16 m_targetPort;
    bool m_refusing = false;
    std::vector<std::pair<QPointer<QTcpSocket>, QPointer<QTcpSocket>>> m_pairs;
};
