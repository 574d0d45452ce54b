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
    // Issue 21 item 9: where the sandbox differed from CPython 3.11 without saying so.
    QTest::newRow("str escapes: \\u \\U octal \\x and the simple ones")
        << "print(len('\\u0041'), '\\u0041\\x42\\103', len('\\U0001F600'), len('\\777'), '\\1234', len('\\0'),"
           " ['\\a\\b\\f\\v\\0'])"
        << "1 ABC 1 1 S4 1 ['\\x07\\x08\\x0c\\x0b\\x00']\n";
    QTest::newRow("unknown escapes stay, raw strings unchanged")
        << "print(len('\\q'), '\\q\\8', len(r'\\u0041'), r'\\n', 'a\\\nb')"
        << "2 \\q\\8 6 \\n ab\n";
    QTest::newRow("len, indexing and slicing count code points")
        << "s = 'h\\u00e9llo\\U0001F600'\nprint(len(s), s[1], s[-1], s[1:3], s[::-1], [s[5]])"
        << "6 é 😀 él 😀olléh ['😀']\n";
    QTest::newRow("a lone surrogate is one code point, shown escaped")
        << "print(len('\\ud800'), ['\\ud800', '\\x80\\xa0\\xad\\xe9'])"
        << "1 ['\\ud800', '\\x80\\xa0\\xadé']\n";
    QTest::newRow("CR-only line ends") << "x = 1\ry = 2\rprint(x + y)\r"
                                       << "3\n";
    QTest::newRow("mixed CR, CRLF and LF line ends, in strings too") << "x = '''a\r\nb\rc'''\r\ny = 2\rprint([x], y)\n"
                                                                     << "['a\\nb\\nc'] 2\n";
    QTest::newRow("form feed resets the indentation count") << "\fx = 1\nif x:\n    x = 2\n\f    print(x)"
                                                            << "2\n";
    QTest::newRow("consistent tabs") << "if 1:\n\tx = 1\n\tif x:\n\t\tprint(x)"
                                     << "1\n";
    QTest::newRow("200 nested parentheses (CPython's limit)")
        << QString("x = %1-1%2\nprint(x)").arg(QString(200, '('), QString(200, ')')) << "-1\n";
    QTest::newRow("200 nested lists") << "x = " + QString(200, '[') + QString(200, ']') + "\nprint(len(x))"
                                      << "1\n";
    QTest::newRow("an expression 1000 deep") << "x = " + QString(999, '-') + "1\nprint(x)"
                                             << "-1\n";
    QTest::newRow("99 levels of indentation") << [] {
      QString p;
      for (int i = 0; i < 99; ++i) p += QString(i, ' ') + "if 1:\n";
      return p + QString(99, ' ') + "print('deep')\n";
    }() << "deep\n";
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
    // Issue 21 item 9: CPython's errors where the sandbox used to accept or differ.
    QTest::newRow("truncated \\x") << "x = 'ab\\x4'"
                                   << "SyntaxError: (unicode error) 'unicodeescape' codec can't decode bytes in "
                                      "position 2-4: truncated \\xXX escape (line 1)";
    QTest::newRow("truncated \\u") << "x = 'ab\\u12g'"
                                   << "SyntaxError: (unicode error) 'unicodeescape' codec can't decode bytes in "
                                      "position 2-5: truncated \\uXXXX escape (line 1)";
    QTest::newRow("truncated \\U") << "x = '\\U1234'"
                                   << "SyntaxError: (unicode error) 'unicodeescape' codec can't decode bytes in "
                                      "position 0-5: truncated \\UXXXXXXXX escape (line 1)";
    QTest::newRow("\\U above U+10FFFF") << "x = '\\U0011FFFF'"
                                        << "SyntaxError: (unicode error) 'unicodeescape' codec can't decode bytes in "
                                           "position 0-9: illegal Unicode character (line 1)";
    QTest::newRow("escape position counts a non-ASCII character as ten")
        << "x = 'é\\x4'"
        << "SyntaxError: (unicode error) 'unicodeescape' codec can't decode bytes in position 10-12: truncated "
           "\\xXX escape (line 1)";
    QTest::newRow("escape error on the literal's last line")
        << "x = 1\ny = '''a\nb\n\\x4'''"
        << "SyntaxError: (unicode error) 'unicodeescape' codec can't decode bytes in position 4-6: truncated \\xXX "
           "escape (line 4)";
    QTest::newRow("\\N{...} refused by name")
        << "x = '\\N{LATIN SMALL LETTER A}'"
        << "SyntaxError: \\N{...} escapes (Unicode character names) are not supported in robot programs; write the "
           "character as \\uXXXX (line 1)";
    QTest::newRow("malformed \\N") << "x = '\\N'"
                                   << "SyntaxError: (unicode error) 'unicodeescape' codec can't decode bytes in "
                                      "position 0-1: malformed \\N character escape (line 1)";
    QTest::newRow("printing a lone surrogate")
        << "print('a', '\\ud800')"
        << "UnicodeEncodeError: 'utf-8' codec can't encode character '\\ud800' in position 0: surrogates not "
           "allowed (line 1)";
    QTest::newRow("tab, then eight spaces") << "if 1:\n\tx = 1\n        y = 2"
                                            << "TabError: inconsistent use of tabs and spaces in indentation (line 3)";
    QTest::newRow("eight spaces, then a tab")
        << "if 1:\n        x = 1\n\ty = 2"
        << "TabError: inconsistent use of tabs and spaces in indentation (line 3)";
    QTest::newRow("spaces and a tab, then a tab") << "if 1:\n  \tx = 1\n\ty = 2"
                                                  << "TabError: inconsistent use of tabs and spaces in indentation "
                                                     "(line 3)";
    QTest::newRow("form feed makes the body unindented") << "if 1:\n    \fx = 1"
                                                         << "IndentationError: expected an indented block after 'if' "
                                                            "statement on line 1 (line 2)";
    QTest::newRow("CR line ends keep line numbers") << "x = 1\ry = 2\r\nz = w\r"
                                                    << "NameError: name 'w' is not defined (line 3)";
    QTest::newRow("201 nested parentheses")
        << "x = " + QString(201, '(') + "1" + QString(201, ')') << "SyntaxError: too many nested parentheses (line 1)";
    QTest::newRow("an expression 1001 deep") << "x = " + QString(1000, '-') + "1"
                                             << "RecursionError: maximum recursion depth exceeded during compilation "
                                                "(line 1)";
    QTest::newRow("100 levels of indentation") << [] {
      QString p;
      for (int i = 0; i < 100; ++i) p += QString(i, ' ') + "if 1:\n";
      return p + QString(100, ' ') + "pass\n";
    }() << "IndentationError: too many levels of indentation (line 101)";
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

  // Program text as bytes: what is not UTF-8 is refused where it is, as CPython refuses it.
  void sourceBytes_data() {
    QTest::addColumn<QByteArray>("program");
    QTest::addColumn<QString>("outcome");
    QTest::newRow("invalid start byte") << QByteArray("x = 1\ny = '\xff'\n")
                                        << "SyntaxError: (unicode error) 'utf-8' codec can't decode byte 0xff in "
                                           "column 6: invalid start byte (line 2)";
    QTest::newRow("truncated sequence in a comment")
        << QByteArray("x = 1  # \xc3(\n")
        << "SyntaxError: (unicode error) 'utf-8' codec can't decode byte 0xc3 in column 10: invalid continuation "
           "byte (line 1)";
    QTest::newRow("encoded surrogate") << QByteArray("x = '\xed\xa0\x80'\n")
                                       << "SyntaxError: (unicode error) 'utf-8' codec can't decode byte 0xed in "
                                          "column 6: invalid continuation byte (line 1)";
    QTest::newRow("above U+10FFFF, after a CR line end")
        << QByteArray("x = 1\ry = '\xf4\x90\x80\x80'\n")
        << "SyntaxError: (unicode error) 'utf-8' codec can't decode byte 0xf4 in column 6: invalid continuation "
           "byte (line 2)";
    QTest::newRow("overlong") << QByteArray("x = '\xc0\xaf'\n")
                              << "SyntaxError: (unicode error) 'utf-8' codec can't decode byte 0xc0 in column 6: "
                                 "invalid start byte (line 1)";
    QTest::newRow("a BOM is skipped") << QByteArray("\xef\xbb\xbfprint('\xc3\xa9')\n") << "é\n";
  }
  void sourceBytes() {
    QFETCH(QByteArray, program);
    QFETCH(QString, outcome);
    const std::string text(program.constData(), static_cast<std::size_t>(program.size()));
    QCOMPARE(QString::fromStdString(::outcome(text)), outcome);
    // The static check reports the same first error (it parses the same way).
    if (outcome.contains("Error:")) QCOMPARE(QString::fromStdString(first_finding(text)), outcome);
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
    // Issue 21 item 9: the string budget counts characters (code points), as it says and len() does.
    QTest::newRow("600 two-byte characters fit 1000") << "s = '\\u00e9' * 600\nt = s + s[:300]\nprint(len(t))"
                                                      << "900\n";
    QTest::newRow("a literal of 600 two-byte characters")
        << QString("s = '%1'\nprint(len(s), len(f'{s}{s[:10]}'))").arg(QString(600, QChar(0xE9))) << "600 610\n";
    QTest::newRow("1001 two-byte characters")
        << "s = 'é' * 1001"
        << "RuntimeError: string length budget exceeded: a string of 1001 characters (limit 1000) (line 1)";
    QTest::newRow("printing 150 two-byte characters fits 200")
        << "print('é' * 150)" << QString(150, QChar(0xE9)) + "\n";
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
