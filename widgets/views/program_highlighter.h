#pragma once

#include <QSet>
#include <QSyntaxHighlighter>
#include <QTextCharFormat>

namespace nesy::widgets {

// Colouring for the robot program (core/script's Python subset): keywords, strings
// (triple-quoted ones across lines), # comments, numbers, and calls of the rw primitives
// and builtins core defines (the names come from core, so a new primitive is coloured too).
class ProgramHighlighter : public QSyntaxHighlighter {
  Q_OBJECT

 public:
  enum Role { Keyword, String, Comment, Number, Primitive, Builtin };

  explicit ProgramHighlighter(QTextDocument* document);

  [[nodiscard]] QTextCharFormat format(Role role) const;
  [[nodiscard]] const QSet<QString>& primitives() const { return primitives_; }

 protected:
  void highlightBlock(const QString& text) override;

 private:
  // Formats a string starting at `i` (just after its opening quotes) and returns the index
  // after its end, or -1 when a triple-quoted string continues on the next line.
  int finishString(const QString& text, int i, QChar quote, bool triple, int from);

  QTextCharFormat keyword_, string_, comment_, number_, primitive_, builtin_;
  QSet<QString> keywords_;
  QSet<QString> primitives_;
  QSet<QString> builtins_;
};

}  // namespace nesy::widgets
