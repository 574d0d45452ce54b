// The operator window walked in Korean (issue finding 14's bar): at 1280×720, with NeSyPlan's
// Korean and Qt's own (qtbase_ko.qm) loaded as nesyplan-operator --lang ko loads them, a
// whole demonstration is driven by input events only — clicks on the action bar, the menus
// and the dialogs' buttons, typing, Esc — and after every step every text the window shows
// is walked for English words: each widget's text, tooltip and placeholder, every menu and
// submenu, the status bar's message and fields, the progress panel while a stage runs,
// dock titles and tabs, table headers and cells, the 3D view's caption and labels, the
// timeline's lanes, and each dialog that comes up (Approve, Dispatch, the unsaved-changes
// box, Settings…, the Open and Save As file dialogs).
//
// What is data stays as it is and is left out exactly: text core wrote (a failure's reason,
// a diagnostic's message and hint, the approval summary, a progress report, a detection's
// label, a dry-run step's log line), PDDL atoms, file names and paths, codes, the scene's
// block and section names, and the names ui_text_walk.h lists (PDDL, LLM, RTDE, key names…).
// Everything else, frames around core's text included ("%1 failed (%2): %3"), must be Korean.
#include <QAbstractButton>
#include <QApplication>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QHash>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QTreeWidget>
#include <algorithm>
#include <chrono>
#include <thread>

#include "gui/gui_fixture.h"
#include "pddl/diagnostic.h"
#include "pddl/parse.h"
#include "pipeline/run_summary.h"
#include "support/ui_text_walk.h"
#include "widgets/docks/attempts_dock.h"
#include "widgets/docks/camera_dock.h"
#include "widgets/docks/goal_dock.h"
#include "widgets/docks/plan_timeline_dock.h"
#include "widgets/docks/problem_pddl_dock.h"
#include "widgets/docks/sections_dock.h"
#include "widgets/live_camera_feed.h"
#include "widgets/operator_status_bar.h"
#include "widgets/pddl_live_checker.h"
#include "widgets/progress_panel.h"
#include "widgets/settings_dialog.h"
#include "widgets/translation.h"
#include "widgets/views/plan_timeline_view.h"
#include "widgets/views/playback_bar.h"
#include "widgets/views/scene_view_3d.h"

using nesy::test::GuiStation;
using nesy::test::Shown;
using nesy::test::SlowLlm;
using nesy::widgets::ActionId;
namespace llm = nesy::llm;
namespace pipeline = nesy::pipeline;

namespace {

// The shipped domain's names: its predicates and actions make PDDL atoms ("(on red green)",
// "(pickup red t2)"), its name is data ("blocksworld").
nesy::test::DataNames domainNames() {
  nesy::test::DataNames names;
  nesy::pddl::Diagnostics diags;
  const std::string text = nesy::test::read_file(nesy::test::resource_path("domains/blocksworld.pddl"));
  const auto domain = nesy::pddl::parse_domain(text, "blocksworld.pddl", diags);
  if (!domain) qFatal("the shipped domain does not parse");
  names.words << QString::fromStdString(domain->name);
  for (const auto& p : domain->predicates) names.predicates << QString::fromStdString(p.name);
  for (const auto& a : domain->actions) names.predicates << QString::fromStdString(a.name);
  return names;
}

// The walk: what the window shows, checked after each step; every English word found is kept
// (where, what, which words) and the test fails at its end with the whole list.
class KoreanWalk {
 public:
  // `scene`: what the station was started with; its names and words are data.
  KoreanWalk(GuiStation& s, const nesy::world::Scene& scene) : s_(s), names_(domainNames()) {
    for (const auto& b : scene.world.blocks) {
      for (const std::string& n : {b.id, b.colour, b.letter})
        if (!n.empty()) names_.words << QString::fromStdString(n);
    }
    // A section's label is the scene file's ("front right"), as its goals are (the Examples
    // menu): English, the language the simulated model reads goals in. Each is data only in
    // the dock that shows it: a 3D label "basket" must still be Korean.
    for (const auto& section : scene.world.cell.sections) {
      names_.words << QString::fromStdString(section.id);
      noteCoreText(QString::fromStdString(section.label), s.window.sectionsDock());
    }
    for (const auto& task : scene.tasks)
      for (const std::string& phrasing : task.phrasings)
        noteCoreText(QString::fromStdString(phrasing), s.window.goalDock());
  }

