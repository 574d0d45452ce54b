// Finding the PDDL problem or the program in replies written the way chat models write
// them: prose around the block, several blocks, self-corrections, missing fences, CRLF.

#include <QtTest>

#include "llm/extract.h"
#include "pddl/analysis.h"
#include "support/pddl_test_helpers.h"

using namespace nesy;
using namespace nesy::llm;

namespace {

const std::string kProblem =
    "(define (problem stack)\n"
    "  (:domain blocksworld)\n"
    "  (:objects red green blue - block t1 t2 t3 t4 t5 t6 basket - table)\n"
    "  (:init (arm-empty) (on-table green t2) (on red green) (on blue red) (clear blue)\n"
    "         (clear-table t1) (clear-table t3) (clear-table t4) (clear-table t5) (clear-table t6)\n"
    "         (clear-table basket))\n"
    "  (:goal (and (on-table red t6) (on green red) (on blue green))))\n";

const std::string kDomainHead =
    "(define (domain blocksworld)\n  (:requirements :strips :typing)\n  (:types block table))\n";

Extraction must(const ExtractResult& r) {
  if (!r.ok()) qFatal("extraction failed: %s", r.error.c_str());
  return *r.block;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

}  // namespace

class TestLlmExtract : public QObject {
  Q_OBJECT

 private slots:
  void fencedPddlWithProseAround() {
    const Extraction e = must(extract("Sure! Here is the PDDL problem for your goal:\n\n```pddl\n" + kProblem +
                                          "```\n\nLet me know if you need anything else.",
                                      Artifact::Problem));
    QCOMPARE(e.text, kProblem);
    QCOMPARE(e.fence_info, std::string("pddl"));
    QVERIFY(e.fenced && e.complete);
    QCOMPARE(e.candidates, std::size_t{1});
  }

  void lispAndUnlabelledAndTildeFences() {
    for (const std::string& open :
         {std::string("```lisp"), std::string("```"), std::string("~~~"), std::string("```PDDL")}) {
      const std::string close = open[0] == '~' ? "~~~" : "```";
      const Extraction e = must(extract("Problem:\n" + open + "\n" + kProblem + close + "\n", Artifact::Problem));
      QCOMPARE(e.text, kProblem);
      QVERIFY(e.complete);
    }
  }

  void unfencedProblemIsScannedToItsBalancingParen() {
    const Extraction e =
        must(extract("Here you go (as requested):\n" + kProblem + "Hope this helps! (Ask again.)", Artifact::Problem));
    QCOMPARE(e.text, kProblem);
    QVERIFY(!e.fenced && e.complete);
  }

  void parenthesesInCommentsDoNotCount() {
    const std::string commented = replaced(kProblem, "(clear blue)", "(clear blue) ; blue is on top (nothing on it\n");
    const Extraction e = must(extract("Answer: " + commented + "\nDone.", Artifact::Problem));
    QCOMPARE(e.text, commented);
    QVERIFY(e.complete);
  }

  void picksTheProblemOverTheDomain() {
    const std::string reply =
        "The domain is:\n```pddl\n" + kDomainHead + "```\nand the problem:\n```pddl\n" + kProblem + "```\n";
    QCOMPARE(must(extract(reply, Artifact::Problem)).text, kProblem);
    QCOMPARE(must(extract(reply, Artifact::Domain)).text, kDomainHead);
  }

  void aReplyThatCorrectsItselfGivesTheLastCompleteBlock() {
    const std::string wrong = replaced(kProblem, "(on-table red t6)", "(on red t6)");
    const std::string reply =
        "```pddl\n" + wrong + "```\nWait, `on` takes two blocks. Corrected:\n```pddl\n" + kProblem + "```";
    const Extraction e = must(extract(reply, Artifact::Problem));
    QCOMPARE(e.text, kProblem);
    QCOMPARE(e.candidates, std::size_t{2});
  }

  void aTruncatedLastBlockLosesToAnEarlierCompleteOne() {
    const std::string cut = kProblem.substr(0, kProblem.size() / 2);
    const std::string reply = "```pddl\n" + kProblem + "```\nA tidier version:\n```pddl\n" + cut;
    const Extraction e = must(extract(reply, Artifact::Problem));
    QCOMPARE(e.text, kProblem);
    QVERIFY(e.complete);
  }

  void missingClosingFenceRunsToTheEnd() {
    const Extraction e = must(extract("```pddl\n" + kProblem + "\n\n", Artifact::Problem));
    QCOMPARE(e.text, kProblem);
    QVERIFY(e.fenced && !e.complete);  // the only candidate: returned, marked incomplete
  }

  void unbalancedProblemIsReturnedForTheCheckerToReport() {
    const std::string broken = replaced(kProblem, "(on red green)", "(on red green");
    const Extraction e = must(extract("```pddl\n" + broken + "```", Artifact::Problem));
    QCOMPARE(e.text, broken);
    QVERIFY(!e.complete);
    const pddl::SourceText d{"blocksworld.pddl", test::read_file(test::resource_path("domains/blocksworld.pddl"))};
    const pddl::SourceText p{"problem.pddl", e.text};
    QVERIFY(test::find_code(pddl::analyze(d, &p).diagnostics, "pddl.syntax.unbalanced") != nullptr);
  }

