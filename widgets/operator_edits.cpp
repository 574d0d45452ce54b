#include "widgets/operator_edits.h"

#include <QCoreApplication>
#include <utility>

#include "widgets/pipeline_controller.h"

namespace nesy::widgets {

namespace {

QString editName(EditedArtifact artifact) {
  switch (artifact) {
    case EditedArtifact::Description:
      return QCoreApplication::translate("nesy::widgets::OperatorEdits", "Edit scene description");
    case EditedArtifact::Problem:
      return QCoreApplication::translate("nesy::widgets::OperatorEdits", "Edit problem PDDL");
    case EditedArtifact::Program:
      return QCoreApplication::translate("nesy::widgets::OperatorEdits", "Edit robot program");
  }
  return {};
}

}  // namespace

ArtifactEditCommand::ArtifactEditCommand(PipelineController& controller, EditedArtifact artifact, QString before,
                                         QString after, std::function<void()> changed)
    : QUndoCommand(editName(artifact)),
      controller_(controller),
      artifact_(artifact),
      before_(std::move(before)),
      after_(std::move(after)),
      changed_(std::move(changed)) {}

void ArtifactEditCommand::apply(const QString& text) {
  switch (artifact_) {
    case EditedArtifact::Description:
      controller_.applyDescription(text);
      break;
    case EditedArtifact::Problem:
      controller_.applyProblem(text);
      break;
    case EditedArtifact::Program:
      controller_.applyProgram(text);
      break;
  }
  if (changed_) changed_();
}

RevertCommand::RevertCommand(PipelineController& controller, int attemptNumber, EditedArtifact artifact, QString before,
                             std::function<void()> changed)
    : QUndoCommand(
          QCoreApplication::translate("nesy::widgets::OperatorEdits", "Revert to attempt #%1").arg(attemptNumber)),
      controller_(controller),
      number_(attemptNumber),
      artifact_(artifact),
      before_(std::move(before)),
      changed_(std::move(changed)) {}

void RevertCommand::redo() {
  controller_.revertTo(number_);
  if (changed_) changed_();
}

void RevertCommand::undo() {
  // The same edit an ArtifactEditCommand's undo makes.
  ArtifactEditCommand(controller_, artifact_, before_, before_, changed_).undo();
}

GoalEditCommand::GoalEditCommand(QString before, QString after, std::function<void(const QString&)> setGoal)
    : QUndoCommand(QCoreApplication::translate("nesy::widgets::OperatorEdits", "Edit goal")),
      before_(std::move(before)),
      after_(std::move(after)),
      setGoal_(std::move(setGoal)) {}

DetectionsEditCommand::DetectionsEditCommand(PipelineController& controller, std::vector<perception::Detection> before,
                                             std::vector<perception::Detection> after, const QString& text,
                                             std::function<void()> changed)
    : QUndoCommand(text),
      controller_(controller),
      before_(std::move(before)),
      after_(std::move(after)),
      changed_(std::move(changed)) {}

void DetectionsEditCommand::undo() {
  controller_.applyDetections(before_);
  if (changed_) changed_();
}

void DetectionsEditCommand::redo() {
  controller_.applyDetections(after_);
  if (changed_) changed_();
}

SectionMoveCommand::SectionMoveCommand(PipelineController& controller, QString section, Position before, Position after,
                                       const QString& text, std::function<void()> changed)
    : QUndoCommand(text),
      controller_(controller),
      section_(std::move(section)),
      before_(before),
      after_(after),
      changed_(std::move(changed)) {}

void SectionMoveCommand::apply(Position position) {
  (void)controller_.applySectionPosition(section_, position.x, position.y);
  if (changed_) changed_();
}

}  // namespace nesy::widgets