  // Core wrote it (a progress report is kept as it arrives): shown as it is, under `scope`
  // only, or anywhere when `scope` is null.
  void noteCoreText(const QString& text, const QObject* scope = nullptr) {
    if (text.trimmed().isEmpty()) return;
    QList<const QObject*>& scopes = core_[text];
    if (!scopes.contains(scope)) scopes << scope;
  }

  // Everything the main window shows now, its status bar message included.
  void window(const QString& step) {
    collectCoreTexts();
    QList<Shown> shown = nesy::test::visibleStrings(&s_.window, kOptions);
    nesy::widgets::OperatorStatusBar* bar = s_.window.operatorStatusBar();
    shown << Shown{QStringLiteral("status message"), bar->currentMessage(), bar};
    nesy::widgets::SceneView3d* view = s_.window.sceneView();
    shown << Shown{QStringLiteral("sceneView caption"), view->caption(), view};
    for (const nesy::widgets::SceneLabel& label : view->frame().labels)
      shown << Shown{QStringLiteral("sceneView label"), label.text, view};
    for (const QString& lane : s_.window.planTimelineDock()->view()->laneNames())
      shown << Shown{QStringLiteral("timeline lane"), lane, s_.window.planTimelineDock()->view()};
    check(step, shown);
    ++walks_;
  }

  // One widget and its children: a dialog, a menu, the progress panel.
  void widget(const QString& step, QWidget* root) {
    collectCoreTexts();
    check(step, nesy::test::visibleStrings(root, kOptions));
    ++walks_;
  }

  // The approval box: its informative text is core's approval summary, exactly.
  void approval(const QString& step, QMessageBox* box) {
    const pipeline::Pipeline& p = s_.pipeline();
    QVERIFY(p.current_plan() && p.dry_run_trace());
    const QString summary =
        QString::fromStdString(pipeline::approval_summary(*p.current_plan(), p.session().program, *p.dry_run_trace()));
    QCOMPARE(box->informativeText(), summary);
    noteCoreText(summary);
    widget(step, box);
  }

  [[nodiscard]] const QStringList& findings() const { return findings_; }
  [[nodiscard]] int walks() const { return walks_; }
  [[nodiscard]] int strings() const { return strings_; }
  [[nodiscard]] const QSet<QString>& seen() const { return seen_; }

 private:
  static constexpr nesy::test::WalkOptions kOptions{true, true};

  // Core's text in the session and the docks: failure reasons, diagnostics, the camera's
  // detections and the dry run's log lines.
  void collectCoreTexts() {
    if (s_.busy()) return;  // the session is the worker's while a stage runs
    const pipeline::Pipeline& p = s_.pipeline();
    for (const auto& a : p.session().attempts) {
      noteCoreText(QString::fromStdString(a.failure_message));
      for (const auto& d : a.diagnostics) noteDiagnostic(d);
    }
    for (const auto& d : s_.window.problemPddlDock()->findings()) noteDiagnostic(d);
    // The camera dock's: the live picture's source as core's frame source describes it
    // ("simulated: 640x360, noise on"), the detections' labels ("red block").
    const nesy::widgets::CameraDock* camera = s_.window.cameraDock();
    noteCoreText(camera->liveFeed()->sourceDescription(), camera);
    if (p.perception()) {
      for (const auto& d : p.perception()->detections) noteCoreText(QString::fromStdString(d.label), camera);
    }
    if (p.dry_run_trace()) {
      for (const auto& step : p.dry_run_trace()->steps) {
        noteCoreText(QString::fromStdString(step.failure));
        for (const std::string& line : step.log) noteCoreText(QString::fromStdString(line));
      }
    }
  }
  void noteDiagnostic(const nesy::session::Diagnostic& d) {
    noteCoreText(QString::fromStdString(d.message));
    noteCoreText(QString::fromStdString(d.hint));
  }

