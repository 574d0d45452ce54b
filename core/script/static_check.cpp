#include "script/static_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>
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

// Definite assignment of one name on the path being analysed: never assigned, assigned on
// some paths, on every path. Where paths meet, a name keeps its level only if both agree.
enum class Level : std::uint8_t { Unassigned, Maybe, Definite };

Level join(Level a, Level b) {
  return a == b ? a : Level::Maybe;
}

// A name whose level a stretch of the analysis changed: from `base` to `last`.
struct Change {
  std::string_view name;
  Level base;
  Level last;
};
using Delta = std::vector<Change>;

// The assignment state of the path being analysed, changed in place. The branches of an
// `if` and a loop's body run one after the other on this one state and are undone through
// the trail, so a join costs what the branches changed, not the number of names the
// program has (copying and merging whole sets at every branch was quadratic: issue 21).
// `reachable` is false after return/break/continue; `empty` marks the state after a
// `while True` left by no break, which assigns nothing (it joins as the identity and adds
// nothing to an enclosing loop's "assigned on some path").
class Flow {
 public:
  [[nodiscard]] Level level(std::string_view name) const {
    const auto it = levels_.find(name);
    return it == levels_.end() ? Level::Unassigned : it->second;
  }
  void set(std::string_view name, Level level) {
    const auto [it, inserted] = levels_.try_emplace(name, Level::Unassigned);
    if (it->second == level) return;
    trail_.emplace_back(name, it->second);
    it->second = level;
  }
  [[nodiscard]] std::size_t mark() const { return trail_.size(); }
  // Every name changed since `mark`, once, with its level then and now.
  [[nodiscard]] Delta since(std::size_t mark) const {
    Delta out;
    std::unordered_set<std::string_view> seen;
    for (std::size_t i = mark; i < trail_.size(); ++i) {
      const auto& [name, old] = trail_[i];
      if (seen.insert(name).second) out.push_back({name, old, Level::Unassigned});
    }
    for (Change& c : out) c.last = level(c.name);
    return out;
  }
  [[nodiscard]] std::size_t changes_since(std::size_t mark) const { return trail_.size() - mark; }
  // Back to the state at `mark`, reachable again.
  void undo(std::size_t mark) {
    while (trail_.size() > mark) {
      levels_[trail_.back().first] = trail_.back().second;
      trail_.pop_back();
    }
    reachable = true;
    empty = false;
  }

  bool reachable = true;
  bool empty = false;

 private:
  std::unordered_map<std::string_view, Level> levels_;
  std::vector<std::pair<std::string_view, Level>> trail_;
};

