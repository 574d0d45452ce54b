#include "widgets/views/pddl_highlighter.h"

#include <QGuiApplication>
#include <QPalette>
#include <QSet>

#include "widgets/views/highlight_format.h"

namespace nesy::widgets {

namespace {

// Words that are keywords right after an opening parenthesis.
const QSet<QString>& headWords() {
  static const QSet<QString> words{QStringLiteral("define"), QStringLiteral("problem"), QStringLiteral("domain"),
                                   QStringLiteral("and"),    QStringLiteral("not"),     QStringLiteral("or"),
                                   QStringLiteral("forall"), QStringLiteral("exists"),  QStringLiteral("when"),
                                   QStringLiteral("either"), QStringLiteral("imply"),   QStringLiteral("=")};
  return words;
}

bool isBoundary(QChar c) {
  return c.isSpace() || c == QLatin1Char('(') || c == QLatin1Char(')') || c == QLatin1Char(';');
}

bool isNumber(const QString& word) {
  bool ok = false;
  word.toDouble(&ok);
  return ok && !word.isEmpty() && (word[0].isDigit() || word[0] == QLatin1Char('-') || word[0] == QLatin1Char('.'));
}

// The block state packs the parenthesis depth and the depth of an open (either …) + 1.
constexpr int kDepthBits = 16;
int packState(int depth, int eitherDepth) {
  return (eitherDepth << kDepthBits) | (depth & 0xffff);
}

}  // namespace

PddlHighlighter::PddlHighlighter(QTextDocument* document) : QSyntaxHighlighter(document) {
  keyword_ = highlightFormat(QColor(0, 70, 170), QColor(110, 170, 255), /*bold=*/true);
  comment_ = highlightFormat(QColor(100, 110, 100), QColor(140, 150, 140), false, /*italic=*/true);
  variable_ = highlightFormat(QColor(140, 40, 140), QColor(220, 140, 220));
  type_ = highlightFormat(QColor(0, 120, 110), QColor(90, 200, 190));
  number_ = highlightFormat(QColor(170, 90, 0), QColor(240, 170, 80));
  const QList<QPair<QColor, QColor>> cycle{{QColor(110, 110, 110), QColor(170, 170, 170)},
                                           {QColor(0, 110, 180), QColor(100, 180, 240)},
                                           {QColor(160, 100, 0), QColor(230, 180, 80)},
                                           {QColor(140, 40, 140), QColor(210, 140, 210)}};
  for (const auto& [light, dark] : cycle) parens_.append(highlightFormat(light, dark));
}

QTextCharFormat PddlHighlighter::format(Role role) const {
  switch (role) {
    case Keyword:
      return keyword_;
    case Comment:
      return comment_;
    case Variable:
      return variable_;
    case Type:
      return type_;
    case Number:
      return number_;
    case Paren:
      return parens_.first();
  }
  return {};
}

QTextCharFormat PddlHighlighter::parenFormat(int depth) const {
  return parens_[std::max(0, depth) % parens_.size()];
}

void PddlHighlighter::highlightBlock(const QString& text) {
  const int previous = previousBlockState();
  int depth = previous < 0 ? 0 : previous & 0xffff;
  int eitherDepth = previous < 0 ? 0 : previous >> kDepthBits;  // depth + 1 of an open (either
  bool afterOpen = false;                                       // the previous token was '('
  bool expectType = false;                                      // the previous token was a " - " separator
  const int n = static_cast<int>(text.size());
  int i = 0;
  while (i < n) {
    const QChar c = text[i];
    if (c.isSpace()) {
      ++i;
      continue;
    }
    if (c == QLatin1Char(';')) {
      setFormat(i, n - i, comment_);
      break;
    }
    if (c == QLatin1Char('(')) {
      setFormat(i, 1, parenFormat(depth));
      ++depth;
      ++i;
      afterOpen = true;
      continue;
    }
    if (c == QLatin1Char(')')) {
      depth = std::max(0, depth - 1);
      setFormat(i, 1, parenFormat(depth));
      if (eitherDepth > 0 && depth < eitherDepth) eitherDepth = 0;
      ++i;
      afterOpen = false;
      expectType = false;
      continue;
    }
    int end = i;
    while (end < n && !isBoundary(text[end])) ++end;
    const QString word = text.mid(i, end - i);
    if (word == QLatin1String("-") && i > 0 && text[i - 1].isSpace()) {
      expectType = true;  // "?x - block", "red green - block"
    } else if (word.startsWith(QLatin1Char(':'))) {
      setFormat(i, end - i, keyword_);
      expectType = false;
    } else if (word.startsWith(QLatin1Char('?'))) {
      setFormat(i, end - i, variable_);
      expectType = false;
    } else if (afterOpen && headWords().contains(word)) {
      setFormat(i, end - i, keyword_);
      if (word == QLatin1String("either")) eitherDepth = depth;
      expectType = false;
    } else if (isNumber(word)) {
      setFormat(i, end - i, number_);
      expectType = false;
    } else if (expectType || (eitherDepth > 0 && depth == eitherDepth)) {
      setFormat(i, end - i, type_);
      expectType = false;
    }
    afterOpen = false;
    i = end;
  }
  setCurrentBlockState(packState(depth, eitherDepth));
}

}  // namespace nesy::widgets