  // Whether `o` is `scope` or inside it (a widget's or an action's parents).
  static bool within(const QObject* o, const QObject* scope) {
    if (scope == nullptr) return true;
    for (; o != nullptr; o = o->parent())
      if (o == scope) return true;
    return false;
  }

  void check(const QString& step, const QList<Shown>& shown) {
    // Longest first: a message that holds another is taken out whole.
    QStringList all = core_.keys();
    std::sort(all.begin(), all.end(), [](const QString& a, const QString& b) { return a.size() > b.size(); });
    for (const Shown& s : shown) {
      if (s.text.trimmed().isEmpty()) continue;
      ++strings_;
      seen_.insert(s.text);
      QStringList core;
      for (const QString& c : all) {
        const QList<const QObject*>& scopes = core_[c];
        if (std::any_of(scopes.begin(), scopes.end(), [&s](const QObject* scope) { return within(s.owner, scope); }))
          core << c;
      }
      QString ours = s.text;
      for (const QString& c : core) ours.replace(c, QStringLiteral(" "));
      // Core's text cut short to fit its label ("place_object: right arm put 'blue' on '…").
      if (ours.endsWith(QChar(0x2026))) {
        const QString start = ours.chopped(1);
        if (std::any_of(core.begin(), core.end(), [&start](const QString& c) { return c.startsWith(start); })) continue;
      }
      const QStringList words = nesy::test::englishWords(ours, names_);
      if (!words.isEmpty())
        findings_ << QStringLiteral("[%1] %2: \"%3\" → %4").arg(step, s.where, s.text, words.join(QLatin1Char(' ')));
    }
    findings_.removeDuplicates();
  }

  GuiStation& s_;
  nesy::test::DataNames names_;
  QHash<QString, QList<const QObject*>> core_;
  QStringList findings_;
  QSet<QString> seen_;
  int walks_ = 0;
  int strings_ = 0;
};

// The progress panel walked each time it comes up (its stage name, elapsed time and Cancel),
// with the status bar's "running" message; core's reports are noted as core's.
class ProgressWatch : public QObject {
 public:
  ProgressWatch(GuiStation& s, KoreanWalk& walk) : s_(s), walk_(walk) {
    s.window.operatorStatusBar()->progressPanel()->installEventFilter(this);
    connect(&s.controller(), &nesy::widgets::PipelineController::progress, this,
            [this](nesy::session::Stage, double, const QString& text) { walk_.noteCoreText(text); });
  }
  [[nodiscard]] int shown() const { return shown_; }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::Show) {
      ++shown_;
      nesy::widgets::OperatorStatusBar* bar = s_.window.operatorStatusBar();
      walk_.widget(QStringLiteral("progress %1").arg(shown_), bar->progressPanel());
      walk_.widget(QStringLiteral("progress %1: status").arg(shown_), bar);
    }
    return QObject::eventFilter(watched, event);
  }

 private:
  GuiStation& s_;
  KoreanWalk& walk_;
  int shown_ = 0;
};

// A click on the action's button in the action bar, the stage to its end, then the walk.
void click(GuiStation& s, KoreanWalk& walk, ActionId id) {
  s.click(id);
  if (QTest::currentTestFailed()) return;
  walk.window(QStringLiteral("after ") + s.action(id)->objectName());
}

// Approve and Dispatch ask first: the dialog walked, then its go button clicked.
void clickAndConfirm(GuiStation& s, KoreanWalk& walk, ActionId id, const char* dialog) {
  bool seen = false;
  nesy::test::when_modal(
      QString::fromLatin1(dialog),
      [&walk, dialog](QWidget* w) {
        auto* box = qobject_cast<QMessageBox*>(w);
        if (QLatin1String(dialog) == QLatin1String("approvalSummary"))
          walk.approval(QStringLiteral("dialog approvalSummary"), box);
        else
          walk.widget(QStringLiteral("dialog ") + QLatin1String(dialog), box);
        nesy::test::click_box_button(box, QMessageBox::AcceptRole);
      },
      &seen);
  click(s, walk, id);
  QVERIFY2(seen, dialog);
}

