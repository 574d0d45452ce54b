#pragma once

#include <QLocale>
#include <QString>

#include "pipeline/pipeline_parts.h"

class QSettings;

namespace nesy::widgets {

// What the operator window remembers between runs (QSettings): the pipeline's parts as the
// settings dialog edits them, and interface preferences. Keys live in the groups llm/,
// pipeline/, planner/, perception/, execution/ and interface/, beside the window's own
// geometry/state. Never a key's value: the spec names the environment variable only.
struct OperatorSettings {
  pipeline::PartsSpec parts;
  QString language;  // "" the system's, or a language code: "en", "ko"

  // Reads what is saved; a missing key, a value of the wrong type or a name no registry
  // lists leaves the default, so the dialog never shows a choice it does not offer.
  void load(QSettings& settings);
  void save(QSettings& settings) const;

  // The locale the interface should use: `language`'s, or the system's.
  [[nodiscard]] QLocale locale() const;

  // The interface languages offered, in order: "" (the system's), "en", "ko".
  [[nodiscard]] static QStringList languageCodes();

  friend bool operator==(const OperatorSettings&, const OperatorSettings&) = default;
};

}  // namespace nesy::widgets
