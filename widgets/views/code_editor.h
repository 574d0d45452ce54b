#pragma once

#include <QList>
#include <QPlainTextEdit>
#include <QString>
#include <QTextEdit>

#include "session/session.h"

namespace nesy::widgets {

// The editor of every text artifact (problem PDDL, domain, robot program): a line-number
// gutter, wavy underlines over the diagnostics' ranges with their message as hover text,
// "jump to" for the diagnostics list, a highlighted current line (the running program line,
// the 3D playback's step) and a failing line (where the program stopped).
class CodeEditor : public QPlainTextEdit {
  Q_OBJECT

 public:
  // One diagnostic's place in the text. Lines and columns are 1-based and count QString
  // characters; the range is [line:column, endLine:endColumn). endLine/endColumn 0 (or an
  // empty range) underlines the token at line:column; column 0 the whole line.
  struct Mark {
    int line = 0;
    int column = 0;
    int endLine = 0;
    int endColumn = 0;
    QString severity;  // "error", "warning", "note"
    QString code;
    QString message;
    QString hint;
    friend bool operator==(const Mark&, const Mark&) = default;
  };

  explicit CodeEditor(QWidget* parent = nullptr);

  // A core diagnostic as a mark. Core counts columns in UTF-8 bytes; given the text the
  // diagnostic is about, they are converted to QString columns (identical for ASCII).
  [[nodiscard]] static Mark markFromDiagnostic(const session::Diagnostic& diagnostic, const QString& text = {});

  void setMarks(QList<Mark> marks);
  void clearMarks() { setMarks({}); }
  [[nodiscard]] const QList<Mark>& marks() const { return marks_; }
  // The underline selections, one per mark in marks() order (their cursors follow edits).
  [[nodiscard]] const QList<QTextEdit::ExtraSelection>& markSelections() const { return markSelections_; }
  // The hover text at a viewport position, "" when no mark is under it.
  [[nodiscard]] QString markToolTipAt(const QPoint& viewportPos) const;

  // Moves the cursor to line:column (1-based, clamped), centres it and takes the focus.
  void goTo(int line, int column = 1);

  // 0 clears. The current line is scrolled into view without moving the text cursor.
  void setCurrentLine(int line);
  [[nodiscard]] int currentLine() const { return currentLine_; }
  void setFailingLine(int line);
  [[nodiscard]] int failingLine() const { return failingLine_; }

  [[nodiscard]] QWidget* lineNumberArea() const { return gutter_; }
  [[nodiscard]] int lineNumberAreaWidth() const;

 protected:
  void resizeEvent(QResizeEvent* event) override;
  bool viewportEvent(QEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  friend class CodeEditorGutter;
  void paintGutter(QPaintEvent* event);
  void updateGutterWidth();
  void updateGutter(const QRect& rect, int dy);
  void rebuildMarkSelections();
  void applyExtraSelections();
  void scrollLineIntoView(int line);
  [[nodiscard]] QTextCursor rangeCursor(const Mark& mark) const;
  [[nodiscard]] QColor severityColor(const QString& severity) const;

  QWidget* gutter_ = nullptr;
  QList<Mark> marks_;
  QList<QTextEdit::ExtraSelection> markSelections_;
  int currentLine_ = 0;
  int failingLine_ = 0;
};

}  // namespace nesy::widgets
