// State invariants synthesized from domains: the exact sets for the paper's domain and the
// IPC domains (the groups Fast Downward's translator finds for them, plus the conservation
// laws it also proves), and candidates that look like invariants but are not.

#include <QtTest>
#include <algorithm>
#include <set>
#include <string>

#include "pddl/invariants.h"
#include "support/pddl_test_helpers.h"

using namespace nesy;

namespace {

std::set<std::string> invariant_texts(const std::string& domain_text) {
  pddl::Diagnostics diags;
  const auto domain = pddl::parse_domain(domain_text, "domain.pddl", diags);
  if (!domain || diags.has_errors()) qFatal("domain does not parse: %s", test::dump(diags).c_str());
  const pddl::DomainIndex index(*domain);
  std::set<std::string> out;
  for (const pddl::Invariant& inv : pddl::find_invariants(index)) {
    out.insert(inv.text() + (inv.exactly_one ? " =1" : " <=1"));
  }
  return out;
}

std::string joined(const std::set<std::string>& s) {
  std::string out;
  for (const std::string& x : s) out += x + "\n";
  return out;
}

}  // namespace

class TestPddlInvariants : public QObject {
  Q_OBJECT

 private slots:
  void paper_domain() {
    const auto found = invariant_texts(test::read_file(test::resource_path("domains/blocksworld.pddl")));
    const std::set<std::string> expected = {
        "{(holding ?0) (on ?0 *) (on-table ?0 *)} =1",  // each block in one place
        "{(clear ?0) (holding ?0) (on * ?0)} =1",       // each block: free, held, or under one block
        "{(clear-table ?0) (on-table * ?0)} =1",        // each section: free or one stack base
        "{(arm-empty) (holding *)} =1",                 // the arm: empty or holding one block
        "{(clear *) (clear-table *)} =1",               // a conservation law, not meant to hold
    };
    QVERIFY2(found == expected, joined(found).c_str());
  }

  void ipc_domains_data() {
    QTest::addColumn<QString>("domain");
    QTest::addColumn<QStringList>("expected");
    QTest::newRow("blocks") << "benchmarks/blocks/domain.pddl"
                            << QStringList{"{(handempty) (holding *)} =1", "{(clear ?0) (holding ?0) (on * ?0)} =1",
                                           "{(holding ?0) (on ?0 *) (ontable ?0)} =1"};
    QTest::newRow("gripper") << "benchmarks/gripper/domain.pddl"
                             << QStringList{"{(at-robby *)} =1", "{(at ?0 *) (carry ?0 *)} =1",
                                            "{(carry * ?0) (free ?0)} =1"};
    QTest::newRow("logistics") << "benchmarks/logistics00/domain.pddl" << QStringList{"{(at ?0 *) (in ?0 *)} =1"};
    QTest::newRow("depot") << "benchmarks/depot/domain.pddl"
                           << QStringList{"{(clear *)} =1", "{(available ?0) (lifting ?0 *)} =1",
                                          "{(at ?0 *) (in ?0 *) (lifting * ?0)} =1",
                                          "{(in ?0 *) (lifting * ?0) (on ?0 *)} =1",
                                          "{(clear ?0) (in ?0 *) (lifting * ?0) (on * ?0)} =1"};
  }
  void ipc_domains() {
    QFETCH(QString, domain);
    QFETCH(QStringList, expected);
    const auto found = invariant_texts(test::read_file(test::data_path(domain.toStdString())));
    std::set<std::string> want;
    for (const QString& e : expected) want.insert(e.toStdString());
    QVERIFY2(found == want, joined(found).c_str());
  }

  // An action that adds two atoms of a candidate group for the same object (a "heavy"
  // action) refutes it, as does an add effect nothing balances.
  void refuted_candidates() {
    const auto found = invariant_texts(R"(
      (define (domain d) (:requirements :strips :typing) (:types thing place)
        (:predicates (at ?x - thing ?p - place) (seen ?x - thing) (free ?p - place))
        (:action clone :parameters (?x - thing ?p ?q - place)
          :precondition (and (at ?x ?p) (free ?q))
          :effect (and (at ?x ?q) (not (free ?q))))
        (:action move :parameters (?x - thing ?p ?q - place)
          :precondition (and (at ?x ?p) (free ?q))
          :effect (and (at ?x ?q) (free ?p) (not (at ?x ?p)) (not (free ?q))))))");
    // `clone` adds (at ?x ?q) without removing (at ?x ?p): no "one place per thing".
    for (const std::string& text : found) QVERIFY2(text.find("(at ?0 *)") == std::string::npos, text.c_str());
    // Each place is free or holds one thing: both actions add (at ?x ?q) only by
    // taking (free ?q), and move frees ?p as it leaves.
    QVERIFY2(found.contains("{(at * ?0) (free ?0)} =1"), joined(found).c_str());
  }

  // Inequality and types rule out the coincidence that would make an action heavy.
  void inequality_rules_out_heavy_action() {
    const std::string domain = R"(
      (define (domain d) (:requirements :strips :equality)
        (:predicates (token ?x) (spare))
        (:action split :parameters (?x ?y)
          :precondition (and (token ?x) (not (= ?x ?y)))
          :effect (and (token ?y) (spare) (not (token ?x))))))";
    // split adds (token ?y) and (spare): over no parameters both belong to
    // {(spare) (token *)}, which split makes two-of — refuted.
    const auto found = invariant_texts(domain);
    QVERIFY2(!found.contains("{(spare) (token *)} =1") && !found.contains("{(spare) (token *)} <=1"),
             joined(found).c_str());
    // {(token *)} alone: (token ?y) is balanced by deleting (token ?x); ?x = ?y is excluded.
    QVERIFY2(found.contains("{(token *)} =1"), joined(found).c_str());
  }
};

QTEST_APPLESS_MAIN(TestPddlInvariants)
#include "tst_pddl_invariants.moc"
