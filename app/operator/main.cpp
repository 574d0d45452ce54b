// nesyplan-operator: parse the command line, load the translation, show the operator window.
#include <QApplication>
#include <QLibraryInfo>
#include <QSettings>
#include <QTranslator>
#include <cstdio>
#include <string>
#include <vector>

#include "about/build_info.h"
#include "app/operator/operator_options.h"
#include "app/operator/screenshot.h"
#include "widgets/main_window.h"
#include "widgets/translation.h"

int main(int argc, char* argv[]) {
  std::vector<std::string> arguments = nesy::app::shieldOwnArguments(argc, argv);
  std::vector<char*> qtArgv;
  for (std::string& argument : arguments) qtArgv.push_back(argument.data());
  qtArgv.push_back(nullptr);
  int qtArgc = argc;
  QApplication app(qtArgc, qtArgv.data());
  // QSettings' default scope: ~/.config/NeSyPlan/nesyplan-operator.conf on Linux.
  QCoreApplication::setOrganizationName(QStringLiteral("NeSyPlan"));
  QCoreApplication::setApplicationName(QStringLiteral("nesyplan-operator"));
  QCoreApplication::setApplicationVersion(QString::fromStdString(nesy::about::version()));

  const nesy::app::ParsedOptions parsed = nesy::app::parseOperatorOptions(QCoreApplication::arguments());
  if (!parsed.options) {
    std::fputs(parsed.output.toLocal8Bit().constData(), stdout);
    std::fputs(parsed.error.toLocal8Bit().constData(), stderr);
    return parsed.exitCode;
  }
  const nesy::app::OperatorOptions& options = *parsed.options;

  QLocale::setDefault(options.locale);
  QTranslator translator;
  if (nesy::widgets::loadTranslation(translator, options.locale)) QCoreApplication::installTranslator(&translator);
  QTranslator qtTranslator;  // Qt's own strings (context menus, standard buttons), when installed
  if (qtTranslator.load(options.locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                        QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    QCoreApplication::installTranslator(&qtTranslator);
  }

  nesy::widgets::MainWindow window;
  window.setScenePath(options.scenePath);
  window.setSessionPath(options.sessionPath);

  if (!options.screenshotPath.isEmpty()) {
    // The default layout, not the user's remembered one: screenshots are reproducible.
    const QString error = nesy::app::saveScreenshot(window, QSize(1600, 1000), options.screenshotPath);
    if (!error.isEmpty()) {
      std::fprintf(stderr, "nesyplan-operator: %s\n", error.toLocal8Bit().constData());
      return 1;
    }
    return 0;
  }

  QSettings settings;
  window.restoreLayout(settings);
  QObject::connect(&app, &QCoreApplication::aboutToQuit, &window,
                   [&window, &settings] { window.saveLayout(settings); });
  window.show();
  return QApplication::exec();
}
