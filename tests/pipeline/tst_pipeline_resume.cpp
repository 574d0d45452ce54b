// Pipeline::resume (a saved session reopened) and the operator's edits the window makes:
// revert to an attempt, rewrite the pending feedback, rename or delete a detection, move a
// table section.
#include <QtTest>
#include <algorithm>
#include <memory>
#include <string>

#include "session/session_file.h"
#include "support/pipeline_test_helpers.h"

using namespace nesy;
using session::Stage;

namespace {

std::shared_ptr<llm::Backend> llm_with(llm::FaultKind kind, double repair) {
  llm::SimulatedConfig c;
  c.seed = 3;
  c.rates = llm::FaultRates();
  c.rates.set(kind, 1.0);
  c.repair_probability = repair;
  return std::make_shared<llm::SimulatedBackend>(c);
}

// Through the file, as the GUI does it: what a reopened window gets.
session::Session saved_and_loaded(const session::Session& s) {
  const session::SessionLoad load = session::parse_session(session::write_session(s), "test.nesy");
  if (!load.ok()) throw std::runtime_error(load.error);
  return *load.session;
}

std::unique_ptr<pipeline::Pipeline> reopened(const pipeline::Pipeline& p, std::shared_ptr<llm::Backend> llm) {
  auto q = std::make_unique<pipeline::Pipeline>(
      test::pipeline_input("stack", "unused: the session's goal wins", std::move(llm)));
  q->resume(saved_and_loaded(p.session()));
  return q;
}

}  // namespace

class TestPipelineResume : public QObject {
  Q_OBJECT

 private slots:
  // Saved after a dry-run: the checked problem, the plan and the checked program come
  // back; the approval does not (its trajectories are not in the file); a new dry-run,
  // approval and dispatch finish the job.
  void resumesAfterDryRunAndDispatches() {
    pipeline::Pipeline p(test::pipeline_input("stack", test::kStackRedGreenBlue, test::simulated_llm(false)));
    QVERIFY(p.perceive() && p.describe() && p.formulate() && p.check() && p.plan() && p.translate() && p.check_code() &&
            p.dry_run() && p.approve("operator"));
    QVERIFY(p.dispatch_approved());
    auto q = reopened(p, test::simulated_llm(false));
    QCOMPARE(q->session().attempts, p.session().attempts);
    QCOMPARE(q->session().problem, p.session().problem);
    QCOMPARE(q->session().plan, p.session().plan);
    QCOMPARE(q->session().program, p.session().program);
    QCOMPARE(q->session().frame_png, p.session().frame_png);
    QCOMPARE(q->session().approvals, p.session().approvals);
    QCOMPARE(q->session().goal, std::string(test::kStackRedGreenBlue));
    QVERIFY(q->problem_checked());
    QVERIFY(q->current_plan().has_value());
    QCOMPARE(q->current_plan()->steps.size(), p.current_plan()->steps.size());
    QVERIFY(q->schedule().has_value());
    QVERIFY(q->perception().has_value());
    QCOMPARE(q->perception()->detections.size(), p.perception()->detections.size());
    QVERIFY(q->program_checked());
    QVERIFY(!q->dispatch_approved());
    QVERIFY(!q->dry_run_trace().has_value());
    const std::size_t before = q->session().attempts.size();
    QVERIFY(q->dry_run() && q->approve("operator") && q->dispatch());
    QCOMPARE(q->session().attempts.size(), before + 3);
    // New attempts continue the numbering and the clock.
    const session::Attempt& first_new = q->session().attempts[before];
    QCOMPARE(first_new.number, static_cast<int>(before) + 1);
    QVERIFY(first_new.started_at >= q->session().attempts[before - 1].started_at);
    QVERIFY(q->session().goal_reached);
  }

