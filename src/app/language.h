// The interface language: the system locale by default, or the surveyor's choice from the Settings
// menu (kept in QSettings, applied at the next start). Installs Lodestone's embedded translations
// (:/i18n/lodestone_<lang>.qm) and Qt's own (qtbase_<lang>, for standard dialogs and buttons), and
// makes that locale the default so numbers are formatted the way the surveyor reads them.
#pragma once

#include <QList>
#include <QString>

class QCoreApplication;

namespace lodestone::app {

struct LanguageChoice {
  QString code;        // "" = follow the system, otherwise a language code ("en", "nl", ...)
  QString nativeName;  // shown in the menu in its own language ("Nederlands")
};

// The choices the Settings menu offers, "follow the system" first.
QList<LanguageChoice> languageChoices();

// The saved choice ("" when none is saved, i.e. follow the system).
QString savedLanguage();
void saveLanguage(const QString& code);

// The language that `code` resolves to: the code itself, or the system's UI language when empty,
// falling back to English when Lodestone has no translation for it.
QString resolveLanguage(const QString& code);

// Installs the translators for `code` (see resolveLanguage) on app and sets the default QLocale.
// Returns the language actually used. Safe to call again: the previous translators are removed.
QString installLanguage(QCoreApplication* app, const QString& code);

}  // namespace lodestone::app
