#pragma once

#include <QDockWidget>
#include <QList>
#include <QString>

#include "widgets/views/code_editor.h"

class QLabel;
class QTreeWidget;

namespace nesy::widgets {

class ProgramHighlighter;

// The robot program (the Python subset of core/script) that Translate wrote, highlighted,
// with the static check's findings underlined and listed below it (click one to jump to it),
// the effect check's outcome, the failing line of a dry run and the running line.
class ProgramDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit ProgramDock(QWidget* parent = nullptr);

  // A QPlainTextEdit like the other docks' editors (callers iterate over them together).
  [[nodiscard]] QPlainTextEdit* editor() const { return editor_; }
  [[nodiscard]] CodeEditor* codeEditor() const { return editor_; }
  [[nodiscard]] ProgramHighlighter* highlighter() const { return highlighter_; }

  // The static check's findings: underlined in the editor and listed. Empty: "no findings".
  void setStaticCheck(QList<CodeEditor::Mark> findings);
  // The effect check (does the program do what the plan says): one line, green or red.
  void setEffectCheck(bool ok, const QString& text);
  // Where a dry run stopped (0 clears), and the line that is running (0 clears).
  void setFailingLine(int line) { editor_->setFailingLine(line); }
  void setRunningLine(int line) { editor_->setCurrentLine(line); }
  // Back to "not checked yet": no findings, no effect outcome, no failing line.
  void clearResults();

  [[nodiscard]] QTreeWidget* staticCheckList() const { return findings_; }
  [[nodiscard]] QLabel* staticCheckLabel() const { return staticLabel_; }
  [[nodiscard]] QLabel* effectCheckLabel() const { return effectLabel_; }

 private:
  CodeEditor* editor_ = nullptr;
  ProgramHighlighter* highlighter_ = nullptr;
  QLabel* staticLabel_ = nullptr;
  QTreeWidget* findings_ = nullptr;
  QLabel* effectLabel_ = nullptr;
};

}  // namespace nesy::widgets
