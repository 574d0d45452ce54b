// nesyplan-operator: parse the command line, load the translation, show the operator window.
#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QIcon>
#include <QMessageBox>
#include <QScreen>
#include <QSettings>
#include <QStandardPaths>
#include <QTranslator>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "about/build_info.h"
#include "app/operator/operator_options.h"
#include "app/operator/screenshot.h"
#include "llm/backend_factory.h"
#include "pipeline/pipeline.h"
#include "pipeline/pipeline_parts.h"
#include "session/session_file.h"
#include "widgets/action_registry.h"
#include "widgets/docks/camera_dock.h"
#include "widgets/docks/problem_pddl_dock.h"
#include "widgets/main_window.h"
#include "widgets/operator_settings.h"
#include "widgets/pddl_live_checker.h"
#include "widgets/pipeline_controller.h"
#include "widgets/session_document.h"
#include "widgets/settings_dialog.h"
#include "widgets/translation.h"

namespace {

// The pipeline for a scene, as the Settings dialog configured it (the simulated LLM with the
// paper's fault rates by default): the same builder as `nesyplan run`. Null, with `error`
// set, when the settings cannot be built (a cassette that is missing, an executor that is
// not there yet).
// `simStreamInterval` >= 0 (--sim-stream-interval): the simulated LLM, when it is the one
// configured, pauses that long between the pieces of a streamed reply.
nesy::widgets::SessionDocument::ControllerFactory controllerFactory(QSettings& settings, double simStreamInterval) {
  return [&settings, simStreamInterval](const nesy::world::Scene& scene,
                                        QString& error) -> std::unique_ptr<nesy::widgets::PipelineController> {
    nesy::widgets::OperatorSettings configured;
    configured.load(settings);
    nesy::pipeline::BuiltParts built = nesy::pipeline::build_pipeline_parts(configured.parts);
    if (!built.ok()) {
      // Saved settings this build cannot run (a cassette since moved, the HTTP detector)
      // must not lock the operator out: the defaults, said on stderr.
      std::fprintf(stderr, "nesyplan-operator: settings in %s: %s; using the defaults\n",
                   settings.fileName().toLocal8Bit().constData(), built.error.located().c_str());
      built = nesy::pipeline::build_pipeline_parts(nesy::pipeline::PartsSpec{});
    }
    if (!built.ok()) {
      error = QString::fromStdString(built.error.located());
      return nullptr;
    }
    if (simStreamInterval >= 0 && built.backend.backend == "sim" && built.backend.sim.stream) {
      // A pacing only a person watching needs, so not a setting: the backend made again with it.
      built.backend.sim.stream_interval_seconds = simStreamInterval;
      nesy::llm::MadeBackend made = nesy::llm::make_backend(built.backend);
      if (made.backend) built.input.llm = std::move(made.backend);
    }
    built.input.scene = scene;
    return std::make_unique<nesy::widgets::PipelineController>(std::move(built.input));
  };
}

// Until the controller is idle (a reopened session is resumed on the worker).
void waitUntilIdle(const nesy::widgets::SessionDocument& document) {
  while (document.controller() != nullptr && document.controller()->isBusy()) {
    QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 50);
  }
  QCoreApplication::processEvents();
}

// No layout remembered: 1600x1000 where the screen has room for it (and the window's frame),
// else the whole screen — maximized, in the arrangement for that size (1280x720, 1366x768).
void showAtFirstStart(nesy::widgets::MainWindow& window) {
  const QSize preferred(1600, 1000);
  const QScreen* screen = window.screen();
  const QSize room = screen != nullptr ? screen->availableGeometry().size() : preferred;
  const bool fits = room.width() >= preferred.width() + 40 && room.height() >= preferred.height() + 80;
  const QSize size = fits ? preferred : preferred.boundedTo(room);
  window.arrangeFor(size);
  if (fits) {
    window.show();
  } else {
    window.showMaximized();
  }
}

}  // namespace

