// Streamed LLM replies in the operator window (issue 23, docs/operator-window.md "Streaming
// replies"), driven by input events only: the simulated LLM streams its answers in pieces
// 50 ms apart, and the attempt view shows the reply as it arrives, before the stage is done,
// then the recorded attempt in its place; STOP (Esc, the progress panel's Cancel) ends a
// stream at once (the time to idle is printed, not asserted); a stream that breaks off shows
// the failure, not the partial text; reasoning and unknown token counts are shown apart; the
// Settings dialog's provider presets, chosen by the keyboard, fill their fields and persist.
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScreen>
#include <QScrollBar>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QTreeWidget>
#include <chrono>
#include <thread>

#include "gui/gui_fixture.h"
#include "llm/chat.h"
#include "llm/provider.h"
#include "session/attempt_queries.h"
#include "widgets/docks/attempts_dock.h"
#include "widgets/docks/goal_dock.h"
#include "widgets/docks/plan_timeline_dock.h"
#include "widgets/models/attempts_model.h"
#include "widgets/operator_settings.h"
#include "widgets/operator_status_bar.h"
#include "widgets/progress_panel.h"
#include "widgets/settings_dialog.h"
#include "widgets/views/attempt_detail_view.h"

using nesy::test::GuiStation;
using nesy::widgets::ActionId;
using nesy::widgets::AttemptDetailView;
using nesy::widgets::AttemptsDock;
namespace llm = nesy::llm;
namespace session = nesy::session;

namespace {

constexpr double kPieceInterval = 0.05;  // seconds between the simulator's pieces

using Wrap = std::function<std::shared_ptr<llm::Backend>(std::shared_ptr<llm::Backend>)>;

// The simulated LLM streaming its replies `interval` seconds a piece.
nesy::widgets::SessionDocument::ControllerFactory streamingFactory(double interval = kPieceInterval, Wrap wrap = {}) {
  return nesy::test::simulated_factory(llm::FaultRates(), {}, std::move(wrap), [interval](llm::SimulatedConfig& c) {
    c.stream = true;
    c.stream_interval_seconds = interval;
  });
}

// The simulator's answer, as a server that returns reasoning apart and reports no usage.
class ReasoningLlm final : public llm::Backend {
 public:
  explicit ReasoningLlm(std::shared_ptr<llm::Backend> inner) : inner_(std::move(inner)) {}
  llm::Result complete(const llm::Request& request) override {
    llm::Result r = inner_->complete(request);
    if (r.ok()) {
      r.response->reasoning = "First I find the blocks on the table, then the sections they stand on.";
      r.response->usage = llm::Usage{0, 0, 0, false};
    }
    return r;
  }
  [[nodiscard]] std::string name() const override { return inner_->name(); }

 private:
  std::shared_ptr<llm::Backend> inner_;
};

// A server that streams the model's reasoning apart before the answer (vLLM's and
// DeepSeek's reasoning_content): the simulator's answer, after three pieces of thought.
class ThinkingLlm final : public llm::Backend {
 public:
  explicit ThinkingLlm(std::shared_ptr<llm::Backend> inner) : inner_(std::move(inner)) {}
  llm::Result complete(const llm::Request& request) override {
    llm::Request quiet = request;
    quiet.on_stream = nullptr;
    llm::Result r = inner_->complete(quiet);
    if (!r.ok()) return r;
    const auto start = std::chrono::steady_clock::now();
    const auto since = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    std::string thought;
    for (const char* piece : {"The camera shows three blocks. ", "Red is on green, ", "blue on red. "}) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      if (request.cancel != nullptr && request.cancel->load()) return cancelled();
      thought += piece;
      if (request.on_stream) request.on_stream({since(), {}, piece});
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    if (request.on_stream) request.on_stream({since(), r.response->text, {}});
    r.response->reasoning = thought;
    r.response->streamed = true;
    r.response->first_token_seconds = 0.2;
    return r;
  }
  [[nodiscard]] std::string name() const override { return inner_->name(); }

