#pragma once

#include <QDockWidget>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QStringList>

class QTextLayout;
class QToolButton;

namespace nesy::widgets {

// The goal field: a QLineEdit — a goal is one sentence: Enter submits, there are no newlines;
// editing, selection, undo and the clipboard are QLineEdit's — whose text wraps over up to
// kLines lines, so a long goal reads whole in the window's narrow left column. Painting, the
// mouse's positions and Up/Down between the wrapped lines are this class's.
class GoalEdit : public QLineEdit {
  Q_OBJECT

 public:
  static constexpr int kLines = 3;

  explicit GoalEdit(QWidget* parent = nullptr);

  [[nodiscard]] QSize sizeHint() const override;
  [[nodiscard]] QSize minimumSizeHint() const override;
  // Where the text is laid out, in widget pixels.
  [[nodiscard]] QRect textArea() const;
  // Lines the text wraps into at the current width (1 when empty).
  [[nodiscard]] int lineCount() const;
  // The wrapped line the cursor is on (0 = first).
  [[nodiscard]] int cursorLine() const;
  // The text position under a widget point.
  [[nodiscard]] int positionAt(QPoint point) const;
  // The cursor's rectangle in widget pixels.
  [[nodiscard]] QRect wrappedCursorRect() const;

  [[nodiscard]] QVariant inputMethodQuery(Qt::InputMethodQuery query) const override;

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void inputMethodEvent(QInputMethodEvent* event) override;
  void focusInEvent(QFocusEvent* event) override;
  void focusOutEvent(QFocusEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  // Lays `text` out wrapped at the text area's width, one line every lineSpacing.
  void layOut(QTextLayout& layout, const QString& text) const;
  // The text as laid out: the display text with the input method's preedit at the cursor.
  [[nodiscard]] QString shownText() const;
  [[nodiscard]] int lineHeight() const;
  // Scrolls by whole lines so the cursor's line is shown.
  void keepCursorShown();
  // Cursor to `position`, extending the selection from its anchor when `extend`.
  void moveTo(int position, bool extend);

  int topLine_ = 0;  // the first wrapped line shown
  int anchor_ = -1;  // where a mouse selection started; -1 = no drag
  QString preedit_;  // the input method's text being composed (Hangul, …)
  int preeditCursor_ = 0;
  QElapsedTimer doubleClicked_;  // a press soon after is a triple click: select the whole goal
};

// The operator's goal in plain words ("stack the red block on the green block"). Enter
// submits it (goalSubmitted, then nextStageRequested) and adds it to the history, which Up
// and Down walk like a shell's (from the field's first or last wrapped line); the Examples
// button offers the scene's catalogued tasks (the paper's demonstrations on the shipped
// scenes).
class GoalDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit GoalDock(QWidget* parent = nullptr);

  // The goal field (a GoalEdit, wrapping over GoalEdit::kLines lines).
  [[nodiscard]] QLineEdit* lineEdit() const { return edit_; }
  [[nodiscard]] GoalEdit* goalEdit() const { return edit_; }
  [[nodiscard]] QToolButton* examplesButton() const { return examples_; }

  // Goals submitted, oldest first, without repeats in a row; at most kHistoryLimit.
  static constexpr int kHistoryLimit = 50;
  [[nodiscard]] const QStringList& history() const { return history_; }
  // The examples menu's entries; an empty list disables the button.
  void setExamples(const QStringList& goals);

 signals:
  // Enter in the field with a goal in it: the goal, trimmed (the operator controller makes
  // it an undoable edit).
  void goalSubmitted(const QString& goal);
  // Right after goalSubmitted, for the same Enter: the operator asked to go on with this
  // goal — run the next sensible stage (Describe while nothing is described, else Formulate).
  void nextStageRequested(const QString& goal);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void submit();
  void walkHistory(int step);

  GoalEdit* edit_ = nullptr;
  QToolButton* examples_ = nullptr;
  QStringList history_;
  int historyIndex_ = -1;  // -1: editing a new goal; else the history entry shown
  QString draft_;          // what was typed before walking the history
};

}  // namespace nesy::widgets
