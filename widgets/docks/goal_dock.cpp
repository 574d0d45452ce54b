#include "widgets/docks/goal_dock.h"

#include <QAction>
#include <QApplication>
#include <QEvent>
#include <QHBoxLayout>
#include <QInputMethodEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QStyle>
#include <QStyleOptionFrame>
#include <QTextLayout>
#include <QToolButton>
#include <algorithm>
#include <utility>

namespace nesy::widgets {

namespace {

// QLineEdit's own margins between its frame's contents and the text.
constexpr int kHorizontalMargin = 2;
constexpr int kVerticalMargin = 1;

}  // namespace

// --- the goal field

GoalEdit::GoalEdit(QWidget* parent) : QLineEdit(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setAttribute(Qt::WA_InputMethodEnabled);
  // QLineEdit repaints only the strip where its own single line would be; the wrapped lines
  // are painted whole on every change.
  const auto changed = [this] {
    keepCursorShown();
    update();
  };
  connect(this, &QLineEdit::textChanged, this, changed);
  connect(this, &QLineEdit::cursorPositionChanged, this, changed);
  connect(this, &QLineEdit::selectionChanged, this, changed);
}

int GoalEdit::lineHeight() const {
  return std::max(1, fontMetrics().lineSpacing());
}

QSize GoalEdit::sizeHint() const {
  ensurePolished();
  const QFontMetrics metrics = fontMetrics();
  const QMargins text = textMargins(), contents = contentsMargins();
  const int h =
      kLines * lineHeight() + 2 * kVerticalMargin + text.top() + text.bottom() + contents.top() + contents.bottom();
  const int w = metrics.horizontalAdvance(QLatin1Char('x')) * 40 + 2 * kHorizontalMargin + text.left() + text.right() +
                contents.left() + contents.right();
  QStyleOptionFrame option;
  initStyleOption(&option);
  return style()->sizeFromContents(QStyle::CT_LineEdit, &option, QSize(w, h), this);
}

QSize GoalEdit::minimumSizeHint() const {
  const QSize hint = sizeHint();
  return {std::min(hint.width(), fontMetrics().horizontalAdvance(QLatin1Char('x')) * 12), hint.height()};
}

QRect GoalEdit::textArea() const {
  QStyleOptionFrame option;
  initStyleOption(&option);
  QRect area = style()->subElementRect(QStyle::SE_LineEditContents, &option, this).marginsRemoved(textMargins());
  area.adjust(kHorizontalMargin, kVerticalMargin, -kHorizontalMargin, -kVerticalMargin);
  return area;
}

QString GoalEdit::shownText() const {
  QString text = displayText();
  if (!preedit_.isEmpty()) text.insert(std::clamp(cursorPosition(), 0, static_cast<int>(text.size())), preedit_);
  return text;
}

void GoalEdit::layOut(QTextLayout& layout, const QString& text) const {
  layout.setText(text);
  layout.setFont(font());
  QTextOption option;
  option.setWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
  option.setTextDirection(layoutDirection());
  layout.setTextOption(option);
  layout.setCacheEnabled(true);
  const qreal width = std::max(1, textArea().width());
  layout.beginLayout();
  for (int i = 0;; ++i) {
    QTextLine line = layout.createLine();
    if (!line.isValid()) break;
    line.setLineWidth(width);
    line.setPosition(QPointF(0, i * lineHeight()));
  }
  layout.endLayout();
}

int GoalEdit::lineCount() const {
  const QString text = shownText();
  QTextLayout layout;
  layOut(layout, text);
  return std::max(1, layout.lineCount());
}

int GoalEdit::cursorLine() const {
  QTextLayout layout;
  layOut(layout, displayText());
  const QTextLine line = layout.lineForTextPosition(cursorPosition());
  return line.isValid() ? line.lineNumber() : 0;
}

int GoalEdit::positionAt(QPoint point) const {
  QTextLayout layout;
  layOut(layout, displayText());
  if (layout.lineCount() == 0) return 0;
  const QRect area = textArea();
  const int y = point.y() - area.top() + topLine_ * lineHeight();
  const int index = std::clamp(y / lineHeight(), 0, layout.lineCount() - 1);
  return layout.lineAt(index).xToCursor(point.x() - area.left());
}

QRect GoalEdit::wrappedCursorRect() const {
  QTextLayout layout;
  layOut(layout, shownText());
  const QRect area = textArea();
  const int position = cursorPosition() + (preedit_.isEmpty() ? 0 : preeditCursor_);
  const QTextLine line = layout.lineForTextPosition(position);
  if (!line.isValid()) return {area.topLeft(), QSize(1, lineHeight())};
  const int x = area.left() + static_cast<int>(line.cursorToX(position));
  const int y = area.top() + (line.lineNumber() - topLine_) * lineHeight();
  return {x, y, std::max(1, style()->pixelMetric(QStyle::PM_TextCursorWidth, nullptr, this)), lineHeight()};
}

void GoalEdit::keepCursorShown() {
  const int visible = std::max(1, textArea().height() / lineHeight());
  const int line = cursorLine();
  if (line < topLine_) topLine_ = line;
  if (line >= topLine_ + visible) topLine_ = line - visible + 1;
  topLine_ = std::clamp(topLine_, 0, std::max(0, lineCount() - visible));
}

void GoalEdit::moveTo(int position, bool extend) {
  if (!extend) {
    deselect();
    setCursorPosition(position);
    return;
  }
  const int cursor = cursorPosition();
  const int anchor = !hasSelectedText() ? cursor : selectionStart() == cursor ? selectionEnd() : selectionStart();
  setSelection(anchor, position - anchor);
}

QVariant GoalEdit::inputMethodQuery(Qt::InputMethodQuery query) const {
  if (query == Qt::ImCursorRectangle || query == Qt::ImAnchorRectangle) return wrappedCursorRect();
  return QLineEdit::inputMethodQuery(query);
}

void GoalEdit::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  QStyleOptionFrame option;
  initStyleOption(&option);
  style()->drawPrimitive(QStyle::PE_PanelLineEdit, &option, &painter, this);

