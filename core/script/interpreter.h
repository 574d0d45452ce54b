#pragma once

// The tree-walking interpreter of robot programs. One Interpreter runs one program: the
// host defines globals (the rw module, t1 … t6, basket), then run() executes the module.
// Every statement, loop iteration and call is a step; every step checks the budgets.
// Errors are ScriptError with CPython's names and wording and a traceback.

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "script/ast.h"
#include "script/budgets.h"
#include "script/error.h"
#include "script/value.h"

namespace nesy::script {

class Interpreter {
 public:
  explicit Interpreter(Budgets budgets = {});

  // The globals a program starts with, beside the builtins.
  void define(const std::string& name, Value value);
  [[nodiscard]] const Value* global(const std::string& name) const;
  [[nodiscard]] std::vector<std::string> global_names() const;
  [[nodiscard]] const Value* builtin(const std::string& name) const;

  // Runs the whole module; throws ScriptError.
  void run(const ast::Module& module);

  // --- for builtins and the API ---
  [[noreturn]] void raise(const std::string& type, const std::string& message);
  Heap& heap() { return heap_; }
  const Budgets& budgets() const { return budgets_; }
  BuiltinObject* make_builtin(std::string name, Signature signature, std::function<Value(Interpreter&, CallArgs&)> fn);
  HandleObject* make_handle(std::string type_name, std::string repr);
  Value make_list(std::vector<Value> items);
  Value make_tuple(std::vector<Value> items);
  Value make_string(std::string text);
  // Charges `cells` to the memory budget and `work` (items touched) to the step budget.
  void allocate(std::size_t cells);
  void charge(std::size_t work);
  void check_collection(std::size_t size, std::string_view what);
  void grow(std::size_t new_size, std::string_view what);
  void write_output(std::string_view text);
  [[nodiscard]] const std::string& output() const { return output_; }
  [[nodiscard]] std::int64_t steps() const { return steps_; }
  [[nodiscard]] int line() const { return frames_.back().line; }

  // Python's iteration: the items of a list, tuple, str, dict (keys) or range.
  std::vector<Value> iterate(const Value& v);
  bool less(const Value& a, const Value& b, std::string_view op);
  // Python's ==, its element comparisons charged to the step budget.
  bool equals(const Value& a, const Value& b);

 private:
  enum class Flow { Normal, Break, Continue, Return };

  struct Frame {
    std::string function;
    int line = 0;
    std::unordered_map<std::string, Value>* locals = nullptr;  // null at module level
    const std::unordered_set<std::string>* local_names = nullptr;
  };

  // interpreter.cpp: the step and wall-clock budgets, str() within the string budget.
  void tick();
  std::string to_str(const Value& v);
  // interpreter_statements.cpp (with iterate()).
  Flow exec_block(const ast::Block& block);
  Flow exec(const ast::Stmt& s);
  Flow exec_inner(const ast::Stmt& s);
  void exec_for(const ast::Stmt& s, Flow& flow);
  void assign(const ast::Expr& target, const Value& value);
  void store_name(const std::string& name, const Value& value);
  // interpreter_expressions.cpp.
  Value eval(const ast::Expr& e);
  Value eval_name(const ast::Expr& e);
  Value eval_attribute(const ast::Expr& e);
  Value eval_compare(const ast::Expr& e);
  Value eval_fstring(const ast::Expr& e);
  std::vector<std::string> visible_names() const;
  // interpreter_calls.cpp.
  Value eval_call(const ast::Expr& e);
  Value call_function(FunctionObject* f, CallArgs& args);
  Value call_method(MethodObject* m, CallArgs& args);
  const std::unordered_set<std::string>& locals_of(const ast::Stmt& def);
  // interpreter_operators.cpp (with less() and equals()).
  Value binary(std::string_view op, const Value& a, const Value& b);
  Value augmented(std::string_view op, const Value& target, const Value& rhs);
  Value unary(std::string_view op, const Value& v);
  bool contains(const Value& container, const Value& item);
  // interpreter_indexing.cpp.
  Value subscript(const Value& container, const Value& index);
  void store_subscript(const Value& container, const Value& index, const Value& value);
  Value slice(const Value& container, const ast::Expr& slice_expr);

  Budgets budgets_;
  Heap heap_;
  std::unordered_map<std::string, Value> globals_;
  std::unordered_map<std::string, Value> builtins_;
  std::unordered_map<const ast::Stmt*, std::unordered_set<std::string>> local_names_;
  std::vector<Frame> frames_;
  Value return_value_;
  std::string output_;
  std::size_t output_chars_ = 0;  // code points in output_: the output budget counts characters
  std::int64_t steps_ = 0;
  std::size_t cells_ = 0;
  std::chrono::steady_clock::time_point deadline_;
};

// Installs print, len, range, abs, min, max, round (script/builtins.cpp).
void install_builtins(Interpreter& interp, std::unordered_map<std::string, Value>& into);

}  // namespace nesy::script
