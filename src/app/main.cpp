// The lodestone GUI: opens the project named on the command line, or the built-in demo site.
#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>

#include "language.h"
#include "main_window.h"
#include "project_model.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("Lodestone"));
  QApplication::setApplicationName(QStringLiteral("Lodestone"));
  QApplication::setApplicationVersion(QStringLiteral(LODESTONE_VERSION));
  // Ties the windows to the installed desktop file and its icon (Wayland uses it for the app id).
  QGuiApplication::setDesktopFileName(QStringLiteral("io.github.lodestone_survey.Lodestone"));
  QApplication::setWindowIcon(QIcon::fromTheme(QStringLiteral("io.github.lodestone_survey.Lodestone")));

  // The language is chosen before any window exists: --language, else the saved choice, else the
  // system locale. The option is parsed by hand here because the parser's own texts need it first.
  QString language = lodestone::app::savedLanguage();
  const QStringList args = QCoreApplication::arguments();
  for (int i = 1; i < args.size(); ++i) {
    if (args[i] == QLatin1String("--language") && i + 1 < args.size()) language = args[i + 1];
    else if (args[i].startsWith(QLatin1String("--language="))) language = args[i].section(QLatin1Char('='), 1);
  }
  lodestone::app::installLanguage(&app, language);

  QCommandLineParser cli;
  cli.setApplicationDescription(QApplication::translate("main", "Geomagnetic indoor surveying and localization"));
  cli.addHelpOption();
  cli.addVersionOption();
  cli.addOption(QCommandLineOption(QStringLiteral("language"),
                                   QApplication::translate("main", "Interface language: en, nl, fr or de (default: the system's)"),
                                   QStringLiteral("code")));
  cli.addPositionalArgument(QStringLiteral("project"),
                            QApplication::translate("main", "Project file to open (default: the demo site)"));
  cli.process(app);

  lodestone::models::ProjectModel project;
  const QString path = cli.positionalArguments().value(0);
  QString error;
  const bool loaded = !path.isEmpty() && project.loadFile(path, &error);
  if (!loaded) project.loadDemo();

  lodestone::app::MainWindow window(&project);
  window.show();
  if (!path.isEmpty() && !loaded)
    window.showError(QApplication::translate("main", "Cannot open project"),
                     error + QStringLiteral("\n\n") +
                         QApplication::translate("main", "Showing the built-in demo site instead."));
  return app.exec();
}