  // Saved right after a failed check: Replan is offered, with the same feedback the
  // pipeline would have sent, in the same conversation (the fix prompt quotes it).
  void resumesAFailedCheckWithItsFeedback() {
    pipeline::Pipeline p(
        test::pipeline_input("stack", test::kStackRedGreenBlue, llm_with(llm::FaultKind::UnbalancedParens, 1.0)));
    QVERIFY(p.perceive() && p.describe() && p.formulate());
    QVERIFY(!p.check());
    QCOMPARE(p.session().attempts.back().failure, std::string("problem.syntax"));
    const std::string feedback = p.pending_feedback(Stage::Formulate);
    QVERIFY(!feedback.empty());
    auto q = reopened(p, llm_with(llm::FaultKind::UnbalancedParens, 1.0));
    QCOMPARE(q->replan_stage(), std::optional<Stage>(Stage::Formulate));
    QCOMPARE(q->pending_feedback(Stage::Formulate), feedback);
    QVERIFY(!q->problem_checked());
    QVERIFY(q->formulate());
    const session::Attempt& fix = q->session().attempts.back();
    QCOMPARE(fix.round, 1);
    QCOMPARE(fix.feedback, feedback);
    QVERIFY(q->check() && q->plan());
  }

  // The operator rewrites the feedback before Replan: that text is what the model is sent.
  void pendingFeedbackIsEditable() {
    pipeline::Pipeline p(
        test::pipeline_input("stack", test::kStackRedGreenBlue, llm_with(llm::FaultKind::UnbalancedParens, 1.0)));
    QVERIFY(p.perceive() && p.describe() && p.formulate());
    QVERIFY(!p.check());
    p.set_pending_feedback(Stage::Formulate, "Line 7 lacks a closing parenthesis; count them again.");
    QVERIFY(p.formulate());
    QCOMPARE(p.session().attempts.back().feedback,
             std::string("Line 7 lacks a closing parenthesis; count them again."));
    QVERIFY(p.session().attempts.back().prompt.find("count them again") != std::string::npos);
    QVERIFY(p.pending_feedback(Stage::Translate).empty());  // that loop has not started
  }

  // Revert: an earlier problem comes back as an operator edit; what followed is invalidated.
  void revertRestoresAnEarlierArtifact() {
    pipeline::Pipeline p(
        test::pipeline_input("stack", test::kStackRedGreenBlue, llm_with(llm::FaultKind::UnbalancedParens, 1.0)));
    QVERIFY(p.perceive() && p.describe() && p.formulate());
    const int broken = p.session().attempts.back().number;
    const std::string broken_text = p.session().problem;
    QVERIFY(!p.check());
    QVERIFY(p.formulate() && p.check());
    QVERIFY(p.problem_checked());
    QVERIFY(p.revert_to(broken));
    QCOMPARE(p.session().problem, broken_text);
    QVERIFY(p.session().attempts.back().edited_by_operator);
    QCOMPARE(p.session().attempts.back().stage, nesy::session::Stage::Formulate);
    QVERIFY(!p.problem_checked());
    // Attempts without one of the three artifacts cannot be reverted to.
    const auto check = std::find_if(p.session().attempts.begin(), p.session().attempts.end(),
                                    [](const session::Attempt& a) { return a.stage == nesy::session::Stage::Check; });
    QVERIFY(!p.revert_to(check->number));
    QVERIFY(!p.revert_to(0));
    QVERIFY(!p.revert_to(1000));
  }

  // Deleting the detection of a block: its atoms go, the edit is an attempt, the problem
  // must be checked again — and now disagrees with what the camera is said to see.
  void detectionEditsRederiveAtoms() {
    pipeline::Pipeline p(test::pipeline_input("stack", test::kStackRedGreenBlue, test::simulated_llm(false)));
    QVERIFY(!p.set_detections({}));  // nothing perceived yet
    QVERIFY(p.perceive() && p.describe() && p.formulate() && p.check());
    std::vector<perception::Detection> detections = p.perception()->detections;
    const auto red = std::find_if(detections.begin(), detections.end(),
                                  [](const perception::Detection& d) { return d.colour == "red"; });
    QVERIFY(red != detections.end());
    detections.erase(red);
    const std::size_t atoms = p.perception()->atoms.atoms.size();
    QVERIFY(p.set_detections(detections));
    QVERIFY(p.perception()->atoms.atoms.size() < atoms);
    QVERIFY(p.session().attempts.back().edited_by_operator);
    QCOMPARE(p.session().attempts.back().stage, nesy::session::Stage::Perceive);
    QVERIFY(!p.problem_checked());
    // Saved and reopened: the edit stands (the camera's own detections do not come back),
    // each kept detection with its mask again.
    QVERIFY(p.session().edited_detections.has_value());
    auto q = reopened(p, test::simulated_llm(false));
    QCOMPARE(q->perception()->detections.size(), detections.size());
    QCOMPARE(q->perception()->atoms.atoms.size(), p.perception()->atoms.atoms.size());
    for (std::size_t i = 0; i < detections.size(); ++i) {
      QCOMPARE(q->perception()->detections[i].label, detections[i].label);
      QCOMPARE(q->perception()->detections[i].mask.empty(), detections[i].mask.empty());
      if (!detections[i].mask.empty())
        QCOMPARE(cv::countNonZero(q->perception()->detections[i].mask != detections[i].mask), 0);
    }
    QVERIFY(!p.check());
    QCOMPARE(p.session().attempts.back().failure, std::string("problem.semantic.perception-mismatch"));
    QVERIFY(!q->check());
    QCOMPARE(q->session().attempts.back().failure, std::string("problem.semantic.perception-mismatch"));
    // A new look replaces the edit.
    QVERIFY(q->perceive());
    QVERIFY(!q->session().edited_detections.has_value());
    QCOMPARE(q->perception()->detections.size(), detections.size() + 1);
  }

