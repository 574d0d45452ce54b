#pragma once

#include <QSyntaxHighlighter>
#include <QTextCharFormat>

namespace nesy::widgets {

// PDDL colouring for the problem and domain editors: comments, keywords (define, :init,
// and, forall, …), ?variables, type names after " - ", numbers, and parentheses coloured by
// nesting depth (carried across lines in the block state) so unbalanced ones stand out.
class PddlHighlighter : public QSyntaxHighlighter {
  Q_OBJECT

 public:
  enum Role { Keyword, Comment, Variable, Type, Number, Paren };

  explicit PddlHighlighter(QTextDocument* document);

  // The format a role is drawn with (parentheses: depth 0's), for tests and legends.
  [[nodiscard]] QTextCharFormat format(Role role) const;
  // The parentheses' format at nesting depth `depth` (0 outermost).
  [[nodiscard]] QTextCharFormat parenFormat(int depth) const;

 protected:
  void highlightBlock(const QString& text) override;

 private:
  QTextCharFormat keyword_, comment_, variable_, type_, number_;
  QList<QTextCharFormat> parens_;
};

}  // namespace nesy::widgets
