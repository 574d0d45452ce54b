#pragma once

// The values of a robot program. Scalars are held inline; strings are immutable and
// shared; lists, tuples, dicts, functions and API handles live in the interpreter's Heap
// and are referred to by pointer, so `a = b` aliases a list exactly as in Python and
// `.copy()` is the only way to get a second one. The heap owns every object until the run
// ends: a list that contains itself cannot leak, and the cumulative memory budget
// (budgets.h) bounds what a run can allocate.

#include <any>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

namespace nesy::script {

namespace ast {
struct Stmt;
}

struct NoneType {
  friend bool operator==(NoneType, NoneType) { return true; }
};

struct ListObject;
struct TupleObject;
struct DictObject;
struct FunctionObject;
struct BuiltinObject;
struct HandleObject;
struct MethodObject;

using StrRef = std::shared_ptr<const std::string>;

using Value = std::variant<NoneType, bool, std::int64_t, double, StrRef, ListObject*, TupleObject*, DictObject*,
                           FunctionObject*, BuiltinObject*, HandleObject*, MethodObject*>;

struct ListObject {
  std::vector<Value> items;
};

struct TupleObject {
  std::vector<Value> items;
};

// Insertion-ordered, keyed by a canonical form of the key so that 1, 1.0 and True are one
// key, as in Python.
struct DictObject {
  std::vector<std::pair<Value, Value>> items;
  std::unordered_map<std::string, std::size_t> index;
};

struct FunctionObject {
  const ast::Stmt* def = nullptr;
};

class Interpreter;
struct CallArgs {
  std::vector<Value> positional;
  std::vector<std::pair<std::string, Value>> keywords;
  int line = 0;
};

// How a callable counts its arguments, for the CPython-worded TypeError when they do not
// match (shared by the interpreter and the static check, script/arity.h).
struct Signature {
  enum class Style {
    Named,     // a def or an rw primitive: "f() takes 1 positional argument but 2 were given"
    Exactly,   // len, abs: "len() takes exactly one argument (2 given)"
    Expected,  // range, min, max: "range expected at most 3 arguments, got 4"
    AtMost,    // round: "round() takes at most 2 arguments (3 given)"
    Any,       // print
  };
  Style style = Style::Named;
  std::vector<std::string> params;    // Named: positional parameter names
  int min = 0;                        // Exactly/Expected/AtMost
  int max = 0;                        // -1 = unbounded
  std::vector<std::string> keywords;  // accepted keyword arguments
};

struct BuiltinObject {
  std::string name;  // as shown in messages: "len", "pick_up_object"
  Signature signature;
  std::function<Value(Interpreter&, CallArgs&)> call;
  bool primitive = false;  // an rw primitive: its RuntimeErrors are robot failures
};

// An opaque object of the API: the `rw` module, a BBox. `attributes` are what `.name`
// finds (the module's primitives); `payload` is for the API's own use.
struct HandleObject {
  std::string type_name;  // "module", "BBox"
  std::string repr;       // "<module 'rw'>"
  std::unordered_map<std::string, Value> attributes;
  std::any payload;
};

// `xs.append` before it is called.
struct MethodObject {
  Value self;
  std::string name;
};

class Heap {
 public:
  template <typename T>
  T* make() {
    if constexpr (std::is_same_v<T, ListObject>) return &lists_.emplace_back();
    if constexpr (std::is_same_v<T, TupleObject>) return &tuples_.emplace_back();
    if constexpr (std::is_same_v<T, DictObject>) return &dicts_.emplace_back();
    if constexpr (std::is_same_v<T, FunctionObject>) return &functions_.emplace_back();
    if constexpr (std::is_same_v<T, BuiltinObject>) return &builtins_.emplace_back();
    if constexpr (std::is_same_v<T, HandleObject>) return &handles_.emplace_back();
    if constexpr (std::is_same_v<T, MethodObject>) return &methods_.emplace_back();
  }

 private:
  // std::deque: addresses stay valid as it grows.
  std::deque<ListObject> lists_;
  std::deque<TupleObject> tuples_;
  std::deque<DictObject> dicts_;
  std::deque<FunctionObject> functions_;
  std::deque<BuiltinObject> builtins_;
  std::deque<HandleObject> handles_;
  std::deque<MethodObject> methods_;
};

inline Value make_str(std::string s) {
  return std::make_shared<const std::string>(std::move(s));
}

// Thrown by repr/str/equal/dict_key when a value is nested deeper than kMaxValueDepth or
// its text would pass the caller's length limit; the interpreter turns it into the budget
// RuntimeError, so a list nested 100k deep or a print of a 100k-item list cannot exhaust
// the stack or the memory.
// Work is the element comparisons of one ==, bounded by what is left of the step budget:
// lists that share their items (`[[x] * 1000] * 1000`) are small in memory and huge to
// compare.
struct ValueLimit {
  enum class Kind { Depth, Length, Work } kind;
};
inline constexpr int kMaxValueDepth = 100;

// Python's type(x).__name__: "int", "list", "NoneType", "builtin_function_or_method" ...
[[nodiscard]] std::string type_name(const Value& v);
[[nodiscard]] bool truthy(const Value& v);
[[nodiscard]] bool is_number(const Value& v);  // bool, int or float
[[nodiscard]] double as_double(const Value& v);

// The canonical key of a hashable value, or nullopt for an unhashable one (list, dict).
// Throws ValueLimit(Length) for a key longer than 1,000,000 characters (tuples of tuples
// that share their items).
[[nodiscard]] std::optional<std::string> dict_key(const Value& v);

// repr() and str() as CPython prints them (floats shortest round-trip, "1.0" not "1";
// strings quoted the way Python chooses; a list inside itself as [...]).
[[nodiscard]] std::string repr(const Value& v, std::size_t max_length = std::string::npos);
[[nodiscard]] std::string str(const Value& v, std::size_t max_length = std::string::npos);
[[nodiscard]] std::string repr_float(double d);

// Python's ==: numbers by value across bool/int/float, sequences item by item, dicts as
// sets of pairs, objects by identity.
// `work`, when given, is decremented per element compared; below zero throws ValueLimit.
[[nodiscard]] bool equal(const Value& a, const Value& b, int depth = 0, std::int64_t* work = nullptr);

}  // namespace nesy::script