 private:
  static llm::Result cancelled() {
    llm::Result r;
    r.error = llm::Error{llm::kCancelled, "cancelled", 0, 1};
    return r;
  }
  std::shared_ptr<llm::Backend> inner_;
};

// A stream that breaks off: a few pieces, then a transport failure, as the HTTP backend
// reports a connection dropped mid-stream.
class BreakingLlm final : public llm::Backend {
 public:
  llm::Result complete(const llm::Request& request) override {
    const auto start = std::chrono::steady_clock::now();
    for (const char* piece : {"- The red block ", "is on section t1. ", "- The green block ", "is on "}) {
      std::this_thread::sleep_for(std::chrono::milliseconds(150));
      if (request.on_stream)
        request.on_stream({std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), piece, {}});
    }
    llm::Result r;
    r.error = llm::Error{llm::kTransportError,
                         "the stream from http://127.0.0.1:9/v1/chat/completions broke off: connection reset", 200, 1};
    return r;
  }
  [[nodiscard]] std::string name() const override { return "http"; }
};

// The last attempt of `stage` in the session.
const session::Attempt* lastOf(const GuiStation& s, const std::string& stage) {
  return session::last_attempt(s.session(), *session::parse_stage(stage));
}

AttemptsDock* dock(GuiStation& s) {
  return s.window.attemptsDock();
}
AttemptDetailView* detail(GuiStation& s) {
  return dock(s)->detailView();
}
QString shownReply(GuiStation& s) {
  return detail(s)->replyView()->toPlainText();
}

// Attempt `number`'s row, clicked with the mouse (and so selected and shown).
QTreeWidgetItem* clickRow(GuiStation& s, int number) {
  QTreeWidget* list = dock(s)->list();
  QTreeWidgetItem* row = nesy::test::attempt_row(dock(s), number);
  if (row == nullptr) return nullptr;
  dock(s)->raise();
  list->scrollToItem(row);
  QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(row).center());
  return dock(s)->selectedAttempt() == number ? row : nullptr;
}

// Until the live reply shows some text in the attempt view (the stage runs).
void waitForLiveText(GuiStation& s) {
  QTRY_VERIFY_WITH_TIMEOUT(dock(s)->hasLiveReply() && detail(s)->showsLiveReply() && !shownReply(s).isEmpty(), 20000);
  QVERIFY(s.busy());
}

}  // namespace

