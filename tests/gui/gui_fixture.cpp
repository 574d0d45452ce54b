#include "gui/gui_fixture.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QCoreApplication>
#include <QEventLoop>
#include <QLibraryInfo>
#include <QLineEdit>
#include <QStandardPaths>
#include <QTest>
#include <QToolButton>
#include <QTreeWidget>
#include <thread>
#include <utility>

#include "widgets/action_bar.h"
#include "widgets/docks/attempts_dock.h"
#include "widgets/docks/goal_dock.h"
#include "widgets/operator_status_bar.h"
#include "widgets/progress_panel.h"
#include "widgets/translation.h"

namespace nesy::test {

void quiet_offscreen_warnings() {
  static QtMessageHandler previous = nullptr;
  previous = qInstallMessageHandler([](QtMsgType type, const QMessageLogContext& context, const QString& message) {
    if (type == QtWarningMsg && message.contains(QLatin1String("does not support propagateSizeHints"))) return;
    previous(type, context, message);
  });
}

void init_gui_suite(const GuiSuite& suite) {
  quiet_offscreen_warnings();
  QStandardPaths::setTestModeEnabled(true);
  if (!suite.application.isEmpty()) {
    QCoreApplication::setOrganizationName(QStringLiteral("NeSyPlanTests"));
    QCoreApplication::setApplicationName(suite.application);
  }
  if (suite.locale) QLocale::setDefault(*suite.locale);
  if (suite.robot_model) shared_robot_model();
}

QString KoreanTranslations::load() {
  const QLocale korean(QLocale::Korean, QLocale::SouthKorea);
  if (!widgets::loadTranslation(ours_, korean)) return QStringLiteral("NeSyPlan's Korean is not in nesyplan_widgets");
  if (!widgets::loadQtTranslation(qt_, korean))
    return QStringLiteral("no qtbase_ko.qm in %1: install qt6-translations-l10n (packaging/install-deps.sh)")
        .arg(QLibraryInfo::path(QLibraryInfo::TranslationsPath));
  return {};
}

bool KoreanTranslations::install() {
  return QCoreApplication::installTranslator(&ours_) && QCoreApplication::installTranslator(&qt_);
}

void KoreanTranslations::remove() {
  QCoreApplication::removeTranslator(&qt_);
  QCoreApplication::removeTranslator(&ours_);
}

void settle() {
  for (int i = 0; i < 4; ++i) {
    QCoreApplication::sendPostedEvents();
    QCoreApplication::processEvents();
  }
}

void show_and_settle(QWidget& window, QSize size) {
  window.resize(size);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  settle();
}

void activate(QWidget& window) {
  window.activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(&window));
}

void spin(int ms) {
  QEventLoop loop;
  QTimer::singleShot(ms, &loop, &QEventLoop::quit);
  loop.exec();
}

bool spin_until(const std::function<bool()>& done, int ms) {
  QElapsedTimer clock;
  clock.start();
  while (!done() && clock.elapsed() < ms) spin(5);
  return done();
}

GapMeter::GapMeter() {
  timer_.setTimerType(Qt::PreciseTimer);
  timer_.setInterval(10);
  QObject::connect(&timer_, &QTimer::timeout, [this] {
    note(clock_.elapsed());
    ++ticks_;
  });
}

void GapMeter::start() {
  clock_.start();
  last_ = 0;
  maxGap_ = 0;
  maxGapEnd_ = 0;
  ticks_ = 0;
  timer_.start();
}

void GapMeter::stop() {
  note(clock_.elapsed());
  timer_.stop();
}

void GapMeter::note(qint64 now) {
  if (now - last_ > maxGap_) {
    maxGap_ = now - last_;
    maxGapEnd_ = now;
  }
  last_ = now;
}