  const QRect area = textArea();
  painter.setClipRect(area);
  const QPointF origin(area.left(), area.top() - topLine_ * lineHeight());
  const QString text = shownText();
  QTextLayout layout;
  if (text.isEmpty()) {
    if (placeholderText().isEmpty()) return;
    layOut(layout, placeholderText());
    painter.setPen(palette().color(QPalette::PlaceholderText));
    layout.draw(&painter, origin);
  } else {
    layOut(layout, text);
    QList<QTextLayout::FormatRange> formats;
    if (!preedit_.isEmpty()) {
      QTextLayout::FormatRange composing;
      composing.start = std::clamp(cursorPosition(), 0, static_cast<int>(displayText().size()));
      composing.length = static_cast<int>(preedit_.size());
      composing.format.setFontUnderline(true);
      formats.append(composing);
    } else if (hasSelectedText()) {
      QTextLayout::FormatRange selected;
      selected.start = selectionStart();
      selected.length = selectionLength();
      selected.format.setBackground(palette().brush(QPalette::Highlight));
      selected.format.setForeground(palette().brush(QPalette::HighlightedText));
      formats.append(selected);
    }
    painter.setPen(palette().color(isEnabled() ? QPalette::Active : QPalette::Disabled, QPalette::Text));
    layout.draw(&painter, origin, formats);
  }
  if (hasFocus() && !isReadOnly()) {
    // Drawn steadily: QLineEdit's blink repaints only its own strip.
    painter.setPen(palette().color(QPalette::Text));
    const int position = text.isEmpty() ? 0 : cursorPosition() + (preedit_.isEmpty() ? 0 : preeditCursor_);
    layout.drawCursor(&painter, origin, position,
                      std::max(1, style()->pixelMetric(QStyle::PM_TextCursorWidth, nullptr, this)));
  }
}

void GoalEdit::mousePressEvent(QMouseEvent* event) {
  // Left selects, middle pastes (X11) at the point; QLineEdit would place both by x alone.
  if (event->button() != Qt::LeftButton && event->button() != Qt::MiddleButton) {
    QLineEdit::mousePressEvent(event);
    return;
  }
  if (event->button() == Qt::LeftButton && doubleClicked_.isValid() &&
      doubleClicked_.elapsed() < QApplication::doubleClickInterval()) {
    doubleClicked_.invalidate();  // a triple click: the whole goal
    selectAll();
    return;
  }
  const int position = positionAt(event->position().toPoint());
  const bool extend = event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier);
  moveTo(position, extend);
  if (event->button() == Qt::LeftButton) {
    const int cursor = cursorPosition();
    anchor_ = !hasSelectedText() ? cursor : selectionStart() == cursor ? selectionEnd() : selectionStart();
  }
  event->accept();
}

void GoalEdit::mouseMoveEvent(QMouseEvent* event) {
  if (anchor_ < 0 || !(event->buttons() & Qt::LeftButton)) {
    QLineEdit::mouseMoveEvent(event);
    return;
  }
  setSelection(anchor_, positionAt(event->position().toPoint()) - anchor_);
  event->accept();
}

void GoalEdit::mouseReleaseEvent(QMouseEvent* event) {
  anchor_ = -1;
  // QLineEdit's: the X11 selection clipboard, the middle button's paste at the cursor.
  QLineEdit::mouseReleaseEvent(event);
}

void GoalEdit::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) {
    QLineEdit::mouseDoubleClickEvent(event);
    return;
  }
  // The word under the point.
  const QString text = displayText();
  const int position = positionAt(event->position().toPoint());
  int start = position, end = position;
  while (start > 0 && text.at(start - 1).isLetterOrNumber()) --start;
  while (end < text.size() && text.at(end).isLetterOrNumber()) ++end;
  if (start == end && end < text.size()) ++end;
  setSelection(start, end - start);
  doubleClicked_.start();
  event->accept();
}

