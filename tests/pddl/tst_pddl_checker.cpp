// The static checker: each kind of mistake gets its code, its location and a hint an LLM
// can act on; valid files get nothing.

#include <QtTest>
#include <filesystem>

#include "pddl/checker.h"
#include "pddl/did_you_mean.h"
#include "support/pddl_test_helpers.h"

using namespace nesy::pddl;
using nesy::test::check_texts;
using nesy::test::dump;
using nesy::test::find_code;
using nesy::test::read_file;
using nesy::test::resource_path;

namespace {

std::string blocksworld() {
  return read_file(resource_path("domains/blocksworld.pddl"));
}

// A valid problem for the blocksworld domain with one line replaced by `line3`.
std::string problem_with(const std::string& objects, const std::string& init, const std::string& goal,
                         const std::string& domain_name = "blocksworld") {
  return "(define (problem t) (:domain " + domain_name + ")\n" +  // line 1
         "  (:objects " + objects + ")\n" +                       // line 2
         "  (:init " + init + ")\n" +                             // line 3
         "  (:goal " + goal + "))\n";                             // line 4
}

const std::string kObjects = "red_block blue_block - block t1 t2 - table";
const std::string kInit =
    "(arm-empty) (on-table red_block t1) (on-table blue_block t2) (clear red_block) (clear blue_block)";

}  // namespace

class TestPddlChecker : public QObject {
  Q_OBJECT

 private slots:
  void cleanProblemHasNoDiagnostics() {
    Diagnostics diags;
    check_texts(blocksworld(), problem_with(kObjects, kInit, "(on red_block blue_block)"), diags);
    QVERIFY2(diags.empty(), dump(diags).c_str());
  }

  void domainMismatch() {
    Diagnostics diags;
    check_texts(blocksworld(), problem_with(kObjects, kInit, "(on red_block blue_block)", "blocks-world"), diags);
    const Diagnostic* d = find_code(diags, "pddl.check.domain-mismatch");
    QVERIFY2(d, dump(diags).c_str());
    QCOMPARE(d->range.begin.line, 1u);
    QCOMPARE(d->range.begin.column, 30u);
    QCOMPARE(d->hint, std::string("write '(:domain blocksworld)'"));
  }

  void spaceInNameSuggestsTheJoinedName() {
    Diagnostics diags;
    check_texts(blocksworld(), problem_with(kObjects, kInit, "(on blue block red_block)"), diags);
    QCOMPARE(diags.error_count(), std::size_t{1});  // no follow-on arity error
    const Diagnostic& d = diags.items().at(0);
    QCOMPARE(d.code, std::string("pddl.check.unknown-object"));
    QCOMPARE(d.range.begin.line, 4u);
    QCOMPARE(d.range.begin.column, 14u);
    QCOMPARE(d.range.end.column, 24u);
    QCOMPARE(d.hint, std::string("did you mean 'blue_block'?"));
  }

  void misspelledObjectSuggestsDeclaredOne() {
    Diagnostics diags;
    check_texts(blocksworld(), problem_with(kObjects, kInit, "(on red_blok blue_block)"), diags);
    const Diagnostic* d = find_code(diags, "pddl.check.unknown-object");
    QVERIFY2(d, dump(diags).c_str());
    QCOMPARE(d->hint, std::string("did you mean 'red_block'?"));
  }

  void unknownPredicateSuggestsNearest() {
    Diagnostics diags;
    check_texts(blocksworld(), problem_with(kObjects, kInit + " (ontable red_block t1)", "(on red_block blue_block)"),
                diags);
    const Diagnostic* d = find_code(diags, "pddl.check.unknown-predicate");
    QVERIFY2(d, dump(diags).c_str());
    QCOMPARE(d->range.begin.line, 3u);
    QCOMPARE(d->hint, std::string("did you mean 'on-table'?"));
  }

  void wrongArity() {
    Diagnostics diags;
    check_texts(blocksworld(), problem_with(kObjects, kInit, "(on-table red_block)"), diags);
    const Diagnostic* d = find_code(diags, "pddl.check.arity");
    QVERIFY2(d, dump(diags).c_str());
    QVERIFY(d->message.find("takes 2 arguments, found 1") != std::string::npos);
    QVERIFY(d->hint.find("(on-table ?x - 'block' ?t - 'table')") != std::string::npos);
  }

