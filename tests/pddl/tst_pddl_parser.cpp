// The parser: what it builds from valid text, and the located diagnostics and recovery
// it gives on broken text.

#include <QtTest>

#include "pddl/parse.h"
#include "support/pddl_test_helpers.h"

using namespace nesy::pddl;
using nesy::test::dump;
using nesy::test::find_code;

namespace {

const char* const kTypedDomain = R"((define (domain Cell)
  (:requirements :strips :typing :negative-preconditions :equality :action-costs)
  (:types block table - object arm)
  (:constants basket - table)
  (:predicates (on ?x - block ?y - block) (on-table ?x - block ?t - (either table)) (clear ?x - block))
  (:functions (total-cost) - number (dist ?a ?b - table) - number)
  (:action Move
    :parameters (?x - block ?from ?to - table)
    :precondition (and (on-table ?x ?from) (not (= ?from ?to)) (clear ?x))
    :effect (and (not (on-table ?x ?from)) (on-table ?x ?to) (increase (total-cost) (dist ?from ?to)))))
)";

}  // namespace

class TestPddlParser : public QObject {
  Q_OBJECT

 private slots:
  void parsesTypedDomainWithCosts() {
    Diagnostics diags;
    const auto d = parse_domain(kTypedDomain, "cell.pddl", diags);
    QVERIFY2(d && diags.empty(), dump(diags).c_str());
    QCOMPARE(d->name, std::string("cell"));  // names are case-insensitive, stored lower-case
    QCOMPARE(d->requirements.size(), std::size_t{5});
    QCOMPARE(d->types.size(), std::size_t{3});
    QCOMPARE(d->types[0].types, std::vector<std::string>{"object"});
    QCOMPARE(d->types[2].name, std::string("arm"));
    QCOMPARE(d->constants.at(0).types, std::vector<std::string>{"table"});
    QCOMPARE(d->predicates.at(1).params.at(1).types, std::vector<std::string>{"table"});
    QCOMPARE(d->functions.size(), std::size_t{2});
    QCOMPARE(d->functions[1].params.size(), std::size_t{2});
    const Action& a = d->actions.at(0);
    QCOMPARE(a.name, std::string("move"));
    QCOMPARE(a.params.size(), std::size_t{3});
    QCOMPARE(a.params[1].types, std::vector<std::string>{"table"});
    QCOMPARE(a.precondition.kind, Condition::Kind::And);
    QCOMPARE(a.precondition.children.at(1).kind, Condition::Kind::Not);
    QCOMPARE(a.precondition.children[1].children.at(0).kind, Condition::Kind::Equal);
    QCOMPARE(a.effect.literals.size(), std::size_t{2});
    QVERIFY(a.effect.literals[0].negated);
    QCOMPARE(a.effect.increases.size(), std::size_t{1});
    QVERIFY(a.effect.increases[0].function.has_value());
    QCOMPARE(a.effect.increases[0].function->function, std::string("dist"));
  }

  void recordsSourceRanges() {
    Diagnostics diags;
    const auto d = parse_domain(kTypedDomain, "cell.pddl", diags);
    QVERIFY(d);
    const Atom& atom = d->actions[0].precondition.children[0].atom;  // (on-table ?x ?from) on line 9
    QCOMPARE(atom.origin.range.begin.line, 9u);
    QCOMPARE(atom.origin.range.begin.column, 24u);
    QCOMPARE(atom.origin.range.end.column, 43u);  // one past its ')'
    QCOMPARE(atom.args.at(1).origin.range.begin.column, 37u);
  }

