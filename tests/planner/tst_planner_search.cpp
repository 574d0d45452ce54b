// The search engines: optimal costs where promised, valid plans from every engine,
// proofs of unsolvability, and every limit ending in a `limit` result.

#include <QtTest>
#include <atomic>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "planner/heuristic.h"
#include "planner/planner.h"
#include "support/planner_test_helpers.h"

using namespace nesy;
using namespace nesy::planner;
using nesy::test::blocks_path;
using nesy::test::load_files;
using nesy::test::load_texts;
using nesy::test::resource_path;

namespace {

// optimal_cost from tests/data/benchmarks/blocks/reference.csv (Fast Downward, seq-opt-lmcut).
std::optional<Cost> reference_cost(const std::string& instance) {
  std::ifstream in(test::data_path("benchmarks/blocks/reference.csv"));
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string name, cost;
    std::getline(row, name, ',');
    std::getline(row, cost, ',');
    if (name == instance && !cost.empty()) return std::stoll(cost);
  }
  return std::nullopt;
}

SearchOptions options(SearchAlgorithm a, const std::string& h) {
  SearchOptions o;
  o.algorithm = a;
  o.heuristic = h;
  o.limits.time_seconds = 120;  // a hang guard only; no test depends on it
  return o;
}

const char* const kOneShot =
    "(define (domain oneshot) (:predicates (fuel) (a) (b))"
    " (:action use-a :parameters () :precondition (fuel) :effect (and (not (fuel)) (a)))"
    " (:action use-b :parameters () :precondition (fuel) :effect (and (not (fuel)) (b))))";

}  // namespace

class TestPlannerSearch : public QObject {
  Q_OBJECT

 private slots:
  void examplesAreSolvedOptimally() {
    const std::pair<const char*, Cost> cases[] = {{"pickplace", 2}, {"stack", 8}, {"rearrange", 8}};
    for (const auto& [name, cost] : cases) {
      const auto l = load_files(resource_path("domains/blocksworld.pddl"),
                                resource_path(std::string("domains/examples/") + name + ".pddl"));
      const PlanResult r = plan(l.domain, l.problem, options(SearchAlgorithm::AStar, "lmcut"));
      QCOMPARE(r.search.status, SearchStatus::Solved);
      QCOMPARE(r.search.cost, cost);
      QCOMPARE(test::validated_cost(l, r.search.plan), std::optional<std::int64_t>(cost));
    }
  }

  void optimalEnginesMatchTheReferenceCost_data() {
    QTest::addColumn<QString>("instance");
    QTest::addColumn<QString>("heuristic");
    for (const char* i :
         {"probBLOCKS-4-0", "probBLOCKS-4-1", "probBLOCKS-4-2", "probBLOCKS-5-0", "probBLOCKS-5-1", "probBLOCKS-5-2",
          "probBLOCKS-6-0", "probBLOCKS-6-1", "probBLOCKS-6-2", "probBLOCKS-7-0", "probBLOCKS-8-0"}) {
      for (const char* h : {"lmcut", "hmax", "blind"}) {
        if (std::string(h) == "blind" && std::string(i) > "probBLOCKS-6") continue;  // slow without guidance
        QTest::newRow((std::string(i) + "/" + h).c_str()) << QString(i) << QString(h);
      }
    }
  }

  void optimalEnginesMatchTheReferenceCost() {
    QFETCH(QString, instance);
    QFETCH(QString, heuristic);
    const auto l = load_files(blocks_path("domain.pddl"), blocks_path(instance.toStdString() + ".pddl"));
    const PlanResult r = plan(l.domain, l.problem, options(SearchAlgorithm::AStar, heuristic.toStdString()));
    QCOMPARE(r.search.status, SearchStatus::Solved);
    const auto expected = reference_cost(instance.toStdString());
    QVERIFY(expected);
    QCOMPARE(r.search.cost, *expected);
    QCOMPARE(test::validated_cost(l, r.search.plan), std::optional<std::int64_t>(*expected));
  }

