#pragma once

#include <QDockWidget>
#include <QString>

#include "widgets/views/code_editor.h"

class QLabel;
class QTabWidget;

namespace nesy::widgets {

class PddlHighlighter;
class PddlLiveChecker;
class TextDiffView;

// The problem PDDL editor: what Formulate wrote, editable by the operator, highlighted, with
// the live check's findings underlined (hover for the message and hint) and counted below;
// a "Diff" tab shows the changes from the previous version (the last attempt's problem).
class ProblemPddlDock : public QDockWidget {
  Q_OBJECT

 public:
  enum Tab { ProblemTab, DiffTab };

  explicit ProblemPddlDock(QWidget* parent = nullptr);

  // A QPlainTextEdit like the other docks' editors (callers iterate over them together).
  [[nodiscard]] QPlainTextEdit* editor() const { return editor_; }
  [[nodiscard]] CodeEditor* codeEditor() const { return editor_; }
  [[nodiscard]] TextDiffView* diffView() const { return diff_; }
  [[nodiscard]] QTabWidget* tabs() const { return tabs_; }
  [[nodiscard]] PddlLiveChecker* liveChecker() const { return checker_; }
  [[nodiscard]] PddlHighlighter* highlighter() const { return highlighter_; }
  [[nodiscard]] QLabel* checkStatusLabel() const { return status_; }

  // The domain the live check reads the problem against (the default domain at start).
  void setDomainText(const QString& text);
  // The diff shows `text` → the editor's text, refreshed on every edit.
  void setPreviousVersion(const QString& text);
  [[nodiscard]] QString previousVersion() const { return previous_; }
  // The pipeline check's findings for the text shown now: underlined along with the live
  // check's until the text changes.
  void setCheckMarks(const QList<CodeEditor::Mark>& marks);

 signals:
  // The live check's outcome for the editor's current text.
  void liveChecked(int errors, int warnings);

 private:
  void refreshDiff();
  void showCheckResult(const QList<CodeEditor::Mark>& marks, int errors, int warnings);

  QTabWidget* tabs_ = nullptr;
  CodeEditor* editor_ = nullptr;
  PddlHighlighter* highlighter_ = nullptr;
  PddlLiveChecker* checker_ = nullptr;
  TextDiffView* diff_ = nullptr;
  QLabel* status_ = nullptr;
  QString previous_;
  QString checkedText_;  // what setCheckMarks' marks were found in
  QList<CodeEditor::Mark> checkMarks_;
};

}  // namespace nesy::widgets
