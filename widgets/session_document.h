#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <QUndoStack>
#include <functional>
#include <memory>
#include <optional>

#include "session/session.h"
#include "world/scene_file.h"

class QSettings;
class QWidget;

namespace nesy::widgets {

class MainWindow;
class OperatorController;
class PipelineController;

// What SessionDocument asks the operator, and what it tells them when a step fails. The
// document raises no dialog itself: a test can answer a modal loop only by polling for it,
// and a kiosk setup with fixed paths wants none, so either installs prompts of its own.
class DocumentPrompts {
 public:
  enum class Unsaved { Save, Discard, Cancel };
  // Which step failed (a test tells them apart; the dialog's title and name follow from it).
  enum class Failure { Start, Open, Resume, Reconfigure, Save };

  DocumentPrompts() = default;
  virtual ~DocumentPrompts() = default;
  DocumentPrompts(const DocumentPrompts&) = delete;
  DocumentPrompts& operator=(const DocumentPrompts&) = delete;

  // Unsaved work would be lost: save it first, discard it, or stay. `unappliedEdits`: text
  // typed into an editor is not applied yet (Save applies it first).
  virtual Unsaved askUnsaved(bool unappliedEdits) = 0;
  // The session file to open, starting in `folder`; "" for cancel.
  virtual QString chooseOpenPath(const QString& folder) = 0;
  // Where to save, `suggested` first (the current file, else a folder); "" for cancel.
  virtual QString chooseSavePath(const QString& suggested) = 0;
  // `message` says what went wrong and why; nothing changed.
  virtual void showFailure(Failure failure, const QString& message) = 0;
};

// The prompts as the operator meets them: Qt's message boxes and its own (not the
// platform's) file dialogs, each named for tests that walk or click them.
class DialogPrompts : public DocumentPrompts {
 public:
  explicit DialogPrompts(QWidget* parent) : parent_(parent) {}
  Unsaved askUnsaved(bool unappliedEdits) override;
  QString chooseOpenPath(const QString& folder) override;
  QString chooseSavePath(const QString& suggested) override;
  void showFailure(Failure failure, const QString& message) override;

 private:
  QWidget* parent_;
};

// The operator window's session as a document (docs/operator-window.md "Sessions open and save"):
// New, Open, Save, Save As, Open Recent; the title shows the file and an unsaved mark;
// closing with unsaved work asks; the session is autosaved to a recovery file that the next
// start offers when the last one did not end cleanly.
//
// It owns the window's PipelineController and OperatorController and builds new ones, with
// `factory`, for New (the start scene) and Open (the file's scene, then Pipeline::resume).
// Files are written only while the pipeline is idle: the worker owns the session meanwhile.
// It owns the undo stack of the operator's edits too (Tiled's rule: the document, not a
// view or a controller, owns its history), and puts its questions through DocumentPrompts.
class SessionDocument : public QObject {
  Q_OBJECT

 public:
  // Builds a controller for a scene; null with `error` set when it cannot.
  using ControllerFactory = std::function<std::unique_ptr<PipelineController>(const world::Scene&, QString& error)>;

  // `settings` keeps the recent files; the recovery file lives in `recoveryDir`.
  SessionDocument(MainWindow& window, ControllerFactory factory, QSettings& settings, QString recoveryDir,
                  QObject* parent = nullptr);
  ~SessionDocument() override;

  // A fresh session on `scene` (the --scene file): what New starts again.
  bool start(const world::Scene& scene, const QString& goal = {});
  // Loads `path` and resumes it; a damaged file is reported (file:line:col) and nothing
  // changes. `asked`: whether unsaved work may be asked about first (false in tests that
  // open directly). Without `asked` unsaved work is discarded.
  bool open(const QString& path, bool askFirst = true);
  // Save to the current file (Save As when untitled); false when it could not be written
  // or the operator cancelled.
  bool save();
  bool saveAs(const QString& path);
  // The factory's configuration changed (the Settings dialog): the session goes on in a
  // controller built anew, resumed from what it has; the file and unsaved mark stay.
  bool reconfigure();
  // Unsaved work: asks Save / Discard / Cancel. True when the caller may go on.
  bool maybeSave();

  [[nodiscard]] QString path() const { return path_; }
  [[nodiscard]] bool isModified() const { return modified_; }
  [[nodiscard]] QStringList recentFiles() const;
  [[nodiscard]] QString recoveryPath() const;
  // A recovery file left by a run that did not end cleanly (empty when none).
  [[nodiscard]] QString pendingRecovery() const;
  // Opens the recovery file as an unsaved session; the file it belonged to, if any, is kept.
  bool recover();
  // Writes the recovery file now when there is unsaved work and the pipeline is idle.
  void autosave();
  // Removes the recovery file: the session ended cleanly (saved, discarded, or quit).
  void discardRecovery();

  [[nodiscard]] PipelineController* controller() const { return controller_.get(); }
  [[nodiscard]] OperatorController* wiring() const { return wiring_.get(); }
  // The operator's applied edits of this session (description, goal, problem, program,
  // detections, sections). A new controller empties it: its commands speak to the old one.
  // Clean where the session was last saved or opened.
  [[nodiscard]] QUndoStack& undoStack() { return undoStack_; }

  // Replaces the dialogs (null: the dialogs again).
  void setPrompts(std::unique_ptr<DocumentPrompts> prompts);
  [[nodiscard]] DocumentPrompts& prompts() const { return *prompts_; }

  static constexpr int kRecentLimit = 8;
  static constexpr int kAutosaveMs = 30'000;

 signals:
  // A new controller replaced the old one (New, Open, recovery).
  void controllerChanged();
  void opened(const QString& path);

 private:
  bool install(std::unique_ptr<PipelineController> controller);
  bool write(const QString& path, QString& error);
  void setModified(bool modified);
  void setPath(const QString& path);
  void addRecent(const QString& path);
  void fillRecentMenu();
  void updateActions();
  QString askSavePath();

  MainWindow& window_;
  ControllerFactory factory_;
  QSettings& settings_;
  QString recoveryDir_;
  std::optional<world::Scene> startScene_;
  std::unique_ptr<DocumentPrompts> prompts_;
  // Declared in this order: the wiring goes before the controller it is connected to, and
  // both before the stack the wiring pushes onto.
  QUndoStack undoStack_;
  std::unique_ptr<PipelineController> controller_;
  std::unique_ptr<OperatorController> wiring_;
  QString path_;
  bool modified_ = false;
  QTimer autosaveTimer_;
};

}  // namespace nesy::widgets
