#include "app/operator/operator_options.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFileInfo>

namespace nesy::app {

namespace {

constexpr int kUsageError = 2;
const QString kShieldedSession = QStringLiteral("nesy-session");

ParsedOptions usageError(const QString& message) {
  ParsedOptions result;
  result.exitCode = kUsageError;
  result.error = QStringLiteral("nesyplan-operator: %1\n").arg(message);
  return result;
}

// An input file named on the command line must exist and be a file.
QString checkInputFile(const QString& kind, const QString& path) {
  const QFileInfo info(path);
  if (!info.exists()) return QStringLiteral("%1 file not found: %2").arg(kind, path);
  if (!info.isFile()) return QStringLiteral("%1 path is not a file: %2").arg(kind, path);
  return {};
}

}  // namespace

ParsedOptions parseOperatorOptions(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("NeSyPlan operator window: LLM-assisted robot task planning."));
  const QCommandLineOption help = parser.addHelpOption();
  const QCommandLineOption version = parser.addVersionOption();
  const QCommandLineOption scene(QStringLiteral("scene"), QStringLiteral("Start with the scene file <file>."),
                                 QStringLiteral("file"));
  const QCommandLineOption session(QStringLiteral("session"), QStringLiteral("Open the session file <file>."),
                                   QStringLiteral("file"));
  const QCommandLineOption screenshot(
      QStringLiteral("screenshot"),
      QStringLiteral("Render the window (at 1600x1000, or --screenshot-size) into the PNG <file> and exit."),
      QStringLiteral("file"));
  const QCommandLineOption screenshotSize(
      QStringLiteral("screenshot-size"),
      QStringLiteral("The window's size for --screenshot, e.g. 1280x720 (the arrangement for that size; it fails "
                     "when the window cannot be made that small)."),
      QStringLiteral("WxH"));
  const QCommandLineOption lang(QStringLiteral("lang"),
                                QStringLiteral("User interface language: ko or en (default: the system's)."),
                                QStringLiteral("language"));
  const QCommandLineOption simStreamInterval(
      QStringLiteral("sim-stream-interval"),
      QStringLiteral("The simulated LLM streams each reply in pieces <seconds> apart (0 to 5, e.g. 0.05), so the "
                     "reply can be watched arriving in the Attempts dock (Settings: Stream on)."),
      QStringLiteral("seconds"));
  QCommandLineOption shieldedSession(kShieldedSession, QString(), QStringLiteral("file"));
  shieldedSession.setFlags(QCommandLineOption::HiddenFromHelp);
  parser.addOptions({scene, session, screenshot, screenshotSize, lang, simStreamInterval, shieldedSession});
  parser.addPositionalArgument(QStringLiteral("file"),
                               QStringLiteral("A session (*.nesy) or a scene (*.scene.json) to open."),
                               QStringLiteral("[file]"));

  if (!parser.parse(arguments)) {
    return usageError(parser.errorText().replace(QLatin1String("--") + kShieldedSession, QLatin1String("--session")));
  }
  if (parser.isSet(help)) {
    ParsedOptions result;
    result.output = parser.helpText();
    return result;
  }
  if (parser.isSet(version)) {
    ParsedOptions result;
    result.output = QStringLiteral("nesyplan-operator %1\n").arg(QCoreApplication::applicationVersion());
    return result;
  }
  // One file without an option (the desktop entry's %f, a file manager's "open with"): a
  // session (*.nesy) or a scene (*.scene.json), told by its name.
  const QStringList positional = parser.positionalArguments();
  if (positional.size() > 1) {
    return usageError(QStringLiteral("unexpected argument: %1").arg(positional.at(1)));
  }
  QString positionalSession, positionalScene;
  if (!positional.isEmpty()) {
    const QString& file = positional.constFirst();
    if (file.endsWith(QLatin1String(".nesy"), Qt::CaseInsensitive)) {
      positionalSession = file;
    } else if (file.endsWith(QLatin1String(".scene.json"), Qt::CaseInsensitive)) {
      positionalScene = file;
    } else {
      return usageError(
          QStringLiteral("cannot tell what %1 is: name a session (*.nesy) or a scene (*.scene.json)").arg(file));
    }
  }
  const bool sessionSet = parser.isSet(session) || parser.isSet(shieldedSession) || !positionalSession.isEmpty();
  const bool sceneSet = parser.isSet(scene) || !positionalScene.isEmpty();
  if ((parser.isSet(session) || parser.isSet(shieldedSession)) && !positionalSession.isEmpty()) {
    return usageError(QStringLiteral("two sessions given: %1 and --session").arg(positionalSession));
  }
  if (parser.isSet(scene) && !positionalScene.isEmpty()) {
    return usageError(QStringLiteral("two scenes given: %1 and --scene").arg(positionalScene));
  }
  if (sceneSet && sessionSet) {
    return usageError(QStringLiteral("use either --scene or --session, not both"));
  }

