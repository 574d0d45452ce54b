#pragma once
// The GUI suites' one fixture (tests/gui): every suite starts from init_gui_suite, drives an
// operator station (GuiStation: the window and its session document as nesyplan-operator
// wires them; WiredStation: a window wired straight to a controller, no document), answers
// modal dialogs by clicks or the document's prompts without any, and waits on the event
// loop rather than sleeping, so what it measures of the UI thread is the code's own.
#include <QElapsedTimer>
#include <QLocale>
#include <QMessageBox>
#include <QSettings>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <QTranslator>
#include <QUndoStack>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "support/pipeline_test_helpers.h"
#include "widgets/action_registry.h"
#include "widgets/main_window.h"
#include "widgets/operator_controller.h"
#include "widgets/pipeline_controller.h"
#include "widgets/session_document.h"

class QAction;
class QToolButton;
class QTreeWidget;
class QTreeWidgetItem;
class QWidget;

namespace nesy::widgets {
class AttemptsDock;
class ProgressPanel;
}  // namespace nesy::widgets

namespace nesy::test {

inline constexpr int kGuiStageTimeoutMs = 300000;  // a hang guard (ASan builds are slow), not an expectation
// A goal for the stack scene in the words the simulated model reads.
inline const char* const kStackOnTheRight =
    "stack red at the bottom, green in the middle, blue on top, on the right side";

// ------------------------------------------------------------------ the suite

// What a suite's initTestCase sets before anything is shown.
struct GuiSuite {
  // The default locale; none keeps the machine's (a suite that loads a translation itself).
  std::optional<QLocale> locale = QLocale(QLocale::English, QLocale::UnitedStates);
  // The organisation and application QSettings() uses, for suites whose windows keep their
  // layout in the default store (never the user's: test mode is on).
  QString application;
  // The robot model loaded once, before any clock a test reads runs.
  bool robot_model = true;
};
// The offscreen platform's harmless warnings kept out of the log, QStandardPaths in test
// mode, then `suite`.
void init_gui_suite(const GuiSuite& suite = {});
// The offscreen platform warns that it cannot propagate size hints, for every window.
void quiet_offscreen_warnings();

// NeSyPlan's Korean and Qt's (qtbase_ko.qm), loaded as nesyplan-operator --lang ko loads them.
class KoreanTranslations {
 public:
  KoreanTranslations() = default;
  ~KoreanTranslations() { remove(); }
  KoreanTranslations(const KoreanTranslations&) = delete;
  KoreanTranslations& operator=(const KoreanTranslations&) = delete;
  // Empty when both loaded, else which one is missing and how to get it.
  [[nodiscard]] QString load();
  [[nodiscard]] bool install();
  void remove();
  // NeSyPlan's alone, for a walk with Qt's Korean and not ours.
  [[nodiscard]] QTranslator& ours() { return ours_; }

 private:
  QTranslator ours_;
  QTranslator qt_;
};

// ------------------------------------------------------------------ the event loop

// Shown at `size` and laid out: layout and dock sizing run in posted events.
void show_and_settle(QWidget& window, QSize size = {1600, 1000});
// Posted events (layout, dock sizing) delivered, without waiting on a clock.
void settle();
// Keyboard shortcuts go to the active window.
void activate(QWidget& window);
// Runs a real event loop (no sleeps between event batches) for `ms`.
void spin(int ms);
// Runs the event loop until `done` or `ms` passed; whether `done`.
bool spin_until(const std::function<bool()>& done, int ms);

// The largest time between two ticks of a 10 ms timer on the UI thread.
class GapMeter {
 public:
  GapMeter();
  void start();
  void stop();
  [[nodiscard]] qint64 maxGap() const { return maxGap_; }
  [[nodiscard]] int ticks() const { return ticks_; }
  // When (ms after start()) the largest gap ended: tells a stall at a stage's end from one
  // in the middle of the call.
  [[nodiscard]] qint64 maxGapEnd() const { return maxGapEnd_; }

 private:
  void note(qint64 now);

  QTimer timer_;
  QElapsedTimer clock_;
  qint64 last_ = 0;
  qint64 maxGap_ = 0;
  qint64 maxGapEnd_ = 0;
  int ticks_ = 0;
};

// ------------------------------------------------------------------ modal dialogs

// Runs `handle` on the modal dialog named `objectName` once it is up (the caller then
// opens it, e.g. by a click); `seen` tells whether it ever came.
// It waits until the keyboard focus is inside the dialog (a slow build shows a dialog before it
// takes the focus, and keys sent then would go to the window behind it), for at most 5 s.
void when_modal(const QString& objectName, std::function<void(QWidget*)> handle, bool* seen = nullptr);
// The message box's button of `role` (AcceptRole: the go button), clicked with the mouse.
void click_box_button(QWidget* box, QMessageBox::ButtonRole role);
// The message box's standard button `which`, clicked with the mouse.
void click_box_button(QWidget* box, QMessageBox::StandardButton which);

// The document's questions answered by the test, with no modal loop to wait for: each one
// given an answer here is answered so; the others raise the real dialogs, which a test may
// still click (when_modal) to check what the operator sees.
class ScriptedPrompts : public widgets::DialogPrompts {
 public:
  using DialogPrompts::DialogPrompts;
  // The path chosen in the Open (saving false) or Save As (saving true) dialog; "" cancels.
  std::function<QString(bool saving)> path;
  // The answer to "save the unsaved work first?"; `unappliedEdits` as the document asks it.
  std::function<Unsaved(bool unappliedEdits)> unsaved;
  // Told what failed instead of the warning box.
  std::function<void(Failure what, const QString& message)> failure;

