#pragma once
// One operator station for the GUI suites: the main window and its session document as the
// app wires them, with settings and the recovery folder in a test directory; the action
// bar's buttons; modal dialogs answered by clicks. Tests drive it through input events.
#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QMessageBox>
#include <QSettings>
#include <QString>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <chrono>
#include <functional>
#include <memory>
#include <thread>
#include <utility>

#include "support/pipeline_test_helpers.h"
#include "widgets/action_bar.h"
#include "widgets/action_registry.h"
#include "widgets/main_window.h"
#include "widgets/pipeline_controller.h"
#include "widgets/session_document.h"

namespace nesy::test {

inline constexpr int kGuiStageTimeoutMs = 300000;  // a hang guard (ASan builds are slow), not an expectation

// An LLM answering after `delay` unless STOP comes first (a model takes seconds; the
// operator must be able to stop it mid-call), polling cancellation as the HTTP backend does.
class SlowLlm final : public llm::Backend {
 public:
  SlowLlm(std::shared_ptr<llm::Backend> inner, std::chrono::milliseconds delay)
      : inner_(std::move(inner)), delay_(delay) {}
  llm::Result complete(const llm::Request& request) override {
    const auto until = std::chrono::steady_clock::now() + delay_;
    while (std::chrono::steady_clock::now() < until) {
      if (request.cancel != nullptr && request.cancel->load()) {
        llm::Result r;
        r.error = llm::Error{llm::kCancelled, "cancelled", 0, 0};
        return r;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return inner_->complete(request);
  }
  [[nodiscard]] std::string name() const override { return inner_->name(); }

 private:
  std::shared_ptr<llm::Backend> inner_;
  std::chrono::milliseconds delay_;
};

// A factory of pipelines on the simulated LLM (no injected faults unless `rates` says) and
// `settings`, for SessionDocument. `tweak` changes the simulator's configuration (its
// streaming: stream, stream_interval_seconds) before it is made; `wrap` wraps it.
inline widgets::SessionDocument::ControllerFactory simulated_factory(
    llm::FaultRates rates = llm::FaultRates(), pipeline::PipelineSettings settings = {},
    std::function<std::shared_ptr<llm::Backend>(std::shared_ptr<llm::Backend>)> wrap = {},
    std::function<void(llm::SimulatedConfig&)> tweak = {}) {
  return [rates, settings, wrap, tweak](const world::Scene& scene, QString&) {
    llm::SimulatedConfig config;
    config.seed = 1;
    config.rates = rates;
    config.repair_probability = 1.0;
    if (tweak) tweak(config);
    pipeline::PipelineInput input;
    input.scene = scene;
    std::shared_ptr<llm::Backend> backend = std::make_shared<llm::SimulatedBackend>(config);
    input.llm = wrap ? wrap(std::move(backend)) : std::move(backend);
    input.robot = shared_robot_model();
    input.settings = settings;
    return std::make_unique<widgets::PipelineController>(std::move(input));
  };
}

struct GuiStation {
  GuiStation(const QString& dir, widgets::SessionDocument::ControllerFactory factory = simulated_factory())
      : settings(dir + QStringLiteral("/settings.ini"), QSettings::IniFormat),
        document(window, std::move(factory), settings, dir + QStringLiteral("/recovery")) {}

  [[nodiscard]] QAction* action(widgets::ActionId id) const { return window.actionRegistry().action(id); }
  [[nodiscard]] QToolButton* button(widgets::ActionId id) const {
    return qobject_cast<QToolButton*>(window.actionBar()->widgetForAction(action(id)));
  }
  [[nodiscard]] widgets::PipelineController& controller() const { return *document.controller(); }
  [[nodiscard]] const pipeline::Pipeline& pipeline() const { return controller().pipeline(); }
  [[nodiscard]] const session::Session& session() const { return pipeline().session(); }
  [[nodiscard]] bool busy() const { return document.controller() != nullptr && controller().isBusy(); }
  void waitIdle() const { QTRY_VERIFY_WITH_TIMEOUT(!busy(), kGuiStageTimeoutMs); }

  widgets::MainWindow window;
  QSettings settings;
  widgets::SessionDocument document;
};

// Runs `handle` on the modal dialog named `objectName` once it is up (the caller then
// opens it, e.g. by a click); `seen` tells whether it ever came.
// It waits until the keyboard focus is inside the dialog (a slow build shows a dialog before it
// takes the focus, and keys sent then would go to the window behind it), for at most 5 s.
inline void when_modal(const QString& objectName, std::function<void(QWidget*)> handle, bool* seen = nullptr) {
  auto* timer = new QTimer(qApp);
  timer->setInterval(20);
  auto up = std::make_shared<int>(0);  // ticks the dialog has been up without the focus
  QObject::connect(timer, &QTimer::timeout, timer, [timer, objectName, handle = std::move(handle), seen, up] {
    QWidget* modal = QApplication::activeModalWidget();
    if (modal == nullptr || modal->objectName() != objectName) return;
    const QWidget* focus = QApplication::focusWidget();
    if ((focus == nullptr || !modal->isAncestorOf(focus)) && ++*up < 250) return;
    timer->stop();
    timer->deleteLater();
    if (seen != nullptr) *seen = true;
    handle(modal);
  });
  timer->start();
}

// The message box's button of `role` (AcceptRole: the go button), clicked with the mouse.
inline void click_box_button(QWidget* widget, QMessageBox::ButtonRole role) {
  auto* box = qobject_cast<QMessageBox*>(widget);
  if (box == nullptr) return;
  for (QAbstractButton* b : box->buttons())
    if (box->buttonRole(b) == role) {
      QTest::mouseClick(b, Qt::LeftButton);
      return;
    }
}

}  // namespace nesy::test
