// nesyplan-operator: parse the command line, load the translation, show the operator window.
#include <QApplication>
#include <QLibraryInfo>
#include <QSettings>
#include <QTranslator>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "about/build_info.h"
#include "app/operator/operator_options.h"
#include "app/operator/screenshot.h"
#include "llm/simulated_backend.h"
#include "pipeline/pipeline.h"
#include "robot/robot_model.h"
#include "widgets/main_window.h"
#include "widgets/operator_controller.h"
#include "widgets/pipeline_controller.h"
#include "widgets/translation.h"

namespace {

// The pipeline for `--scene F`: the simulated LLM (the paper's fault rates, seed 1) and the
// shipped dual-UR5e model. Null, with `error` set, when the scene or the model cannot be read.
std::unique_ptr<nesy::widgets::PipelineController> makeController(const QString& scenePath, std::string& error) {
  nesy::world::SceneLoad load = nesy::world::load_scene(scenePath.toStdString());
  if (!load.ok()) {
    error = load.error;
    return nullptr;
  }
  nesy::pipeline::PipelineInput input;
  input.scene = std::move(*load.scene);
  nesy::llm::SimulatedConfig config;
  config.seed = 1;
  input.llm = std::make_shared<nesy::llm::SimulatedBackend>(config);
  input.recorded.llm_backend = nesy::llm::kSimulatedBackend;
  input.recorded.llm_model = nesy::llm::kSimulatedModel;
  input.recorded.llm_seed = config.seed;
  try {
    input.robot = std::make_shared<const nesy::robot::RobotModel>(
        nesy::robot::load_robot_model(nesy::robot::default_robot_model_path()));
  } catch (const std::exception& e) {
    error = std::string("robot model: ") + e.what();
    return nullptr;
  }
  return std::make_unique<nesy::widgets::PipelineController>(std::move(input));
}

}  // namespace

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

  // Declared after the window: destroyed first, so the worker stops before the docks go.
  std::unique_ptr<nesy::widgets::PipelineController> controller;
  std::unique_ptr<nesy::widgets::OperatorController> wiring;
  if (!options.scenePath.isEmpty()) {
    std::string error;
    controller = makeController(options.scenePath, error);
    if (!controller) {
      std::fprintf(stderr, "nesyplan-operator: %s\n", error.c_str());
      return 1;
    }
    wiring = std::make_unique<nesy::widgets::OperatorController>(window, *controller);
  }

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
