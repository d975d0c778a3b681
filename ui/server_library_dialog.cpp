// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "server_library_dialog.h"

#include "library_location.h"
#include "widget_help.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QUrl>
#include <QUrlQuery>

namespace motiondex {

ServerLibraryDialog::ServerLibraryDialog(QWidget *parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Open server library"));
    m_host = new QLineEdit(QStringLiteral("localhost"));
    m_host->setObjectName(QStringLiteral("serverHost"));
    describeControl(m_host, tr("Server"),
                    tr("The host name or address of the PostgreSQL server that keeps the shared library"));
    m_port = new QSpinBox;
    m_port->setRange(1, 65535);
    m_port->setValue(5432);
    m_port->setObjectName(QStringLiteral("serverPort"));
    describeControl(m_port, tr("Port"), tr("The server's port (PostgreSQL's default is 5432)"));
    m_database = new QLineEdit;
    m_database->setObjectName(QStringLiteral("serverDatabase"));
    m_database->setPlaceholderText(tr("for example motiondex"));
    describeControl(m_database, tr("Database"),
                    tr("The database that holds the library. An empty database becomes a new library."));
    m_user = new QLineEdit(qEnvironmentVariable("PGUSER", qEnvironmentVariable("USER")));
    m_user->setObjectName(QStringLiteral("serverUser"));
    describeControl(m_user, tr("User"),
                    tr("The database role to log in as. What it may do decides what you can do: a role that "
                       "may only read opens the library for searching and practice."));
    m_tls = new QComboBox;
    m_tls->setObjectName(QStringLiteral("serverTls"));
    m_tls->addItem(tr("As libpq negotiates (prefer TLS)"), QString());
    m_tls->addItem(tr("Require TLS"), QStringLiteral("require"));
    m_tls->addItem(tr("Require TLS and verify the server's certificate"), QStringLiteral("verify-full"));
    m_tls->addItem(tr("No TLS"), QStringLiteral("disable"));
    describeControl(m_tls, tr("Encryption"),
                    tr("Whether the connection must be encrypted (libpq's sslmode). Verifying the certificate "
                       "needs the server's root certificate in ~/.postgresql/root.crt."));
    m_address = new QLabel;
    m_address->setObjectName(QStringLiteral("serverAddress"));
    m_address->setTextInteractionFlags(Qt::TextSelectableByMouse);
    describeControl(m_address, tr("Address"),
                    tr("The library's address, as motiondex-cli takes it and the recent list keeps it"));
    auto *password = new QLabel(
        tr("The password, when the server asks for one, comes from ~/.pgpass or the "
           "PGPASSWORD variable; MotionDex does not ask for it or keep it."));
    password->setWordWrap(true);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel);
    m_open = buttons->button(QDialogButtonBox::Open);
    m_open->setObjectName(QStringLiteral("serverOpen"));
    describeControl(m_open, tr("Open"), tr("Open the library on the server"));
    describeControl(buttons->button(QDialogButtonBox::Cancel), tr("Cancel"), tr("Close without opening a library"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto *form = new QFormLayout(this);
    form->addRow(tr("&Server:"), m_host);
    form->addRow(tr("&Port:"), m_port);
    form->addRow(tr("&Database:"), m_database);
    form->addRow(tr("&User:"), m_user);
    form->addRow(tr("&Encryption:"), m_tls);
    form->addRow(tr("Address:"), m_address);
    form->addRow(password);
    form->addRow(buttons);

    for (QLineEdit *edit : {m_host, m_database, m_user})
        connect(edit, &QLineEdit::textChanged, this, &ServerLibraryDialog::update);
    connect(m_port, &QSpinBox::valueChanged, this, &ServerLibraryDialog::update);
    connect(m_tls, &QComboBox::currentIndexChanged, this, &ServerLibraryDialog::update);
    update();
}

QString ServerLibraryDialog::location() const
{
    ServerLocation server;
    server.host = m_host->text().trimmed();
    server.port = m_port->value();
    server.database = m_database->text().trimmed();
    server.user = m_user->text().trimmed();
    QUrl url(serverLocationUri(server));
    if (const QString mode = m_tls->currentData().toString(); !mode.isEmpty())
        url.setQuery(QStringLiteral("sslmode=") + mode);
    return url.toString();
}

void ServerLibraryDialog::update()
{
    QString error;
    const bool usable = !m_database->text().trimmed().isEmpty() && parseServerLocation(location(), &error);
    m_address->setText(usable ? location() : tr("(name a database)"));
    m_open->setEnabled(usable);
}

} // namespace motiondex
