#include "widgets/views/text_diff_view.h"

#include <QEvent>
#include <QTextBlock>
#include <QTextCursor>
#include <vector>

#include <dtl/dtl.hpp>

#include "widgets/views/code_font.h"

namespace nesy::widgets {

namespace {

// Lines of `text`; a trailing newline does not make an extra empty line, so "a\n" and "a"
// diff as equal line sequences.
std::vector<QString> splitLines(const QString& text) {
  std::vector<QString> lines;
  if (text.isEmpty()) return lines;
  const QStringList parts = text.split(QLatin1Char('\n'));
  lines.assign(parts.begin(), parts.end());
  if (text.endsWith(QLatin1Char('\n'))) lines.pop_back();
  return lines;
}

// `tint` mixed into the palette's base colour: visible on both light and dark bases.
QColor blend(const QColor& base, const QColor& tint, double amount) {
  return QColor::fromRgbF(static_cast<float>(base.redF() * (1 - amount) + tint.redF() * amount),
                          static_cast<float>(base.greenF() * (1 - amount) + tint.greenF() * amount),
                          static_cast<float>(base.blueF() * (1 - amount) + tint.blueF() * amount));
}

}  // namespace

TextDiffView::TextDiffView(QWidget* parent) : QPlainTextEdit(parent) {
  setObjectName(QStringLiteral("textDiffView"));
  setReadOnly(true);
  setFont(codeFont());
  setLineWrapMode(QPlainTextEdit::NoWrap);
  setUndoRedoEnabled(false);
  setToolTip(tr("Changes from the previous version: removed lines start with \"-\", added lines with \"+\"."));
  render();
}

void TextDiffView::setTexts(const QString& before, const QString& after) {
  before_ = before;
  after_ = after;
  render();
}

void TextDiffView::changeEvent(QEvent* event) {
  QPlainTextEdit::changeEvent(event);
  // The tints come from the palette: recolour when the theme changes.
  if (event->type() == QEvent::PaletteChange) render();
}

void TextDiffView::render() {
  const std::vector<QString> a = splitLines(before_);
  const std::vector<QString> b = splitLines(after_);
  dtl::Diff<QString, std::vector<QString>> diff(a, b, /*deletesFirst=*/true);
  diff.compose();

  added_ = 0;
  removed_ = 0;
  for (const auto& [line, info] : diff.getSes().getSequence()) {
    if (info.type == dtl::SES_ADD) ++added_;
    if (info.type == dtl::SES_DELETE) ++removed_;
  }

  clear();
  if (added_ + removed_ == 0) {
    setPlaceholderText(before_.isEmpty() ? tr("Nothing to compare yet.") : tr("No changes from the previous version."));
    return;
  }
  setPlaceholderText(QString());

  const QColor base = palette().color(QPalette::Base);
  QTextBlockFormat common;
  QTextBlockFormat removed;
  removed.setBackground(blend(base, QColor(220, 50, 47), 0.28));
  QTextBlockFormat addedFormat;
  addedFormat.setBackground(blend(base, QColor(60, 170, 60), 0.28));

  QTextCursor cursor(document());
  cursor.beginEditBlock();
  bool first = true;
  for (const auto& [line, info] : diff.getSes().getSequence()) {
    const QTextBlockFormat& format =
        info.type == dtl::SES_ADD ? addedFormat : (info.type == dtl::SES_DELETE ? removed : common);
    const QString prefix = info.type == dtl::SES_ADD      ? QStringLiteral("+ ")
                           : info.type == dtl::SES_DELETE ? QStringLiteral("- ")
                                                          : QStringLiteral("  ");
    if (first) {
      cursor.setBlockFormat(format);
      first = false;
    } else {
      cursor.insertBlock(format);
    }
    cursor.insertText(prefix + line);
  }
  cursor.endEditBlock();
  moveCursor(QTextCursor::Start);
}

}  // namespace nesy::widgets