  void everyEngineGivesValidPlans_data() {
    QTest::addColumn<QString>("algorithm");
    QTest::addColumn<QString>("heuristic");
    for (const char* a : {"astar", "gbfs", "lazy-gbfs"}) {
      for (const std::string& h : heuristic_names()) {
        QTest::newRow((std::string(a) + "/" + h).c_str()) << QString(a) << QString::fromStdString(h);
      }
    }
  }

  void everyEngineGivesValidPlans() {
    QFETCH(QString, algorithm);
    QFETCH(QString, heuristic);
    for (const char* i : {"probBLOCKS-4-1", "probBLOCKS-6-2"}) {
      const auto l = load_files(blocks_path("domain.pddl"), blocks_path(std::string(i) + ".pddl"));
      const PlanResult r =
          plan(l.domain, l.problem, options(*parse_algorithm(algorithm.toStdString()), heuristic.toStdString()));
      QCOMPARE(r.search.status, SearchStatus::Solved);
      const auto cost = test::validated_cost(l, r.search.plan);
      QVERIFY(cost);
      QCOMPARE(*cost, r.search.cost);
      QVERIFY(r.search.stats.expanded > 0);
      QVERIFY(r.search.stats.generated >= r.search.stats.expanded);
    }
  }

  void greedyFFSolvesLargerInstances() {
    const auto l = load_files(blocks_path("domain.pddl"), blocks_path("probBLOCKS-14-0.pddl"));
    const PlanResult r = plan(l.domain, l.problem, options(SearchAlgorithm::EagerGreedy, "ff"));
    QCOMPARE(r.search.status, SearchStatus::Solved);
    QVERIFY(test::validated_cost(l, r.search.plan));
  }

  void actionCostsAreOptimised() {
    // Two routes to z: x→z costs 10, x→y→z costs 7. Unit-cost search would take the first.
    const auto l = load_texts(test::kRoadDomain, test::kRoadProblem);
    for (const char* h : {"lmcut", "hmax", "blind"}) {
      const PlanResult r = plan(l.domain, l.problem, options(SearchAlgorithm::AStar, h));
      QCOMPARE(r.search.cost, Cost{7});
      QCOMPARE(r.search.plan, (std::vector<std::string>{"(go x y)", "(go y z)"}));
      QCOMPARE(test::validated_cost(l, r.search.plan), std::optional<std::int64_t>(7));
    }
  }

  void negativePreconditionsAreRespected() {
    const auto l = load_texts(
        "(define (domain door) (:requirements :strips :negative-preconditions)"
        " (:predicates (open) (inside) (locked))"
        " (:action unlock :parameters () :precondition (locked) :effect (not (locked)))"
        " (:action open-door :parameters () :precondition (not (locked)) :effect (open))"
        " (:action enter :parameters () :precondition (open) :effect (inside)))",
        "(define (problem p) (:domain door) (:init (locked)) (:goal (inside)))");
    const PlanResult r = plan(l.domain, l.problem, options(SearchAlgorithm::AStar, "lmcut"));
    QCOMPARE(r.search.plan, (std::vector<std::string>{"(unlock)", "(open-door)", "(enter)"}));
    QVERIFY(test::validated_cost(l, r.search.plan));
  }

  void trivialGoalsGiveEmptyPlans() {
    const auto l = load_files(resource_path("domains/blocksworld.pddl"), resource_path("domains/examples/stack.pddl"));
    auto already = l.problem;
    already.goal = pddl::Condition{};  // (and): nothing to achieve
    for (const char* a : {"astar", "gbfs", "lazy-gbfs"}) {
      const PlanResult r = plan(l.domain, already, options(*parse_algorithm(a), "lmcut"));
      QCOMPARE(r.search.status, SearchStatus::Solved);
      QVERIFY(r.search.plan.empty());
      QCOMPARE(r.search.cost, Cost{0});
    }
  }

