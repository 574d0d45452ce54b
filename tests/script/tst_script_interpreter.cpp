// The sandboxed interpreter: Python semantics of the subset, CPython's error names and
// wording with tracebacks, the budgets, the static check, and the rw API's calls as a
// recording backend sees them.

#include <QtTest>

#include "script/error.h"
#include "script/program.h"
#include "script/recording_backend.h"
#include "script/static_check.h"
#include "world/cell.h"

using namespace nesy;
using script::Budgets;
using script::RecordingBackend;
using script::RunResult;

namespace {

RunResult run(const std::string& text, const Budgets& budgets = {}, RecordingBackend* backend = nullptr) {
  RecordingBackend local;
  return script::run_robot_program(text, backend != nullptr ? *backend : local, world::default_cell(), budgets);
}

// What print() wrote, or the error headline.
std::string outcome(const std::string& text, const Budgets& budgets = {}) {
  const RunResult r = run(text, budgets);
  return r.ok() ? r.output : r.error->headline();
}

std::string first_finding(const std::string& text) {
  const auto findings = script::check_robot_program(text, world::default_cell());
  return findings.empty() ? "clean" : findings.front().headline();
}

}  // namespace

class TestScriptInterpreter : public QObject {
  Q_OBJECT

 private slots:
  // --- semantics (each expected output is what CPython 3.11 prints) ---
  void semantics_data() {
    QTest::addColumn<QString>("program");
    QTest::addColumn<QString>("output");
    QTest::newRow("floor division and modulo on negatives")
        << "print(-7 // 2, -7 % 2, 7 // -2, 7 % -2, -7.5 // 2, -7.5 % 2)"
        << "-4 1 -4 -1 -4.0 0.5\n";
    QTest::newRow("negative indexing") << "a = [1, 2, 3]\nprint(a[-1], 'xyz'[-2], (4, 5)[-2])"
                                       << "3 y 4\n";
    QTest::newRow("slicing") << "a = [0, 1, 2, 3, 4]\nprint(a[1:3], a[::-2], a[-2:], a[:100], 'hello'[1:4])"
                             << "[1, 2] [4, 2, 0] [3, 4] [0, 1, 2, 3, 4] ell\n";
    QTest::newRow("list aliasing") << "a = [1]\nb = a\nb.append(2)\nprint(a)"
                                   << "[1, 2]\n";
    QTest::newRow("+= extends a list in place") << "a = b = [1]\na += (2,)\na *= 2\nprint(a, b, a is b)"
                                                << "[1, 2, 1, 2] [1, 2, 1, 2] True\n";
    QTest::newRow("repeating an empty sequence (fuzz finding)")
        << "x = [] * 100 ** 9\ny = '' * 10 ** 18\nprint(len(x), len(y))"
        << "0 0\n";
    QTest::newRow("copy breaks aliasing") << "a = [1]\nb = a.copy()\nb.append(2)\nprint(a, b)"
                                          << "[1] [1, 2]\n";
    QTest::newRow("pose aliasing like the paper") << "p = t1\np[2] += 0.08\nprint(round(t1[2], 2))"
                                                  << "0.87\n";
    QTest::newRow("pose copy like the paper") << "p = t1.copy()\np[2] += 0.08\nprint(t1[2])"
                                              << "0.79\n";
    QTest::newRow("truthiness values")
        << "for v in [[], [0], '', 'a', 0, 0.5, None, {}]:\n    print(1 if v else 0, end='')"
        << "01010100";
    QTest::newRow("== on lists") << "print([1, [2]] == [1, [2]], [1] == [1.0], (1,) == [1], [1, 2] != [2, 1])"
                                 << "True True False True\n";
    QTest::newRow("f-strings") << "x = 3\nname = 'red'\nprint(f'{name} block at {x * 2} {[x]} {{x}}')"
                               << "red block at 6 [3] {x}\n";
    QTest::newRow("float repr") << "print(0.1 + 0.2, 1.0, 1e16, 1e-05, 2.5e-7, -0.0, 3 / 2)"
                                << "0.30000000000000004 1.0 1e+16 1e-05 2.5e-07 -0.0 1.5\n";
    QTest::newRow("repr of strings in lists") << "print(['it\\'s', 'a\\nb', \"q\"])"
                                              << "[\"it's\", 'a\\nb', 'q']\n";
    QTest::newRow("tuple unpacking") << "a, (b, c) = 1, [2, 3]\nb, a = a, b\nprint(a, b, c)"
                                     << "2 1 3\n";
    QTest::newRow("dict keys unify numbers") << "d = {1: 'a'}\nd[1.0] = 'b'\nd[True] = 'c'\nprint(d, len(d))"
                                             << "{1: 'c'} 1\n";
    QTest::newRow("chained comparison") << "x = 5\nprint(1 < x <= 5, 1 < x < 3, 'a' < 'b')"
                                        << "True False True\n";
    QTest::newRow("round half to even") << "print(round(0.5), round(1.5), round(2.5), round(2.675, 2), round(-0.5))"
                                        << "0 2 2 2.67 0\n";
    QTest::newRow("builtins") << "print(min([3, 1]), max(1, 5, 2), abs(-3), len(range(2, 11, 3)), range(3)[-1])"
                              << "1 5 3 3 2\n";
    QTest::newRow("while break continue")
        << "i = 0\nwhile True:\n    i += 1\n    if i < 3:\n        continue\n    break\nprint(i)"
        << "3\n";
    QTest::newRow("def and return")
        << "def lift(p, dz):\n    q = p.copy()\n    q[2] += dz\n    return q\nprint(lift([0, 0, 1], 0.5)[2])"
        << "1.5\n";
    QTest::newRow("globals read in def") << "H = 0.05\ndef h(n):\n    return n * H\nprint(h(2))"
                                         << "0.1\n";
    QTest::newRow("integer power and big ints") << "print(2 ** 62, 10 ** 18, 2 ** -1)"
                                                << "4611686018427387904 1000000000000000000 0.5\n";
    QTest::newRow("self-containing list") << "a = [1]\na.append(a)\nprint(a)"
                                          << "[1, [...]]\n";
    QTest::newRow("in and not in") << "print(2 in [1, 2], 'x' not in 'xyz', 'k' in {'k': 1}, 3 in range(0, 6, 3))"
                                   << "True False True True\n";
  }
  void semantics() {
    QFETCH(QString, program);
    QFETCH(QString, output);
    QCOMPARE(QString::fromStdString(outcome(program.toStdString())), output);
  }

