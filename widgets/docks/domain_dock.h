#pragma once

#include <QDockWidget>
#include <QString>

#include "widgets/views/code_editor.h"

class QLabel;

namespace nesy::widgets {

// The planning domain, read-only: resources/domains/blocksworld.pddl found through core's
// nesy::about::resource_path, with a one-line summary parsed by core (name, actions,
// predicates) above the text, highlighted like the problem.
class DomainDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit DomainDock(QWidget* parent = nullptr);

  // The default domain's path, as core resolves it.
  [[nodiscard]] static QString defaultDomainPath();

  // Shows the domain file at `path`; false (and a message in the editor) if it cannot be read.
  bool loadDomain(const QString& path);

  [[nodiscard]] QString domainPath() const { return path_; }
  [[nodiscard]] bool isLoaded() const { return loaded_; }
  // A QPlainTextEdit like the other docks' editors (callers iterate over them together).
  [[nodiscard]] QPlainTextEdit* editor() const { return editor_; }
  [[nodiscard]] CodeEditor* codeEditor() const { return editor_; }
  [[nodiscard]] QLabel* summaryLabel() const { return summary_; }

 private:
  QLabel* summary_ = nullptr;
  CodeEditor* editor_ = nullptr;
  QString path_;
  bool loaded_ = false;
};

}  // namespace nesy::widgets