  // The object `nesyplan plan --json` prints, key for key: a limit carries its kind, the
  // initial h and the explanation only when there are some.
  void searchResultJson() {
    SearchResult s;
    s.status = SearchStatus::Limit;
    s.limit = LimitKind::Expansions;
    s.plan = {"(pick-up a)"};
    s.cost = 1;
    s.planner = "astar(lmcut)";
    s.explanation = "stopped after 100 expansions";
    s.stats = {.expanded = 100,
               .generated = 250,
               .evaluated = 240,
               .reopened = 3,
               .search_seconds = 0.5,
               .search_cpu_seconds = 0.25,
               .peak_memory_bytes = 4096,
               .peak_resident_growth_bytes = 8192,
               .state_variables = 12,
               .state_bits = 20,
               .initial_h = Cost{7}};
    QCOMPARE(to_json(s).dump(),
             std::string(R"j({"cost":1,"evaluated":240,"expanded":100,"explanation":"stopped after 100 expansions",)j"
                         R"j("generated":250,"initial_h":7,"limit":"expansion","peak_resident_growth_bytes":8192,)j"
                         R"j("peak_search_memory_bytes":4096,"plan":["(pick-up a)"],"planner":"astar(lmcut)",)j"
                         R"j("search_cpu_s":0.25,"search_time_s":0.5,"state_bits":20,"state_variables":12,)j"
                         R"j("status":"limit"})j"));
    s.status = SearchStatus::Solved;
    s.explanation.clear();
    s.stats.initial_h.reset();
    for (const char* key : {"limit", "explanation", "initial_h"}) QVERIFY2(!to_json(s).contains(key), key);

    // A planner run adds its total time, the grounding when asked and the two-arm schedule.
    const auto l = load_files(resource_path("domains/blocksworld.pddl"), resource_path("domains/examples/stack.pddl"));
    const PlanResult r = plan(l.domain, l.problem, options(SearchAlgorithm::AStar, "lmcut"));
    const nlohmann::json j = to_json(r, true);
    QCOMPARE(j["status"].get<std::string>(), std::string("solved"));
    QCOMPARE(j["total_time_s"].get<double>(), r.total_seconds);
    QCOMPARE(j["grounding"]["facts"].get<std::size_t>(), r.grounding.facts);
    QCOMPARE(j["two_arm"]["makespan"].get<int>(), 7);
    std::size_t steps = 0;
    for (const nlohmann::json& lane : j["two_arm"]["lanes"]) {
      for (const nlohmann::json& step : lane) {
        QCOMPARE(step["action"].get<std::string>(), r.search.plan.at(step["step"].get<std::size_t>()));
        ++steps;
      }
    }
    QCOMPARE(steps, r.search.plan.size());
    QVERIFY(!to_json(r, false).contains("grounding"));
  }

  void mutexGoalsAreUnsolvableBeforeSearch() {
    // Both goals are reachable in the relaxation, but the one unit of fuel buys only one:
    // h^2 sees that (a) and (b) never hold together.
    const auto l = load_texts(kOneShot, "(define (problem p) (:domain oneshot) (:init (fuel)) (:goal (and (a) (b))))");
    const PlanResult r = plan(l.domain, l.problem, options(SearchAlgorithm::AStar, "lmcut"));
    QCOMPARE(r.search.status, SearchStatus::Unsolvable);
    QVERIFY2(r.search.explanation.find("(a) and (b) can never hold at the same time") != std::string::npos,
             r.search.explanation.c_str());
    QCOMPARE(r.search.stats.expanded, std::uint64_t{0});
  }

