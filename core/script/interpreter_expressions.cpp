// The Expr half of the tree walk: literals, names ("Did you mean"), f-strings, attributes, comparison chains.

#include <fmt/format.h>

#include <algorithm>

#include "pddl/did_you_mean.h"
#include "script/interpreter.h"
#include "script/utf8.h"

namespace nesy::script {

namespace {
using ast::Expr;
using ast::ExprKind;
}  // namespace

Value Interpreter::eval(const Expr& e) {
  switch (e.kind) {
    case ExprKind::Name:
      return eval_name(e);
    case ExprKind::Int:
      return e.int_value;
    case ExprKind::Float:
      return e.float_value;
    case ExprKind::Bool:
      return e.int_value != 0;
    case ExprKind::None:
      return NoneType{};
    case ExprKind::Str:
      return make_string(e.text);
    case ExprKind::FString:
      return eval_fstring(e);
    case ExprKind::List:
    case ExprKind::Tuple: {
      std::vector<Value> items;
      items.reserve(e.items.size());
      for (const auto& item : e.items) items.push_back(eval(*item));
      return e.kind == ExprKind::List ? make_list(std::move(items)) : make_tuple(std::move(items));
    }
    case ExprKind::Dict: {
      DictObject* d = heap_.make<DictObject>();
      for (std::size_t i = 0; i + 1 < e.items.size(); i += 2) {
        const Value key = eval(*e.items[i]);
        const Value value = eval(*e.items[i + 1]);
        store_subscript(d, key, value);
      }
      return d;
    }
    case ExprKind::Unary: {
      const Value v = eval(*e.items[0]);
      frames_.back().line = e.line;
      return unary(e.text, v);
    }
    case ExprKind::Binary: {
      const Value a = eval(*e.items[0]);
      const Value b = eval(*e.items[1]);
      frames_.back().line = e.line;
      return binary(e.text, a, b);
    }
    case ExprKind::BoolOp: {
      Value a = eval(*e.items[0]);
      if (e.text == "and" ? !truthy(a) : truthy(a)) return a;
      return eval(*e.items[1]);
    }
    case ExprKind::Compare:
      return eval_compare(e);
    case ExprKind::Call:
      return eval_call(e);
    case ExprKind::Attribute:
      return eval_attribute(e);
    case ExprKind::Subscript: {
      const Value container = eval(*e.items[0]);
      if (e.items[1]->kind == ExprKind::Slice) return slice(container, *e.items[1]);
      const Value index = eval(*e.items[1]);
      frames_.back().line = e.line;
      return subscript(container, index);
    }
    case ExprKind::Slice:
      raise("SyntaxError", "invalid syntax");
    case ExprKind::IfExp:
      return truthy(eval(*e.items[1])) ? eval(*e.items[0]) : eval(*e.items[2]);
  }
  return NoneType{};
}

std::vector<std::string> Interpreter::visible_names() const {
  std::vector<std::string> names;
  const Frame& f = frames_.back();
  if (f.locals != nullptr) {
    for (const auto& [name, value] : *f.locals) names.push_back(name);
  }
  for (const auto& [name, value] : globals_) names.push_back(name);
  for (const auto& [name, value] : builtins_) names.push_back(name);
  std::sort(names.begin(), names.end());
  return names;
}

Value Interpreter::eval_name(const Expr& e) {
  const Frame& f = frames_.back();
  if (f.local_names != nullptr && f.local_names->count(e.text) != 0) {
    const auto it = f.locals->find(e.text);
    if (it != f.locals->end()) return it->second;
    frames_.back().line = e.line;
    raise("UnboundLocalError",
          fmt::format("cannot access local variable '{}' where it is not associated with a value", e.text));
  }
  if (const auto it = globals_.find(e.text); it != globals_.end()) return it->second;
  if (const auto it = builtins_.find(e.text); it != builtins_.end()) return it->second;
  frames_.back().line = e.line;
  const std::vector<std::string> names = visible_names();
  const std::vector<std::string_view> views(names.begin(), names.end());
  const std::string close = pddl::closest_name(e.text, views);
  raise("NameError", close.empty() ? fmt::format("name '{}' is not defined", e.text)
                                   : fmt::format("name '{}' is not defined. Did you mean: '{}'?", e.text, close));
}

Value Interpreter::eval_fstring(const Expr& e) {
  std::string out;
  std::size_t chars = 0;  // code points so far: stop building once over the budget
  for (const auto& part : e.items) {
    const std::size_t before = out.size();
    if (part->kind == ExprKind::Str) {
      out += part->text;
    } else {
      out += to_str(eval(*part));
    }
    chars += utf8::code_points(std::string_view(out).substr(before));
    if (chars > budgets_.max_string) break;
  }
  return make_string(std::move(out));
}

Value Interpreter::eval_attribute(const Expr& e) {
  const Value target = eval(*e.items[0]);
  frames_.back().line = e.line;
  const std::string& name = e.text;
  if (const auto* h = std::get_if<HandleObject*>(&target)) {
    const auto it = (*h)->attributes.find(name);
    if (it != (*h)->attributes.end()) return it->second;
    if ((*h)->type_name == "module") {
      std::vector<std::string_view> names;
      for (const auto& [n, v] : (*h)->attributes) names.push_back(n);
      std::sort(names.begin(), names.end());
      const std::string close = pddl::closest_name(name, names);
      // The module's repr is "<module 'rw'>"; its name sits between the quotes.
      const std::string module = (*h)->repr.substr(9, (*h)->repr.size() - 11);
      raise("AttributeError",
            close.empty() ? fmt::format("module '{}' has no attribute '{}'", module, name)
                          : fmt::format("module '{}' has no attribute '{}'. Did you mean: '{}'?", module, name, close));
    }
  }
  if (std::holds_alternative<ListObject*>(target) && (name == "append" || name == "copy")) {
    MethodObject* m = heap_.make<MethodObject>();
    m->self = target;
    m->name = name;
    return m;
  }
  raise("AttributeError", fmt::format("'{}' object has no attribute '{}'", type_name(target), name));
}

Value Interpreter::eval_compare(const Expr& e) {
  Value left = eval(*e.items[0]);
  for (std::size_t i = 0; i < e.ops.size(); ++i) {
    const Value right = eval(*e.items[i + 1]);
    frames_.back().line = e.line;
    const std::string& op = e.ops[i];
    bool result = false;
    if (op == "==") {
      result = equals(left, right);
    } else if (op == "!=") {
      result = !equals(left, right);
    } else if (op == "in") {
      result = contains(right, left);
    } else if (op == "not in") {
      result = !contains(right, left);
    } else if (op == "is" || op == "is not") {
      const bool same =
          left.index() == right.index() &&
          (std::holds_alternative<StrRef>(left) ? std::get<StrRef>(left) == std::get<StrRef>(right) : left == right);
      result = op == "is" ? same : !same;
    } else if (op == "<") {
      result = less(left, right, op);
    } else if (op == ">") {
      result = less(right, left, op);
    } else if (op == "<=") {
      result = !less(right, left, op);
    } else {
      result = !less(left, right, op);
    }
    if (!result) return false;
    left = right;
  }
  return true;
}

}  // namespace nesy::script