  void parsesProblemWithCostsAndMetric() {
    Diagnostics diags;
    const auto p = parse_problem(R"(
      ; comment before
      (define (problem P1) (:domain cell)
        (:objects a b - block t1 t2 - table)
        (:init (on-table a t1) (on-table b t2) (clear a) (= (total-cost) 0) (= (dist t1 t2) 3))
        (:goal (and (on a b) (not (clear b))))
        (:metric minimize (total-cost))))",
                                 "p.pddl", diags);
    QVERIFY2(p && diags.empty(), dump(diags).c_str());
    QCOMPARE(p->objects.size(), std::size_t{4});
    QCOMPARE(p->init.size(), std::size_t{3});
    QCOMPARE(p->init_values.size(), std::size_t{2});
    QCOMPARE(p->init_values[1].value, std::int64_t{3});
    QCOMPARE(p->goal.children.size(), std::size_t{2});
    QVERIFY(p->minimize_total_cost);
  }

  void parsesPlanWithCostComment() {
    Diagnostics diags;
    const auto plan = parse_plan("; cost = 2 (unit cost)\n(PICKUP a t1)\n(putdown a t2) ; done\n", "p.plan", diags);
    QVERIFY2(plan && diags.empty(), dump(diags).c_str());
    QCOMPARE(plan->steps.size(), std::size_t{2});
    QCOMPARE(plan->steps[0].action, std::string("pickup"));
    QCOMPARE(plan->steps[1].args, (std::vector<std::string>{"a", "t2"}));
    QCOMPARE(plan->declared_cost, std::optional<std::int64_t>(2));
  }

  void detectsFileKind() {
    QCOMPARE(detect_file_kind("(define (domain x))"), FileKind::Domain);
    QCOMPARE(detect_file_kind("Here it is:\n(define\n (PROBLEM x))"), FileKind::Problem);
    QCOMPARE(detect_file_kind("hello"), FileKind::Unknown);
  }

  void missingParenBeforeNextSectionIsLocatedAndRecovered() {
    Diagnostics diags;
    const auto p = parse_problem(
        "(define (problem p) (:domain d)\n"
        "  (:objects a b)\n"
        "  (:init (on a b) (clear a)\n"
        "  (:goal (on b a)))\n",
        "p.pddl", diags);
    QVERIFY(p);
    QCOMPARE(diags.error_count(), std::size_t{1});
    const Diagnostic& d = diags.items()[0];
    QCOMPARE(d.code, std::string("pddl.syntax.unbalanced"));
    QCOMPARE(d.range.begin.line, 3u);  // where the ')' belongs: after (clear a)
    QCOMPARE(d.range.begin.column, 28u);
    QVERIFY(d.message.find("'(:init'") != std::string::npos);
    QCOMPARE(d.notes.at(0).range.begin.line, 3u);  // "(:init opened here"
    // Recovery: the goal after the missing ')' was still read.
    QCOMPARE(p->goal.kind, Condition::Kind::Atom);
    QCOMPARE(p->goal.atom.predicate, std::string("on"));
    QCOMPARE(p->init.size(), std::size_t{2});
  }

  void missingParenInsideAtomIsRecovered() {
    Diagnostics diags;
    const auto p =
        parse_problem("(define (problem p) (:domain d) (:objects a b)\n(:init (on a b (clear a))\n(:goal (on b a)))",
                      "p.pddl", diags);
    QVERIFY(p);
    QCOMPARE(diags.error_count(), std::size_t{1});
    QCOMPARE(diags.items()[0].code, std::string("pddl.syntax.unbalanced"));
    QCOMPARE(diags.items()[0].range.begin.line, 2u);
    QCOMPARE(diags.items()[0].range.begin.column, 15u);  // right after "(on a b"

    QCOMPARE(p->init.size(), std::size_t{2});
  }

  void reportsEveryIndependentError() {
    Diagnostics diags;
    (void)parse_problem(
        "(define (problem p) (:domain d)\n"
        "  (:objects a, b)\n"                   // comma
        "  (:init (on a b) (not (clear a)))\n"  // negative init
        "  (:goal (or (on b a) (on a b))))\n",  // unsupported
        "p.pddl", diags);
    QVERIFY(find_code(diags, "pddl.syntax.unexpected-char"));
    QVERIFY(find_code(diags, "pddl.syntax.negative-init"));
    QVERIFY(find_code(diags, "pddl.unsupported"));
    QCOMPARE(find_code(diags, "pddl.syntax.unexpected-char")->range.begin.line, 2u);
    QCOMPARE(find_code(diags, "pddl.syntax.negative-init")->range.begin.line, 3u);
    QCOMPARE(find_code(diags, "pddl.unsupported")->range.begin.line, 4u);
  }

  void refusesUnsupportedRequirementsAndSections() {
    Diagnostics diags;
    (void)parse_domain(
        "(define (domain d) (:requirements :strips :conditional-effects)\n"
        "(:predicates (p ?x))\n"
        "(:derived (q ?x) (p ?x))\n"
        "(:action a :parameters (?x) :precondition (p ?x) :effect (when (p ?x) (not (p ?x)))))",
        "d.pddl", diags);
    std::vector<unsigned> lines;
    for (const Diagnostic& d : diags.items()) {
      QCOMPARE(d.code, std::string("pddl.unsupported"));
      lines.push_back(d.range.begin.line);
    }
    QCOMPARE(lines, (std::vector<unsigned>{1, 3, 4}));
  }

  void unknownRequirementSuggestsNearest() {
    Diagnostics diags;
    (void)parse_domain("(define (domain d) (:requirements :typeing) (:predicates (p)))", "d.pddl", diags);
    const Diagnostic* d = find_code(diags, "pddl.syntax.unknown-requirement");
    QVERIFY2(d, dump(diags).c_str());
    QCOMPARE(d->hint, std::string("did you mean ':typing'?"));
  }

  void variableInProblemIsAnError() {
    Diagnostics diags;
    (void)parse_problem("(define (problem p) (:domain d) (:objects a) (:init (clear ?a)) (:goal (clear a)))", "p",
                        diags);
    QVERIFY(find_code(diags, "pddl.syntax.variable-in-problem"));
  }

  void wrongFileKindIsNamed() {
    Diagnostics diags;
    const auto p = parse_problem("(define (domain d) (:predicates (p)))", "p.pddl", diags);
    QVERIFY(!p);
    QCOMPARE(diags.items().at(0).code, std::string("pddl.syntax.wrong-file-kind"));
  }

  void proseAroundPddlIsReportedOnce() {
    Diagnostics diags;
    const auto p = parse_problem(
        "Sure! Here is the problem:\n(define (problem p) (:domain d) (:objects a) (:init) (:goal (clear a)))\nHope it "
        "helps.",
        "p.pddl", diags);
    QVERIFY(p);  // the PDDL itself was read
    QCOMPARE(diags.error_count(), std::size_t{2});
    QCOMPARE(diags.items()[0].code, std::string("pddl.syntax.prose"));
    QCOMPARE(diags.items()[0].range.begin.line, 1u);
    QVERIFY(diags.items()[0].message.find("'Sure! Here is the problem:'") != std::string::npos);
    QCOMPARE(diags.items()[1].code, std::string("pddl.syntax.trailing"));
    QCOMPARE(diags.items()[1].range.begin.line, 3u);
  }

  void markdownFenceIsNamed() {
    Diagnostics diags;
    (void)parse_problem("```pddl\n(define (problem p) (:domain d) (:objects a) (:init) (:goal (clear a)))\n```\n", "p",
                        diags);
    QCOMPARE(diags.error_count(), std::size_t{2});
    QCOMPARE(diags.items()[0].code, std::string("pddl.syntax.markdown-fence"));
    QCOMPARE(diags.items()[1].code, std::string("pddl.syntax.markdown-fence"));
    QCOMPARE(diags.items()[1].range.begin.line, 3u);
  }

  void tooDeepNestingIsRefused() {
    std::string goal;
    for (int i = 0; i < 500; ++i) goal += "(and ";
    goal += "(clear a)";
    for (int i = 0; i < 500; ++i) goal += ")";
    Diagnostics diags;
    const auto p =
        parse_problem("(define (problem p) (:domain d) (:objects a) (:init) (:goal " + goal + "))", "p", diags);
    QVERIFY(p);
    QCOMPARE(diags.error_count(), std::size_t{1});
    QCOMPARE(diags.items()[0].code, std::string("pddl.syntax.too-deep"));
  }

  void unclosedAtEndOfFileNamesTheOpener() {
    Diagnostics diags;
    (void)parse_problem("(define (problem p) (:domain d)\n(:objects a)\n(:init (clear a)\n", "p", diags);
    const Diagnostic* d = find_code(diags, "pddl.syntax.unbalanced");
    QVERIFY2(d, dump(diags).c_str());
    QVERIFY(d->message.find("end of file") != std::string::npos);
    QVERIFY(!d->notes.empty());
    QCOMPARE(d->range.begin.line, 3u);  // after the last token, not on the empty last line
    QCOMPARE(d->range.begin.column, 17u);
    QCOMPARE(d->notes[0].range.begin.line, 3u);
  }

  void extraParenClosingTheFormEarlyIsRecovered() {
    Diagnostics diags;
    const auto p = parse_problem("(define (problem p) (:domain d) (:objects a)\n(:init (clear a)))\n(:goal (clear a)))",
                                 "p", diags);
    QVERIFY(p);
    QCOMPARE(diags.error_count(), std::size_t{1});
    QCOMPARE(diags.items()[0].code, std::string("pddl.syntax.unbalanced"));
    QCOMPARE(diags.items()[0].range.begin.line, 2u);
    QCOMPARE(diags.items()[0].range.begin.column, 18u);
    QCOMPARE(p->goal.kind, Condition::Kind::Atom);  // the goal after it was still read
  }

  void goalWithSeveralConditionsAsksForAnd() {
    Diagnostics diags;
    (void)parse_problem("(define (problem p) (:domain d) (:objects a b) (:init) (:goal (on a b) (on b a)))", "p",
                        diags);
    QCOMPARE(diags.error_count(), std::size_t{1});
    QVERIFY(diags.items()[0].hint.find("(and (on a b)") != std::string::npos);
  }

  void caretSnippetPointsAtTheRange() {
    Diagnostic d{Severity::Error,         "pddl.check.unknown-object",  "p.pddl", SourceRange{{2, 5, 0}, {2, 9, 0}},
                 "unknown object 'blue'", "did you mean 'blue_block'?", {}};
    const std::string text = format_diagnostic(d, "line one\n(on blue block)\n");
    QCOMPARE(text, std::string("p.pddl:2:5: error: unknown object 'blue' [pddl.check.unknown-object]\n"
                               " 2 | (on blue block)\n"
                               "   |     ^~~~\n"
                               "  hint: did you mean 'blue_block'?\n"));
  }
};

QTEST_APPLESS_MAIN(TestPddlParser)
#include "tst_pddl_parser.moc"
