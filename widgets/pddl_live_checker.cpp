#include "widgets/pddl_live_checker.h"

#include <QFutureWatcher>
#include <QPlainTextEdit>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include "pddl/analysis.h"
#include "pipeline/problem_check.h"

namespace nesy::widgets {

PddlLiveChecker::PddlLiveChecker(QPlainTextEdit* editor, QObject* parent) : QObject(parent), editor_(editor) {
  debounce_ = new QTimer(this);
  debounce_->setSingleShot(true);
  debounce_->setInterval(400);
  connect(debounce_, &QTimer::timeout, this, &PddlLiveChecker::checkNow);
  if (editor_) connect(editor_, &QPlainTextEdit::textChanged, this, &PddlLiveChecker::textEdited);
}

PddlLiveChecker::~PddlLiveChecker() = default;

void PddlLiveChecker::setDomainText(const QString& text, const QString& fileName) {
  domain_ = text.toStdString();
  domainFile_ = fileName.toStdString();
  textEdited();  // the same problem may read differently against another domain
}

void PddlLiveChecker::setDebounceInterval(int milliseconds) {
  debounce_->setInterval(std::max(0, milliseconds));
}

int PddlLiveChecker::debounceInterval() const {
  return debounce_->interval();
}

bool PddlLiveChecker::isPending() const {
  return running_ > 0 || debounce_->isActive();
}

void PddlLiveChecker::setEnabled(bool enabled) {
  enabled_ = enabled;
  if (!enabled_) debounce_->stop();
}

void PddlLiveChecker::textEdited() {
  ++generation_;
  if (enabled_) debounce_->start();
}

PddlLiveChecker::Result PddlLiveChecker::check(const std::string& domain, const std::string& domainFile,
                                               const std::string& problem) {
  Result result;
  if (QString::fromStdString(problem).trimmed().isEmpty()) return result;
  const pddl::SourceText domainSource{domainFile, domain};
  const pddl::SourceText problemSource{pipeline::kProblemFile, problem};
  const pddl::Analysis analysis = pddl::analyze(domainSource, &problemSource);
  const QString text = QString::fromStdString(problem);
  for (const pddl::Diagnostic& d : analysis.diagnostics.items()) {
    // The domain's own findings belong to the domain view; their lines are not this text's.
    if (d.file != pipeline::kProblemFile) continue;
    session::Diagnostic s = pipeline::to_session(d);
    result.marks.append(CodeEditor::markFromDiagnostic(s, text));
    if (d.severity == pddl::Severity::Error) ++result.errors;
    if (d.severity == pddl::Severity::Warning) ++result.warnings;
    result.diagnostics.push_back(std::move(s));
  }
  return result;
}

void PddlLiveChecker::checkNow() {
  debounce_->stop();
  if (!editor_) return;
  const quint64 generation = generation_;
  auto* watcher = new QFutureWatcher<Result>(this);
  connect(watcher, &QFutureWatcher<Result>::finished, this, [this, watcher, generation] {
    watcher->deleteLater();
    --running_;
    if (generation != generation_) {
      ++dropped_;  // the text moved on while this ran
      return;
    }
    last_ = watcher->result();
    emit checked(last_.marks, last_.errors, last_.warnings);
  });
  ++running_;
  emit checkStarted();
  watcher->setFuture(
      QtConcurrent::run(&PddlLiveChecker::check, domain_, domainFile_, editor_->toPlainText().toStdString()));
}

}  // namespace nesy::widgets