void when_modal(const QString& objectName, std::function<void(QWidget*)> handle, bool* seen) {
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

void click_box_button(QWidget* widget, QMessageBox::ButtonRole role) {
  auto* box = qobject_cast<QMessageBox*>(widget);
  if (box == nullptr) return;
  for (QAbstractButton* b : box->buttons())
    if (box->buttonRole(b) == role) {
      QTest::mouseClick(b, Qt::LeftButton);
      return;
    }
}

void click_box_button(QWidget* widget, QMessageBox::StandardButton which) {
  auto* box = qobject_cast<QMessageBox*>(widget);
  QVERIFY(box != nullptr);
  QTest::mouseClick(box->button(which), Qt::LeftButton);
}

ScriptedPrompts::Unsaved ScriptedPrompts::askUnsaved(bool unappliedEdits) {
  return unsaved ? unsaved(unappliedEdits) : DialogPrompts::askUnsaved(unappliedEdits);
}

QString ScriptedPrompts::chooseOpenPath(const QString& folder) {
  return path ? path(false) : DialogPrompts::chooseOpenPath(folder);
}

QString ScriptedPrompts::chooseSavePath(const QString& suggested) {
  return path ? path(true) : DialogPrompts::chooseSavePath(suggested);
}

void ScriptedPrompts::showFailure(Failure what, const QString& message) {
  if (failure) {
    failure(what, message);
  } else {
    DialogPrompts::showFailure(what, message);
  }
}

llm::Result SlowLlm::complete(const llm::Request& request) {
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

widgets::SessionDocument::ControllerFactory simulated_factory(
    llm::FaultRates rates, pipeline::PipelineSettings settings,
    std::function<std::shared_ptr<llm::Backend>(std::shared_ptr<llm::Backend>)> wrap,
    std::function<void(llm::SimulatedConfig&)> tweak) {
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

QStringList column_texts(const QTreeWidget* list, int col) {
  QStringList out;
  for (int i = 0; i < list->topLevelItemCount(); ++i) out << list->topLevelItem(i)->text(col);
  return out;
}

QTreeWidgetItem* attempt_row(const widgets::AttemptsDock* dock, int number) {
  QTreeWidget* list = dock->list();
  for (int i = 0; i < list->topLevelItemCount(); ++i)
    if (list->topLevelItem(i)->data(widgets::AttemptsDock::NumberColumn, Qt::UserRole).toInt() == number)
      return list->topLevelItem(i);
  return nullptr;
}

namespace {

QAction* actionOf(const widgets::MainWindow& window, widgets::ActionId id) {
  return window.actionRegistry().action(id);
}

QToolButton* buttonOf(const widgets::MainWindow& window, widgets::ActionId id) {
  return qobject_cast<QToolButton*>(window.actionBar()->widgetForAction(actionOf(window, id)));
}

}  // namespace

GuiStation::GuiStation(const QString& dir, widgets::SessionDocument::ControllerFactory factory)
    : settings(dir + QStringLiteral("/settings.ini"), QSettings::IniFormat),
      document(window, std::move(factory), settings, dir + QStringLiteral("/recovery")) {}

GuiStation::GuiStation(const QString& dir,
                       const std::function<widgets::SessionDocument::ControllerFactory(QSettings&)>& factoryReading)
    : settings(dir + QStringLiteral("/settings.ini"), QSettings::IniFormat),
      document(window, factoryReading(settings), settings, dir + QStringLiteral("/recovery")) {}

QAction* GuiStation::action(widgets::ActionId id) const {
  return actionOf(window, id);
}

QToolButton* GuiStation::button(widgets::ActionId id) const {
  return buttonOf(window, id);
}

QString GuiStation::status() const {
  return window.operatorStatusBar()->currentMessage();
}

void GuiStation::waitIdle() const {
  QTRY_VERIFY_WITH_TIMEOUT(!busy(), stageTimeoutMs);
}

void GuiStation::press(widgets::ActionId id) {
  QToolButton* b = button(id);
  QVERIFY2(b != nullptr && b->isEnabled(), qPrintable(action(id)->objectName() + QStringLiteral(" is disabled")));
  QTest::mouseClick(b, Qt::LeftButton);
}

void GuiStation::click(widgets::ActionId id) {
  press(id);
  if (QTest::currentTestFailed()) return;
  waitIdle();
}

void GuiStation::typeGoal(const QString& goal) {
  QLineEdit* field = window.goalDock()->lineEdit();
  QTest::mouseClick(field, Qt::LeftButton);
  QTest::keyClick(field, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClick(field, Qt::Key_Delete);
  QTest::keyClicks(field, goal);
  QCOMPARE(field->text(), goal);
}

ScriptedPrompts& GuiStation::prompts() {
  if (prompts_ == nullptr) {
    auto made = std::make_unique<ScriptedPrompts>(&window);
    prompts_ = made.get();
    document.setPrompts(std::move(made));
  }
  return *prompts_;
}

WiredStation::WiredStation(pipeline::PipelineInput input)
    : controller(std::make_unique<widgets::PipelineController>(std::move(input))),
      wiring(std::make_unique<widgets::OperatorController>(window, *controller, undo)) {
  wiring->setConfirmation([](session::Stage, const QString&) { return true; });
}

WiredStation::~WiredStation() {
  wiring.reset();
  controller.reset();
}

QAction* WiredStation::action(widgets::ActionId id) const {
  return actionOf(window, id);
}

QToolButton* WiredStation::button(widgets::ActionId id) const {
  return buttonOf(window, id);
}

widgets::ProgressPanel* WiredStation::panel() const {
  return window.operatorStatusBar()->progressPanel();
}

}  // namespace nesy::test
