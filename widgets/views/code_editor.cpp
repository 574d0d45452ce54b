#include "widgets/views/code_editor.h"

#include <QHash>
#include <QHelpEvent>
#include <QPainter>
#include <QScrollBar>
#include <QTextBlock>
#include <QToolTip>
#include <algorithm>

#include "widgets/views/code_font.h"

namespace nesy::widgets {

// The gutter is a plain child widget painted by the editor, which knows the block geometry.
class CodeEditorGutter : public QWidget {
 public:
  explicit CodeEditorGutter(CodeEditor* editor) : QWidget(editor), editor_(editor) {
    setObjectName(QStringLiteral("lineNumberArea"));
  }
  [[nodiscard]] QSize sizeHint() const override { return {editor_->lineNumberAreaWidth(), 0}; }

 protected:
  void paintEvent(QPaintEvent* event) override { editor_->paintGutter(event); }

 private:
  CodeEditor* editor_;
};

namespace {

constexpr int kGutterMarkerWidth = 8;  // the severity / failing-line marker left of the numbers

bool isTokenBoundary(QChar c) {
  return c.isSpace() || c == QLatin1Char('(') || c == QLatin1Char(')') || c == QLatin1Char(';') ||
         c == QLatin1Char(',') || c == QLatin1Char(':') || c == QLatin1Char('[') || c == QLatin1Char(']');
}

int severityRank(const QString& severity) {
  if (severity == QLatin1String("error")) return 2;
  if (severity == QLatin1String("warning")) return 1;
  return 0;
}

// A 1-based UTF-8 byte column of `line` as a 1-based QString column.
int utf16Column(const QString& line, int byteColumn) {
  if (byteColumn <= 1) return byteColumn;
  const QByteArray bytes = line.toUtf8();
  const int n = std::min<int>(byteColumn - 1, static_cast<int>(bytes.size()));
  return static_cast<int>(QString::fromUtf8(bytes.left(n)).size()) + 1 + std::max(0, byteColumn - 1 - n);
}

}  // namespace

CodeEditor::CodeEditor(QWidget* parent) : QPlainTextEdit(parent) {
  setFont(codeFont());
  setLineWrapMode(QPlainTextEdit::NoWrap);
  gutter_ = new CodeEditorGutter(this);
  connect(this, &QPlainTextEdit::blockCountChanged, this, &CodeEditor::updateGutterWidth);
  connect(this, &QPlainTextEdit::updateRequest, this, &CodeEditor::updateGutter);
  // The gutter shows the cursor's line number in bold.
  connect(this, &QPlainTextEdit::cursorPositionChanged, gutter_, qOverload<>(&QWidget::update));
  updateGutterWidth();
}

CodeEditor::Mark CodeEditor::markFromDiagnostic(const session::Diagnostic& d, const QString& text) {
  Mark m{.line = d.line,
         .column = d.column,
         .endLine = d.end_line,
         .endColumn = d.end_column,
         .severity = QString::fromStdString(d.severity),
         .code = QString::fromStdString(d.code),
         .message = QString::fromStdString(d.message),
         .hint = QString::fromStdString(d.hint)};
  if (!text.isEmpty()) {
    const QStringList lines = text.split(QLatin1Char('\n'));
    auto lineText = [&](int line) { return line >= 1 && line <= lines.size() ? lines[line - 1] : QString(); };
    m.column = utf16Column(lineText(m.line), m.column);
    m.endColumn = utf16Column(lineText(m.endLine), m.endColumn);
  }
  return m;
}

int CodeEditor::lineNumberAreaWidth() const {
  int digits = 1;
  for (int n = std::max(1, blockCount()); n >= 10; n /= 10) ++digits;
  digits = std::max(digits, 2);
  return kGutterMarkerWidth + 6 + fontMetrics().horizontalAdvance(QLatin1Char('9')) * digits;
}

void CodeEditor::updateGutterWidth() {
  setViewportMargins(lineNumberAreaWidth(), 0, 0, 0);
}

void CodeEditor::updateGutter(const QRect& rect, int dy) {
  if (dy != 0)
    gutter_->scroll(0, dy);
  else
    gutter_->update(0, rect.y(), gutter_->width(), rect.height());
  if (rect.contains(viewport()->rect())) updateGutterWidth();
}

void CodeEditor::resizeEvent(QResizeEvent* event) {
  QPlainTextEdit::resizeEvent(event);
  const QRect r = contentsRect();
  gutter_->setGeometry(QRect(r.left(), r.top(), lineNumberAreaWidth(), r.height()));
}

void CodeEditor::changeEvent(QEvent* event) {
  QPlainTextEdit::changeEvent(event);
  if (event->type() == QEvent::PaletteChange || event->type() == QEvent::FontChange) {
    updateGutterWidth();
    rebuildMarkSelections();
  }
}

void CodeEditor::paintGutter(QPaintEvent* event) {
  QPainter painter(gutter_);
  const QPalette pal = palette();
  painter.fillRect(event->rect(), pal.color(QPalette::AlternateBase));

  // The worst severity on each line, for the marker.
  QHash<int, int> worst;
  for (const Mark& m : marks_) worst[m.line] = std::max(worst.value(m.line, -1), severityRank(m.severity));

  QTextBlock block = firstVisibleBlock();
  int top = qRound(blockBoundingGeometry(block).translated(contentOffset()).top());
  int bottom = top + qRound(blockBoundingRect(block).height());
  const int lineHeight = fontMetrics().height();
  while (block.isValid() && top <= event->rect().bottom()) {
    const int line = block.blockNumber() + 1;
    if (block.isVisible() && bottom >= event->rect().top()) {
      if (line == failingLine_) {
        painter.setPen(Qt::NoPen);
        painter.setBrush(severityColor(QStringLiteral("error")));
        const int d = std::min(kGutterMarkerWidth, lineHeight) - 2;
        painter.drawEllipse(QRect(2, top + (lineHeight - d) / 2, d, d));
      } else if (worst.contains(line)) {
        const QString severity = worst[line] == 2   ? QStringLiteral("error")
                                 : worst[line] == 1 ? QStringLiteral("warning")
                                                    : QStringLiteral("note");
        painter.fillRect(QRect(2, top + 1, 3, lineHeight - 2), severityColor(severity));
      }
      QFont f = font();
      f.setBold(line == currentLine_ || line == textCursor().blockNumber() + 1);
      painter.setFont(f);
      painter.setPen(pal.color(QPalette::PlaceholderText));
      painter.drawText(kGutterMarkerWidth, top, gutter_->width() - kGutterMarkerWidth - 4, lineHeight,
                       Qt::AlignRight | Qt::AlignVCenter, QString::number(line));
    }
    block = block.next();
    top = bottom;
    bottom = top + qRound(blockBoundingRect(block).height());
  }
}

QColor CodeEditor::severityColor(const QString& severity) const {
  if (severity == QLatin1String("error")) return QColor(220, 50, 47);
  if (severity == QLatin1String("warning")) return QColor(230, 150, 0);
  return palette().color(QPalette::Link);
}

QTextCursor CodeEditor::rangeCursor(const Mark& m) const {
  QTextDocument* doc = document();
  const int lastLine = doc->blockCount();
  const QTextBlock block = doc->findBlockByNumber(std::clamp(m.line, 1, lastLine) - 1);
  QTextCursor cursor(block);
  const QString text = block.text();
  if (m.column <= 0) {  // the whole line
    cursor.movePosition(QTextCursor::EndOfBlock, QTextCursor::KeepAnchor);
    if (!cursor.hasSelection() && !text.isEmpty()) cursor.movePosition(QTextCursor::EndOfBlock);
    return cursor;
  }
  int start = std::clamp(m.column - 1, 0, static_cast<int>(text.size()));
  const bool hasEnd = m.endLine > 0 && (m.endLine > m.line || (m.endLine == m.line && m.endColumn > m.column));
  if (hasEnd) {
    // A range over several lines (an unclosed parenthesis runs to the end of the file) is
    // underlined on its first line only: a whole file wavy-underlined says nothing.
    const bool oneLine = m.endLine == m.line;
    const int endIndex =
        oneLine ? std::clamp(m.endColumn - 1, 0, static_cast<int>(text.size())) : static_cast<int>(text.size());
    cursor.setPosition(block.position() + start);
    cursor.setPosition(block.position() + endIndex, QTextCursor::KeepAnchor);
    if (cursor.hasSelection()) return cursor;
  }
  // The token at the column: a parenthesis alone, else up to the next boundary. Past the
  // end of the line (an unexpected end of input) the last character is marked instead.
  if (start >= text.size() && !text.isEmpty()) start = static_cast<int>(text.size()) - 1;
  int end = start;
  if (end < text.size()) {
    if (isTokenBoundary(text[end]) && !text[end].isSpace()) {
      ++end;
    } else {
      while (end < text.size() && !isTokenBoundary(text[end])) ++end;
      if (end == start) ++end;
    }
  }
  cursor.setPosition(block.position() + start);
  cursor.setPosition(block.position() + end, QTextCursor::KeepAnchor);
  return cursor;
}

void CodeEditor::setMarks(QList<Mark> marks) {
  marks_ = std::move(marks);
  rebuildMarkSelections();
  gutter_->update();
}

void CodeEditor::rebuildMarkSelections() {
  markSelections_.clear();
  for (const Mark& m : marks_) {
    QTextEdit::ExtraSelection selection;
    selection.cursor = rangeCursor(m);
    selection.format.setUnderlineStyle(QTextCharFormat::WaveUnderline);
    selection.format.setUnderlineColor(severityColor(m.severity));
    markSelections_.append(selection);
  }
  applyExtraSelections();
}

void CodeEditor::applyExtraSelections() {
  QList<QTextEdit::ExtraSelection> all;
  const QColor base = palette().color(QPalette::Base);
  auto lineSelection = [&](int line, const QColor& tint) {
    QTextEdit::ExtraSelection s;
    const QTextBlock block = document()->findBlockByNumber(line - 1);
    s.cursor = QTextCursor(block);
    QColor c = tint;
    c.setAlphaF(base.lightness() < 128 ? 0.35f : 0.22f);
    s.format.setBackground(c);
    s.format.setProperty(QTextFormat::FullWidthSelection, true);
    return s;
  };
  if (currentLine_ > 0 && currentLine_ <= blockCount())
    all.append(lineSelection(currentLine_, palette().color(QPalette::Highlight)));
  if (failingLine_ > 0 && failingLine_ <= blockCount())
    all.append(lineSelection(failingLine_, severityColor(QStringLiteral("error"))));
  all.append(markSelections_);
  setExtraSelections(all);
}

void CodeEditor::scrollLineIntoView(int line) {
  const QTextBlock block = document()->findBlockByNumber(line - 1);
  if (!block.isValid()) return;
  const QRectF geometry = blockBoundingGeometry(block).translated(contentOffset());
  if (geometry.top() >= 0 && geometry.bottom() <= viewport()->height()) return;
  // Without wrapping the vertical scroll bar counts lines: centre the block.
  const int visibleLines = std::max(1, viewport()->height() / std::max(1, fontMetrics().height()));
  verticalScrollBar()->setValue(block.firstLineNumber() - visibleLines / 2);
}

void CodeEditor::setCurrentLine(int line) {
  currentLine_ = std::max(0, line);
  if (currentLine_ > 0) scrollLineIntoView(currentLine_);
  applyExtraSelections();
  gutter_->update();
}

void CodeEditor::setFailingLine(int line) {
  failingLine_ = std::max(0, line);
  if (failingLine_ > 0) scrollLineIntoView(failingLine_);
  applyExtraSelections();
  gutter_->update();
}

void CodeEditor::goTo(int line, int column) {
  const QTextBlock block = document()->findBlockByNumber(std::clamp(line, 1, std::max(1, blockCount())) - 1);
  QTextCursor cursor(block);
  cursor.setPosition(block.position() + std::clamp(column - 1, 0, static_cast<int>(block.text().size())));
  setTextCursor(cursor);
  centerCursor();
  setFocus(Qt::OtherFocusReason);
}

QString CodeEditor::markToolTipAt(const QPoint& viewportPos) const {
  const QTextCursor at = cursorForPosition(viewportPos);
  // cursorForPosition snaps to the nearest boundary, also far right of a line's end: only
  // count positions within a character's width of the text.
  if (std::abs(cursorRect(at).center().x() - viewportPos.x()) > fontMetrics().horizontalAdvance(QLatin1Char('M')))
    return {};
  const int pos = at.position();
  QStringList parts;
  for (int i = 0; i < markSelections_.size(); ++i) {
    const QTextCursor& c = markSelections_[i].cursor;
    if (pos < c.selectionStart() || pos > c.selectionEnd()) continue;
    const Mark& m = marks_[i];
    QString text = m.code.isEmpty() ? tr("%1: %2").arg(m.severity, m.message)
                                    : tr("%1: %2 [%3]").arg(m.severity, m.message, m.code);
    if (!m.hint.isEmpty()) text += QLatin1Char('\n') + tr("Hint: %1").arg(m.hint);
    parts.append(text);
  }
  return parts.join(QStringLiteral("\n\n"));
}

bool CodeEditor::viewportEvent(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    const QString text = markToolTipAt(help->pos());
    if (text.isEmpty()) {
      QToolTip::hideText();
      event->ignore();
    } else {
      QToolTip::showText(help->globalPos(), text, viewport());
    }
    return true;
  }
  return QPlainTextEdit::viewportEvent(event);
}

}  // namespace nesy::widgets
