// Calls, apart from evaluation as they own the frames: arity checks, function scopes and locals, list methods.

#include <fmt/format.h>

#include "script/arity.h"
#include "script/interpreter.h"

namespace nesy::script {

namespace {

using ast::ExprKind;
using ast::StmtKind;

// Names a def assigns: its locals, by Python's rule (assignment anywhere in the body).
void collect_targets(const ast::Expr& target, std::unordered_set<std::string>& out) {
  if (target.kind == ExprKind::Name) out.insert(target.text);
  if (target.kind == ExprKind::Tuple || target.kind == ExprKind::List) {
    for (const auto& item : target.items) collect_targets(*item, out);
  }
}
void collect_locals(const ast::Block& block, std::unordered_set<std::string>& out) {
  for (const auto& s : block) {
    switch (s->kind) {
      case StmtKind::Assign:
      case StmtKind::AugAssign:
      case StmtKind::For:
        for (const auto& t : s->targets) collect_targets(*t, out);
        break;
      case StmtKind::Def:
        out.insert(s->text);
        continue;  // a nested def's body has its own scope
      default:
        break;
    }
    collect_locals(s->body, out);
    collect_locals(s->orelse, out);
  }
}

}  // namespace

Value Interpreter::eval_call(const ast::Expr& e) {
  const Value callee = eval(*e.items[0]);
  CallArgs args;
  args.line = e.line;
  for (std::size_t i = 1; i < e.items.size(); ++i) args.positional.push_back(eval(*e.items[i]));
  for (const auto& k : e.keywords) args.keywords.emplace_back(k.name, eval(*k.value));
  frames_.back().line = e.line;
  tick();
  std::vector<std::string> keyword_names;
  for (const auto& [k, v] : args.keywords) keyword_names.push_back(k);
  if (auto* f = std::get_if<FunctionObject*>(&callee)) {
    Signature sig;
    sig.params = (*f)->def->params;
    if (auto msg = arity_error((*f)->def->text, sig, args.positional.size(), keyword_names)) raise("TypeError", *msg);
    return call_function(*f, args);
  }
  if (auto* b = std::get_if<BuiltinObject*>(&callee)) {
    if (auto msg = arity_error((*b)->name, (*b)->signature, args.positional.size(), keyword_names)) {
      raise("TypeError", *msg);
    }
    return (*b)->call(*this, args);
  }
  if (auto* m = std::get_if<MethodObject*>(&callee)) return call_method(*m, args);
  raise("TypeError", fmt::format("'{}' object is not callable", type_name(callee)));
}

const std::unordered_set<std::string>& Interpreter::locals_of(const ast::Stmt& def) {
  auto it = local_names_.find(&def);
  if (it != local_names_.end()) return it->second;
  std::unordered_set<std::string> names(def.params.begin(), def.params.end());
  collect_locals(def.body, names);
  return local_names_.emplace(&def, std::move(names)).first->second;
}

Value Interpreter::call_function(FunctionObject* f, CallArgs& args) {
  const ast::Stmt& def = *f->def;
  // frames_[0] is the module; the budget counts the program's own nested calls.
  if (static_cast<int>(frames_.size()) > budgets_.max_depth) {
    raise("RuntimeError", fmt::format("recursion depth budget exceeded ({} nested calls)", budgets_.max_depth));
  }
  std::unordered_map<std::string, Value> locals;
  for (std::size_t i = 0; i < args.positional.size(); ++i) locals[def.params[i]] = args.positional[i];
  for (auto& [k, v] : args.keywords) locals[k] = v;
  frames_.push_back(Frame{def.text, def.line, &locals, &locals_of(def)});
  return_value_ = NoneType{};
  const Flow flow = exec_block(def.body);
  Value result = flow == Flow::Return ? return_value_ : Value{NoneType{}};
  frames_.pop_back();
  return result;
}

Value Interpreter::call_method(MethodObject* m, CallArgs& args) {
  ListObject* l = std::get<ListObject*>(m->self);
  if (!args.keywords.empty()) raise("TypeError", fmt::format("list.{}() takes no keyword arguments", m->name));
  if (m->name == "append") {
    if (args.positional.size() != 1) {
      raise("TypeError", fmt::format("list.append() takes exactly one argument ({} given)", args.positional.size()));
    }
    grow(l->items.size() + 1, "list");
    l->items.push_back(args.positional[0]);
    return NoneType{};
  }
  if (!args.positional.empty()) {
    raise("TypeError", fmt::format("list.copy() takes no arguments ({} given)", args.positional.size()));
  }
  return make_list(l->items);
}

}  // namespace nesy::script
