// The invariant groups and the compact state encoding against the truth: on small tasks,
// every reachable state (exhaustive breadth-first enumeration) has at most one true fact
// in each group (exactly one in exactly-one groups), and packing it then unpacking gives
// it back. If the invariant synthesis ever proved something false, this is where it shows.

#include <QtTest>

#include "planner/h2_mutexes.h"
#include "planner/state_packer.h"
#include "planner/state_registry.h"
#include "support/planner_test_helpers.h"
#include "support/state_space.h"

using namespace nesy;
using namespace nesy::planner;

class TestPlannerStateEncoding : public QObject {
  Q_OBJECT

 private slots:
  void groupsHoldInEveryReachableState_data() {
    QTest::addColumn<QString>("domain");
    QTest::addColumn<QString>("problem");
    QTest::addColumn<bool>("h2");
    const QString res = NESY_RESOURCE_DIR;
    const QString data = NESY_TEST_DATA_DIR;
    for (bool h2 : {false, true}) {
      const char* tag = h2 ? "+h2" : "";
      QTest::newRow(QString("stack%1").arg(tag).toUtf8())
          << res + "/domains/blocksworld.pddl" << res + "/domains/examples/stack.pddl" << h2;
      QTest::newRow(QString("rearrange%1").arg(tag).toUtf8())
          << res + "/domains/blocksworld.pddl" << res + "/domains/examples/rearrange.pddl" << h2;
      QTest::newRow(QString("blocks-5-0%1").arg(tag).toUtf8())
          << data + "/benchmarks/blocks/domain.pddl" << data + "/benchmarks/blocks/probBLOCKS-5-0.pddl" << h2;
      QTest::newRow(QString("gripper-1%1").arg(tag).toUtf8())
          << data + "/benchmarks/gripper/domain.pddl" << data + "/benchmarks/gripper/prob01.pddl" << h2;
      QTest::newRow(QString("logistics-4-0%1").arg(tag).toUtf8())
          << data + "/benchmarks/logistics00/domain.pddl" << data + "/benchmarks/logistics00/probLOGISTICS-4-0.pddl"
          << h2;
      QTest::newRow(QString("depot-1%1").arg(tag).toUtf8())
          << data + "/benchmarks/depot/domain.pddl" << data + "/benchmarks/depot/p01.pddl" << h2;
    }
  }
  void groupsHoldInEveryReachableState() {
    QFETCH(QString, domain);
    QFETCH(QString, problem);
    QFETCH(bool, h2);
    const auto l = test::load_files(domain.toStdString(), problem.toStdString());
    Task task = test::ground_task(l);
    if (h2) (void)prune_with_h2(task);
    QVERIFY2(!task.groups.empty(), "every one of these domains has invariants");
    const StatePacker packer(task);
    QVERIFY(packer.packed_bits() < task.fact_count());  // the point of it

    // The first 200,000 states breadth-first where the space is larger (rearrange, logistics).
    const test::StateSpace space = test::enumerate_states(task, 200000);
    QVERIFY(space.states.size() > 10);
    const auto& states = space.states;
    std::vector<Word> packed(packer.packed_words()), back(packer.fact_words());
    for (const auto& s : states) {
      for (const FactGroup& g : task.groups) {
        int count = 0;
        for (FactId f : g.facts) count += StateRegistry::test(s, f) ? 1 : 0;
        if (count > 1 || (g.exactly_one && count != 1)) {
          std::string text;
          for (FactId f : g.facts) text += task.facts[f] + " ";
          QFAIL(qPrintable(QString("group {%1} has %2 true facts").arg(text.c_str()).arg(count)));
        }
      }
      packer.pack(std::span<const Word>(s.data(), packer.fact_words()), packed);
      packer.unpack(packed, back);
      QVERIFY(std::equal(back.begin(), back.end(), s.begin()));
    }
  }

  // The paper's cell: each block's place, what is on it, each section and the arm.
  void paperDomainGroups() {
    const auto l = test::load_files(std::string(NESY_RESOURCE_DIR) + "/domains/blocksworld.pddl",
                                    std::string(NESY_RESOURCE_DIR) + "/domains/examples/stack.pddl");
    const Task task = test::ground_task(l);
    QCOMPARE(task.groups.size(), std::size_t{3 + 3 + 7 + 1});
    for (const FactGroup& g : task.groups) QVERIFY(g.exactly_one);
    const StatePacker packer(task);
    QCOMPARE(packer.variables(), std::size_t{14});
    QVERIFY(packer.packed_bits() <= 32);  // 41 facts in one 64-bit word, half used
  }

  // A domain without invariants still packs: one bit per fact.
  void noGroupsMeansOneBitPerFact() {
    const auto l = test::load_texts(test::kRoadDomain, test::kRoadProblem);
    Task task = test::ground_task(l);
    task.groups.clear();
    const StatePacker packer(task);
    QCOMPARE(packer.packed_bits(), task.fact_count());
    QCOMPARE(packer.variables(), task.fact_count());
  }
};

QTEST_APPLESS_MAIN(TestPlannerStateEncoding)
#include "tst_planner_state_encoding.moc"