  // --- errors: CPython's names and wording ---
  void errors_data() {
    QTest::addColumn<QString>("program");
    QTest::addColumn<QString>("headline");
    QTest::newRow("int overflow") << "x = 9223372036854775807\ny = x + 1"
                                  << "OverflowError: integer overflow: the result does not fit in 64 bits (line 2)";
    QTest::newRow("int literal overflow")
        << "x = 99999999999999999999"
        << "OverflowError: integer literal is too large for a robot program (64-bit) (line 1)";
    QTest::newRow("index") << "a = []\nb = a[0]"
                           << "IndexError: list index out of range (line 2)";
    QTest::newRow("assignment index") << "a = [1]\na[3] = 0"
                                      << "IndexError: list assignment index out of range (line 2)";
    QTest::newRow("tuple item assignment") << "a = (1, 2)\na[0] = 3"
                                           << "TypeError: 'tuple' object does not support item assignment (line 2)";
    QTest::newRow("key") << "d = {'a': 1}\nprint(d['b'])"
                         << "KeyError: 'b' (line 2)";
    QTest::newRow("unhashable") << "d = {}\nd[[1]] = 2"
                                << "TypeError: unhashable type: 'list' (line 2)";
    QTest::newRow("compare types") << "x = 1 < 'a'"
                                   << "TypeError: '<' not supported between instances of 'int' and 'str' (line 1)";
    QTest::newRow("unpack too few") << "a, b, c = [1, 2]"
                                    << "ValueError: not enough values to unpack (expected 3, got 2) (line 1)";
    QTest::newRow("not iterable") << "for x in 5:\n    pass"
                                  << "TypeError: 'int' object is not iterable (line 1)";
    QTest::newRow("unary") << "x = -'a'"
                           << "TypeError: bad operand type for unary -: 'str' (line 1)";
    QTest::newRow("len") << "n = len(5)"
                         << "TypeError: object of type 'int' has no len() (line 1)";
    QTest::newRow("min empty") << "m = min([])"
                               << "ValueError: min() arg is an empty sequence (line 1)";
    QTest::newRow("range step") << "r = range(1, 2, 0)"
                                << "ValueError: range() arg 3 must not be zero (line 1)";
    QTest::newRow("range float") << "r = range(2.0)"
                                 << "TypeError: 'float' object cannot be interpreted as an integer (line 1)";
    QTest::newRow("slice step") << "x = [1][::0]"
                                << "ValueError: slice step cannot be zero (line 1)";
    QTest::newRow("string multiply float") << "x = 'a' * 1.5"
                                           << "TypeError: can't multiply sequence by non-int of type 'float' (line 1)";
    QTest::newRow("unsupported operand")
        << "x = None + 1"
        << "TypeError: unsupported operand type(s) for +: 'NoneType' and 'int' (line 1)";
    QTest::newRow("primitive failure is RuntimeError") << "rw.place_object(t1)"
                                                       << "RuntimeError: boom (line 1)";
    QTest::newRow("break outside loop") << "break"
                                        << "SyntaxError: 'break' outside loop (line 1)";
    QTest::newRow("return outside function") << "return 1"
                                             << "SyntaxError: 'return' outside function (line 1)";
    QTest::newRow("assign to call")
        << "f() = 1"
        << "SyntaxError: cannot assign to function call here. Maybe you meant '==' instead of '='? (line 1)";
    QTest::newRow("dedent mismatch")
        << "if True:\n    x = 1\n  y = 2"
        << "IndentationError: unindent does not match any outer indentation level (line 3)";
    QTest::newRow("invalid character") << "x = 1 € 2"
                                       << "SyntaxError: invalid character '€' (U+20AC) (line 1)";
    QTest::newRow("null byte") << QString::fromLatin1("x = 1\0", 6)
                               << "SyntaxError: source code cannot contain null bytes (line 1)";
    QTest::newRow("set literal") << "s = {1, 2}"
                                 << "SyntaxError: set literals are not supported in robot programs (line 1)";
    QTest::newRow("global") << "def f():\n    global x"
                            << "SyntaxError: 'global' is not supported in robot programs (line 2)";
    QTest::newRow("bitwise") << "x = 1 | 2"
                             << "SyntaxError: the '|' operator is not supported in robot programs (line 1)";
    QTest::newRow("loop else") << "for i in []:\n    pass\nelse:\n    pass"
                               << "SyntaxError: 'else' after a loop is not supported in robot programs (line 3)";
    QTest::newRow("attribute assignment")
        << "rw.x = 1"
        << "SyntaxError: assigning to attributes is not supported in robot programs (line 1)";
    QTest::newRow("percent formatting")
        << "x = '%d' % 3"
        << "TypeError: '%' string formatting is not supported in robot programs; use an f-string (line 1)";
  }
  void errors() {
    QFETCH(QString, program);
    QFETCH(QString, headline);
    RecordingBackend backend;
    backend.fail_with = "boom";
    const RunResult r = run(program.toStdString(), {}, &backend);
    QVERIFY(!r.ok());
    QCOMPARE(QString::fromStdString(r.error->headline()), headline);
  }

