#pragma once

#include <QLocale>
#include <QSize>
#include <QString>
#include <QStringList>
#include <optional>
#include <string>
#include <vector>

namespace nesy::app {

// What `nesyplan-operator [--scene F | --session F] [--screenshot OUT.png [--screenshot-size WxH]]
// [--lang ko|en] [--sim-stream-interval SECONDS]` asked for (README, "Command line").
struct OperatorOptions {
  QString scenePath;
  QString sessionPath;
  QString screenshotPath;
  QSize screenshotSize{1600, 1000};  // the window's size for --screenshot
  QLocale locale;                    // the system locale unless --lang forced one
  bool localeForced = false;         // --lang given: it wins over the Settings dialog's language
  // The simulated LLM streams its replies in pieces this far apart (docs/operator-window.md
  // "Streaming replies"), to watch the streaming view and STOP a stream; < 0: not given (the
  // simulator streams without a pause, as fast as it answers).
  double simStreamInterval = -1;
};

// Either options to run with, or text to print and an exit code: 0 for --help/--version
// (text on stdout), 2 for a usage error (text on stderr).
struct ParsedOptions {
  std::optional<OperatorOptions> options;
  int exitCode = 0;
  QString output;
  QString error;
};

[[nodiscard]] ParsedOptions parseOperatorOptions(const QStringList& arguments);

// QGuiApplication takes "-session ID" / "--session ID" for X11 session management and removes
// it from the arguments before the app sees them, so our --session would vanish. This returns
// argv with our --session renamed to a spelling Qt leaves alone (parseOperatorOptions accepts
// both). Build QApplication from it.
[[nodiscard]] std::vector<std::string> shieldOwnArguments(int argc, const char* const* argv);

}  // namespace nesy::app