  OperatorOptions options;
  options.locale = QLocale::system();
  options.localeForced = parser.isSet(lang);
  if (parser.isSet(lang)) {
    const QString value = parser.value(lang).toLower();
    if (value == QLatin1String("ko")) {
      options.locale = QLocale(QLocale::Korean, QLocale::SouthKorea);
    } else if (value == QLatin1String("en")) {
      options.locale = QLocale(QLocale::English, QLocale::UnitedStates);
    } else {
      return usageError(QStringLiteral("unknown language '%1' for --lang (use ko or en)").arg(parser.value(lang)));
    }
  }
  if (sceneSet) {
    options.scenePath = parser.isSet(scene) ? parser.value(scene) : positionalScene;
    if (const QString problem = checkInputFile(QStringLiteral("scene"), options.scenePath); !problem.isEmpty()) {
      return usageError(problem);
    }
  }
  if (sessionSet) {
    options.sessionPath = !positionalSession.isEmpty()    ? positionalSession
                          : parser.isSet(shieldedSession) ? parser.value(shieldedSession)
                                                          : parser.value(session);
    if (const QString problem = checkInputFile(QStringLiteral("session"), options.sessionPath); !problem.isEmpty()) {
      return usageError(problem);
    }
  }
  options.screenshotPath = parser.value(screenshot);
  if (parser.isSet(screenshotSize)) {
    if (!parser.isSet(screenshot)) return usageError(QStringLiteral("--screenshot-size needs --screenshot"));
    const QStringList parts = parser.value(screenshotSize).toLower().split(QLatin1Char('x'));
    bool wide = false, high = false;
    const int w = parts.size() == 2 ? parts[0].toInt(&wide) : 0;
    const int h = parts.size() == 2 ? parts[1].toInt(&high) : 0;
    if (!wide || !high || w < 320 || h < 240 || w > 8192 || h > 8192) {
      return usageError(QStringLiteral("--screenshot-size wants WIDTHxHEIGHT between 320x240 and 8192x8192, not '%1'")
                            .arg(parser.value(screenshotSize)));
    }
    options.screenshotSize = QSize(w, h);
  }

  if (parser.isSet(simStreamInterval)) {
    bool ok = false;
    const double seconds = parser.value(simStreamInterval).toDouble(&ok);
    if (!ok || !(seconds >= 0 && seconds <= 5)) {
      return usageError(QStringLiteral("--sim-stream-interval wants seconds from 0 to 5, not '%1'")
                            .arg(parser.value(simStreamInterval)));
    }
    options.simStreamInterval = seconds;
  }

  ParsedOptions result;
  result.options = options;
  return result;
}

std::vector<std::string> shieldOwnArguments(int argc, const char* const* argv) {
  const std::string longName = "--session";
  const std::string shielded = "--" + kShieldedSession.toStdString();
  std::vector<std::string> result;
  result.reserve(static_cast<std::size_t>(argc));
  for (int i = 0; i < argc; ++i) {
    std::string argument = argv[i];
    if (i > 0 && (argument == longName || argument.rfind(longName + "=", 0) == 0)) {
      argument.replace(0, longName.size(), shielded);
    }
    result.push_back(std::move(argument));
  }
  return result;
}

}  // namespace nesy::app
