// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <QDialog>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace motiondex {

// File ▸ Open server library…: where a shared library on a PostgreSQL server
// is (host, port, database, user, TLS). It asks for no password on purpose:
// libpq reads it from ~/.pgpass or PGPASSWORD (or the server trusts the login
// by peer or certificate), so the recent-libraries list holds an address only.
class ServerLibraryDialog : public QDialog
{
    Q_OBJECT

public:
    explicit ServerLibraryDialog(QWidget *parent = nullptr);

    // postgresql://user@host:port/database?sslmode=…, as library_location.h reads it.
    QString location() const;

private:
    void update();

    QLineEdit *m_host = nullptr;
    QSpinBox *m_port = nullptr;
    QLineEdit *m_database = nullptr;
    QLineEdit *m_user = nullptr;
    QComboBox *m_tls = nullptr;
    QLabel *m_address = nullptr;
    QPushButton *m_open = nullptr;
};

} // namespace motiondex
