// The operator window skeleton (docs/operator-window.md): docks, action bar, STOP, layout memory, title,
// Korean translation, the central 3D placeholder, and the real nesyplan-operator binary.
#include <QAction>
#include <QDockWidget>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QProcess>
#include <QSet>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QTranslator>
#include <QWindow>
#include <QXmlStreamReader>
#include <memory>

#include "about/resource_path.h"
#include "gui/gui_fixture.h"
#include "session/session_file.h"
#include "widgets/action_bar.h"
#include "widgets/action_registry.h"
#include "widgets/docks/attempts_dock.h"
#include "widgets/docks/camera_dock.h"
#include "widgets/docks/diagnostics_dock.h"
#include "widgets/docks/domain_dock.h"
#include "widgets/docks/goal_dock.h"
#include "widgets/docks/plan_timeline_dock.h"
#include "widgets/docks/problem_pddl_dock.h"
#include "widgets/docks/program_dock.h"
#include "widgets/docks/scene_description_dock.h"
#include "widgets/main_window.h"
#include "widgets/operator_status_bar.h"
#include "widgets/translation.h"
#include "widgets/views/scene_view_3d.h"
#include "world/scene_file.h"

using nesy::widgets::ActionId;
using nesy::widgets::MainWindow;

namespace {

const QSize kWindowSize(1600, 1000);

// Shows the window at the screenshot size and lets layout settle, without waiting on a clock.
// The registry's actions on the action bar, in bar order (chevrons, spacer and separators
// are left out).
QStringList barActionNames(const MainWindow& window) {
  QStringList names;
  for (const QAction* action : window.actionBar()->actions()) {
    if (action->objectName().endsWith(QLatin1String("Action"))) names << action->objectName();
  }
  return names;
}

int distinctColours(const QImage& image, int step) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += step) {
    for (int x = 0; x < image.width(); x += step) colours.insert(image.pixel(x, y));
  }
  return static_cast<int>(colours.size());
}

struct ProcessResult {
  int exitCode = -1;
  QString standardError;
};

ProcessResult runOperator(const QStringList& arguments, const QString& configHome) {
  QProcess process;
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  environment.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
  environment.insert(QStringLiteral("XDG_CONFIG_HOME"), configHome);  // never the user's settings
  environment.insert(QStringLiteral("XDG_RUNTIME_DIR"), configHome);  // a 0700 folder: no warning
  process.setProcessEnvironment(environment);
  process.start(QStringLiteral(NESY_OPERATOR_PATH), arguments);
  if (!process.waitForFinished(120000)) {
    process.kill();
    process.waitForFinished();
    return {};
  }
  ProcessResult result;
  result.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
  result.standardError = QString::fromLocal8Bit(process.readAllStandardError());
  return result;
}

// Installs the Korean translation for one scope.
class KoreanScope {
 public:
  KoreanScope() { loaded_ = nesy::widgets::loadTranslation(translator_, QLocale(QLocale::Korean)); }
  ~KoreanScope() { QCoreApplication::removeTranslator(&translator_); }
  KoreanScope(const KoreanScope&) = delete;
  KoreanScope& operator=(const KoreanScope&) = delete;
  [[nodiscard]] bool install() { return loaded_ && QCoreApplication::installTranslator(&translator_); }

 private:
  QTranslator translator_;
  bool loaded_ = false;
};

// The offscreen platform warns once per shown top-level window that it cannot propagate size
// hints; that is the platform, not the code under test.
}  // namespace

