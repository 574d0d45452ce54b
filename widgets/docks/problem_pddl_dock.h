#pragma once

#include <QDockWidget>
#include <QString>
#include <vector>

#include "session/session.h"

#include "widgets/views/code_editor.h"

class QLabel;
class QTabWidget;

namespace nesy::widgets {

class PddlHighlighter;
class PddlLiveChecker;
class TextDiffView;

// The problem PDDL editor: what Formulate wrote, editable by the operator, highlighted, with
// its findings underlined (hover for the message and hint) and counted below; a "Diff" tab
// shows the changes from the previous version (the last attempt's problem).
//
// One list of findings for the text in the editor: the live check's (syntax, names, types,
// invariants, re-run after every edit) and, while the text is the one the pipeline checked,
// that check's too (perception and goal cross-checks the live check cannot make). The footer
// counts exactly these, each is underlined (one without a place on line 1), and the
// Diagnostics dock lists them (findingsChanged).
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
  // The pipeline check's findings for the text shown now: part of findings() until the text
  // changes.
  void setCheckDiagnostics(const std::vector<session::Diagnostic>& diagnostics);
  // What the editor's text is known to have, in order: the pipeline check's, then the live
  // check's that it did not already report.
  [[nodiscard]] const std::vector<session::Diagnostic>& findings() const { return findings_; }

 signals:
  // The live check's outcome for the editor's current text.
  void liveChecked(int errors, int warnings);
  // findings() changed (a live check came back, the pipeline's check arrived, an edit
  // dropped it).
  void findingsChanged();

 private:
  void refreshDiff();
  void onLiveChecked();
  void showFindings();

  QTabWidget* tabs_ = nullptr;
  CodeEditor* editor_ = nullptr;
  PddlHighlighter* highlighter_ = nullptr;
  PddlLiveChecker* checker_ = nullptr;
  TextDiffView* diff_ = nullptr;
  QLabel* status_ = nullptr;
  QString previous_;
  QString checkedText_;  // what checkDiagnostics_ were found in
  std::vector<session::Diagnostic> checkDiagnostics_;
  std::vector<session::Diagnostic> liveDiagnostics_;  // the live check's, for liveText_
  QString liveText_;
  std::vector<session::Diagnostic> findings_;
};

}  // namespace nesy::widgets
