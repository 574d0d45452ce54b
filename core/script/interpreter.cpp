// The Interpreter's core: globals, run(), budgets, errors and allocation; the tree walk is in interpreter_*.cpp.

#include "script/interpreter.h"

#include <fmt/format.h>

#include <algorithm>
#include <new>

#include "script/interpreter_internal.h"
#include "script/utf8.h"

namespace nesy::script {

namespace {

using detail::kWorkPerStep;

// The wall clock is read every this many steps: cheap, and a step is short.
constexpr std::int64_t kClockInterval = 256;

}  // namespace

Interpreter::Interpreter(Budgets budgets) : budgets_(budgets) {
  frames_.push_back(Frame{"<module>", 0, nullptr, nullptr});
  install_builtins(*this, builtins_);
}

void Interpreter::define(const std::string& name, Value value) {
  globals_[name] = std::move(value);
}

const Value* Interpreter::global(const std::string& name) const {
  const auto it = globals_.find(name);
  return it == globals_.end() ? nullptr : &it->second;
}

const Value* Interpreter::builtin(const std::string& name) const {
  const auto it = builtins_.find(name);
  return it == builtins_.end() ? nullptr : &it->second;
}

std::vector<std::string> Interpreter::global_names() const {
  std::vector<std::string> names;
  for (const auto& [name, value] : globals_) names.push_back(name);
  std::sort(names.begin(), names.end());
  return names;
}

void Interpreter::run(const ast::Module& module) {
  deadline_ = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                     std::chrono::duration<double>(budgets_.max_seconds));
  try {
    exec_block(module.body);
  } catch (const std::bad_alloc&) {
    raise("RuntimeError", "memory budget exceeded (the host ran out of memory)");
  }
}

// --- budgets and errors ---

void Interpreter::raise(const std::string& type, const std::string& message) {
  std::vector<TraceFrame> trace;
  trace.reserve(frames_.size());
  for (const Frame& f : frames_) trace.push_back(TraceFrame{f.function, f.line});
  throw ScriptError(type, message, frames_.back().line, std::move(trace));
}

void Interpreter::tick() {
  ++steps_;
  if (steps_ > budgets_.max_steps) {
    raise("RuntimeError", fmt::format("step budget exceeded ({} steps)", budgets_.max_steps));
  }
  if (steps_ % kClockInterval == 0 && std::chrono::steady_clock::now() > deadline_) {
    raise("RuntimeError", fmt::format("wall-clock budget exceeded ({} s)", budgets_.max_seconds));
  }
}

void Interpreter::charge(std::size_t work) {
  steps_ += static_cast<std::int64_t>(work / kWorkPerStep);
  tick();
}

void Interpreter::allocate(std::size_t cells) {
  cells_ += cells;
  if (cells_ > budgets_.max_memory_cells) {
    raise("RuntimeError", fmt::format("memory budget exceeded ({} cells allocated)", budgets_.max_memory_cells));
  }
}

void Interpreter::check_collection(std::size_t size, std::string_view what) {
  if (size > budgets_.max_collection) {
    raise("RuntimeError", fmt::format("collection size budget exceeded: a {} of {} items (limit {})", what, size,
                                      budgets_.max_collection));
  }
  allocate(size);
  charge(size);
}

// One more item: the collection limit on the new size, one cell of memory.
void Interpreter::grow(std::size_t new_size, std::string_view what) {
  if (new_size > budgets_.max_collection) {
    raise("RuntimeError", fmt::format("collection size budget exceeded: a {} of {} items (limit {})", what, new_size,
                                      budgets_.max_collection));
  }
  allocate(1);
}

Value Interpreter::make_list(std::vector<Value> items) {
  check_collection(items.size(), "list");
  ListObject* l = heap_.make<ListObject>();
  l->items = std::move(items);
  return l;
}

Value Interpreter::make_tuple(std::vector<Value> items) {
  check_collection(items.size(), "tuple");
  TupleObject* t = heap_.make<TupleObject>();
  t->items = std::move(items);
  return t;
}

Value Interpreter::make_string(std::string text) {
  // Characters as len() counts them (code points), not UTF-8 bytes.
  if (text.size() > budgets_.max_string) {
    const std::size_t chars = utf8::code_points(text);
    if (chars > budgets_.max_string) {
      raise("RuntimeError", fmt::format("string length budget exceeded: a string of {} characters (limit {})", chars,
                                        budgets_.max_string));
    }
  }
  allocate(text.size() / 16 + 1);
  charge(text.size() / 16);
  return make_str(std::move(text));
}

BuiltinObject* Interpreter::make_builtin(std::string name, Signature signature,
                                         std::function<Value(Interpreter&, CallArgs&)> fn) {
  BuiltinObject* b = heap_.make<BuiltinObject>();
  b->name = std::move(name);
  b->signature = std::move(signature);
  b->call = std::move(fn);
  return b;
}

HandleObject* Interpreter::make_handle(std::string type_name, std::string repr_text) {
  HandleObject* h = heap_.make<HandleObject>();
  h->type_name = std::move(type_name);
  h->repr = std::move(repr_text);
  return h;
}

void Interpreter::write_output(std::string_view text) {
  const std::size_t chars = utf8::code_points(text);
  if (output_chars_ + chars > budgets_.max_output) {
    raise("RuntimeError", fmt::format("output budget exceeded ({} characters printed)", budgets_.max_output));
  }
  output_ += text;
  output_chars_ += chars;
}

std::string Interpreter::to_str(const Value& v) {
  try {
    return str(v, budgets_.max_string);
  } catch (const ValueLimit& limit) {
    if (limit.kind == ValueLimit::Kind::Depth)
      raise("RuntimeError", "recursion depth budget exceeded while converting a value to a string");
    raise("RuntimeError",
          fmt::format("string length budget exceeded: a string of more than {} characters", budgets_.max_string));
  }
}

}  // namespace nesy::script
