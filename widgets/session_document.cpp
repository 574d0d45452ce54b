#include "widgets/session_document.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <utility>

#include "session/session_file.h"
#include "widgets/action_registry.h"
#include "widgets/main_window.h"
#include "widgets/operator_controller.h"
#include "widgets/operator_status_bar.h"
#include "widgets/pipeline_controller.h"

namespace nesy::widgets {

namespace {

constexpr const char* kRecentKey = "sessions/recent";
constexpr const char* kRecoveredFromKey = "sessions/recoveredFrom";
const QString kSuffix = QStringLiteral("nesy");

}  // namespace

// The dialogs' texts stay SessionDocument's for the translation (its context in the .ts).
DocumentPrompts::Unsaved DialogPrompts::askUnsaved(bool unappliedEdits) {
  QMessageBox box(QMessageBox::Question, SessionDocument::tr("Unsaved Session"),
                  unappliedEdits ? SessionDocument::tr(
                                       "Edits typed into the editors are not applied, and the session is not saved. "
                                       "Apply the edits and save the session first?")
                                 : SessionDocument::tr("The session has changes that are not saved. Save them first?"),
                  QMessageBox::NoButton, parent_);
  box.setObjectName(QStringLiteral("unsavedChangesBox"));
  box.setStandardButtons(QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save:
      return Unsaved::Save;
    case QMessageBox::Discard:
      return Unsaved::Discard;
    default:
      return Unsaved::Cancel;
  }
}

QString DialogPrompts::chooseOpenPath(const QString& folder) {
  QFileDialog dialog(parent_, SessionDocument::tr("Open Session"), folder,
                     SessionDocument::tr("NeSyPlan sessions (*.nesy);;All files (*)"));
  dialog.setObjectName(QStringLiteral("openSessionDialog"));
  dialog.setOption(QFileDialog::DontUseNativeDialog);  // the same dialog everywhere
  dialog.setFileMode(QFileDialog::ExistingFile);
  if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return {};
  return dialog.selectedFiles().constFirst();
}

QString DialogPrompts::chooseSavePath(const QString& suggested) {
  QFileDialog dialog(parent_, SessionDocument::tr("Save Session As"), suggested,
                     SessionDocument::tr("NeSyPlan sessions (*.nesy)"));
  dialog.setObjectName(QStringLiteral("saveSessionDialog"));
  dialog.setOption(QFileDialog::DontUseNativeDialog);
  dialog.setAcceptMode(QFileDialog::AcceptSave);
  dialog.setDefaultSuffix(kSuffix);
  if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return {};
  return dialog.selectedFiles().constFirst();
}

// Titled and named by the step that failed: a test finds the box by its name.
void DialogPrompts::showFailure(Failure failure, const QString& message) {
  const auto [title, name] = [failure]() -> std::pair<QString, QString> {
    switch (failure) {
      case Failure::Start:
        return {SessionDocument::tr("New Session"), QStringLiteral("startFailedBox")};
      case Failure::Open:
        return {SessionDocument::tr("Open Session"), QStringLiteral("openFailedBox")};
      case Failure::Resume:
        return {SessionDocument::tr("Open Session"), QStringLiteral("resumeFailedBox")};
      case Failure::Reconfigure:
        return {SessionDocument::tr("Settings"), QStringLiteral("settingsFailedBox")};
      case Failure::Save:
        return {SessionDocument::tr("Save Session"), QStringLiteral("saveFailedBox")};
    }
    return {};
  }();
  QMessageBox box(QMessageBox::Warning, title, message, QMessageBox::Ok, parent_);
  box.setObjectName(name);
  box.exec();
}

SessionDocument::SessionDocument(MainWindow& window, ControllerFactory factory, QSettings& settings,
                                 QString recoveryDir, QObject* parent)
    : QObject(parent),
      window_(window),
      factory_(std::move(factory)),
      settings_(settings),
      recoveryDir_(std::move(recoveryDir)),
      prompts_(std::make_unique<DialogPrompts>(&window_)) {
  ActionRegistry& registry = window_.actionRegistry();
  connect(registry.action(ActionId::New), &QAction::triggered, this, [this] {
    if (startScene_ && maybeSave()) start(*startScene_);
  });
  connect(registry.action(ActionId::Open), &QAction::triggered, this, [this] {
    if (!maybeSave()) return;
    if (const QString path = prompts_->chooseOpenPath(QFileInfo(path_).absolutePath()); !path.isEmpty())
      open(path, false);
  });
  connect(registry.action(ActionId::Save), &QAction::triggered, this, &SessionDocument::save);
  connect(registry.action(ActionId::SaveAs), &QAction::triggered, this, [this] {
    const QString target = askSavePath();
    if (!target.isEmpty()) saveAs(target);
  });
  window_.setCloseGuard([this] {
    if (!maybeSave()) return false;
    discardRecovery();
    return true;
  });
  autosaveTimer_.setInterval(kAutosaveMs);
  connect(&autosaveTimer_, &QTimer::timeout, this, &SessionDocument::autosave);
  autosaveTimer_.start();
  fillRecentMenu();
  updateActions();
}

SessionDocument::~SessionDocument() = default;

void SessionDocument::setPrompts(std::unique_ptr<DocumentPrompts> prompts) {
  prompts_ = prompts ? std::move(prompts) : std::make_unique<DialogPrompts>(&window_);
}

bool SessionDocument::install(std::unique_ptr<PipelineController> controller) {
  if (!controller) return false;
  wiring_.reset();
  // Its commands hold the controller they were made on, which goes now.
  undoStack_.clear();
  controller_ = std::move(controller);
  wiring_ = std::make_unique<OperatorController>(window_, *controller_, undoStack_);
  // Anything the pipeline records is new work; the operator's typing becomes work when applied.
  connect(controller_.get(), &PipelineController::attemptRecorded, this, [this] { setModified(true); });
  connect(controller_.get(), &PipelineController::logEntry, this, [this] { setModified(true); });
  connect(controller_.get(), &PipelineController::busyChanged, this, &SessionDocument::updateActions);
  connect(controller_.get(), &PipelineController::stageDone, this, [this] {
    if (modified_) autosave();
  });
  emit controllerChanged();
  updateActions();
  return true;
}

bool SessionDocument::start(const world::Scene& scene, const QString& goal) {
  startScene_ = scene;
  QString error;
  std::unique_ptr<PipelineController> controller = factory_(scene, error);
  if (!controller) {
    prompts_->showFailure(DocumentPrompts::Failure::Start, tr("Cannot start a session: %1").arg(error));
    return false;
  }
  if (!goal.isEmpty()) controller->setGoal(goal);
  install(std::move(controller));
  setPath({});
  setModified(false);
  window_.operatorStatusBar()->showReady();
  return true;
}

bool SessionDocument::open(const QString& path, bool askFirst) {
  if (askFirst && !maybeSave()) return false;
  session::SessionLoad load = session::load_session(path.toStdString());
  if (!load.ok()) {
    prompts_->showFailure(DocumentPrompts::Failure::Open,
                          tr("The session could not be opened:\n%1").arg(QString::fromStdString(load.error)));
    return false;
  }
  QString error;
  std::unique_ptr<PipelineController> controller = factory_(load.session->scene, error);
  if (!controller) {
    prompts_->showFailure(DocumentPrompts::Failure::Resume, tr("Cannot resume %1: %2").arg(path, error));
    return false;
  }
  if (!startScene_) startScene_ = load.session->scene;
  controller->resume(std::move(*load.session));
  install(std::move(controller));
  // Said once the resume is done (after the wiring's own "done" message).
  connect(
      controller_.get(), &PipelineController::stageDone, this,
      [this, path] { window_.operatorStatusBar()->showMessage(tr("Opened %1").arg(QFileInfo(path).fileName())); },
      Qt::SingleShotConnection);
  setPath(path);
  // A file of an older version is saved in the new one only when the operator saves.
  setModified(load.migrated);
  if (QFileInfo(path) != QFileInfo(recoveryPath())) addRecent(path);
  emit opened(path);
  return true;
}

bool SessionDocument::reconfigure() {
  if (!controller_ || controller_->isBusy()) return false;
  session::Session current = controller_->pipeline().session();
  QString error;
  std::unique_ptr<PipelineController> controller = factory_(current.scene, error);
  if (!controller) {
    prompts_->showFailure(DocumentPrompts::Failure::Reconfigure, tr("The new settings cannot be used: %1").arg(error));
    return false;
  }
  controller->resume(std::move(current));
  const bool modified = modified_;
  install(std::move(controller));
  setModified(modified);
  return true;
}

bool SessionDocument::save() {
  if (path_.isEmpty()) {
    const QString target = askSavePath();
    return !target.isEmpty() && saveAs(target);
  }
  return saveAs(path_);
}

bool SessionDocument::saveAs(const QString& target) {
  QString path = target;
  if (QFileInfo(path).suffix().isEmpty()) path += QLatin1Char('.') + kSuffix;
  QString error;
  if (!write(path, error)) {
    prompts_->showFailure(DocumentPrompts::Failure::Save, error);
    return false;
  }
  setPath(path);
  setModified(false);
  discardRecovery();
  addRecent(path);
  window_.operatorStatusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()));
  return true;
}