  void exhaustedSearchProvesUnsolvable() {
    // Three jobs, two tokens: every pair of jobs can be done (so h^2 cannot tell), all
    // three cannot. Only exhausting the state space proves it.
    const auto l = load_texts(
        "(define (domain tokens) (:requirements :strips :typing) (:types job token)"
        " (:predicates (free ?t - token) (done ?j - job))"
        " (:action work :parameters (?j - job ?t - token) :precondition (free ?t)"
        "  :effect (and (not (free ?t)) (done ?j))))",
        "(define (problem p) (:domain tokens) (:objects a b c - job t1 t2 - token)"
        " (:init (free t1) (free t2)) (:goal (and (done a) (done b) (done c))))");
    for (const char* a : {"astar", "gbfs", "lazy-gbfs"}) {
      const PlanResult r = plan(l.domain, l.problem, options(*parse_algorithm(a), "ff"));
      QCOMPARE(r.search.status, SearchStatus::Unsolvable);
      QVERIFY2(r.search.explanation.find("reachable states were explored") != std::string::npos,
               r.search.explanation.c_str());
      QVERIFY(r.search.stats.expanded > 1);
    }
  }

  void relaxedUnreachableGoalIsUnsolvableWithReason() {
    const auto l = load_texts(kOneShot, "(define (problem p) (:domain oneshot) (:init) (:goal (a)))");
    const PlanResult r = plan(l.domain, l.problem, options(SearchAlgorithm::AStar, "lmcut"));
    QCOMPARE(r.search.status, SearchStatus::Unsolvable);
    QVERIFY2(r.search.explanation.find("(a)") != std::string::npos, r.search.explanation.c_str());
    QVERIFY2(r.search.explanation.find("(use-a) needs (fuel), which never holds") != std::string::npos,
             r.search.explanation.c_str());
  }

  void expansionLimit() {
    const auto l = load_files(blocks_path("domain.pddl"), blocks_path("probBLOCKS-9-0.pddl"));
    SearchOptions o = options(SearchAlgorithm::AStar, "lmcut");
    o.limits.expansions = 500;
    const PlanResult r = plan(l.domain, l.problem, o);
    QCOMPARE(r.search.status, SearchStatus::Limit);
    QCOMPARE(r.search.limit, LimitKind::Expansions);
    QCOMPARE(r.search.stats.expanded, std::uint64_t{500});
  }

  void timeLimit() {
    const auto l = load_files(blocks_path("domain.pddl"), blocks_path("probBLOCKS-10-0.pddl"));
    SearchOptions o = options(SearchAlgorithm::AStar, "lmcut");
    o.limits.time_seconds = 0.05;  // 10-0 needs seconds: the limit must be what stops it
    const PlanResult r = plan(l.domain, l.problem, o);
    QCOMPARE(r.search.status, SearchStatus::Limit);
    QCOMPARE(r.search.limit, LimitKind::Time);
    QVERIFY(r.search.explanation.find("time") != std::string::npos);
  }

  void memoryLimit() {
    const auto l = load_files(blocks_path("domain.pddl"), blocks_path("probBLOCKS-9-0.pddl"));
    SearchOptions o = options(SearchAlgorithm::AStar, "blind");
    o.limits.memory_bytes = 1u << 20;
    const PlanResult r = plan(l.domain, l.problem, o);
    QCOMPARE(r.search.status, SearchStatus::Limit);
    QCOMPARE(r.search.limit, LimitKind::Memory);
    // Whichever measure crossed it first: the search's tables, or the resident set's growth
    // (under AddressSanitizer, with its shadow memory and redzones, that one comes first).
    const auto& s = r.search.stats;
    QVERIFY2(
        std::max(s.peak_memory_bytes, s.peak_resident_growth_bytes) > o.limits.memory_bytes,
        qPrintable(
            QString("tables %1 B, resident growth %2 B").arg(s.peak_memory_bytes).arg(s.peak_resident_growth_bytes)));
    QVERIFY(r.search.explanation.find("memory") != std::string::npos);
  }

  // Grounding is part of the run the limits bound (issue 21 item 3): 3,000 blocks on the
  // table give 9 million (stack x y) instantiations, seconds to minutes of grounding.
  static nesy::test::Loaded grounding_explosion() {
    std::string objects, init;
    for (int i = 0; i < 3000; ++i) {
      objects += " b" + std::to_string(i);
      init += " (ontable b" + std::to_string(i) + ") (clear b" + std::to_string(i) + ")";
    }
    return load_texts(nesy::test::read_file(blocks_path("domain.pddl")),
                      "(define (problem big) (:domain blocks) (:objects" + objects + ") (:init (handempty)" + init +
                          ") (:goal (on b0 b1)))");
  }