  void tracebackQuotesEachFrame() {
    const std::string program = "def place(p):\n    rw.place_object(p)\n\nplace(t1)\n";
    RecordingBackend backend;
    backend.fail_with = "place_object: no arm holds a block";
    const RunResult r = run(program, {}, &backend);
    QVERIFY(!r.ok());
    QCOMPARE(r.error->failure_code(), std::string("code.primitive"));
    QCOMPARE(script::format_error(*r.error, program, "program.py"),
             std::string("Traceback (most recent call last):\n"
                         "  File \"program.py\", line 4, in <module>\n"
                         "    place(t1)\n"
                         "  File \"program.py\", line 2, in place\n"
                         "    rw.place_object(p)\n"
                         "RuntimeError: place_object: no arm holds a block (line 2)\n"));
  }

  void syntaxErrorShowsTheLine() {
    const std::string program = "x = 1\nimport os\n";
    const RunResult r = run(program);
    QVERIFY(!r.ok());
    QCOMPARE(r.error->failure_code(), std::string("code.syntax"));
    QCOMPARE(
        script::format_error(*r.error, program, "p.py"),
        std::string("  File \"p.py\", line 2\n    import os\nSyntaxError: 'import' is not supported in robot programs "
                    "(line 2)\n"));
  }

  void failureCodes() {
    QCOMPARE(run("x = y").error->failure_code(), std::string("code.name"));
    QCOMPARE(run("x = [][0]").error->failure_code(), std::string("code.type"));
  }