// The analysis ran out of its budget (Budgets::max_check_steps) at `line`.
struct CheckBudgetExceeded {
  int line;
};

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
  Checker(const ast::Module& module, const CheckEnvironment& env, const Budgets& budgets)
      : module_(module), max_steps_(budgets.max_check_steps) {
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
    try {
      for (const auto& name : predefined_) flow_.set(name, Level::Definite);
      for (const auto& [name, sig] : builtins_) flow_.set(name, Level::Definite);
      Scope module_scope;
      block(module_.body, module_scope);
      for (const Stmt* def : deferred_) function(*def);
    } catch (const CheckBudgetExceeded& stop) {
      report("RuntimeError", fmt::format("static check budget exceeded ({} analysis steps)", max_steps_), stop.line);
    }
    std::stable_sort(errors_.begin(), errors_.end(),
                     [](const ScriptError& a, const ScriptError& b) { return a.line() < b.line(); });
    return std::move(errors_);
  }

 private:
  struct Scope {
    const Stmt* def = nullptr;  // null at module level
    Names locals;
    std::vector<Delta>* breaks = nullptr;  // what each break of the innermost loop changed …
    std::size_t loop_mark = 0;             // … since the loop began
  };

  // One analysis step per statement, expression, name carried across a join and name
  // offered to a did-you-mean: the static check's budget, so no program makes it run
  // unbounded (docs/script.md, "Budgets").
  void charge(std::size_t steps) {
    steps_ += steps;
    if (steps_ > max_steps_) throw CheckBudgetExceeded{line_};
  }

  void collect_defs(const Stmt& s, const std::map<std::string, int>& counts) {
    if (s.kind == StmtKind::Def) {
      const auto it = counts.find(s.text);
      if (it != counts.end() && it->second == 1) defs_[s.text] = &s;
    }
  }

  void report(std::string type, std::string message, int line) {
    errors_.emplace_back(std::move(type), std::move(message), line);
  }

  std::vector<std::string> known_names(const Scope& scope) {
    charge(module_names_.size() + predefined_.size() + builtins_.size() + scope.locals.size());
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

  void use(const Expr& e, const Scope& scope) {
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
    const Level level = flow_.level(name);
    if (level == Level::Definite) return;
    if (!reported_.insert({scope.def, name}).second) return;
    if (level == Level::Maybe) {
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

  void expr(const Expr& e, const Scope& scope) {
    charge(1);
    switch (e.kind) {
      case ExprKind::Name:
        use(e, scope);
        return;
      case ExprKind::Attribute:
        attribute(e, scope);
        return;
      case ExprKind::Call:
        call(e, scope);
        return;
      case ExprKind::BoolOp:
      case ExprKind::IfExp: {
        // The first operand always runs; the others maybe: names they assign do not
        // exist (the subset has no := anyway), so checking them on the same state is exact.
        for (const auto& item : e.items) {
          if (item) expr(*item, scope);
        }
        return;
      }
      default:
        for (const auto& item : e.items) {
          if (item) expr(*item, scope);
        }
        for (const auto& k : e.keywords) expr(*k.value, scope);
    }
  }

  bool is_rw(const Expr& e) const { return e.kind == ExprKind::Name && e.text == "rw" && rw_is_module_; }

  void attribute(const Expr& e, const Scope& scope) {
    expr(*e.items[0], scope);
    if (!is_rw(*e.items[0]) || primitives_.count(e.text) != 0) return;
    std::vector<std::string_view> names;
    for (const auto& [n, sig] : primitives_) names.push_back(n);
    const std::string close = pddl::closest_name(e.text, names);
    report("AttributeError",
           close.empty() ? fmt::format("module 'rw' has no attribute '{}'", e.text)
                         : fmt::format("module 'rw' has no attribute '{}'. Did you mean: '{}'?", e.text, close),
           e.line);
  }

  void call(const Expr& e, const Scope& scope) {
    for (const auto& item : e.items) expr(*item, scope);
    for (const auto& k : e.keywords) expr(*k.value, scope);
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

  void assign_targets(const Expr& target) {
    if (target.kind == ExprKind::Name) flow_.set(target.text, Level::Definite);
    if (target.kind == ExprKind::Tuple || target.kind == ExprKind::List) {
      for (const auto& item : target.items) assign_targets(*item);
    }
  }

  void assign(const Expr& target, const Scope& scope) {
    if (target.kind == ExprKind::Subscript) {
      for (const auto& item : target.items) expr(*item, scope);
      return;
    }
    if (target.kind == ExprKind::Tuple || target.kind == ExprKind::List) {
      for (const auto& item : target.items) {
        if (item->kind == ExprKind::Subscript) assign(*item, scope);
      }
    }
    assign_targets(target);
  }

  void block(const ast::Block& b, Scope& scope) {
    for (const auto& stmt : b) {
      if (!flow_.reachable) return;  // dead code after return/break/continue
      statement(*stmt, scope);
    }
  }

  static bool always_true(const Expr& e) {
    return (e.kind == ExprKind::Bool || e.kind == ExprKind::Int) && e.int_value != 0;
  }

  Delta changes_since(std::size_t mark) {
    charge(flow_.changes_since(mark));
    return flow_.since(mark);
  }

  // The two branches of an `if` in turn on the one state; then each name either changed
  // gets the join of its two levels. An unreachable branch joins as the identity.
  void if_statement(const Stmt& st, Scope& scope) {
    expr(*st.test, scope);
    const std::size_t mark = flow_.mark();
    block(st.body, scope);
    const bool then_reachable = flow_.reachable;
    const Delta then_changes = changes_since(mark);
    flow_.undo(mark);
    block(st.orelse, scope);
    if (!then_reachable) return;  // the else state as it stands
    if (!flow_.reachable) {       // the then state, redone
      flow_.undo(mark);
      for (const Change& c : then_changes) flow_.set(c.name, c.last);
      return;
    }
    const Delta else_changes = changes_since(mark);
    std::unordered_set<std::string_view> in_then;
    for (const Change& c : then_changes) {
      in_then.insert(c.name);
      flow_.set(c.name, join(c.last, flow_.level(c.name)));  // the else level, changed or not
    }
    for (const Change& c : else_changes) {
      if (in_then.count(c.name) == 0) flow_.set(c.name, join(c.base, c.last));
    }
  }

  void loop_statement(const Stmt& st, Scope& scope) {
    if (st.kind == StmtKind::While) {
      expr(*st.test, scope);
    } else {
      expr(*st.value, scope);
    }
    const std::size_t mark = flow_.mark();
    if (st.kind == StmtKind::For) assign(*st.targets[0], scope);
    std::vector<Delta> breaks;
    std::vector<Delta>* outer = scope.breaks;
    const std::size_t outer_mark = scope.loop_mark;
    scope.breaks = &breaks;
    scope.loop_mark = mark;
    block(st.body, scope);
    scope.breaks = outer;
    scope.loop_mark = outer_mark;
    const Delta body_changes = flow_.empty ? Delta{} : changes_since(mark);
    flow_.undo(mark);
    if (st.kind == StmtKind::While && always_true(*st.test)) {
      // Leaves only through a break: the join of the break states.
      if (breaks.empty()) {
        flow_.reachable = false;
        flow_.empty = true;
        return;
      }
      struct Joined {
        Level base;
        Level level;
        std::size_t count;
      };
      std::unordered_map<std::string_view, Joined> joined;
      for (const Delta& b : breaks) {
        charge(b.size());
        for (const Change& c : b) {
          const auto [it, inserted] = joined.try_emplace(c.name, Joined{c.base, c.last, 0});
          if (!inserted) it->second.level = join(it->second.level, c.last);
          ++it->second.count;
        }
      }
      // A name a break left unchanged has its level from before the loop there.
      for (const auto& [name, j] : joined) flow_.set(name, j.count < breaks.size() ? join(j.level, j.base) : j.level);
      return;
    }
    // The body may run zero times: only the names assigned before are certain; a name
    // assigned on some path through the body, or before a break, is assigned maybe.
    const auto maybe = [this](const Delta& changes) {
      for (const Change& c : changes) {
        if (c.base == Level::Unassigned && c.last != Level::Unassigned) flow_.set(c.name, Level::Maybe);
      }
    };
    maybe(body_changes);
    for (const Delta& b : breaks) maybe(b);
  }

  void statement(const Stmt& st, Scope& scope) {
    line_ = st.line;
    charge(1);
    switch (st.kind) {
      case StmtKind::Expr:
        expr(*st.value, scope);
        return;
      case StmtKind::Assign:
        expr(*st.value, scope);
        for (const auto& t : st.targets) assign(*t, scope);
        return;
      case StmtKind::AugAssign:
        expr(*st.targets[0], scope);  // `x += 1` reads x first
        expr(*st.value, scope);
        assign(*st.targets[0], scope);
        return;
      case StmtKind::If:
        if_statement(st, scope);
        return;
      case StmtKind::While:
      case StmtKind::For:
        loop_statement(st, scope);
        return;
      case StmtKind::Def:
        deferred_.push_back(&st);
        flow_.set(st.text, Level::Definite);
        return;
      case StmtKind::Return:
        if (st.value) expr(*st.value, scope);
        flow_.reachable = false;
        return;
      case StmtKind::Break:
        if (scope.breaks != nullptr) scope.breaks->push_back(changes_since(scope.loop_mark));
        flow_.reachable = false;
        return;
      case StmtKind::Continue:
        flow_.reachable = false;
        return;
      case StmtKind::Pass:
        return;
    }
  }

  void function(const Stmt& def) {
    line_ = def.line;
    Scope scope;
    scope.def = &def;
    scope.locals.insert(def.params.begin(), def.params.end());
    assigned_anywhere(def.body, scope.locals);
    flow_ = Flow{};
    for (const auto& p : def.params) flow_.set(p, Level::Definite);
    block(def.body, scope);
  }

  const ast::Module& module_;
  std::size_t max_steps_;
  std::size_t steps_ = 0;
  int line_ = 1;  // the statement being analysed: where a budget stop is reported
  std::map<std::string, Signature> primitives_;
  std::map<std::string, Signature> builtins_;
  std::map<std::string, const Stmt*> defs_;  // defined once, by def only: a known signature
  Names module_names_;
  Names predefined_;
  bool rw_is_module_ = true;
  Flow flow_;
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

std::vector<ScriptError> check_module(const ast::Module& module, const CheckEnvironment& env, const Budgets& budgets) {
  return Checker(module, env, budgets).run();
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
    return check_module(module, env, budgets);
  } catch (const ScriptError& e) {
    return {e};
  }
}

}  // namespace nesy::script
