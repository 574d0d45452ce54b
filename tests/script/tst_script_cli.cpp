// `nesyplan script check` and `nesyplan script run` (README "Command line"): exit codes, and the
// error text exactly as the LLM receives it.

#include <QtTest>
#include <filesystem>
#include <fstream>

#include "support/cli_test_helpers.h"
#include "support/pddl_test_helpers.h"
#include "support/run_process.h"

using nesy::test::cli_path;
using nesy::test::data_path;
using nesy::test::resource_path;
using nesy::test::run_process;

class TestScriptCli : public QObject {
  Q_OBJECT

 private slots:
  void checkClean() {
    const auto r = run_process({cli_path(), "script", "check", data_path("script/ok_stack_fig5.py")});
    QCOMPARE(r.exit_code, 0);
    QVERIFY(r.out.find(": ok") != std::string::npos);
  }

  void checkPrintsEveryFindingAsPython() {
    nesy::test::TempFiles files;
    const std::string p = files.write("prog.py", "bbox = rw.detect_object('red')\nrw.pick_object(pose)\n");
    const auto r = run_process({cli_path(), "script", "check", p});
    QCOMPARE(r.exit_code, 1);
    // As CPython evaluates: the callee before its argument; each finding quotes its line.
    QCOMPARE(r.out, std::string("Traceback (most recent call last):\n"
                                "  File \"prog.py\", line 2\n"
                                "    rw.pick_object(pose)\n"
                                "AttributeError: module 'rw' has no attribute 'pick_object'. Did you mean: "
                                "'pick_up_object'? (line 2)\n"
                                "Traceback (most recent call last):\n"
                                "  File \"prog.py\", line 2\n"
                                "    rw.pick_object(pose)\n"
                                "NameError: name 'pose' is not defined (line 2)\n"));
  }

  void checkSyntaxError() {
    const auto r = run_process({cli_path(), "script", "check", data_path("script/bad_import.py")});
    QCOMPARE(r.exit_code, 1);
    QCOMPARE(r.out, std::string("  File \"bad_import.py\", line 1\n    import os\n"
                                "SyntaxError: 'import' is not supported in robot programs (line 1)\n"));
  }

  void runWithSceneAndPlan() {
    const auto r = run_process({cli_path(), "script", "run", data_path("script/ok_rearrange_fig7.py"), "--scene",
                                resource_path("scenes/rearrange.scene.json"), "--plan",
                                resource_path("domains/examples/rearrange.plan")});
    QCOMPARE(r.exit_code, 0);
    QVERIFY2(r.out.find("the effect matches the plan (8 steps)") != std::string::npos, r.out.c_str());
  }

  void runEffectMismatch() {
    const auto r =
        run_process({cli_path(), "script", "run", data_path("script/bad_effect_wrong_section.py"), "--scene",
                     resource_path("scenes/stack.scene.json"), "--plan", resource_path("domains/examples/stack.plan")});
    QCOMPARE(r.exit_code, 1);
    QVERIFY2(r.out.rfind("code.effect-mismatch: program leaves red on t5; plan expects (on-table red t6)\n", 0) == 0,
             r.out.c_str());
  }

  void runPrimitiveErrorWithTraceback() {
    const auto r = run_process({cli_path(), "script", "run", data_path("script/bad_pick_covered.py"), "--scene",
                                resource_path("scenes/stack.scene.json")});
    QCOMPARE(r.exit_code, 1);
    QCOMPARE(r.out,
             std::string("Traceback (most recent call last):\n"
                         "  File \"bad_pick_covered.py\", line 3, in <module>\n"
                         "    rw.pick_up_object(pose)\n"
                         "RuntimeError: pick_up_object: cannot grasp 'red' on t2: 'blue' stands on it (line 3)\n"));
  }

  void runHostileProgramEndsCleanly() {
    const auto r = run_process({cli_path(), "script", "run", data_path("script/hostile_while_true.py")}, 60);
    QVERIFY(!r.hung);
    QCOMPARE(r.signal, 0);
    QCOMPARE(r.exit_code, 1);
    QVERIFY(r.out.find("RuntimeError: step budget exceeded (100000 steps) (line 2)\n") != std::string::npos);
  }

  void runPrintsProgramOutput() {
    nesy::test::TempFiles files;
    const std::string p = files.write("p.py", "print('hello', t1[2])\n");
    const auto r = run_process({cli_path(), "script", "run", p});
    QCOMPARE(r.exit_code, 0);
    QVERIFY(r.out.rfind("hello 0.79\n", 0) == 0);
  }

  // Issue 21 item 9: a program over the size budget is the sandbox's budget error (code.type),
  // found by the file's size: a sparse 5 GB file is refused without being read.
  void programOverTheSizeBudget() {
    nesy::test::TempFiles files;
    const std::string big = files.path("big.py");
    { std::ofstream(big, std::ios::binary).put('x'); }
    std::filesystem::resize_file(big, std::uintmax_t{5} << 30);
    for (const char* mode : {"check", "run"}) {
      const auto r = run_process({cli_path(), "script", mode, big}, 60);
      QCOMPARE(r.exit_code, 1);
      QCOMPARE(r.out, std::string("Traceback (most recent call last):\n"
                                  "  File \"big.py\", line 1\n"
                                  "RuntimeError: program size budget exceeded: 5368709120 bytes (limit 1000000) "
                                  "(line 1)\n"));
      QVERIFY2(r.err.find("pddl.") == std::string::npos, r.err.c_str());
      QVERIFY2(r.max_rss_kb < 200 * 1024, std::to_string(r.max_rss_kb).c_str());  // not read into memory
    }
    // Just over the budget: the same error, not a PDDL one.
    const std::string over = files.write("over.py", std::string(1'000'001, '\n'));
    const auto r = run_process({cli_path(), "script", "check", over});
    QCOMPARE(r.exit_code, 1);
    QVERIFY2(r.out.find("RuntimeError: program size budget exceeded: 1000001 bytes (limit 1000000) (line 1)\n") !=
                 std::string::npos,
             r.out.c_str());
  }

  void errorsAndUsage() {
    QCOMPARE(run_process({cli_path(), "script", "check", "/nonexistent/prog.py"}).exit_code, 1);
    QCOMPARE(
        run_process({cli_path(), "script", "run", data_path("script/ok_stack_fig5.py"), "--scene", "/nonexistent.json"})
            .exit_code,
        1);
    QCOMPARE(run_process({cli_path(), "script"}).exit_code, 2);
    QCOMPARE(run_process({cli_path(), "script", "run"}).exit_code, 2);
    QCOMPARE(run_process({cli_path(), "script", "run", "x.py", "--bogus"}).exit_code, 2);
  }
};

QTEST_APPLESS_MAIN(TestScriptCli)
#include "tst_script_cli.moc"