  // --- budgets: each a clean RuntimeError at the line ---
  void budgets_data() {
    QTest::addColumn<QString>("program");
    QTest::addColumn<QString>("headline");
    QTest::newRow("steps") << "i = 0\nwhile i >= 0:\n    i += 1"
                           << "RuntimeError: step budget exceeded (1000 steps) (line 3)";
    QTest::newRow("lazy range costs steps, not memory") << "for i in range(10 ** 15):\n    pass"
                                                        << "RuntimeError: step budget exceeded (1000 steps) (line 2)";
    QTest::newRow("collection")
        << "x = [0] * 101"
        << "RuntimeError: collection size budget exceeded: a list of 101 items (limit 100) (line 1)";
    QTest::newRow("append")
        << "x = []\nfor i in range(200):\n    x.append(i)"
        << "RuntimeError: collection size budget exceeded: a list of 101 items (limit 100) (line 3)";
    QTest::newRow("string")
        << "s = 'ab' * 600"
        << "RuntimeError: string length budget exceeded: a string of 1200 characters (limit 1000) (line 1)";
    QTest::newRow("string literal")
        << QString("s = '%1'").arg(QString(1001, 'x'))
        << "RuntimeError: string length budget exceeded: a string literal longer than 1000 characters (line 1)";
    QTest::newRow("depth") << "def f(n):\n    return f(n)\nf(1)"
                           << "RuntimeError: recursion depth budget exceeded (5 nested calls) (line 2)";
    QTest::newRow("comparing lists that share their items")
        << "a = [[[0] * 50] * 50] * 50\nb = [[[0] * 50] * 50] * 50\nprint(a == b)"
        << "RuntimeError: step budget exceeded (1000 steps) in comparison (line 3)";
    QTest::newRow("memory") << "a = [0] * 90\nwhile True:\n    b = a.copy()"
                            << "RuntimeError: memory budget exceeded (500 cells allocated) (line 3)";
    QTest::newRow("output") << "while True:\n    print('spam spam spam')"
                            << "RuntimeError: output budget exceeded (200 characters printed) (line 2)";
    QTest::newRow("source") << QString("x = 1\n").repeated(400)
                            << "RuntimeError: program size budget exceeded: 2400 bytes (limit 2000) (line 1)";
  }
  void budgets() {
    QFETCH(QString, program);
    QFETCH(QString, headline);
    Budgets b;
    b.max_steps = 1000;
    b.max_collection = 100;
    b.max_string = 1000;
    b.max_depth = 5;
    b.max_memory_cells = 500;
    b.max_output = 200;
    b.max_source_bytes = 2000;
    QCOMPARE(QString::fromStdString(outcome(program.toStdString(), b)), headline);
  }

  void wallClockBudget() {
    Budgets b;
    b.max_steps = std::numeric_limits<std::int64_t>::max();
    b.max_seconds = 0.05;
    QCOMPARE(outcome("while True:\n    pass", b),
             std::string("RuntimeError: wall-clock budget exceeded (0.05 s) (line 2)"));
  }

  void tenMegabyteLiteralWithinSourceLimit() {
    // With the source limit raised, the string budget stops the literal in the lexer.
    Budgets b;
    b.max_source_bytes = 11'000'000;
    const std::string program = "x = '" + std::string(10'000'000, 'a') + "'\n";
    QCOMPARE(outcome(program, b),
             std::string("RuntimeError: string length budget exceeded: a string literal longer than 1000000 characters "
                         "(line 1)"));
  }

