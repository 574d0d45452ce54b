#pragma once

// A Python-style error of a robot program: the exception's name, its message, the line it
// happened on and the call stack at that moment. Its text is what the LLM receives when the
// replanning loop re-runs the translation stage, so it reads like CPython's:
//
//   Traceback (most recent call last):
//     File "program.py", line 7, in <module>
//       move("red", t2)
//     File "program.py", line 3, in move
//       rw.pick_up_object(pose)
//   NameError: name 'pose' is not defined (line 3)
//
// The last line (the "headline") carries the line number as well, because LLM replies are
// often quoted back one line at a time.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace nesy::script {

struct TraceFrame {
  std::string function;  // "<module>" or the def's name
  int line = 0;
};

class ScriptError : public std::runtime_error {
 public:
  ScriptError(std::string type, std::string message, int line, std::vector<TraceFrame> traceback = {});

  [[nodiscard]] const std::string& type() const { return type_; }        // "NameError"
  [[nodiscard]] const std::string& message() const { return message_; }  // "name 'x' is not defined"
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] const std::vector<TraceFrame>& traceback() const { return traceback_; }
  // "NameError: name 'x' is not defined (line 3)"
  [[nodiscard]] std::string headline() const;
  // The docs/pipeline.md failure code: code.syntax, code.name, code.type, code.primitive, or
  // the motion.* code of a primitive the robot could not move for.
  [[nodiscard]] std::string failure_code() const;
  // Set by the rw API when a primitive raised it (a robot-side failure), with its code.
  bool from_primitive = false;
  std::string primitive_code = "code.primitive";

 private:
  std::string type_;
  std::string message_;
  int line_;
  std::vector<TraceFrame> traceback_;
};

// The full text: a traceback quoting the program's lines (or, for a SyntaxError, the line
// itself as CPython shows it), then the headline. `file` is only the name shown.
[[nodiscard]] std::string format_error(const ScriptError& error, std::string_view source,
                                       std::string_view file = "program.py");

// Line `line` (1-based) of `source`, without its newline; "" when out of range.
[[nodiscard]] std::string_view source_line(std::string_view source, int line);

}  // namespace nesy::script
