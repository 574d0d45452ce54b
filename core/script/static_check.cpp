#include "script/static_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <unordered_set>

#include "pddl/did_you_mean.h"
#include "script/arity.h"
#include "script/interpreter.h"
#include "script/parser.h"
#include "script/rw_api.h"
#include "world/cell.h"

namespace nesy::script {

namespace {

using ast::Expr;
using ast::ExprKind;
using ast::Stmt;
using ast::StmtKind;
using Names = std::set<std::string>;

// Definite-assignment state along one path: `must` is assigned on every path to here,
// `may` on at least one. An unreachable state (after return/break) joins as the identity.
struct State {
  Names must;
  Names may;
  bool reachable = true;
};

State join(const State& a, const State& b) {
  if (!a.reachable) return b;
  if (!b.reachable) return a;
  State out;
  std::set_intersection(a.must.begin(), a.must.end(), b.must.begin(), b.must.end(),
                        std::inserter(out.must, out.must.begin()));
  std::set_union(a.may.begin(), a.may.end(), b.may.begin(), b.may.end(), std::inserter(out.may, out.may.begin()));
  return out;
}

void assign_names(const Expr& target, Names& out) {
  if (target.kind == ExprKind::Name) out.insert(target.text);
  if (target.kind == ExprKind::Tuple || target.kind == ExprKind::List) {
    for (const auto& item : target.items) assign_names(*item, out);
  }
}

// Every name a block assigns anywhere (Python's rule for what is local to a def).
void assigned_anywhere(const ast::Block& block, Names& out, std::map<std::string, int>* def_counts = nullptr) {
  for (const auto& s : block) {
    if (s->kind == StmtKind::Assign || s->kind == StmtKind::AugAssign || s->kind == StmtKind::For) {
      for (const auto& t : s->targets) assign_names(*t, out);
      if (def_counts != nullptr) {
        Names here;
        for (const auto& t : s->targets) assign_names(*t, here);
        for (const auto& n : here) (*def_counts)[n] += 100;  // not only a def: no static signature
      }
    }
    if (s->kind == StmtKind::Def) {
      out.insert(s->text);
      if (def_counts != nullptr) ++(*def_counts)[s->text];
      continue;
    }
    assigned_anywhere(s->body, out, def_counts);
    assigned_anywhere(s->orelse, out, def_counts);
  }
}

class Checker {
 public:
  Checker(const ast::Module& module, const CheckEnvironment& env) : module_(module) {
    for (const auto& [name, sig] : env.rw_module) primitives_[name] = sig;
    const Interpreter probe;  // the builtins and their signatures, from the one definition
    for (const char* name : {"print", "len", "range", "abs", "min", "max", "round"}) {
      if (const Value* v = probe.builtin(name)) builtins_[name] = std::get<BuiltinObject*>(*v)->signature;
    }
    std::map<std::string, int> def_counts;
    assigned_anywhere(module.body, module_names_, &def_counts);
    for (const auto& s : module.body) collect_defs(*s, def_counts);
    for (const auto& g : env.globals) predefined_.insert(g);
    rw_is_module_ = module_names_.count("rw") == 0;
  }

  std::vector<ScriptError> run() {
    State s;
    s.must = predefined_;
    for (const auto& [name, sig] : builtins_) s.must.insert(name);
    s.may = s.must;
    Scope module_scope;
    block(module_.body, s, module_scope);
    for (const Stmt* def : deferred_) function(*def);
    std::stable_sort(errors_.begin(), errors_.end(),
                     [](const ScriptError& a, const ScriptError& b) { return a.line() < b.line(); });
    return std::move(errors_);
  }

 private:
  struct Scope {
    const Stmt* def = nullptr;  // null at module level
    Names locals;
    std::vector<State>* breaks = nullptr;  // break states of the innermost `while True`
  };

  void collect_defs(const Stmt& s, const std::map<std::string, int>& counts) {
    if (s.kind == StmtKind::Def) {
      const auto it = counts.find(s.text);
      if (it != counts.end() && it->second == 1) defs_[s.text] = &s;
    }
  }

  void report(std::string type, std::string message, int line) {
    errors_.emplace_back(std::move(type), std::move(message), line);
  }

  std::vector<std::string> known_names(const Scope& scope) const {
    std::vector<std::string> names(module_names_.begin(), module_names_.end());
    names.insert(names.end(), predefined_.begin(), predefined_.end());
    for (const auto& [n, sig] : builtins_) names.push_back(n);
    names.insert(names.end(), scope.locals.begin(), scope.locals.end());
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    return names;
  }