class TestMainWindow : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    nesy::test::GuiSuite suite;
    suite.application = QStringLiteral("tst_gui_main_window");
    suite.robot_model = false;
    nesy::test::init_gui_suite(suite);
  }

  void docksExistWithNamesTitlesAndAreas_data() {
    QTest::addColumn<QString>("objectName");
    QTest::addColumn<QString>("title");
    QTest::addColumn<int>("area");
    QTest::newRow("camera") << "cameraDock"
                            << "Camera" << int(Qt::LeftDockWidgetArea);
    QTest::newRow("scene description") << "sceneDescriptionDock"
                                       << "Scene description" << int(Qt::LeftDockWidgetArea);
    QTest::newRow("goal") << "goalDock"
                          << "Goal" << int(Qt::LeftDockWidgetArea);
    QTest::newRow("problem") << "problemPddlDock"
                             << "Problem PDDL" << int(Qt::RightDockWidgetArea);
    QTest::newRow("domain") << "domainDock"
                            << "Domain" << int(Qt::RightDockWidgetArea);
    QTest::newRow("diagnostics") << "diagnosticsDock"
                                 << "Diagnostics" << int(Qt::RightDockWidgetArea);
    QTest::newRow("program") << "programDock"
                             << "Program" << int(Qt::RightDockWidgetArea);
    QTest::newRow("plan timeline") << "planTimelineDock"
                                   << "Plan timeline" << int(Qt::BottomDockWidgetArea);
    QTest::newRow("attempts") << "attemptsDock"
                              << "Attempts" << int(Qt::BottomDockWidgetArea);
  }

  void docksExistWithNamesTitlesAndAreas() {
    QFETCH(QString, objectName);
    QFETCH(QString, title);
    QFETCH(int, area);
    MainWindow window;
    auto* dock = window.findChild<QDockWidget*>(objectName);
    QVERIFY2(dock != nullptr, qPrintable(objectName));
    QCOMPARE(dock->windowTitle(), title);
    QCOMPARE(int(window.dockWidgetArea(dock)), area);
    QVERIFY(window.docks().contains(dock));
    auto* viewMenu = window.menuBar()->findChild<QMenu*>(QStringLiteral("viewMenu"));
    QVERIFY(viewMenu != nullptr);
    QVERIFY(viewMenu->actions().contains(dock->toggleViewAction()));
  }

  void defaultLayoutFollowsTheSketch() {
    MainWindow window;
    nesy::test::show_and_settle(window, kWindowSize);
    QCOMPARE(window.docks().size(), 10);
    for (const QDockWidget* dock : window.docks()) {
      QVERIFY2(!dock->isFloating(), qPrintable(dock->objectName()));
      QVERIFY2(!dock->isHidden(), qPrintable(dock->objectName()));
    }
    // Problem PDDL and Domain share one place as tabs; the problem is in front.
    QCOMPARE(window.tabifiedDockWidgets(window.problemPddlDock()), QList<QDockWidget*>({window.domainDock()}));
    QVERIFY(window.tabifiedDockWidgets(window.diagnosticsDock()).isEmpty());
    QVERIFY(window.tabifiedDockWidgets(window.programDock()).isEmpty());
    QVERIFY(!window.problemPddlDock()->visibleRegion().isEmpty());
    // Left column top to bottom: camera, scene description, goal.
    QVERIFY(window.cameraDock()->y() < window.sceneDescriptionDock()->y());
    QVERIFY(window.sceneDescriptionDock()->y() < window.goalDock()->y());
    // Right column: problem over diagnostics over program.
    QVERIFY(window.problemPddlDock()->y() < window.diagnosticsDock()->y());
    QVERIFY(window.diagnosticsDock()->y() < window.programDock()->y());
    // The 3D view sits between the columns; the bottom docks run under all three.
    QVERIFY(window.cameraDock()->geometry().right() < window.sceneView()->geometry().left());
    QVERIFY(window.sceneView()->geometry().right() < window.problemPddlDock()->geometry().left());
    QVERIFY(window.planTimelineDock()->y() < window.attemptsDock()->y());
    QVERIFY(window.planTimelineDock()->y() > window.goalDock()->geometry().bottom());
    QVERIFY(window.planTimelineDock()->width() > window.width() * 9 / 10);
  }

  void actionBarHoldsTheStagesInOrder() {
    MainWindow window;
    QCOMPARE(barActionNames(window),
             QStringList({"describeAction", "formulateAction", "planAction", "translateAction", "dryRunAction",
                          "approveAction", "dispatchAction", "replanAction", "editAction", "stopAction"}));
    QStringList texts;
    for (QAction* action : window.actionRegistry().stageActions()) texts << action->text();
    QCOMPARE(texts, QStringList({"Describe", "Formulate", "Plan", "Translate", "Dry-run", "Approve", "Dispatch"}));
    QCOMPARE(window.actionRegistry().action(ActionId::Stop)->text(), QStringLiteral("STOP"));
  }

  void stopIsVisibleAndEnabledWhileStagesAreDisabled() {
    MainWindow window;
    nesy::test::show_and_settle(window, kWindowSize);
    const auto& registry = window.actionRegistry();
    QList<QAction*> pending = registry.stageActions();
    pending << registry.action(ActionId::Replan);
    for (const QAction* action : pending) {
      QVERIFY2(!action->isEnabled(), qPrintable(action->objectName()));
      QVERIFY2(action->toolTip().contains(QLatin1String("Not available yet")), qPrintable(action->objectName()));
    }

    QAction* stop = registry.action(ActionId::Stop);
    QVERIFY(stop->isEnabled());
    QToolButton* button = window.actionBar()->stopButton();
    QVERIFY(button != nullptr);
    QCOMPARE(window.actionBar()->widgetForAction(stop), button);
    QVERIFY(button->isVisible());
    QVERIFY(window.actionBar()->isVisible());
    QVERIFY(window.actionBar()->rect().contains(button->geometry()));  // on the bar, not in its overflow
    QCOMPARE(stop->shortcut(), QKeySequence(Qt::Key_Escape));

    // However narrow the window gets, even with every dock closed, the bar keeps room for
    // every button: STOP never moves into the overflow menu.
    for (QDockWidget* dock : window.docks()) dock->hide();
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    window.resize(1, 600);
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    QCoreApplication::processEvents();
    QVERIFY(window.width() >= window.actionBar()->sizeHint().width());
    QVERIFY(button->isVisible());
    QVERIFY(window.actionBar()->rect().contains(button->geometry()));
    window.resetLayout();
    window.resize(kWindowSize);
    QCoreApplication::processEvents();

    // The bar cannot be hidden from a menu, so neither can STOP.
    QVERIFY(!window.actionBar()->toggleViewAction()->isVisible());
    std::unique_ptr<QMenu> popup(window.createPopupMenu());
    QVERIFY(!popup->actions().contains(window.actionBar()->toggleViewAction()));
    QVERIFY(!window.actionBar()->isMovable());

    // Visually distinct: STOP is painted red.
    const QImage image = button->grab().toImage();
    const QColor fill = image.pixelColor(image.width() - 6, image.height() / 2);
    QVERIFY2(fill.red() > 150 && fill.green() < 90 && fill.blue() < 90, qPrintable(fill.name()));

    stop->trigger();
    QVERIFY(window.statusBar()->currentMessage().contains(QLatin1String("Stop requested")));
  }

  void layoutRoundTripsThroughSettings() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QSettings settings(dir.filePath(QStringLiteral("layout.ini")), QSettings::IniFormat);
    {
      MainWindow window;
      QVERIFY(!window.restoreLayout(settings));  // nothing saved yet: defaults stay
      nesy::test::show_and_settle(window, kWindowSize);
      window.addDockWidget(Qt::RightDockWidgetArea, window.cameraDock());
      window.attemptsDock()->hide();
      window.saveLayout(settings);
    }
    settings.sync();
    QCOMPARE(settings.status(), QSettings::NoError);

    MainWindow restored;
    QCOMPARE(restored.dockWidgetArea(restored.cameraDock()), Qt::LeftDockWidgetArea);
    QVERIFY(restored.restoreLayout(settings));
    nesy::test::show_and_settle(restored, kWindowSize);
    QCOMPARE(restored.dockWidgetArea(restored.cameraDock()), Qt::RightDockWidgetArea);
    QVERIFY(restored.attemptsDock()->isHidden());
    QVERIFY(!restored.planTimelineDock()->isHidden());
    QCOMPARE(restored.size(), kWindowSize);

    // Reset puts everything back where the sketch has it.
    restored.actionRegistry().action(ActionId::ResetLayout)->trigger();
    QCOMPARE(restored.dockWidgetArea(restored.cameraDock()), Qt::LeftDockWidgetArea);
    QVERIFY(!restored.attemptsDock()->isHidden());
  }

  void layoutOfAnotherVersionIsIgnored() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("layout.ini")), QSettings::IniFormat);
    {
      MainWindow window;
      window.addDockWidget(Qt::RightDockWidgetArea, window.cameraDock());
      settings.setValue(QStringLiteral("operatorWindow/state"), window.saveState(MainWindow::kLayoutVersion + 1));
    }
    MainWindow window;
    QVERIFY(!window.restoreLayout(settings));
    QCOMPARE(window.dockWidgetArea(window.cameraDock()), Qt::LeftDockWidgetArea);
  }

  void titleShowsFileAndUnsavedMark() {
    MainWindow window;
    QCOMPARE(window.windowTitle(), QStringLiteral("NeSyPlan — untitled[*]"));
    nesy::test::show_and_settle(window, kWindowSize);
    QCOMPARE(window.windowHandle()->title(), QStringLiteral("NeSyPlan — untitled"));
    window.setWindowModified(true);
    QCOMPARE(window.windowHandle()->title(), QStringLiteral("NeSyPlan — untitled*"));
    window.setSessionPath(QStringLiteral("/some/where/stack.nesy"));
    QCOMPARE(window.sessionPath(), QStringLiteral("/some/where/stack.nesy"));
    QCOMPARE(window.windowHandle()->title(), QStringLiteral("NeSyPlan — stack.nesy*"));
    window.setWindowModified(false);
    QCOMPARE(window.windowHandle()->title(), QStringLiteral("NeSyPlan — stack.nesy"));
  }

  void koreanTranslationCoversTheWindow() {
    KoreanScope korean;
    QVERIFY(korean.install());
    MainWindow window;
    QCOMPARE(window.cameraDock()->windowTitle(), QStringLiteral("카메라"));
    QCOMPARE(window.sceneDescriptionDock()->windowTitle(), QStringLiteral("장면 설명"));
    QCOMPARE(window.goalDock()->windowTitle(), QStringLiteral("목표"));
    QCOMPARE(window.problemPddlDock()->windowTitle(), QStringLiteral("문제 PDDL"));
    QCOMPARE(window.domainDock()->windowTitle(), QStringLiteral("도메인"));
    QCOMPARE(window.diagnosticsDock()->windowTitle(), QStringLiteral("진단"));
    QCOMPARE(window.programDock()->windowTitle(), QStringLiteral("프로그램"));
    QCOMPARE(window.planTimelineDock()->windowTitle(), QStringLiteral("계획 타임라인"));
    QCOMPARE(window.attemptsDock()->windowTitle(), QStringLiteral("시도 기록"));
    QCOMPARE(window.actionRegistry().action(ActionId::Describe)->text(), QStringLiteral("설명"));
    QCOMPARE(window.actionRegistry().action(ActionId::Stop)->text(), QStringLiteral("정지"));
    QCOMPARE(window.windowTitle(), QStringLiteral("NeSyPlan — 제목 없음[*]"));
  }

  void everyActionAndMenuIsTranslated() {
    MainWindow english;
    KoreanScope korean;
    QVERIFY(korean.install());
    MainWindow translated;
    for (int id = 0; id <= int(ActionId::ResetLayout); ++id) {
      const QAction* en = english.actionRegistry().action(ActionId(id));
      const QAction* ko = translated.actionRegistry().action(ActionId(id));
      QVERIFY2(en->text() != ko->text(), qPrintable(en->objectName()));
      QVERIFY2(en->toolTip() != ko->toolTip(), qPrintable(en->objectName()));
    }
    const QList<QAction*> enMenus = english.menuBar()->actions();
    const QList<QAction*> koMenus = translated.menuBar()->actions();
    QCOMPARE(enMenus.size(), koMenus.size());
    for (qsizetype i = 0; i < enMenus.size(); ++i) QVERIFY(enMenus[i]->text() != koMenus[i]->text());
    QVERIFY(english.goalDock()->lineEdit()->placeholderText() != translated.goalDock()->lineEdit()->placeholderText());
  }

  void translationFileIsComplete() {
    QFile file(QStringLiteral(NESY_TRANSLATIONS_DIR "/nesyplan_ko.ts"));
    QVERIFY(file.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&file);
    int messages = 0;
    QString source;
    while (!xml.atEnd()) {
      xml.readNext();
      if (!xml.isStartElement()) continue;
      if (xml.name() == QLatin1String("TS")) {
        QCOMPARE(xml.attributes().value(QLatin1String("language")).toString(), QStringLiteral("ko_KR"));
      } else if (xml.name() == QLatin1String("source")) {
        source = xml.readElementText();
      } else if (xml.name() == QLatin1String("translation")) {
        ++messages;
        QVERIFY2(xml.attributes().value(QLatin1String("type")).isEmpty(), qPrintable(source));  // not unfinished
        QVERIFY2(!xml.readElementText(QXmlStreamReader::IncludeChildElements).trimmed().isEmpty(), qPrintable(source));
      }
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QVERIFY(messages > 50);
  }

  void englishNeedsNoTranslation() {
    QTranslator translator;
    QVERIFY(!nesy::widgets::loadTranslation(translator, QLocale(QLocale::English, QLocale::UnitedKingdom)));
    QVERIFY(nesy::widgets::loadTranslation(translator, QLocale(QLocale::Korean, QLocale::SouthKorea)));
  }

  void domainDockShowsTheBlocksworldDomainReadOnly() {
    MainWindow window;
    auto* domain = window.domainDock();
    QVERIFY(domain->isLoaded());
    QVERIFY(domain->domainPath().endsWith(QLatin1String("domains/blocksworld.pddl")));
    QVERIFY(domain->editor()->isReadOnly());
    QVERIFY(domain->editor()->toPlainText().contains(QLatin1String("(define (domain blocksworld)")));
    QVERIFY(domain->summaryLabel()->text().contains(QLatin1String("blocksworld")));
    QVERIFY(domain->summaryLabel()->text().contains(QLatin1String("actions: 4")));

    QVERIFY(!domain->loadDomain(QStringLiteral(NESY_TEST_DATA_DIR "/no/such/domain.pddl")));
    QVERIFY(!domain->isLoaded());
    QVERIFY(domain->editor()->placeholderText().contains(QLatin1String("Could not read")));
  }

  void goalIsSubmittedWithReturn() {
    MainWindow window;
    nesy::test::show_and_settle(window, kWindowSize);
    QLineEdit* edit = window.goalDock()->lineEdit();
    QSignalSpy submitted(window.goalDock(), &nesy::widgets::GoalDock::goalSubmitted);
    QTest::keyClick(edit, Qt::Key_Return);  // empty: nothing to submit
    QCOMPARE(submitted.count(), 0);
    QTest::keyClicks(edit, QStringLiteral("  stack the red block on the green block "));
    QTest::keyClick(edit, Qt::Key_Return);
    QCOMPARE(submitted.count(), 1);
    QCOMPARE(submitted.at(0).at(0).toString(), QStringLiteral("stack the red block on the green block"));
  }

  void sceneViewRendersOffscreen() {
    MainWindow window;
    nesy::test::show_and_settle(window, kWindowSize);
    auto* view = window.sceneView();
    QCOMPARE(window.centralWidget(), view);
    QVERIFY(view->width() > 400 && view->height() > 300);
    const QImage image = view->grab().toImage();
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), view->size() * view->devicePixelRatioF());
    QVERIFY(distinctColours(image, 4) > 32);  // a drawing, not a flat fill
  }

  void statusBarShowsBackendPlannerTokensAndLatency() {
    MainWindow window;
    auto* bar = window.operatorStatusBar();
    QCOMPARE(window.statusBar(), bar);
    bar->setBackend(QStringLiteral("sim (simulated)"));
    bar->setTokens(1204);
    bar->setLastCallSeconds(0.8);
    QCOMPARE(bar->backendLabel()->text(), QStringLiteral("LLM: sim (simulated)"));
    QCOMPARE(bar->tokensLabel()->text(), QStringLiteral("1,204 tokens"));
    QCOMPARE(bar->latencyLabel()->text(), QStringLiteral("Last call: 0.8 s"));
    QVERIFY(bar->plannerLabel()->text().contains(QLatin1String("LM-cut")));
  }

  void operatorWritesAScreenshot() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString png = dir.filePath(QStringLiteral("operator.png"));
    const ProcessResult result = runOperator({QStringLiteral("--screenshot"), png}, dir.path());
    QVERIFY2(result.exitCode == 0, qPrintable(result.standardError));
    const QImage image(png);
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), kWindowSize);
    QVERIFY(distinctColours(image, 8) > 32);
  }

  void operatorWritesAKoreanScreenshot() {
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("operator-ko.png"));
    const ProcessResult result =
        runOperator({QStringLiteral("--lang"), QStringLiteral("ko"), QStringLiteral("--screenshot"), png}, dir.path());
    QVERIFY2(result.exitCode == 0, qPrintable(result.standardError));
    QCOMPARE(QImage(png).size(), kWindowSize);
  }

  void operatorAcceptsAnExistingSession() {
    // QGuiApplication itself takes "--session" (X11 session management): ours must survive it.
    QTemporaryDir dir;
    const QString session = dir.filePath(QStringLiteral("stack.nesy"));
    nesy::session::Session saved;
    const nesy::world::SceneLoad scene = nesy::world::load_scene(nesy::about::resource_path("scenes/stack.scene.json"));
    QVERIFY2(scene.ok(), scene.error.c_str());
    saved.scene = *scene.scene;
    saved.goal = "stack the blocks";
    QCOMPARE(nesy::session::save_session(saved, session.toStdString()), std::string());
    const QString png = dir.filePath(QStringLiteral("operator.png"));
    const ProcessResult result =
        runOperator({QStringLiteral("--session"), session, QStringLiteral("--screenshot"), png}, dir.path());
    QVERIFY2(result.exitCode == 0, qPrintable(result.standardError));
    QVERIFY(QFile::exists(png));
  }

  // The desktop entry's `nesyplan-operator %f`: a file without an option opens by its kind.
  void operatorOpensAPositionalFile() {
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("operator.png"));
    const QString scene = QString::fromStdString(nesy::about::resource_path("scenes/stack.scene.json"));
    const ProcessResult result = runOperator({scene, QStringLiteral("--screenshot"), png}, dir.path());
    QVERIFY2(result.exitCode == 0, qPrintable(result.standardError));
    QVERIFY(QFile::exists(png));
  }

  // A damaged session file: the reason, located, on stderr; no window, no dialog.
  void operatorRejectsADamagedSession() {
    QTemporaryDir dir;
    const QString session = dir.filePath(QStringLiteral("damaged.nesy"));
    QFile file(session);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("{\n  \"format\": \"nesyplan-session\",\n  \"version\": 2,\n  \"scene\": 7\n}\n");
    file.close();
    const QString png = dir.filePath(QStringLiteral("operator.png"));
    const ProcessResult result =
        runOperator({QStringLiteral("--session"), session, QStringLiteral("--screenshot"), png}, dir.path());
    QCOMPARE(result.exitCode, 1);
    QVERIFY2(result.standardError.contains(session + QStringLiteral(":")), qPrintable(result.standardError));
    QVERIFY(!QFile::exists(png));
  }

  void operatorReportsAScreenshotItCannotSave() {
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("no/such/folder/operator.png"));
    const ProcessResult result = runOperator({QStringLiteral("--screenshot"), png}, dir.path());
    QCOMPARE(result.exitCode, 1);
    QVERIFY2(result.standardError.contains(QLatin1String("cannot save the screenshot")),
             qPrintable(result.standardError));
    QVERIFY(!QFile::exists(png));
  }

  void operatorRejectsBadArguments_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("message");
    QTest::newRow("missing session") << QStringList({"--session", "/no/such/file.nesy"})
                                     << "session file not found: /no/such/file.nesy";
    QTest::newRow("missing session, = form")
        << QStringList({"--session=/no/such/file.nesy"}) << "session file not found: /no/such/file.nesy";
    QTest::newRow("session without file") << QStringList({"--session"}) << "Missing value after '--session'";
    QTest::newRow("missing scene") << QStringList({"--scene", "/no/such/cell.scene.json"})
                                   << "scene file not found: /no/such/cell.scene.json";
    QTest::newRow("scene and session") << QStringList({"--scene", NESY_TEST_DATA_DIR, "--session", NESY_TEST_DATA_DIR})
                                       << "either --scene or --session";
    QTest::newRow("session is a folder") << QStringList({"--session", NESY_TEST_DATA_DIR}) << "is not a file";
    QTest::newRow("unknown language") << QStringList({"--lang", "fr"}) << "unknown language 'fr'";
    QTest::newRow("unknown option") << QStringList({"--frobnicate"}) << "frobnicate";
    QTest::newRow("positional of no known kind") << QStringList({"notes.txt"}) << "cannot tell what notes.txt is";
    QTest::newRow("missing positional session")
        << QStringList({"/no/such/file.nesy"}) << "session file not found: /no/such/file.nesy";
    QTest::newRow("two positionals") << QStringList({"a.nesy", "b.nesy"}) << "unexpected argument: b.nesy";
    QTest::newRow("positional scene and --session")
        << QStringList({"/no/cell.scene.json", "--session", "x.nesy"}) << "either --scene or --session";
  }

  void operatorRejectsBadArguments() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const ProcessResult result = runOperator(arguments, dir.path());
    QCOMPARE(result.exitCode, 2);
    QVERIFY2(result.standardError.contains(message), qPrintable(result.standardError));
  }
};

QTEST_MAIN(TestMainWindow)
#include "tst_gui_main_window.moc"
