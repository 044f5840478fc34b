// Translator installation; see language.h.
#include "language.h"

#include <QCoreApplication>
#include <QFile>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace lodestone::app {

namespace {
const char* const kSettingsKey = "ui/language";

bool haveTranslation(const QString& lang) {
  return lang == QLatin1String("en") || QFile::exists(QStringLiteral(":/i18n/lodestone_%1.qm").arg(lang));
}

// Translators installed by the last installLanguage(), removed by the next one.
QList<QTranslator*>& installed() {
  static QList<QTranslator*> list;
  return list;
}
}  // namespace

QList<LanguageChoice> languageChoices() {
  return {
      {QString(), QCoreApplication::translate("lodestone::app::Language", "System default")},
      {QStringLiteral("en"), QStringLiteral("English")},
      {QStringLiteral("nl"), QStringLiteral("Nederlands")},
      {QStringLiteral("fr"), QStringLiteral("Fran\u00e7ais")},
      {QStringLiteral("de"), QStringLiteral("Deutsch")},
  };
}

QString savedLanguage() { return QSettings().value(QLatin1String(kSettingsKey)).toString(); }

void saveLanguage(const QString& code) {
  QSettings s;
  if (code.isEmpty())
    s.remove(QLatin1String(kSettingsKey));
  else
    s.setValue(QLatin1String(kSettingsKey), code);
}

QString resolveLanguage(const QString& code) {
  if (!code.isEmpty()) return haveTranslation(code) ? code : QStringLiteral("en");
  // uiLanguages() is the user's ordered preference list (LANGUAGE, then LC_MESSAGES/LANG on Linux).
  for (const QString& ui : QLocale::system().uiLanguages()) {
    const QString lang = QLocale(ui).name().section(QLatin1Char('_'), 0, 0);
    if (haveTranslation(lang)) return lang;
  }
  return QStringLiteral("en");
}

QString installLanguage(QCoreApplication* app, const QString& code) {
  for (QTranslator* t : installed()) {
    QCoreApplication::removeTranslator(t);
    delete t;
  }
  installed().clear();

  const QString lang = resolveLanguage(code);
  // Keep the system's regional formats when the surveyor's language is the system's; otherwise
  // format numbers as that language does.
  const QLocale system = QLocale::system();
  const QLocale locale = system.name().startsWith(lang) ? system : QLocale(lang);
  QLocale::setDefault(locale);
  if (lang == QLatin1String("en")) return lang;

  auto* own = new QTranslator(app);
  if (own->load(QStringLiteral(":/i18n/lodestone_%1.qm").arg(lang))) {
    QCoreApplication::installTranslator(own);
    installed() << own;
  } else {
    delete own;
  }
  // Qt's own strings (QDialogButtonBox, QFileDialog...) from qt6-translations-l10n when present.
  auto* qt = new QTranslator(app);
  if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
               QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    QCoreApplication::installTranslator(qt);
    installed() << qt;
  } else {
    delete qt;
  }
  return lang;
}

}  // namespace lodestone::app