void GoalEdit::keyPressEvent(QKeyEvent* event) {
  const bool vertical = event->key() == Qt::Key_Up || event->key() == Qt::Key_Down;
  const bool plain = !(event->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier));
  if (vertical && plain) {
    // Up and Down move between the wrapped lines, keeping the cursor's x.
    QTextLayout layout;
    layOut(layout, displayText());
    const QTextLine line = layout.lineForTextPosition(cursorPosition());
    const int target = line.isValid() ? line.lineNumber() + (event->key() == Qt::Key_Up ? -1 : 1) : -1;
    if (target >= 0 && target < layout.lineCount()) {
      const qreal x = line.cursorToX(cursorPosition());
      moveTo(layout.lineAt(target).xToCursor(x), event->modifiers() & Qt::ShiftModifier);
      event->accept();
      return;
    }
  }
  QLineEdit::keyPressEvent(event);
}

void GoalEdit::inputMethodEvent(QInputMethodEvent* event) {
  preedit_ = event->preeditString();
  preeditCursor_ = static_cast<int>(preedit_.size());
  for (const QInputMethodEvent::Attribute& attribute : event->attributes())
    if (attribute.type == QInputMethodEvent::Cursor)
      preeditCursor_ = std::clamp(attribute.start, 0, static_cast<int>(preedit_.size()));
  QLineEdit::inputMethodEvent(event);
  keepCursorShown();
  update();
}

void GoalEdit::focusInEvent(QFocusEvent* event) {
  QLineEdit::focusInEvent(event);
  update();
}

void GoalEdit::focusOutEvent(QFocusEvent* event) {
  QLineEdit::focusOutEvent(event);
  update();
}

void GoalEdit::resizeEvent(QResizeEvent* event) {
  QLineEdit::resizeEvent(event);
  keepCursorShown();
}

// --- the dock

GoalDock::GoalDock(QWidget* parent) : QDockWidget(tr("Goal"), parent) {
  setObjectName(QStringLiteral("goalDock"));
  auto* body = new QWidget(this);
  auto* layout = new QHBoxLayout(body);
  layout->setContentsMargins(6, 4, 6, 6);
  edit_ = new GoalEdit(body);
  edit_->setObjectName(QStringLiteral("goalEdit"));
  edit_->setPlaceholderText(tr("e.g. Stack the red block on the green block"));
  edit_->setToolTip(
      tr("What the arms should achieve, in plain words. Enter submits it and runs the next stage (Describe, then "
         "Formulate); Up and Down walk the goals given before."));
  edit_->installEventFilter(this);
  layout->addWidget(edit_, 1);
  examples_ = new QToolButton(body);
  examples_->setObjectName(QStringLiteral("goalExamplesButton"));
  examples_->setText(tr("E&xamples"));
  examples_->setToolTip(tr("Goals this scene's task catalogue knows (the paper's demonstrations)"));
  examples_->setPopupMode(QToolButton::InstantPopup);
  examples_->setMenu(new QMenu(examples_));
  examples_->setEnabled(false);
  layout->addWidget(examples_, 0, Qt::AlignTop);
  connect(edit_, &QLineEdit::returnPressed, this, &GoalDock::submit);
  setWidget(body);
}

void GoalDock::setExamples(const QStringList& goals) {
  QMenu* menu = examples_->menu();
  menu->clear();
  for (const QString& goal : goals) {
    QAction* action = menu->addAction(goal);
    connect(action, &QAction::triggered, this, [this, goal] {
      edit_->setText(goal);
      edit_->setFocus();
    });
  }
  examples_->setEnabled(!goals.isEmpty());
}

void GoalDock::submit() {
  const QString goal = edit_->text().trimmed();
  if (goal.isEmpty()) return;
  if (history_.isEmpty() || history_.last() != goal) history_.append(goal);
  while (history_.size() > kHistoryLimit) history_.removeFirst();
  historyIndex_ = -1;
  emit goalSubmitted(goal);
  emit nextStageRequested(goal);
}

void GoalDock::walkHistory(int step) {
  if (history_.isEmpty()) return;
  if (historyIndex_ < 0) {
    if (step > 0) return;  // already at the newest: the draft
    draft_ = edit_->text();
    historyIndex_ = static_cast<int>(history_.size());
  }
  const int next = historyIndex_ + step;
  if (next < 0) return;
  if (next >= history_.size()) {
    historyIndex_ = -1;
    edit_->setText(draft_);
    return;
  }
  historyIndex_ = next;
  edit_->setText(history_.at(next));
}

bool GoalDock::eventFilter(QObject* watched, QEvent* event) {
  if (watched == edit_ && event->type() == QEvent::KeyPress) {
    const auto* key = static_cast<QKeyEvent*>(event);
    if (key->key() == Qt::Key_Up || key->key() == Qt::Key_Down) {
      // Within a goal that wraps, Up and Down move between its lines (and Shift selects);
      // from its first line Up, from its last Down, walk the history.
      const bool up = key->key() == Qt::Key_Up;
      const bool withinGoal = up ? edit_->cursorLine() > 0 : edit_->cursorLine() < edit_->lineCount() - 1;
      if (withinGoal || (key->modifiers() & Qt::ShiftModifier)) return QDockWidget::eventFilter(watched, event);
      walkHistory(up ? -1 : 1);
      return true;
    }
  }
  return QDockWidget::eventFilter(watched, event);
}

}  // namespace nesy::widgets
