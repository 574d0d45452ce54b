#pragma once

#include <QList>
#include <QObject>
#include <QPointer>
#include <QString>
#include <string>
#include <vector>

#include "session/session.h"
#include "widgets/views/code_editor.h"

class QPlainTextEdit;
class QTimer;

namespace nesy::widgets {

// Re-checks a problem PDDL editor while the operator types (docs/operator-window.md): each edit
// restarts a debounce timer; when it fires, core's check (pddl::analyze: syntax, names,
// arities, types, the domain's invariants) runs on the thread pool against the domain text,
// and the findings come back as editor marks. A result for text that has changed since the
// check started is dropped; the next check is already on its way.
class PddlLiveChecker : public QObject {
  Q_OBJECT

 public:
  struct Result {
    std::vector<session::Diagnostic> diagnostics;  // the problem's own findings
    QList<CodeEditor::Mark> marks;                 // the same, in QString columns
    int errors = 0;
    int warnings = 0;
  };

  explicit PddlLiveChecker(QPlainTextEdit* editor, QObject* parent = nullptr);
  ~PddlLiveChecker() override;

  // The domain the problem is checked against (its text, and the name used in messages).
  void setDomainText(const QString& text, const QString& fileName = QStringLiteral("domain.pddl"));
  [[nodiscard]] QString domainText() const { return QString::fromStdString(domain_); }

  void setDebounceInterval(int milliseconds);
  [[nodiscard]] int debounceInterval() const;

  // Off: edits no longer start checks (the pipeline is writing the text, say).
  void setEnabled(bool enabled);
  [[nodiscard]] bool isEnabled() const { return enabled_; }

  // Checks the current text now, skipping the debounce.
  void checkNow();

  [[nodiscard]] bool isChecking() const { return running_ > 0; }
  // A check is due or running for the current text (its findings may still change).
  [[nodiscard]] bool isPending() const;
  [[nodiscard]] const Result& lastResult() const { return last_; }
  // Results that arrived after the text had changed again, and were dropped.
  [[nodiscard]] int staleResultsDropped() const { return dropped_; }

  // The check itself, thread-safe: core's analysis of `problem` against `domain`, keeping
  // the problem file's diagnostics. An empty problem is no finding (nothing written yet).
  [[nodiscard]] static Result check(const std::string& domain, const std::string& domainFile,
                                    const std::string& problem);

 signals:
  void checkStarted();
  void checked(const QList<nesy::widgets::CodeEditor::Mark>& marks, int errors, int warnings);

 private:
  void textEdited();

  QPointer<QPlainTextEdit> editor_;
  QTimer* debounce_ = nullptr;
  std::string domain_;
  std::string domainFile_ = "domain.pddl";
  bool enabled_ = true;
  quint64 generation_ = 0;  // bumped by every change of the text or the domain
  int running_ = 0;
  int dropped_ = 0;
  Result last_;
};

}  // namespace nesy::widgets