// Each menu of the menu bar opened with a click, walked (its submenus too), closed with Esc.
void walkMenus(GuiStation& s, KoreanWalk& walk, const QString& step) {
  QMenuBar* bar = s.window.menuBar();
  for (QAction* a : bar->actions()) {
    QMenu* menu = a->menu();
    if (menu == nullptr || !a->isVisible()) continue;
    QTest::mouseClick(bar, Qt::LeftButton, {}, bar->actionGeometry(a).center());
    QTRY_VERIFY2(menu->isVisible(), qPrintable(a->text()));
    walk.widget(step + QStringLiteral(" menu ") + menu->title(), menu);
    QTest::keyClick(menu, Qt::Key_Escape);
    QTRY_VERIFY(!menu->isVisible());
  }
  // The window's context menu (the docks to show) and the editors' (Qt's Undo, Copy, Paste…).
  std::unique_ptr<QMenu> docks(s.window.createPopupMenu());
  walk.widget(step + QStringLiteral(" context menu"), docks.get());
  std::unique_ptr<QMenu> goal(s.window.goalDock()->lineEdit()->createStandardContextMenu());
  walk.widget(step + QStringLiteral(" goal field's context menu"), goal.get());
  std::unique_ptr<QMenu> problem(s.window.problemPddlDock()->editor()->createStandardContextMenu());
  walk.widget(step + QStringLiteral(" problem editor's context menu"), problem.get());
}

// The dialog's standard button `which`, in its button box, clicked with the mouse.
void clickDialogButton(QWidget* dialog, QDialogButtonBox::StandardButton which) {
  for (QDialogButtonBox* box : dialog->findChildren<QDialogButtonBox*>()) {
    if (QPushButton* b = box->button(which); b != nullptr && b->isVisible()) {
      QTest::mouseClick(b, Qt::LeftButton);
      return;
    }
  }
  QFAIL("no such button");
}

// The findings, one a line in the log (a failure message is cut short), and their count.
QString report(const KoreanWalk& walk) {
  for (const QString& f : walk.findings()) qWarning().noquote() << f;
  return QStringLiteral("%1 English strings (listed above) in %2 walks of %3 strings")
      .arg(walk.findings().size())
      .arg(walk.walks())
      .arg(walk.strings());
}

}  // namespace