  void not_defined(const Expr& e, const Scope& scope) {
    const std::vector<std::string> names = known_names(scope);
    std::vector<std::string_view> views;
    for (const auto& n : names) {
      if (n != e.text) views.push_back(n);
    }
    const std::string close = pddl::closest_name(e.text, views);
    report("NameError",
           close.empty() ? fmt::format("name '{}' is not defined", e.text)
                         : fmt::format("name '{}' is not defined. Did you mean: '{}'?", e.text, close),
           e.line);
  }

  void use(const Expr& e, State& s, const Scope& scope) {
    const std::string& name = e.text;
    const bool local = scope.def != nullptr && scope.locals.count(name) != 0;
    if (scope.def != nullptr && !local) {
      // A global read inside a def: fine if the module assigns it anywhere (the call may
      // come after the assignment).
      if (module_names_.count(name) == 0 && predefined_.count(name) == 0 && builtins_.count(name) == 0) {
        if (reported_.insert({scope.def, name}).second) not_defined(e, scope);
      }
      return;
    }
    if (s.must.count(name) != 0) return;
    if (!reported_.insert({scope.def, name}).second) return;
    if (s.may.count(name) != 0) {
      report(local ? "UnboundLocalError" : "NameError",
             fmt::format("name '{}' may be used before it is assigned: not every path to line {} assigns it", name,
                         e.line),
             e.line);
    } else if (local) {
      report("UnboundLocalError",
             fmt::format("cannot access local variable '{}' where it is not associated with a value", name), e.line);
    } else {
      not_defined(e, scope);
    }
  }

  void expr(const Expr& e, State& s, const Scope& scope) {
    switch (e.kind) {
      case ExprKind::Name:
        use(e, s, scope);
        return;
      case ExprKind::Attribute:
        attribute(e, s, scope);
        return;
      case ExprKind::Call:
        call(e, s, scope);
        return;
      case ExprKind::BoolOp:
      case ExprKind::IfExp: {
        // The first operand always runs; the others maybe: names they assign do not
        // exist (the subset has no := anyway), so checking them on `s` is exact.
        for (const auto& item : e.items) {
          if (item) expr(*item, s, scope);
        }
        return;
      }
      default:
        for (const auto& item : e.items) {
          if (item) expr(*item, s, scope);
        }
        for (const auto& k : e.keywords) expr(*k.value, s, scope);
    }
  }

  bool is_rw(const Expr& e) const { return e.kind == ExprKind::Name && e.text == "rw" && rw_is_module_; }

  void attribute(const Expr& e, State& s, const Scope& scope) {
    expr(*e.items[0], s, scope);
    if (!is_rw(*e.items[0]) || primitives_.count(e.text) != 0) return;
    std::vector<std::string_view> names;
    for (const auto& [n, sig] : primitives_) names.push_back(n);
    const std::string close = pddl::closest_name(e.text, names);
    report("AttributeError",
           close.empty() ? fmt::format("module 'rw' has no attribute '{}'", e.text)
                         : fmt::format("module 'rw' has no attribute '{}'. Did you mean: '{}'?", e.text, close),
           e.line);
  }

  void call(const Expr& e, State& s, const Scope& scope) {
    for (const auto& item : e.items) expr(*item, s, scope);
    for (const auto& k : e.keywords) expr(*k.value, s, scope);
    const Expr& callee = *e.items[0];
    std::optional<std::pair<std::string, Signature>> target;
    if (callee.kind == ExprKind::Attribute && is_rw(*callee.items[0])) {
      const auto it = primitives_.find(callee.text);
      if (it != primitives_.end()) target.emplace(it->first, it->second);
    } else if (callee.kind == ExprKind::Name && !(scope.def != nullptr && scope.locals.count(callee.text) != 0)) {
      if (const auto d = defs_.find(callee.text); d != defs_.end()) {
        Signature sig;
        sig.params = d->second->params;
        target.emplace(callee.text, sig);
      } else if (const auto b = builtins_.find(callee.text);
                 b != builtins_.end() && module_names_.count(callee.text) == 0) {
        target.emplace(b->first, b->second);
      }
    }
    if (!target) return;
    std::vector<std::string> keywords;
    for (const auto& k : e.keywords) keywords.push_back(k.name);
    if (auto msg = arity_error(target->first, target->second, e.items.size() - 1, keywords)) {
      report("TypeError", *msg, e.line);
    }
  }

  void assign(const Expr& target, State& s, const Scope& scope) {
    if (target.kind == ExprKind::Subscript) {
      for (const auto& item : target.items) expr(*item, s, scope);
      return;
    }
    Names names;
    assign_names(target, names);
    if (target.kind == ExprKind::Tuple || target.kind == ExprKind::List) {
      for (const auto& item : target.items) {
        if (item->kind == ExprKind::Subscript) assign(*item, s, scope);
      }
    }
    s.must.insert(names.begin(), names.end());
    s.may.insert(names.begin(), names.end());
  }