  // Moving the section the tower stands on: refused where it may not go; else the cell
  // changes everywhere, the tower moves with it, what followed perception is invalidated,
  // the motion planner plans to the new place, and the file carries the moved section.
  void sectionMovesChangeTheCellEverywhere() {
    pipeline::Pipeline p(test::pipeline_input("stack", test::kStackRedGreenBlue, test::simulated_llm(false)));
    QVERIFY(p.perceive() && p.describe() && p.formulate() && p.check() && p.plan() && p.translate() && p.check_code() &&
            p.dry_run());
    const world::Block& base =
        *std::find_if(p.world().blocks.begin(), p.world().blocks.end(),
                      [](const world::Block& b) { return b.on.kind == world::Support::Kind::Table; });
    const std::string section = base.on.id;
    const std::string block = base.id;
    const world::Pose was = p.world().cell.section(section)->pose;
    const std::size_t attempts = p.session().attempts.size();

    // Refused: onto another section. Nothing changes.
    const world::TableSection& other = *std::find_if(p.world().cell.sections.begin(), p.world().cell.sections.end(),
                                                     [&](const world::TableSection& s) { return s.id != section; });
    const world::Issues refused = p.set_section_position(section, other.pose.position.x, other.pose.position.y);
    QVERIFY(!refused.empty());
    QCOMPARE(refused.front().code, std::string("world.section-overlap"));
    QCOMPARE(p.session().attempts.size(), attempts);
    QCOMPARE(p.world().cell.section(section)->pose, was);
    QVERIFY(p.dry_run_trace().has_value());

    // 2 cm towards the front.
    const double x = was.position.x - 0.02, y = was.position.y;
    QVERIFY(p.set_section_position(section, x, y).empty());
    QCOMPARE(p.world().cell.section(section)->pose.position.x, x);
    QCOMPARE(p.session().scene.world.cell, p.world().cell);
    const std::optional<world::Pose> moved = world::pose_of(p.world(), block);
    QVERIFY(moved.has_value());
    QCOMPARE(moved->position.x, x);
    const session::Attempt& edit = p.session().attempts.back();
    QCOMPARE(edit.stage, nesy::session::Stage::Perceive);
    QVERIFY(edit.edited_by_operator);
    QVERIFY2(edit.artifact.find("moved " + section) != std::string::npos, edit.artifact.c_str());
    QVERIFY(!p.problem_checked());
    QVERIFY(!p.dry_run_trace().has_value());

    // The same problem checks against the moved cell; the dry run's motion goes there.
    QVERIFY(p.check() && p.plan() && p.check_code() && p.dry_run());
    // Saved and reopened: the moved section comes back.
    auto q = reopened(p, test::simulated_llm(false));
    QCOMPARE(q->world().cell.section(section)->pose.position.x, x);
    QCOMPARE(q->session().scene, p.session().scene);
    QVERIFY(q->dry_run() && q->approve("operator") && q->dispatch());
    QVERIFY(q->session().goal_reached);
  }
};

QTEST_GUILESS_MAIN(TestPipelineResume)
#include "tst_pipeline_resume.moc"