  // --- the static check ---
  void staticCheck_data() {
    QTest::addColumn<QString>("program");
    QTest::addColumn<QString>("finding");
    QTest::newRow("clean") << "b = rw.detect_object('red')\np = rw.get_grasp_pose('red', b)\nrw.pick_up_object(p)"
                           << "clean";
    QTest::newRow("both branches assign") << "if len('x') > 0:\n    p = t1\nelse:\n    p = t2\nrw.place_object(p)"
                                          << "clean";
    QTest::newRow("one branch returns")
        << "def f(c):\n    if c:\n        return 0\n    else:\n        v = 1\n    return v\nf(1)"
        << "clean";
    QTest::newRow("while True with break") << "while True:\n    p = t1\n    break\nrw.place_object(p)"
                                           << "clean";
    QTest::newRow("def reads a later global") << "def f():\n    return H\nH = 1\nprint(f())"
                                              << "clean";
    QTest::newRow("elif chain misses one")
        << "x = 1\nif x == 0:\n    p = t1\nelif x == 1:\n    p = t2\nrw.place_object(p)"
        << "NameError: name 'p' may be used before it is assigned: not every path to line 6 assigns it (line 6)";
    QTest::newRow("unknown global in def") << "def f():\n    return grasp_pose\nf()"
                                           << "NameError: name 'grasp_pose' is not defined (line 2)";
    QTest::newRow("wrong arity of builtin") << "r = range()"
                                            << "TypeError: range expected at least 1 argument, got 0 (line 1)";
    QTest::newRow("round arity") << "r = round(1, 2, 3)"
                                 << "TypeError: round() takes at most 2 arguments (3 given) (line 1)";
    QTest::newRow("missing two")
        << "p = rw.get_grasp_pose()"
        << "TypeError: get_grasp_pose() missing 2 required positional arguments: 'label' and 'bbox' (line 1)";
    QTest::newRow("shadowed rw is not checked") << "rw = {'a': 1}\nprint(rw)"
                                                << "clean";
    QTest::newRow("findings in line order") << "x = undefined_a\ny = rw.pik()"
                                            << "NameError: name 'undefined_a' is not defined (line 1)";
  }
  void staticCheck() {
    QFETCH(QString, program);
    QFETCH(QString, finding);
    QCOMPARE(QString::fromStdString(first_finding(program.toStdString())), finding);
  }

  void staticCheckReportsEveryFinding() {
    const auto findings = script::check_robot_program("a = b\nrw.pick_object(t1)\nlen()\n", world::default_cell());
    QCOMPARE(findings.size(), std::size_t{3});
    QCOMPARE(findings[1].type(), std::string("AttributeError"));
    QCOMPARE(findings[2].line(), 3);
  }

  // --- the rw API as the backend sees it ---
  void primitivesReachTheBackend() {
    RecordingBackend backend;
    backend.grasp = world::Pose{{0.1, 0.2, 0.3}, {0, 0, 0, 1}};
    const RunResult r = run(
        "b = rw.detect_object('blue block')\np = rw.get_grasp_pose('blue block', b)\nrw.pick_up_object(p, arm='left')\n"
        "q = basket.copy()\nq[2] += 0.05\nrw.place_object(q)\nprint(b, len(p))\n",
        {}, &backend);
    QVERIFY2(r.ok(), r.ok() ? "" : r.error->headline().c_str());
    QCOMPARE(r.output, std::string("BBox('blue block') 7\n"));
    const std::vector<std::string> expected{
        "detect_object('blue block')",
        "get_grasp_pose('blue block', BBox('blue block'))",
        "pick_up_object([0.1, 0.2, 0.3, 0.0, 0.0, 0.0, 1.0], arm='left')",
        "place_object([-0.625, -0.975, 0.8400000000000001, 0.5, -0.5, -0.5, -0.5])",
    };
    QCOMPARE(backend.calls(), expected);
  }

  void sectionPosesComeFromTheCell() {
    world::Cell cell = world::default_cell();
    cell.sections[0].pose.position.z = 1.5;
    RecordingBackend backend;
    const RunResult r = script::run_robot_program("print(t1[2], len(t6), basket[0])", backend, cell);
    QCOMPARE(r.output, std::string("1.5 7 -0.625\n"));
  }
};

QTEST_APPLESS_MAIN(TestScriptInterpreter)
#include "tst_script_interpreter.moc"