  void block(const ast::Block& b, State& s, Scope& scope) {
    for (const auto& stmt : b) {
      if (!s.reachable) return;  // dead code after return/break/continue
      statement(*stmt, s, scope);
    }
  }

  static bool always_true(const Expr& e) {
    return (e.kind == ExprKind::Bool || e.kind == ExprKind::Int) && e.int_value != 0;
  }

  void statement(const Stmt& st, State& s, Scope& scope) {
    switch (st.kind) {
      case StmtKind::Expr:
        expr(*st.value, s, scope);
        return;
      case StmtKind::Assign:
        expr(*st.value, s, scope);
        for (const auto& t : st.targets) assign(*t, s, scope);
        return;
      case StmtKind::AugAssign:
        expr(*st.targets[0], s, scope);  // `x += 1` reads x first
        expr(*st.value, s, scope);
        assign(*st.targets[0], s, scope);
        return;
      case StmtKind::If: {
        expr(*st.test, s, scope);
        State then = s;
        State otherwise = s;
        block(st.body, then, scope);
        block(st.orelse, otherwise, scope);
        s = join(then, otherwise);
        return;
      }
      case StmtKind::While:
      case StmtKind::For: {
        if (st.kind == StmtKind::While) {
          expr(*st.test, s, scope);
        } else {
          expr(*st.value, s, scope);
        }
        State body = s;
        if (st.kind == StmtKind::For) assign(*st.targets[0], body, scope);
        std::vector<State> breaks;
        std::vector<State>* outer = scope.breaks;
        scope.breaks = &breaks;
        block(st.body, body, scope);
        scope.breaks = outer;
        if (st.kind == StmtKind::While && always_true(*st.test)) {
          // Leaves only through a break.
          State out;
          out.reachable = false;
          for (const State& b : breaks) out = join(out, b);
          s = out;
          return;
        }
        // The body may run zero times: only the names assigned before are certain.
        s.may.insert(body.may.begin(), body.may.end());
        for (const State& b : breaks) s.may.insert(b.may.begin(), b.may.end());
        return;
      }
      case StmtKind::Def: {
        deferred_.push_back(&st);
        s.must.insert(st.text);
        s.may.insert(st.text);
        return;
      }
      case StmtKind::Return:
        if (st.value) expr(*st.value, s, scope);
        s.reachable = false;
        return;
      case StmtKind::Break:
        if (scope.breaks != nullptr) scope.breaks->push_back(s);
        s.reachable = false;
        return;
      case StmtKind::Continue:
        s.reachable = false;
        return;
      case StmtKind::Pass:
        return;
    }
  }

  void function(const Stmt& def) {
    Scope scope;
    scope.def = &def;
    scope.locals.insert(def.params.begin(), def.params.end());
    assigned_anywhere(def.body, scope.locals);
    State s;
    s.must.insert(def.params.begin(), def.params.end());
    s.may = s.must;
    block(def.body, s, scope);
  }

  const ast::Module& module_;
  std::map<std::string, Signature> primitives_;
  std::map<std::string, Signature> builtins_;
  std::map<std::string, const Stmt*> defs_;  // defined once, by def only: a known signature
  Names module_names_;
  Names predefined_;
  bool rw_is_module_ = true;
  std::vector<const Stmt*> deferred_;
  std::set<std::pair<const Stmt*, std::string>> reported_;  // one report per name and scope
  std::vector<ScriptError> errors_;
};

}  // namespace

CheckEnvironment default_check_environment() {
  CheckEnvironment env;
  env.globals = predefined_names(world::default_cell());
  env.rw_module = rw_primitives();
  return env;
}

std::vector<ScriptError> check_module(const ast::Module& module, const CheckEnvironment& env) {
  return Checker(module, env).run();
}

std::vector<ScriptError> check_program(std::string_view source, const CheckEnvironment& env, const Budgets& budgets) {
  if (source.size() > budgets.max_source_bytes) {
    return {ScriptError(
        "RuntimeError",
        fmt::format("program size budget exceeded: {} bytes (limit {})", source.size(), budgets.max_source_bytes), 1)};
  }
  try {
    ParseLimits limits;
    limits.max_string_length = budgets.max_string;
    const ast::Module module = parse_program(source, limits);
    return check_module(module, env);
  } catch (const ScriptError& e) {
    return {e};
  }
}

}  // namespace nesy::script
