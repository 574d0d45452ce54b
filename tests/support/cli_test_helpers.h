#pragma once

// For suites that drive the `nesyplan` binary: files written into a per-suite temporary
// folder, the JSON the CLI prints, and the stage names in it.

#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <fstream>
#include <optional>
#include <string>

#include "session/stage.h"

namespace nesy::test {

class TempFiles {
 public:
  // Writes `content` to `name` in the folder and returns the file's path.
  std::string write(const char* name, const std::string& content) {
    const std::string p = path(name);
    std::ofstream(p) << content;
    return p;
  }
  [[nodiscard]] std::string path(const char* name) const { return dir_.filePath(name).toStdString(); }

 private:
  QTemporaryDir dir_;
};

inline QJsonObject json_object(const std::string& text) {
  QJsonParseError error{};
  const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(text), &error);
  if (error.error != QJsonParseError::NoError) qWarning("not JSON: %s", text.c_str());
  return doc.object();
}

// Whether a stage's name, as `nesyplan run --json` and a session file write it, is of a stage
// that asks the LLM (an unknown name is not).
inline bool names_llm_stage(const std::string& name) {
  const std::optional<session::Stage> stage = session::parse_stage(name);
  return stage && session::asks_llm(*stage);
}

}  // namespace nesy::test