int main(int argc, char* argv[]) {
  std::vector<std::string> arguments = nesy::app::shieldOwnArguments(argc, argv);
  std::vector<char*> qtArgv;
  for (std::string& argument : arguments) qtArgv.push_back(argument.data());
  qtArgv.push_back(nullptr);
  int qtArgc = argc;
  QApplication app(qtArgc, qtArgv.data());
  QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/nesyplan.svg")));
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

  QSettings settings;
  nesy::widgets::OperatorSettings configured;
  configured.load(settings);
  const QLocale locale = options.localeForced || configured.language.isEmpty() ? options.locale : configured.locale();
  QLocale::setDefault(locale);
  QTranslator translator;
  if (nesy::widgets::loadTranslation(translator, locale)) QCoreApplication::installTranslator(&translator);
  QTranslator qtTranslator;  // Qt's own strings (context menus, standard buttons), when installed
  if (nesy::widgets::loadQtTranslation(qtTranslator, locale)) QCoreApplication::installTranslator(&qtTranslator);

  nesy::widgets::MainWindow window;
  window.setScenePath(options.scenePath);

  const QString recoveryDir =
      QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + QStringLiteral("/recovery");
  // Declared after the window: destroyed first, so the worker stops before the docks go.
  nesy::widgets::SessionDocument document(window, controllerFactory(settings, options.simStreamInterval), settings,
                                          recoveryDir);
  QObject::connect(window.actionRegistry().action(nesy::widgets::ActionId::Settings), &QAction::triggered, &window,
                   [&window, &settings, &document] {
                     nesy::widgets::SettingsDialog dialog(settings, &window);
                     if (dialog.exec() == QDialog::Accepted && !document.reconfigure())
                       QMessageBox::information(
                           &window, dialog.windowTitle(),
                           QCoreApplication::translate("nesyplan-operator",
                                                       "The settings are saved; they apply when the running stage is "
                                                       "done and the session is opened again, or at the next start."));
                   });
  if (!options.scenePath.isEmpty()) {
    nesy::world::SceneLoad load = nesy::world::load_scene(options.scenePath.toStdString());
    if (!load.ok()) {
      std::fprintf(stderr, "nesyplan-operator: %s\n", load.error.c_str());
      return 1;
    }
    if (!document.start(*load.scene)) return 1;
  } else if (!options.sessionPath.isEmpty()) {
    if (!options.screenshotPath.isEmpty()) {
      // Headless: a damaged file is said on stderr, not in a dialog nobody can close.
      const nesy::session::SessionLoad load = nesy::session::load_session(options.sessionPath.toStdString());
      if (!load.ok()) {
        std::fprintf(stderr, "nesyplan-operator: %s\n", load.error.c_str());
        return 1;
      }
    }
    if (!document.open(options.sessionPath, false)) return 1;
    waitUntilIdle(document);
  }

  if (!options.screenshotPath.isEmpty()) {
    // The default layout, not the user's remembered one: screenshots are reproducible. The
    // arrangement the window takes at that size (compact below 1440x880).
    window.arrangeFor(options.screenshotSize);
    // The problem's live check runs after a debounce: the picture shows what it found, not
    // "Checking…".
    nesy::widgets::PddlLiveChecker* live = window.problemPddlDock()->liveChecker();
    live->checkNow();
    QElapsedTimer checking;
    checking.start();
    while (live->isPending() && checking.elapsed() < 10000)
      QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 20);
    const QString error = nesy::app::saveScreenshot(window, options.screenshotSize, options.screenshotPath);
    if (!error.isEmpty()) {
      std::fprintf(stderr, "nesyplan-operator: %s\n", error.toLocal8Bit().constData());
      return 1;
    }
    return 0;
  }

  const bool restored = window.restoreLayout(settings);
  // The live feed's remembered real camera (not for screenshots, above: they show the scene).
  window.cameraDock()->restoreLiveSource(settings);
  QObject::connect(&app, &QCoreApplication::aboutToQuit, &window,
                   [&window, &settings] { window.saveLayout(settings); });
  if (restored) {
    window.show();
  } else {
    showAtFirstStart(window);
  }
  if (const QString recovery = document.pendingRecovery(); !recovery.isEmpty()) {
    const auto answer = QMessageBox::question(
        &window, QCoreApplication::translate("nesyplan-operator", "Recover Session"),
        QCoreApplication::translate("nesyplan-operator",
                                    "NeSyPlan did not close cleanly last time. Recover the session it autosaved "
                                    "(%1)?")
            .arg(QFileInfo(recovery).lastModified().toString(Qt::ISODate)),
        QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
    if (answer == QMessageBox::Yes) {
      document.recover();
    } else {
      document.discardRecovery();
    }
  }
  return QApplication::exec();
}
