#include "widgets/views/program_highlighter.h"

#include <QGuiApplication>
#include <QPalette>

#include "script/rw_api.h"
#include "widgets/views/highlight_format.h"

namespace nesy::widgets {

namespace {

enum State { Normal = 0, InTripleSingle = 1, InTripleDouble = 2 };

bool isIdentStart(QChar c) {
  return c.isLetter() || c == QLatin1Char('_');
}
bool isIdentChar(QChar c) {
  return c.isLetterOrNumber() || c == QLatin1Char('_');
}

}  // namespace

ProgramHighlighter::ProgramHighlighter(QTextDocument* document) : QSyntaxHighlighter(document) {
  keyword_ = highlightFormat(QColor(0, 70, 170), QColor(110, 170, 255), /*bold=*/true);
  string_ = highlightFormat(QColor(0, 120, 40), QColor(130, 210, 130));
  comment_ = highlightFormat(QColor(100, 110, 100), QColor(140, 150, 140), false, /*italic=*/true);
  number_ = highlightFormat(QColor(170, 90, 0), QColor(240, 170, 80));
  primitive_ = highlightFormat(QColor(150, 30, 110), QColor(230, 130, 200), /*bold=*/true);
  builtin_ = highlightFormat(QColor(0, 120, 110), QColor(90, 200, 190));
  for (const char* k : {"def", "if",   "else",  "elif", "for",    "in",   "while", "return", "and",      "or",
                        "not", "True", "False", "None", "import", "from", "pass",  "break",  "continue", "is"})
    keywords_.insert(QString::fromLatin1(k));
  for (const auto& [name, signature] : script::rw_primitives()) primitives_.insert(QString::fromStdString(name));
  // core/script/builtins.cpp's names.
  for (const char* b : {"print", "len", "range", "min", "max", "abs", "round"})
    builtins_.insert(QString::fromLatin1(b));
}

QTextCharFormat ProgramHighlighter::format(Role role) const {
  switch (role) {
    case Keyword:
      return keyword_;
    case String:
      return string_;
    case Comment:
      return comment_;
    case Number:
      return number_;
    case Primitive:
      return primitive_;
    case Builtin:
      return builtin_;
  }
  return {};
}

int ProgramHighlighter::finishString(const QString& text, int i, QChar quote, bool triple, int from) {
  const int n = static_cast<int>(text.size());
  while (i < n) {
    if (text[i] == QLatin1Char('\\')) {
      i += 2;
      continue;
    }
    if (text[i] == quote) {
      if (!triple) {
        setFormat(from, i + 1 - from, string_);
        return i + 1;
      }
      if (i + 2 < n && text[i + 1] == quote && text[i + 2] == quote) {
        setFormat(from, i + 3 - from, string_);
        return i + 3;
      }
    }
    ++i;
  }
  setFormat(from, n - from, string_);
  if (triple) setCurrentBlockState(quote == QLatin1Char('\'') ? InTripleSingle : InTripleDouble);
  return triple ? -1 : n;  // an unterminated single-line string ends with its line
}

void ProgramHighlighter::highlightBlock(const QString& text) {
  setCurrentBlockState(Normal);
  const int n = static_cast<int>(text.size());
  int i = 0;
  if (previousBlockState() == InTripleSingle || previousBlockState() == InTripleDouble) {
    const QChar quote = previousBlockState() == InTripleSingle ? QLatin1Char('\'') : QLatin1Char('"');
    i = finishString(text, 0, quote, true, 0);
    if (i < 0) return;
  }
  bool afterDot = false;  // the identifier is an attribute: rw.pick_up_object
  while (i < n) {
    const QChar c = text[i];
    if (c == QLatin1Char('#')) {
      setFormat(i, n - i, comment_);
      return;
    }
    if (c == QLatin1Char('\'') || c == QLatin1Char('"')) {
      const bool triple = i + 2 < n && text[i + 1] == c && text[i + 2] == c;
      i = finishString(text, i + (triple ? 3 : 1), c, triple, i);
      if (i < 0) return;
      afterDot = false;
      continue;
    }
    if (c.isDigit() || (c == QLatin1Char('.') && i + 1 < n && text[i + 1].isDigit())) {
      int end = i;
      while (end < n &&
             (text[end].isLetterOrNumber() || text[end] == QLatin1Char('.') || text[end] == QLatin1Char('_')))
        ++end;
      setFormat(i, end - i, number_);
      i = end;
      afterDot = false;
      continue;
    }
    if (isIdentStart(c)) {
      int end = i;
      while (end < n && isIdentChar(text[end])) ++end;
      const QString word = text.mid(i, end - i);
      int next = end;
      while (next < n && text[next] == QLatin1Char(' ')) ++next;
      const bool call = next < n && text[next] == QLatin1Char('(');
      if (!afterDot && keywords_.contains(word))
        setFormat(i, end - i, keyword_);
      else if (call && primitives_.contains(word))
        setFormat(i, end - i, primitive_);
      else if (call && !afterDot && builtins_.contains(word))
        setFormat(i, end - i, builtin_);
      i = end;
      afterDot = false;
      continue;
    }
    afterDot = c == QLatin1Char('.');
    ++i;
  }
}

}  // namespace nesy::widgets
