#pragma once

// The syntax tree of a robot program. One node type per category (expression, statement)
// with a kind tag keeps the tree-walker a pair of switches; every node knows its line.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace nesy::script::ast {

struct Expr;
struct Stmt;
using ExprPtr = std::unique_ptr<Expr>;
using StmtPtr = std::unique_ptr<Stmt>;
using Block = std::vector<StmtPtr>;

enum class ExprKind {
  Name,     // text
  Int,      // int_value
  Float,    // float_value
  Str,      // text
  FString,  // items: Str pieces and expressions, concatenated with str()
  Bool,     // int_value 0/1
  None,
  List,       // items
  Tuple,      // items
  Dict,       // items: key, value, key, value, ...
  Unary,      // text: "-", "+", "not"; items[0]
  Binary,     // text: "+", "-", "*", "/", "//", "%", "**"; items[0], items[1]
  BoolOp,     // text: "and", "or"; items (two)
  Compare,    // items: operands; ops: "<", "==", "in", "not in", "is", "is not", ...
  Call,       // items[0]: callee, then positional arguments; keywords
  Attribute,  // items[0] . text
  Subscript,  // items[0] [ items[1] ]
  Slice,      // items: lower, upper, step (each may be null)
  IfExp,      // items: body, test, orelse
};

struct Keyword {
  std::string name;
  ExprPtr value;
  int line = 0;
};

struct Expr {
  ExprKind kind = ExprKind::None;
  int line = 0;
  int column = 0;
  int depth = 1;  // of the subtree: the parser bounds it, so evaluating cannot overflow the stack
  std::string text;
  std::int64_t int_value = 0;
  double float_value = 0;
  std::vector<ExprPtr> items;
  std::vector<std::string> ops;
  std::vector<Keyword> keywords;
};

enum class StmtKind {
  Expr,       // value
  Assign,     // targets (a = b = value), value
  AugAssign,  // targets[0], text: the operator without '=', value
  If,         // test, body, orelse
  While,      // test, body
  For,        // targets[0], value: the iterable, body
  Def,        // text: name, params, body
  Return,     // value (may be null)
  Pass,
  Break,
  Continue,
};

struct Stmt {
  StmtKind kind = StmtKind::Pass;
  int line = 0;
  std::string text;
  std::vector<ExprPtr> targets;
  ExprPtr value;
  ExprPtr test;
  Block body;
  Block orelse;
  std::vector<std::string> params;
};

struct Module {
  Block body;
};

}  // namespace nesy::script::ast