  void crlfRepliesComeOutWithLf() {
    const std::string crlf = replaced("Here:\n```pddl\n" + kProblem + "```\nBye\n", "\n", "\r\n");
    QCOMPARE(must(extract(crlf, Artifact::Problem)).text, kProblem);
    QCOMPARE(must(extract(replaced(crlf, "\r\n", "\r"), Artifact::Problem)).text, kProblem);  // old Mac CR
  }

  void caseInsensitiveHeader() {
    const std::string upper = replaced(kProblem, "(define (problem", "(DEFINE  ( Problem");
    QCOMPARE(must(extract("Result:\n" + upper, Artifact::Problem)).text, upper);
  }

  void fenceGluedToTheLastLine() {
    std::string glued = kProblem;
    glued.pop_back();
    const Extraction e = must(extract("```pddl\n" + glued + "```\nThat's it.", Artifact::Problem));
    QCOMPARE(e.text, kProblem);
    QVERIFY(e.complete);
  }

  void indentedFenceInAListItem() {
    std::string indented;
    for (const std::string& line : {std::string("1. The problem:"), std::string("   ```pddl")}) indented += line + "\n";
    indented += kProblem + "   ```\n2. Run the planner.\n";
    QCOMPARE(must(extract(indented, Artifact::Problem)).text, kProblem);
  }

  void pddlFragmentWithoutDefineIsStillReturned() {
    const Extraction e = must(extract("Only the init changes:\n```pddl\n(:init (arm-empty))\n```", Artifact::Problem));
    QCOMPARE(e.text, std::string("(:init (arm-empty))\n"));
    QVERIFY(!e.complete);
  }

  void noPddlIsAClearError() {
    const ExtractResult r = extract("I'm sorry, I cannot help with that.", Artifact::Problem);
    QVERIFY(!r.ok());
    QCOMPARE(r.error, std::string("the reply contains no PDDL problem (no '(define (problem' and no ```pddl block)"));
    QVERIFY(!extract("```json\n{\"a\": 1}\n```", Artifact::Problem).ok());
  }

  void byteOrderMarkIsIgnored() {
    QCOMPARE(must(extract("\xEF\xBB\xBF" + kProblem, Artifact::Problem)).text, kProblem);
  }

  void extractedProblemChecksClean() {
    const pddl::SourceText d{"blocksworld.pddl", test::read_file(test::resource_path("domains/blocksworld.pddl"))};
    const pddl::SourceText p{"problem.pddl", must(extract("Sure!\r\n```pddl\r\n" + replaced(kProblem, "\n", "\r\n") +
                                                              "```\r\nAnything else?",
                                                          Artifact::Problem))
                                                 .text};
    const pddl::Analysis a = pddl::analyze(d, &p);
    QVERIFY2(a.ok(), test::dump(a.diagnostics).c_str());
  }

  // Programs.

  void pythonBlockWithProse() {
    const std::string program = "grasp = rw.get_grasp_pose(\"blue\")\nrw.pick(\"left\", grasp)\n";
    for (const char* info : {"python", "py", "Python3"}) {
      const Extraction e = must(extract(
          std::string("Here is the code:\n```") + info + "\n" + program + "```\nIt picks blue.", Artifact::Program));
      QCOMPARE(e.text, program);
    }
  }

  void programSkipsPddlBlocks() {
    const std::string program = "rw.place(\"left\", rw.get_place_pose(\"t6\"))\n";
    const std::string reply = "Plan:\n```pddl\n(unstack blue red)\n```\nCode:\n```\n" + program + "```\n";
    const Extraction e = must(extract(reply, Artifact::Program));
    QCOMPARE(e.text, program);
    QCOMPARE(e.candidates, std::size_t{1});
  }

  void lastOfSeveralPythonBlocks() {
    const std::string first = "rw.pick_up(\"left\", p)\n";
    const std::string second = "rw.pick(\"left\", p)\n";
    const std::string reply =
        "```python\n" + first + "```\nOops, the primitive is `pick`:\n```python\n" + second + "```";
    QCOMPARE(must(extract(reply, Artifact::Program)).text, second);
  }

  void unfencedCodeAmidProse() {
    const std::string code =
        "# step 1: (unstack blue red)\n"
        "grasp_pose = rw.get_grasp_pose(\"blue\")\n"
        "rw.pick(\"left\", grasp_pose)\n"
        "\n"
        "for i in range(2):\n"
        "    print(i)\n"
        "x, y = 1, 2\n";
    const Extraction e =
        must(extract("Sure. Here is the program:\n\n" + code + "\nThis moves the blue block.\n", Artifact::Program));
    QCOMPARE(e.text, code);
    QVERIFY(!e.fenced);
  }

  void noProgramIsAClearError() {
    const ExtractResult r = extract("Sure. I will do that.\nFirst, pick the blue block.", Artifact::Program);
    QVERIFY(!r.ok());
    QCOMPARE(r.error, std::string("the reply contains no program (no ```python block and no line of code)"));
  }

  void programWithCrlfAndMissingFence() {
    const Extraction e =
        must(extract("```python\r\nrw.pick(\"right\", g)\r\nrw.place(\"right\", q)\r\n", Artifact::Program));
    QCOMPARE(e.text, std::string("rw.pick(\"right\", g)\nrw.place(\"right\", q)\n"));
    QVERIFY(!e.complete);
  }
};

QTEST_APPLESS_MAIN(TestLlmExtract)
#include "tst_llm_extract.moc"