class TestGuiStreaming : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    nesy::test::init_gui_suite();
    QVERIFY(dir_.isValid());
  }

  // Describe and Formulate: the reply grows in the attempt view while the stage runs, then
  // the recorded attempt takes its place with the same text.
  void replyIsVisibleBeforeTheStageCompletes_data() {
    QTest::addColumn<QSize>("size");
    QTest::newRow("1600x1000") << QSize(1600, 1000);
    QTest::newRow("1280x720") << QSize(1280, 720);
  }
  void replyIsVisibleBeforeTheStageCompletes() {
    QFETCH(QSize, size);
    GuiStation s(dir_.path(), streamingFactory());
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window, size);
    s.typeGoal(QString::fromLatin1(nesy::test::kStackRedGreenBlue));

    nesy::widgets::OperatorStatusBar* bar = s.window.operatorStatusBar();
    for (const auto& [id, stage] :
         {std::pair{ActionId::Describe, "describe"}, std::pair{ActionId::Formulate, "formulate"}}) {
      s.press(id);
      waitForLiveText(s);
      if (QTest::currentTestFailed()) return;
      const QString first = shownReply(s);
      QCOMPARE(detail(s)->tabText(AttemptDetailView::ReplyTab), QStringLiteral("Reply (streaming…)"));
      QCOMPARE(detail(s)->currentIndex(), int(AttemptDetailView::ReplyTab));
      // In front: in the compact arrangement the attempts share a place with the timeline.
      QVERIFY(!dock(s)->visibleRegion().isEmpty());
      QCOMPARE(dock(s)->liveReplyItem()->text(AttemptsDock::OutcomeColumn), QStringLiteral("streaming…"));
      QCOMPARE(dock(s)->liveReplyItem()->text(AttemptsDock::StageColumn), QString::fromLatin1(stage));
      QVERIFY(dock(s)->liveReplyItem()->isSelected());
      QVERIFY(detail(s)->replyCaption()->text().contains(QStringLiteral("Not the answer")));

      // It grows while the stage still runs (the live row is there until the record comes).
      bool grew = false;
      QTRY_VERIFY_WITH_TIMEOUT((grew = grew || (dock(s)->hasLiveReply() && shownReply(s).size() > first.size() &&
                                                shownReply(s).startsWith(first))) ||
                                   !s.busy(),
                               20000);
      QVERIFY2(grew, stage);
      QVERIFY(s.busy());
      // Longer than the view: it follows the end as the reply grows.
      QScrollBar* scroll = detail(s)->replyView()->verticalScrollBar();
      QTRY_VERIFY_WITH_TIMEOUT(scroll->maximum() > 0 || !dock(s)->hasLiveReply(), 20000);
      if (dock(s)->hasLiveReply()) {
        const qsizetype longer = shownReply(s).size();
        QTRY_VERIFY_WITH_TIMEOUT(shownReply(s).size() > longer || !dock(s)->hasLiveReply(), 20000);
        if (dock(s)->hasLiveReply()) QCOMPARE(scroll->value(), scroll->maximum());
      }
      // The status bar's figures, estimated while it streams; all of the bar on screen.
      QTRY_VERIFY(bar->streamLabel()->isVisible() && bar->streamLabel()->text().contains(QStringLiteral("≈")));
      QVERIFY2(bar->streamLabel()->text().contains(QStringLiteral("first token "), Qt::CaseInsensitive),
               qPrintable(bar->streamLabel()->text()));
      QVERIFY(!bar->progressPanel()->isHidden());
      QCOMPARE(s.window.size(), size);  // the bar's fields did not widen the window
      for (QWidget* part : bar->findChildren<QWidget*>(Qt::FindDirectChildrenOnly)) {
        if (!part->isVisible()) continue;
        const QRect r(part->mapTo(&s.window, QPoint(0, 0)), part->size());
        QVERIFY2(s.window.rect().contains(r), qPrintable(part->objectName()));
      }
      const QString partial = shownReply(s);
      qInfo("%s: %lld characters shown while streaming (%s)", stage, static_cast<long long>(partial.size()),
            qPrintable(bar->streamLabel()->text()));

      s.waitIdle();
      const session::Attempt* a = lastOf(s, stage);
      QVERIFY(a != nullptr);
      QVERIFY2(a->failure.empty(), a->failure_message.c_str());
      QVERIFY(a->streamed);
      QVERIFY(!dock(s)->hasLiveReply());
      // The record took the live row's place, selected; Formulate's check follows it.
      QCOMPARE(dock(s)->selectedAttempt(), s.session().attempts.back().number);
      QVERIFY(!detail(s)->showsLiveReply());
      clickRow(s, a->number);
      QCOMPARE(detail(s)->attemptNumber(), a->number);
      QCOMPARE(shownReply(s), QString::fromStdString(a->reply));
      QVERIFY(shownReply(s).startsWith(partial));
      QCOMPARE(detail(s)->tabText(AttemptDetailView::ReplyTab), QStringLiteral("Reply"));
      QVERIFY(detail(s)->replyCaption()->text().contains(QStringLiteral("streamed: first token after")));
      // After the call the bar's rate is the server's count, no longer an estimate.
      QVERIFY(bar->streamLabel()->isVisible());
      QVERIFY2(!bar->streamLabel()->text().contains(QStringLiteral("≈")), qPrintable(bar->streamLabel()->text()));
      QVERIFY(bar->streamLabel()->text().contains(QStringLiteral("first token "), Qt::CaseInsensitive));
      QCOMPARE(dock(s)->count(), static_cast<int>(s.session().attempts.size()));
    }
    // Plan: the timeline is in front again, whatever the stream brought forward.
    s.press(ActionId::Plan);
    s.waitIdle();
    QVERIFY(s.pipeline().current_plan().has_value());
    QVERIFY(!s.window.planTimelineDock()->visibleRegion().isEmpty());
  }

  // STOP mid-stream: Esc, and the progress panel's Cancel. The window is idle again at once
  // and the attempt is recorded cancelled; the partial reply is not shown as an answer.
  void stopEndsTheStreamAtOnce_data() {
    QTest::addColumn<int>("stage");  // ActionId
    QTest::addColumn<bool>("escape");
    QTest::newRow("describe, Esc") << int(ActionId::Describe) << true;
    QTest::newRow("formulate, Esc") << int(ActionId::Formulate) << true;
    QTest::newRow("formulate, Cancel") << int(ActionId::Formulate) << false;
  }
  void stopEndsTheStreamAtOnce() {
    QFETCH(int, stage);
    QFETCH(bool, escape);
    const auto id = static_cast<ActionId>(stage);
    GuiStation s(dir_.path(), streamingFactory());
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    s.typeGoal(QString::fromLatin1(nesy::test::kStackRedGreenBlue));
    if (id == ActionId::Formulate) {
      s.press(ActionId::Describe);
      s.waitIdle();
    }
    s.press(id);
    waitForLiveText(s);
    if (QTest::currentTestFailed()) return;
    // Some way into the reply, as an operator would stop it.
    QTRY_VERIFY_WITH_TIMEOUT(shownReply(s).size() > 40 || !s.busy(), 20000);
    QVERIFY(s.busy());

    QElapsedTimer clock;
    clock.start();
    if (escape) {
      QTest::keyClick(&s.window, Qt::Key_Escape);
    } else {
      QTest::mouseClick(s.window.operatorStatusBar()->progressPanel()->cancelButton(), Qt::LeftButton);
    }
    while (s.busy() && clock.elapsed() < 10000) QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
    const qint64 idleMs = clock.elapsed();
    QVERIFY2(!s.busy(), "still busy 10 s after STOP");
    const std::string name = id == ActionId::Describe ? "describe" : "formulate";
    const session::Attempt* a = lastOf(s, name);
    QVERIFY(a != nullptr);
    qInfo("STOP during the %s stream (%s): idle after %lld ms; the attempt took %.3f s", name.c_str(),
          escape ? "Esc" : "Cancel", static_cast<long long>(idleMs), a->seconds);
    QCOMPARE(nesy::widgets::outcomeOf(*a), nesy::widgets::AttemptOutcome::Cancelled);
    QVERIFY(a->reply.empty());
    QVERIFY(!dock(s)->hasLiveReply());
    QCOMPARE(dock(s)->selectedAttempt(), a->number);
    QVERIFY(shownReply(s).isEmpty());
    QVERIFY2(detail(s)->replyView()->placeholderText().startsWith(QStringLiteral("No answer: STOP ended the call")),
             qPrintable(detail(s)->replyView()->placeholderText()));
    QVERIFY(s.window.operatorStatusBar()->progressPanel()->isHidden());
    // The session goes on: the stage runs again, whole.
    s.press(id);
    s.waitIdle();
    QVERIFY(lastOf(s, name)->failure.empty());
  }

  // A stream that breaks off is a failure: the attempt view says so, and what had arrived is
  // not passed off as the reply.
  void brokenStreamShowsTheFailure() {
    GuiStation s(dir_.path(), nesy::test::simulated_factory(llm::FaultRates(), {}, [](std::shared_ptr<llm::Backend>) {
                   return std::make_shared<BreakingLlm>();
                 }));
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    s.press(ActionId::Describe);
    waitForLiveText(s);
    if (QTest::currentTestFailed()) return;
    s.waitIdle();
    const session::Attempt* a = lastOf(s, "describe");
    QVERIFY(a != nullptr);
    QCOMPARE(a->failure, std::string(llm::kTransportError));
    QVERIFY(!dock(s)->hasLiveReply());
    QCOMPARE(dock(s)->selectedAttempt(), a->number);
    QVERIFY(shownReply(s).isEmpty());
    QVERIFY2(
        detail(s)->replyView()->placeholderText().startsWith(QStringLiteral("No answer (llm.transport): the stream")),
        qPrintable(detail(s)->replyView()->placeholderText()));
    QVERIFY2(s.window.operatorStatusBar()->currentMessage().contains(QStringLiteral("broke off")),
             qPrintable(s.window.operatorStatusBar()->currentMessage()));
  }

  // The model's reasoning in its own tab, never in the reply or the artifact; a server that
  // reports no usage: "tokens unknown", not zero.
  void reasoningAndUnknownTokens() {
    GuiStation s(dir_.path(), streamingFactory(0, [](std::shared_ptr<llm::Backend> inner) {
                   return std::make_shared<ReasoningLlm>(std::move(inner));
                 }));
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    s.press(ActionId::Describe);
    s.waitIdle();
    const session::Attempt* a = lastOf(s, "describe");
    QVERIFY(a != nullptr && a->failure.empty());
    QVERIFY(!a->tokens_reported);
    QTreeWidgetItem* row = clickRow(s, a->number);
    QVERIFY(row != nullptr);

    QCOMPARE(row->text(AttemptsDock::TokensColumn), QStringLiteral("?"));
    QVERIFY(!detail(s)->replyCaption()->isHidden());
    QVERIFY2(detail(s)->replyCaption()->text().startsWith(QStringLiteral("Tokens unknown")),
             qPrintable(detail(s)->replyCaption()->text()));
    QCOMPARE(detail(s)->tabText(AttemptDetailView::ReasoningTab), QStringLiteral("Reasoning •"));
    QCOMPARE(detail(s)->reasoningView()->toPlainText(), QString::fromStdString(a->reasoning));
    QVERIFY(!shownReply(s).contains(QStringLiteral("First I find")));
    QVERIFY(!detail(s)->artifactView()->toPlainText().contains(QStringLiteral("First I find")));
    QVERIFY(s.window.operatorStatusBar()->tokensLabel()->text().contains(QStringLiteral("+")));
    QVERIFY2(s.window.operatorStatusBar()->streamLabel()->text().startsWith(QStringLiteral("Tokens unknown")),
             qPrintable(s.window.operatorStatusBar()->streamLabel()->text()));

    // Reasoning tokens counted apart, where the server reports them.
    session::Attempt counted = *a;
    counted.tokens_reported = true;
    counted.prompt_tokens = 900;
    counted.completion_tokens = 300;
    counted.reasoning_tokens = 120;
    AttemptsDock alone;
    alone.setAttempts({counted});
    alone.selectAttempt(counted.number);
    QVERIFY2(alone.detailView()->replyCaption()->text().contains(
                 QStringLiteral("300 completion tokens, 120 of them reasoning")),
             qPrintable(alone.detailView()->replyCaption()->text()));
  }

  // Reasoning streamed apart shows in its own tab as it comes; the reply waits for the answer.
  void reasoningStreamsIntoItsOwnTab() {
    GuiStation s(dir_.path(),
                 nesy::test::simulated_factory(llm::FaultRates(), {}, [](std::shared_ptr<llm::Backend> in) {
                   return std::make_shared<ThinkingLlm>(std::move(in));
                 }));
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    s.press(ActionId::Describe);
    QTRY_VERIFY_WITH_TIMEOUT(detail(s)->showsLiveReply() && detail(s)->tabText(AttemptDetailView::ReasoningTab) ==
                                                                QStringLiteral("Reasoning (streaming…)"),
                             20000);
    QVERIFY(s.busy());
    QVERIFY(detail(s)->reasoningView()->toPlainText().startsWith(QStringLiteral("The camera shows")));
    QVERIFY(shownReply(s).isEmpty());
    QVERIFY2(detail(s)->replyView()->placeholderText().startsWith(QStringLiteral("The model is reasoning")),
             qPrintable(detail(s)->replyView()->placeholderText()));
    s.waitIdle();
    const session::Attempt* a = lastOf(s, "describe");
    QVERIFY(a != nullptr && a->failure.empty());
    QCOMPARE(detail(s)->attemptNumber(), a->number);
    QCOMPARE(detail(s)->reasoningView()->toPlainText(), QString::fromStdString(a->reasoning));
    QCOMPARE(shownReply(s), QString::fromStdString(a->reply));
    QCOMPARE(detail(s)->tabText(AttemptDetailView::ReasoningTab), QStringLiteral("Reasoning •"));
  }

  // Settings…: the provider chosen by the keyboard fills in its URL and key variable and shows
  // its row; the reasoning effort, the image detail and streaming are kept; all of it is there
  // when the dialog opens again. The dialog fits a 1280x720 screen.
  void settingsChooseAProvider() {
    QSettings store(dir_.filePath(QStringLiteral("provider.ini")), QSettings::IniFormat);
    store.clear();
    {
      nesy::widgets::SettingsDialog dialog(store);
      dialog.show();
      QVERIFY(QTest::qWaitForWindowExposed(&dialog));
      // On a 1280x720 screen under a title bar.
      const QSize shown = dialog.size().expandedTo(dialog.minimumSizeHint());
      QVERIFY2(shown.width() <= 1280 && shown.height() <= 680,
               qPrintable(QStringLiteral("%1x%2").arg(shown.width()).arg(shown.height())));
      qInfo("the Settings dialog opens at %dx%d", shown.width(), shown.height());
      auto* backend = dialog.findChild<QComboBox*>(QStringLiteral("backendCombo"));
      auto* provider = dialog.findChild<QComboBox*>(QStringLiteral("providerCombo"));
      auto* baseUrl = dialog.findChild<QLineEdit*>(QStringLiteral("baseUrlEdit"));
      auto* keyEnv = dialog.findChild<QLineEdit*>(QStringLiteral("apiKeyEnvEdit"));
      auto* row = dialog.findChild<QLabel*>(QStringLiteral("providerRowLabel"));
      auto* quirks = dialog.findChild<QLabel*>(QStringLiteral("providerQuirksLabel"));
      auto* effort = dialog.findChild<QComboBox*>(QStringLiteral("reasoningEffortCombo"));
      auto* detailCombo = dialog.findChild<QComboBox*>(QStringLiteral("imageDetailCombo"));
      auto* stream = dialog.findChild<QCheckBox*>(QStringLiteral("streamCheck"));
      QVERIFY(backend && provider && baseUrl && keyEnv && row && quirks && effort && detailCombo && stream);
      QCOMPARE(provider->currentData().toString(), QString());  // from the URL
      QCOMPARE(provider->currentText(), QStringLiteral("From the URL"));
      QVERIFY(!provider->isEnabled());  // the simulator has no provider
      QVERIFY(stream->isEnabled() && stream->isChecked());

      // Alt+B to the backend, Down to HTTP; Alt+V to the provider, Down to OpenAI.
      QTest::keyClick(&dialog, Qt::Key_B, Qt::AltModifier);
      QCOMPARE(QApplication::focusWidget(), static_cast<QWidget*>(backend));
      QTest::keyClick(backend, Qt::Key_Down);
      QCOMPARE(backend->currentData().toString(), QStringLiteral("http"));
      QVERIFY(provider->isEnabled() && effort->isEnabled() && detailCombo->isEnabled());
      QVERIFY2(row->text().startsWith(QStringLiteral("By the URL: OpenAI")), qPrintable(row->text()));
      QTest::keyClick(&dialog, Qt::Key_V, Qt::AltModifier);
      QCOMPARE(QApplication::focusWidget(), static_cast<QWidget*>(provider));
      QTest::keyClick(provider, Qt::Key_Down);
      QCOMPARE(provider->currentData().toString(), QStringLiteral("openai"));
      QCOMPARE(baseUrl->text(), QStringLiteral("https://api.openai.com/v1"));
      QCOMPARE(keyEnv->text(), QStringLiteral("OPENAI_API_KEY"));
      QVERIFY2(row->text().contains(QStringLiteral("max_completion_tokens")), qPrintable(row->text()));
      QVERIFY(row->text().contains(QStringLiteral("Authorization")));
      QVERIFY2(quirks->text().contains(QStringLiteral("refuse max_tokens")), qPrintable(quirks->text()));
      // Down again: Azure OpenAI, its key header and api-version.
      QTest::keyClick(provider, Qt::Key_Down);
      QCOMPARE(provider->currentData().toString(), QStringLiteral("azure"));
      QVERIFY(baseUrl->text().contains(QStringLiteral(".openai.azure.com/openai/deployments/")));
      QCOMPARE(keyEnv->text(), QStringLiteral("AZURE_OPENAI_API_KEY"));
      QVERIFY2(row->text().contains(QStringLiteral("'api-key' header")), qPrintable(row->text()));
      QVERIFY2(row->text().contains(QStringLiteral("api-version=")), qPrintable(row->text()));
      // The longest row, whole: its lines and the quirks' fit the room kept for them.
      QCoreApplication::sendPostedEvents();
      QCoreApplication::processEvents();
      for (QLabel* label : {row, quirks})
        QVERIFY2(label->height() >= label->heightForWidth(label->width()),
                 qPrintable(QStringLiteral("%1: %2 < %3")
                                .arg(label->objectName())
                                .arg(label->height())
                                .arg(label->heightForWidth(label->width()))));
      QCOMPARE(quirks->text(), QString::fromUtf8(llm::find_provider("azure")->quirks.data(),
                                                 static_cast<qsizetype>(llm::find_provider("azure")->quirks.size())));

      // Reasoning effort "high" and image detail "low" by typing; Alt+T turns streaming off.
      QTest::keyClick(&dialog, Qt::Key_E, Qt::AltModifier);
      QCOMPARE(QApplication::focusWidget(), static_cast<QWidget*>(effort));
      QTest::keyClicks(effort, QStringLiteral("high"));
      QCOMPARE(effort->currentData().toString(), QStringLiteral("high"));
      QTest::keyClick(&dialog, Qt::Key_D, Qt::AltModifier);
      QCOMPARE(QApplication::focusWidget(), static_cast<QWidget*>(detailCombo));
      QTest::keyClicks(detailCombo, QStringLiteral("low"));
      QCOMPARE(detailCombo->currentData().toString(), QStringLiteral("low"));
      QTest::keyClick(&dialog, Qt::Key_T, Qt::AltModifier);
      QTRY_VERIFY(!stream->isChecked());
      QVERIFY2(dialog.problems().isEmpty(), qPrintable(dialog.problems().join('\n')));
      QTest::mouseClick(dialog.okButton(), Qt::LeftButton);
      QCOMPARE(dialog.result(), int(QDialog::Accepted));
    }
    {
      nesy::widgets::SettingsDialog again(store);
      QCOMPARE(again.findChild<QComboBox*>(QStringLiteral("providerCombo"))->currentData().toString(),
               QStringLiteral("azure"));
      QCOMPARE(again.findChild<QComboBox*>(QStringLiteral("reasoningEffortCombo"))->currentData().toString(),
               QStringLiteral("high"));
      QCOMPARE(again.findChild<QComboBox*>(QStringLiteral("imageDetailCombo"))->currentData().toString(),
               QStringLiteral("low"));
      QVERIFY(!again.findChild<QCheckBox*>(QStringLiteral("streamCheck"))->isChecked());
      QVERIFY(again.findChild<QLabel*>(QStringLiteral("providerRowLabel"))
                  ->text()
                  .startsWith(QStringLiteral("key in the 'api-key' header · ")));
      // What the pipeline is built from.
      nesy::widgets::OperatorSettings loaded;
      loaded.load(store);
      QCOMPARE(loaded.parts.provider, std::string("azure"));
      QCOMPARE(loaded.parts.reasoning_effort, std::string("high"));
      QCOMPARE(loaded.parts.image_detail, std::string("low"));
      QVERIFY(!loaded.parts.stream);
      QVERIFY(nesy::pipeline::check_parts_spec(loaded.parts).empty());
      // "From the URL" again, by the keyboard: Home in the combo; the URL's preset is named.
      again.show();
      QVERIFY(QTest::qWaitForWindowExposed(&again));
      QTest::keyClick(&again, Qt::Key_V, Qt::AltModifier);
      QTest::keyClick(QApplication::focusWidget(), Qt::Key_Home);
      QCOMPARE(again.settings().parts.provider, std::string());
      QVERIFY2(again.findChild<QLabel*>(QStringLiteral("providerRowLabel"))
                   ->text()
                   .startsWith(QStringLiteral("By the URL: Azure OpenAI")),
               qPrintable(again.findChild<QLabel*>(QStringLiteral("providerRowLabel"))->text()));
    }
  }

 private:
  QTemporaryDir dir_;
};

QTEST_MAIN(TestGuiStreaming)
#include "tst_gui_streaming.moc"
