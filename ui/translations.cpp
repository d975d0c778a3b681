// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace motiondex {

namespace {

// The translators live as long as the application (they are its children).
bool install(QCoreApplication &app, const QString &name, const QString &folder)
{
    auto *translator = new QTranslator(&app);
    // QTranslator tries de_DE, then de, for every UI language of the locale.
    if (translator->load(QLocale(), name, QStringLiteral("_"), folder)
        && QCoreApplication::installTranslator(translator))
        return true;
    delete translator;
    return false;
}

} // namespace

int installTranslations(QCoreApplication &app)
{
    int installed = 0;
    installed += install(app, QStringLiteral("qtbase"), QLibraryInfo::path(QLibraryInfo::TranslationsPath));
    // qt_add_translations() embeds the compiled .qm files under :/i18n.
    installed += install(app, QStringLiteral("motiondex"), QStringLiteral(":/i18n"));
    return installed;
}

} // namespace motiondex