  Unsaved askUnsaved(bool unappliedEdits) override;
  QString chooseOpenPath(const QString& folder) override;
  QString chooseSavePath(const QString& suggested) override;
  void showFailure(Failure what, const QString& message) override;
};

// ------------------------------------------------------------------ the pipeline

// An LLM answering after `delay` unless STOP comes first (a model takes seconds; the
// operator must be able to stop it mid-call), polling cancellation as the HTTP backend does.
class SlowLlm final : public llm::Backend {
 public:
  SlowLlm(std::shared_ptr<llm::Backend> inner, std::chrono::milliseconds delay)
      : inner_(std::move(inner)), delay_(delay) {}
  llm::Result complete(const llm::Request& request) override;
  [[nodiscard]] std::string name() const override { return inner_->name(); }

 private:
  std::shared_ptr<llm::Backend> inner_;
  std::chrono::milliseconds delay_;
};

// A factory of pipelines on the simulated LLM (no injected faults unless `rates` says) and
// `settings`, for SessionDocument. `tweak` changes the simulator's configuration (its
// streaming: stream, stream_interval_seconds) before it is made; `wrap` wraps it.
widgets::SessionDocument::ControllerFactory simulated_factory(
    llm::FaultRates rates = llm::FaultRates(), pipeline::PipelineSettings settings = {},
    std::function<std::shared_ptr<llm::Backend>(std::shared_ptr<llm::Backend>)> wrap = {},
    std::function<void(llm::SimulatedConfig&)> tweak = {});

// ------------------------------------------------------------------ the window's parts

// The texts of column `col`, one per top-level row.
QStringList column_texts(const QTreeWidget* list, int col);
// The attempts dock's row for attempt `number` (nullptr when it has none).
QTreeWidgetItem* attempt_row(const widgets::AttemptsDock* dock, int number);

// ------------------------------------------------------------------ the stations

// One operator station as nesyplan-operator wires it: the main window and its session
// document, with settings and the recovery folder in `dir`. Tests drive it through input
// events on the action bar's buttons.
struct GuiStation {
  explicit GuiStation(const QString& dir, widgets::SessionDocument::ControllerFactory factory = simulated_factory());
  // A factory that reads the station's own settings, as nesyplan-operator's does.
  GuiStation(const QString& dir,
             const std::function<widgets::SessionDocument::ControllerFactory(QSettings&)>& factoryReading);
  GuiStation(const GuiStation&) = delete;
  GuiStation& operator=(const GuiStation&) = delete;

  [[nodiscard]] QAction* action(widgets::ActionId id) const;
  [[nodiscard]] QToolButton* button(widgets::ActionId id) const;
  [[nodiscard]] widgets::PipelineController& controller() const { return *document.controller(); }
  [[nodiscard]] const pipeline::Pipeline& pipeline() const { return controller().pipeline(); }
  [[nodiscard]] const session::Session& session() const { return pipeline().session(); }
  [[nodiscard]] bool busy() const { return document.controller() != nullptr && controller().isBusy(); }
  [[nodiscard]] QString status() const;
  void waitIdle() const;
  // Starts the step with its button; press() returns while it runs, click() when it is done.
  void press(widgets::ActionId id);
  void click(widgets::ActionId id);
  // Typed into the goal field over what it held.
  void typeGoal(const QString& goal);
  void activate() { nesy::test::activate(window); }
  // The document's prompts answered by the test (made and installed on the first call).
  ScriptedPrompts& prompts();

  int stageTimeoutMs = kGuiStageTimeoutMs;
  widgets::MainWindow window;
  QSettings settings;
  widgets::SessionDocument document;

 private:
  ScriptedPrompts* prompts_ = nullptr;  // the document's
};

// The window, a controller and their wiring without a session document (what the document
// adds is tst_gui_operator_session's), torn down wiring first, then the controller (which
// cancels and joins its worker), then the window. Approval and dispatch are answered yes:
// their dialogs are tested where the document is.
struct WiredStation {
  explicit WiredStation(pipeline::PipelineInput input);
  ~WiredStation();
  WiredStation(const WiredStation&) = delete;
  WiredStation& operator=(const WiredStation&) = delete;

  [[nodiscard]] QAction* action(widgets::ActionId id) const;
  [[nodiscard]] QToolButton* button(widgets::ActionId id) const;
  [[nodiscard]] widgets::ProgressPanel* panel() const;
  [[nodiscard]] const session::Session& session() const { return controller->pipeline().session(); }

  widgets::MainWindow window;
  QUndoStack undo;  // the document's, were there one
  std::unique_ptr<widgets::PipelineController> controller;
  std::unique_ptr<widgets::OperatorController> wiring;
};

}  // namespace nesy::test