  void timeLimitHoldsWhileGrounding() {
    const auto l = grounding_explosion();
    SearchOptions o = options(SearchAlgorithm::AStar, "lmcut");
    o.limits.time_seconds = 0.2;
    const PlanResult r = plan(l.domain, l.problem, o);
    QCOMPARE(r.search.status, SearchStatus::Limit);
    QCOMPARE(r.search.limit, LimitKind::Time);
    QVERIFY2(r.search.explanation.find("while grounding") != std::string::npos, r.search.explanation.c_str());
    QCOMPARE(r.grounding.operators, std::size_t{0});  // no task was handed on
    qInfo("stopped after %.3f s of a 0.2 s limit", r.total_seconds);
  }

  void memoryLimitHoldsWhileGrounding() {
    const auto l = grounding_explosion();
    SearchOptions o = options(SearchAlgorithm::AStar, "lmcut");
    o.limits.memory_bytes = std::size_t{48} << 20;
    o.limits.time_seconds = 120;  // a guard: the memory limit must be what stops it
    const PlanResult r = plan(l.domain, l.problem, o);
    QCOMPARE(r.search.status, SearchStatus::Limit);
    QCOMPARE(r.search.limit, LimitKind::Memory);
    QVERIFY2(r.search.explanation.find("while grounding") != std::string::npos, r.search.explanation.c_str());
    // The growth is reported for a run stopped before the search (it was 0), and it stops
    // near the limit, not at a multiple of it.
    const std::size_t growth = r.search.stats.peak_resident_growth_bytes;
    QVERIFY2(growth > 0 && growth < o.limits.memory_bytes * 3 / 2, qPrintable(QString("growth %1 B").arg(growth)));
  }

  void cancellationWhileGrounding() {
    const auto l = grounding_explosion();
    std::atomic<bool> cancel{false};
    SearchOptions o = options(SearchAlgorithm::AStar, "lmcut");
    o.limits.cancel = &cancel;
    o.limits.time_seconds = 120;  // a guard against a cancel that is not looked at
    std::thread canceller([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      cancel = true;
    });
    const PlanResult r = plan(l.domain, l.problem, o);
    canceller.join();
    QCOMPARE(r.search.status, SearchStatus::Limit);
    QCOMPARE(r.search.limit, LimitKind::Cancelled);
    QVERIFY2(r.search.explanation.find("while grounding") != std::string::npos, r.search.explanation.c_str());
  }

  void cancellationFromAnotherThreadAndProgress() {
    const auto l = load_files(blocks_path("domain.pddl"), blocks_path("probBLOCKS-10-0.pddl"));
    std::atomic<bool> cancel{false}, done{false};
    std::atomic<int> reports{0};
    SearchOptions o = options(SearchAlgorithm::AStar, "lmcut");
    o.limits.cancel = &cancel;
    o.progress = [&](const SearchProgress& p) {
      QVERIFY(p.expanded > 0 && p.generated >= p.expanded && p.f >= p.h);
      ++reports;
    };
    // The canceller waits for the search to report progress, then cancels: no sleeping.
    std::thread canceller([&] {
      while (reports.load() < 2 && !done.load()) std::this_thread::yield();
      cancel = true;
    });
    const PlanResult r = plan(l.domain, l.problem, o);
    done = true;
    canceller.join();
    QCOMPARE(r.search.status, SearchStatus::Limit);
    QCOMPARE(r.search.limit, LimitKind::Cancelled);
    QVERIFY(reports.load() >= 2);
  }
};

QTEST_APPLESS_MAIN(TestPlannerSearch)
#include "tst_planner_search.moc"