bool SessionDocument::write(const QString& path, QString& error) {
  if (!controller_) {
    error = tr("There is no session to save.");
    return false;
  }
  if (controller_->isBusy()) {
    error = tr("A stage is running: save when it is done, or press STOP first.");
    return false;
  }
  const std::string failure = session::save_session(controller_->pipeline().session(), path.toStdString());
  error = QString::fromStdString(failure);
  return failure.empty();
}

bool SessionDocument::maybeSave() {
  // Text typed into an editor and not applied is work too: it would go with the window.
  const bool unapplied = wiring_ && wiring_->hasUnappliedEdits();
  if (!modified_ && !unapplied) return true;
  switch (prompts_->askUnsaved(unapplied)) {
    case DocumentPrompts::Unsaved::Save:
      if (unapplied) wiring_->applyEdits();
      return save();
    case DocumentPrompts::Unsaved::Discard:
      discardRecovery();
      return true;
    case DocumentPrompts::Unsaved::Cancel:
      return false;
  }
  return false;
}

QString SessionDocument::askSavePath() {
  return prompts_->chooseSavePath(path_.isEmpty() ? QDir::homePath() : path_);
}

void SessionDocument::setModified(bool modified) {
  modified_ = modified;
  // One way only: an undo appends to the session's history, so the stack back at its clean
  // index is not the session that was saved.
  if (!modified) undoStack_.setClean();
  window_.setWindowModified(modified);
}