  void typesSwapped() {
    Diagnostics diags;
    check_texts(blocksworld(), problem_with(kObjects, kInit, "(on-table t1 red_block)"), diags);
    QCOMPARE(diags.error_count(), std::size_t{2});
    const Diagnostic& d = diags.items()[0];
    QCOMPARE(d.code, std::string("pddl.check.type-mismatch"));
    QCOMPARE(d.range.begin.column, 20u);
    QVERIFY(d.message.find("first argument of 'on-table' must be 'block', but 't1' is 'table'") != std::string::npos);
  }

  void unknownTypeAndDuplicateObject() {
    Diagnostics diags;
    check_texts(blocksworld(),
                problem_with("red_block - blok red_block - block t1 - table", "(arm-empty)", "(arm-empty)"), diags);
    const Diagnostic* type = find_code(diags, "pddl.check.unknown-type");
    QVERIFY2(type, dump(diags).c_str());
    QCOMPARE(type->hint, std::string("did you mean 'block'?"));
    const Diagnostic* dup = find_code(diags, "pddl.check.duplicate");
    QVERIFY(dup);
    QCOMPARE(dup->notes.at(0).message, std::string("first declared here"));
  }

  void untypedObjectsAreReportedOnceAtTheirDeclaration() {
    Diagnostics diags;
    check_texts(
        blocksworld(),
        problem_with("red blue t1", "(arm-empty) (on-table red t1) (on blue red) (clear blue)", "(on red blue)"),
        diags);
    QCOMPARE(diags.error_count(), std::size_t{3});  // red, blue, t1: once each, not at every use
    const Diagnostic& d = diags.items()[0];
    QCOMPARE(d.code, std::string("pddl.check.type-mismatch"));
    QCOMPARE(d.range.begin.line, 2u);
    QCOMPARE(d.range.begin.column, 13u);
    QVERIFY2(d.message.find("'red' is declared without a type") != std::string::npos, d.message.c_str());
    QCOMPARE(d.hint, std::string("declare it with its type in ':objects', e.g. 'red - block'"));
  }

  void unknownTypeIsReportedOnceAtTheType() {
    Diagnostics diags;
    check_texts(blocksworld(), problem_with("red blue - blocks t1 - table", "(arm-empty)", "(arm-empty)"), diags);
    QCOMPARE(diags.error_count(), std::size_t{1});
    QCOMPARE(diags.items()[0].range.begin.column, 24u);  // at 'blocks'
  }

  void warningsForSuspiciousButLegal() {
    Diagnostics diags;
    check_texts(blocksworld(),
                problem_with(kObjects + " t3 - table", kInit + " (clear red_block)", "(clear red_block)"), diags);
    QVERIFY2(find_code(diags, "pddl.check.goal-already-true"), dump(diags).c_str());
    QVERIFY(find_code(diags, "pddl.check.duplicate-fact"));
    const Diagnostic* unused = find_code(diags, "pddl.check.unused-object");
    QVERIFY(unused);
    QVERIFY(unused->message.find("'t3'") != std::string::npos);
    // A section the problem never mentions is neither free nor occupied: the one error.
    QCOMPARE(diags.error_count(), std::size_t{1});
    const Diagnostic* nowhere = find_code(diags, "pddl.check.invariant");
    QVERIFY2(nowhere && nowhere->message.find("(clear-table t3)") != std::string::npos, dump(diags).c_str());
  }

  void objectInNegatedGoalCountsAsUsed() {
    Diagnostics diags;
    check_texts(blocksworld(),
                problem_with(kObjects + " t3 - table", kInit, "(and (on red_block blue_block) (not (clear-table t3)))"),
                diags);
    // No unused-object warning for t3; only that :init says nothing about it.
    QCOMPARE(diags.items().size(), std::size_t{1});
    QVERIFY2(diags.items()[0].code == "pddl.check.invariant", dump(diags).c_str());
  }