class TestKoreanWalk : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    // As nesyplan-operator --lang ko: the locale, NeSyPlan's translation and Qt's.
    nesy::test::GuiSuite suite;
    suite.locale = QLocale(QLocale::Korean, QLocale::SouthKorea);
    nesy::test::init_gui_suite(suite);
    QVERIFY(dir_.isValid());
    const QString missing = korean_.load();
    QVERIFY2(missing.isEmpty(), qPrintable(missing));
    QVERIFY(korean_.install());
  }

  void cleanupTestCase() { korean_.remove(); }

  // The word check catches what it is for, and lets data through.
  void checkFlagsEnglishWords() {
    using nesy::test::englishWords;
    nesy::test::DataNames names = domainNames();
    names.words << QStringLiteral("red") << QStringLiteral("t3");
    QCOMPARE(englishWords(QStringLiteral("formulate 단계 실패:")), QStringList{QStringLiteral("formulate")});
    QCOMPARE(englishWords(QStringLiteral("진단: problem PDDL")), QStringList({"problem"}));
    QCOMPARE(englishWords(QStringLiteral("plan (arms chosen at the dry run)")).size(), 7);
    QCOMPARE(englishWords(QStringLiteral("left 팔")), QStringList{QStringLiteral("left")});
    QCOMPARE(englishWords(QStringLiteral("Save")), QStringList{QStringLiteral("Save")});
    QCOMPARE(englishWords(QStringLiteral("&Quit")), QStringList{QStringLiteral("Quit")});
    QCOMPARE(englishWords(QStringLiteral("Cu&t\tCtrl+X")), QStringList{QStringLiteral("Cut")});
    QCOMPARE(englishWords(QStringLiteral("nesyplan-sim (simulated)")), QStringList{QStringLiteral("simulated")});
    QVERIFY(englishWords(QStringLiteral("계획 (팔은 모의 실행에서 정해짐)")).isEmpty());
    QVERIFY(englishWords(QStringLiteral("LLM: sim · nesyplan-sim (시뮬레이션)")).isEmpty());
    QVERIFY(englishWords(QStringLiteral("계획기: A* + LM-cut")).isEmpty());
    QVERIFY(englishWords(QStringLiteral("세션 열기(&O)…")).isEmpty());
    QVERIFY(englishWords(QStringLiteral("정식화 단계 실패 (llm.not-understood):")).isEmpty());
    QVERIFY(englishWords(QStringLiteral("열었습니다: /tmp/x/walked.nesy")).isEmpty());
    QVERIFY(englishWords(QStringLiteral("예: OPENAI_API_KEY")).isEmpty());
    QVERIFY(englishWords(QStringLiteral("두 팔을 즉시 정지합니다 (Esc).")).isEmpty());
    QVERIFY(englishWords(QStringLiteral("1280x720, 30 fps, UR5e, RTDE 30004")).isEmpty());
    QVERIFY(englishWords(QStringLiteral("구역 t3 · 블록 red"), names).isEmpty());
    QVERIFY(englishWords(QStringLiteral("(on-table red t3)"), names).isEmpty());
    QCOMPARE(englishWords(QStringLiteral("(arms chosen)"), names).size(), 2);  // not an atom of the domain
    QVERIFY(englishWords(QStringLiteral("검출 'red block' 삭제")).isEmpty());
    QCOMPARE(englishWords(QStringLiteral("시도의 attempt's 설명, 운영자 operator's 편집")).size(), 2);
  }

  // Without the translations the same walk finds the English window's words where the bar
  // says to look: the status message, the progress panel, the menus, the attempts' stages,
  // a message box's standard buttons (Qt's).
  void walkFindsEnglishWithoutTheTranslations() {
    korean_.remove();
    QStringList found;
    {
      GuiStation s(dir_.path());
      const nesy::world::Scene scene = nesy::test::shipped_scene("stack");
      QVERIFY(s.document.start(scene));
      nesy::test::show_and_settle(s.window, QSize(1280, 720));
      KoreanWalk walk(s, scene);
      ProgressWatch progress(s, walk);
      walk.window(QStringLiteral("start"));
      walkMenus(s, walk, QStringLiteral("start"));
      s.typeGoal(QString::fromLatin1(nesy::test::kStackRedGreenBlue));
      click(s, walk, ActionId::Describe);
      QTest::mouseClick(s.window.problemPddlDock()->editor()->viewport(), Qt::LeftButton);
      QTest::keyClicks(s.window.problemPddlDock()->editor(), QStringLiteral("(define"));
      nesy::test::when_modal(QStringLiteral("unsavedChangesBox"), [&walk](QWidget* box) {
        walk.widget(QStringLiteral("dialog unsavedChangesBox"), box);
        nesy::test::click_box_button(box, QMessageBox::RejectRole);
      });
      QVERIFY(!s.window.close());
      found = walk.findings();
      QVERIFY2(found.size() > 300, qPrintable(QString::number(found.size())));
    }
    QVERIFY(korean_.install());
    for (const char* what :
         {"status message: \"describe done.\"", "progressStage text: \"describe\"",
          "attemptsList cell 0,1: \"perceive\"", "menu &File", "status message: \"Ready\"", "text: \"Discard\"",
          "context menu] QAction#edit-undo text", "timeline lane: \"left arm\""})
      QVERIFY2(!found.filter(QLatin1String(what)).isEmpty(), what);
  }

  // The stack demonstration from a typed goal to "goal reached", walked after every step.
  void demonstrationInKorean() {
    GuiStation s(dir_.path());
    const nesy::world::Scene scene = nesy::test::shipped_scene("stack");
    QVERIFY(s.document.start(scene));
    nesy::test::show_and_settle(s.window, QSize(1280, 720));
    KoreanWalk walk(s, scene);
    ProgressWatch progress(s, walk);
    walk.window(QStringLiteral("start"));
    // The walk sees the window (not an empty tree) and the window is Korean.
    QVERIFY(walk.seen().contains(QStringLiteral("설명")));
    QVERIFY(walk.seen().contains(QStringLiteral("준비됨")));
    walkMenus(s, walk, QStringLiteral("start"));

    s.typeGoal(QString::fromLatin1(nesy::test::kStackRedGreenBlue));
    for (ActionId id :
         {ActionId::Describe, ActionId::Formulate, ActionId::Plan, ActionId::Translate, ActionId::DryRun}) {
      click(s, walk, id);
      QVERIFY2(s.session().attempts.back().failure.empty(), qPrintable(s.status()));
    }
    QVERIFY2(s.status() == QStringLiteral("모의 실행 단계 완료."), qPrintable(s.status()));
    QVERIFY(walk.seen().contains(QStringLiteral("왼팔")));  // the timeline's lanes, after the dry run

    // A step of the plan clicked on the timeline, then the dry run played and stopped (Esc).
    nesy::widgets::PlanTimelineView* timeline = s.window.planTimelineDock()->view();
    QVERIFY(!timeline->actions().isEmpty());
    QTest::mouseClick(timeline, Qt::LeftButton, {}, timeline->blockRect(0).center());
    walk.window(QStringLiteral("a timeline step"));
    nesy::widgets::SceneView3d* view = s.window.sceneView();
    QTest::mouseClick(view->playbackBar()->playButton(), Qt::LeftButton);
    QVERIFY(view->playing());
    QTRY_VERIFY(view->stepIndex() >= 0);
    walk.window(QStringLiteral("playing"));
    QTest::keyClick(&s.window, Qt::Key_Escape);
    QVERIFY(!view->playing());
    walk.window(QStringLiteral("playback stopped"));

    // An attempt selected: its prompt, feedback, reply, artifact, diff and diagnostics tabs.
    QTreeWidget* attempts = s.window.attemptsDock()->list();
    s.window.attemptsDock()->raise();
    QTRY_VERIFY(attempts->isVisible());
    QTreeWidgetItem* formulate = attempts->topLevelItem(1);
    QVERIFY(formulate != nullptr);
    QTest::mouseClick(attempts->viewport(), Qt::LeftButton, {}, attempts->visualItemRect(formulate).center());
    walk.window(QStringLiteral("an attempt selected"));

    clickAndConfirm(s, walk, ActionId::Approve, "approvalSummary");
    clickAndConfirm(s, walk, ActionId::Dispatch, "dispatchConfirmation");
    QVERIFY2(s.session().goal_reached, qPrintable(s.status()));
    QCOMPARE(s.status(), QStringLiteral("전송 완료: 목표에 도달했습니다."));
    QVERIFY(!s.window.cameraDock()->staleBanner()->isHidden());  // walked above, in Korean
    walkMenus(s, walk, QStringLiteral("dispatched"));

    QVERIFY2(progress.shown() >= 7, qPrintable(QString::number(progress.shown())));
    // What the walk saw, in Korean: the attempts' stages and the progress panel's, the
    // dialogs' buttons (Approve, Dispatch, Qt's Cancel), the camera's stale banner.
    for (const char* ko : {"인식", "모의 실행", "승인", "전송", "취소",
                           "이 영상은 마지막 전송으로 셀이 바뀌기 전에 찍은 것이라 지금의 셀이 아닙니다. 계획하기 전에 "
                           "설명을 실행해 다시 살펴보십시오."})
      QVERIFY2(walk.seen().contains(QString::fromUtf8(ko)), ko);
    QVERIFY2(walk.findings().isEmpty(), qPrintable(report(walk)));
  }

  // What the window says when things go wrong: a goal the model cannot read, a stage
  // stopped by the operator, a problem with an error in it (the diagnostics list's
  // severities) and the check that fails on it.
  void failuresInKorean() {
    pipeline::PipelineSettings settings;
    GuiStation s(dir_.path(),
                 nesy::test::simulated_factory(llm::FaultRates(), settings, [](std::shared_ptr<llm::Backend> inner) {
                   return std::make_shared<SlowLlm>(std::move(inner), std::chrono::milliseconds(400));
                 }));
    const nesy::world::Scene scene = nesy::test::shipped_scene("stack");
    QVERIFY(s.document.start(scene));
    nesy::test::show_and_settle(s.window, QSize(1280, 720));
    KoreanWalk walk(s, scene);
    ProgressWatch progress(s, walk);

    s.typeGoal(QStringLiteral("stack the purple block on the red one"));
    click(s, walk, ActionId::Describe);
    click(s, walk, ActionId::Formulate);
    QVERIFY2(s.status().startsWith(QStringLiteral("정식화 단계 실패 (llm.not-understood): ")), qPrintable(s.status()));

    // Stopped by the operator (Esc) while the model is asked.
    s.typeGoal(QString::fromLatin1(nesy::test::kStackRedGreenBlue));
    QTest::mouseClick(s.button(ActionId::Formulate), Qt::LeftButton);
    QTRY_VERIFY(!s.window.operatorStatusBar()->progressPanel()->isHidden());
    QTest::keyClick(&s.window, Qt::Key_Escape);
    s.waitIdle();
    walk.window(QStringLiteral("formulate stopped"));
    QVERIFY2(s.status().startsWith(QStringLiteral("운영자가 정식화 단계를 정지했습니다")), qPrintable(s.status()));
    click(s, walk, ActionId::Formulate);
    QVERIFY2(s.pipeline().problem_checked(), qPrintable(s.status()));

    // A typo in the problem: the live check's error listed, then Edit and Plan's check fails.
    QPlainTextEdit* editor = s.window.problemPddlDock()->editor();
    s.window.problemPddlDock()->raise();
    const int at = static_cast<int>(editor->toPlainText().indexOf(QStringLiteral("(on-table red")));
    QVERIFY(at >= 0);
    QTextCursor cursor(editor->document());
    cursor.setPosition(at + 13);
    editor->setTextCursor(cursor);
    editor->setFocus();
    QTest::keyClicks(editor, QStringLiteral("x"));
    QTRY_COMPARE(s.window.problemPddlDock()->findings().size(), std::size_t{1});
    QTRY_VERIFY(!s.window.problemPddlDock()->liveChecker()->isPending());
    walk.window(QStringLiteral("a typo found"));
    QVERIFY(walk.seen().contains(QStringLiteral("오류")));  // the diagnostics list's severity
    click(s, walk, ActionId::Edit);
    click(s, walk, ActionId::Plan);
    QVERIFY2(s.status().startsWith(QStringLiteral("검사 단계 실패 (")), qPrintable(s.status()));
    walkMenus(s, walk, QStringLiteral("after the failed check"));  // Undo names the edit

    QVERIFY2(walk.findings().isEmpty(), qPrintable(report(walk)));
  }

  // Each dialog an operator meets besides Approve and Dispatch: Settings… (from the Edit
  // menu), the unsaved-changes box (closing with typed, unapplied text), Open (its file
  // dialog, Cancel) and Save As (its file dialog, a name typed, Save).
  void dialogsInKorean() {
    GuiStation s(dir_.path());
    // As nesyplan-operator wires it (app/operator/main.cpp).
    QObject::connect(s.action(ActionId::Settings), &QAction::triggered, &s.window, [&s] {
      nesy::widgets::SettingsDialog dialog(s.settings, &s.window);
      dialog.exec();
    });
    const nesy::world::Scene scene = nesy::test::shipped_scene("stack");
    QVERIFY(s.document.start(scene));
    nesy::test::show_and_settle(s.window, QSize(1280, 720));
    KoreanWalk walk(s, scene);

    // Settings…, from the Edit menu: every tab's text, then Cancel.
    bool settingsSeen = false;
    nesy::test::when_modal(
        QStringLiteral("settingsDialog"),
        [&walk](QWidget* dialog) {
          walk.widget(QStringLiteral("dialog settingsDialog"), dialog);
          clickDialogButton(dialog, QDialogButtonBox::Cancel);
        },
        &settingsSeen);
    QMenuBar* bar = s.window.menuBar();
    QAction* editMenu = nullptr;
    for (QAction* a : bar->actions())
      if (a->menu() != nullptr && a->menu()->actions().contains(s.action(ActionId::Settings))) editMenu = a;
    QVERIFY(editMenu != nullptr);
    QTest::mouseClick(bar, Qt::LeftButton, {}, bar->actionGeometry(editMenu).center());
    QTRY_VERIFY(editMenu->menu()->isVisible());
    QTest::mouseClick(editMenu->menu(), Qt::LeftButton, {},
                      editMenu->menu()->actionGeometry(s.action(ActionId::Settings)).center());
    QTRY_VERIFY(settingsSeen);

    // Typed into the problem, not applied: closing asks (Save, Discard, Cancel: Qt's).
    QTest::mouseClick(s.window.problemPddlDock()->editor()->viewport(), Qt::LeftButton);
    QTest::keyClicks(s.window.problemPddlDock()->editor(), QStringLiteral("(define"));
    bool asked = false;
    nesy::test::when_modal(
        QStringLiteral("unsavedChangesBox"),
        [&walk](QWidget* box) {
          walk.widget(QStringLiteral("dialog unsavedChangesBox"), box);
          nesy::test::click_box_button(box, QMessageBox::RejectRole);
        },
        &asked);
    QVERIFY(!s.window.close());
    QVERIFY(asked);

    // Open: the unsaved box again (Discard), then the file dialog, walked and cancelled.
    bool discarded = false, openSeen = false;
    nesy::test::when_modal(
        QStringLiteral("unsavedChangesBox"),
        [](QWidget* box) { nesy::test::click_box_button(box, QMessageBox::DestructiveRole); }, &discarded);
    nesy::test::when_modal(
        QStringLiteral("openSessionDialog"),
        [&walk](QWidget* dialog) {
          QTest::qWait(200);  // the folder's listing arrives from a thread
          walk.widget(QStringLiteral("dialog openSessionDialog"), dialog);
          clickDialogButton(dialog, QDialogButtonBox::Cancel);
        },
        &openSeen);
    s.window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&s.window));
    QTest::keySequence(&s.window, QKeySequence::Open);
    QTRY_VERIFY(openSeen);
    QVERIFY(discarded);

    // Save As: the file dialog walked, a name typed, Save clicked; the window says so.
    const QString file = dir_.filePath(QStringLiteral("walked.nesy"));
    bool saveSeen = false;
    nesy::test::when_modal(
        QStringLiteral("saveSessionDialog"),
        [&walk, file](QWidget* dialog) {
          QTest::qWait(200);
          walk.widget(QStringLiteral("dialog saveSessionDialog"), dialog);
          auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
          QVERIFY(name != nullptr);
          name->clear();
          QTest::keyClicks(name, file);
          clickDialogButton(dialog, QDialogButtonBox::Save);
        },
        &saveSeen);
    s.window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&s.window));
    QTest::keySequence(&s.window, s.action(ActionId::SaveAs)->shortcut().isEmpty()
                                      ? QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)
                                      : s.action(ActionId::SaveAs)->shortcut());
    QTRY_VERIFY(saveSeen);
    QTRY_VERIFY(QFileInfo::exists(file));
    walk.window(QStringLiteral("saved"));
    QVERIFY2(walk.seen().contains(QStringLiteral("저장")), "the standard Save button is not Korean");

    QVERIFY2(walk.findings().isEmpty(), qPrintable(report(walk)));
  }

 private:
  QTemporaryDir dir_;
  nesy::test::KoreanTranslations korean_;
};

QTEST_MAIN(TestKoreanWalk)
#include "tst_gui_korean_walk.moc"
