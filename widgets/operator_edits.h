#pragma once

#include <QString>
#include <QUndoCommand>
#include <functional>
#include <vector>

#include "perception/detection.h"

namespace nesy::widgets {

class PipelineController;

// The operator's edits as undoable commands (docs/operator-window.md "Undo/redo for operator edits").
// The session's history only grows: undoing an edit applies the text it replaced as a new
// operator edit, so the attempt history shows both and nothing is lost. Pushing a command
// applies it (QUndoStack::push calls redo()); `changed` runs after every apply so the
// window shows the result.
enum class EditedArtifact { Description, Problem, Program };

class ArtifactEditCommand : public QUndoCommand {
 public:
  ArtifactEditCommand(PipelineController& controller, EditedArtifact artifact, QString before, QString after,
                      std::function<void()> changed);
  void undo() override { apply(before_); }
  void redo() override { apply(after_); }

 private:
  void apply(const QString& text);

  PipelineController& controller_;
  EditedArtifact artifact_;
  QString before_, after_;
  std::function<void()> changed_;
};

// Revert to an attempt (the attempt history): its artifact becomes the current one
// (Pipeline::revert_to); undo applies the text it replaced.
class RevertCommand : public QUndoCommand {
 public:
  RevertCommand(PipelineController& controller, int attemptNumber, EditedArtifact artifact, QString before,
                std::function<void()> changed);
  void undo() override;
  void redo() override;

 private:
  PipelineController& controller_;
  int number_;
  EditedArtifact artifact_;
  QString before_;
  std::function<void()> changed_;
};

// The goal: a line of text the controller reads when the next job starts.
class GoalEditCommand : public QUndoCommand {
 public:
  GoalEditCommand(QString before, QString after, std::function<void(const QString&)> setGoal);
  void undo() override { setGoal_(before_); }
  void redo() override { setGoal_(after_); }

 private:
  QString before_, after_;
  std::function<void(const QString&)> setGoal_;
};

// The camera dock's rename or delete of a detection: the whole list before and after.
class DetectionsEditCommand : public QUndoCommand {
 public:
  DetectionsEditCommand(PipelineController& controller, std::vector<perception::Detection> before,
                        std::vector<perception::Detection> after, const QString& text, std::function<void()> changed);
  void undo() override;
  void redo() override;

 private:
  PipelineController& controller_;
  std::vector<perception::Detection> before_, after_;
  std::function<void()> changed_;
};

// An operator moving a table section (the sections dock): undo moves it back. Both
// directions were checked when the move was made, so neither is refused.
class SectionMoveCommand : public QUndoCommand {
 public:
  struct Position {
    double x = 0;
    double y = 0;
  };
  SectionMoveCommand(PipelineController& controller, QString section, Position before, Position after,
                     const QString& text, std::function<void()> changed);
  void undo() override { apply(before_); }
  void redo() override { apply(after_); }

 private:
  void apply(Position position);

  PipelineController& controller_;
  QString section_;
  Position before_, after_;
  std::function<void()> changed_;
};

}  // namespace nesy::widgets