  void goalNoActionCanAchieve() {
    const std::string domain =
        "(define (domain d) (:requirements :strips) (:predicates (p ?x) (q ?x))"
        "(:action a :parameters (?x) :precondition (p ?x) :effect (not (p ?x))))";
    Diagnostics diags;
    check_texts(domain, "(define (problem t) (:domain d) (:objects o) (:init (p o)) (:goal (q o)))", diags);
    const Diagnostic* d = find_code(diags, "pddl.check.goal-unreachable");
    QVERIFY2(d, dump(diags).c_str());
  }

  void domainErrors() {
    const std::string domain =
        "(define (domain d)\n"
        "  (:requirements :strips :typing)\n"
        "  (:types block - thing block)\n"
        "  (:predicates (p ?x - block) (p ?y))\n"
        "  (:action a :parameters (?x - blok ?x) :precondition (and (p ?y) (r ?x)) :effect (p ?x c1)))\n";
    Diagnostics diags;
    const auto parsed = parse_domain(domain, "d.pddl", diags);
    QVERIFY(parsed && diags.empty());
    check_domain(*parsed, "d.pddl", diags);
    QVERIFY2(find_code(diags, "pddl.check.implicit-type"), dump(diags).c_str());  // 'thing'
    QVERIFY(find_code(diags, "pddl.check.duplicate"));                            // block, p, ?x
    QVERIFY(find_code(diags, "pddl.check.unknown-type"));                         // blok
    QVERIFY(find_code(diags, "pddl.check.unknown-variable"));                     // ?y
    QVERIFY(find_code(diags, "pddl.check.unknown-predicate"));                    // r
    QVERIFY(find_code(diags, "pddl.check.arity"));                                // (p ?x c1)
  }

  void missingRequirementIsAWarning() {
    const std::string domain =
        "(define (domain d) (:requirements :strips) (:types b) (:predicates (p ?x - b))"
        "(:action a :parameters (?x - b) :precondition (not (p ?x)) :effect (p ?x)))";
    Diagnostics diags;
    const auto parsed = parse_domain(domain, "d.pddl", diags);
    QVERIFY(parsed);
    check_domain(*parsed, "d.pddl", diags);
    QCOMPARE(diags.error_count(), std::size_t{0});
    QCOMPARE(diags.warning_count(), std::size_t{2});  // :typing and :negative-preconditions
  }

  void everyCodeIsDocumented() {
    // Every code the sources can emit has a row in docs/diagnostics.md.
    const std::string docs = read_file(std::string(NESY_SOURCE_DIR) + "/docs/diagnostics.md");
    std::size_t codes = 0;
    for (const auto& entry : std::filesystem::directory_iterator(std::string(NESY_SOURCE_DIR) + "/core/pddl")) {
      const std::string source = read_file(entry.path().string());
      // Codes are string literals: "pddl.<letters, dots, dashes>".
      for (std::size_t at = source.find("\"pddl."); at != std::string::npos; at = source.find("\"pddl.", at + 1)) {
        const std::size_t end = source.find('"', at + 1);
        const std::string code = source.substr(at + 1, end - at - 1);
        if (code.find_first_not_of("abcdefghijklmnopqrstuvwxyz.-") != std::string::npos) continue;
        ++codes;
        QVERIFY2(docs.find("`" + code + "`") != std::string::npos,
                 (code + " is missing from docs/diagnostics.md").c_str());
      }
    }
    QVERIFY(codes > 30);
  }

  void didYouMeanIgnoresSeparatorsAndCase() {
    QCOMPARE(closest_name("on_table", {"on", "on-table", "clear"}), std::string("on-table"));
    QCOMPARE(closest_name("blueblock", {"blue_block", "red_block"}), std::string("blue_block"));
    QCOMPARE(closest_name("hand-empty", {"arm-empty", "holding"}), std::string("arm-empty"));  // classic STRIPS name
    QCOMPARE(closest_name("gripper", {"arm-empty", "holding"}), std::string());                // too far: no guess
    QCOMPARE(closest_name("in", {"on"}), std::string());
    QCOMPARE(edit_distance("stack", "stakc"), std::size_t{1});
  }
};

QTEST_APPLESS_MAIN(TestPddlChecker)
#include "tst_pddl_checker.moc"