void SessionDocument::setPath(const QString& path) {
  path_ = path;
  window_.setSessionPath(path);
}

QStringList SessionDocument::recentFiles() const {
  return settings_.value(QLatin1String(kRecentKey)).toStringList();
}

void SessionDocument::addRecent(const QString& path) {
  QStringList recent = recentFiles();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > kRecentLimit) recent.removeLast();
  settings_.setValue(QLatin1String(kRecentKey), recent);
  fillRecentMenu();
}

void SessionDocument::fillRecentMenu() {
  QMenu* menu = window_.recentMenu();
  if (menu == nullptr) return;
  menu->clear();
  const QStringList recent = recentFiles();
  for (int i = 0; i < recent.size(); ++i) {
    const QString path = recent.at(i);
    // &1 … &8: each entry has its own key.
    QAction* action = menu->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName()));
    action->setToolTip(path);
    action->setData(path);
    connect(action, &QAction::triggered, this, [this, path] { open(path); });
  }
  updateActions();
}

void SessionDocument::updateActions() {
  ActionRegistry& registry = window_.actionRegistry();
  const bool idle = controller_ && !controller_->isBusy();
  registry.action(ActionId::New)->setEnabled(idle && startScene_.has_value());
  registry.action(ActionId::Open)->setEnabled(!controller_ || idle);
  registry.action(ActionId::Save)->setEnabled(idle);
  registry.action(ActionId::SaveAs)->setEnabled(idle);
  // Opening replaces the controller: never while a stage runs on it.
  if (QMenu* recent = window_.recentMenu()) recent->setEnabled((!controller_ || idle) && !recentFiles().isEmpty());
}

QString SessionDocument::recoveryPath() const {
  return QDir(recoveryDir_).filePath(QStringLiteral("autosave.nesy"));
}

QString SessionDocument::pendingRecovery() const {
  return QFileInfo::exists(recoveryPath()) ? recoveryPath() : QString();
}

void SessionDocument::autosave() {
  if (!modified_ || !controller_ || controller_->isBusy()) return;
  QDir().mkpath(recoveryDir_);
  QString error;
  if (write(recoveryPath(), error)) {
    settings_.setValue(QLatin1String(kRecoveredFromKey), path_);
  } else {
    window_.operatorStatusBar()->showMessage(tr("Autosave failed: %1").arg(error));
  }
}

void SessionDocument::discardRecovery() {
  QFile::remove(recoveryPath());
  settings_.remove(QLatin1String(kRecoveredFromKey));
}

bool SessionDocument::recover() {
  const QString file = pendingRecovery();
  if (file.isEmpty()) return false;
  const QString original = settings_.value(QLatin1String(kRecoveredFromKey)).toString();
  if (!open(file, false)) return false;
  // Unsaved again: the operator decides where it goes (its own file, if it had one).
  setPath(original);
  setModified(true);
  return true;
}

}  // namespace nesy::widgets
