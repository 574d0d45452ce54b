// The Fast Downward adapter and the planner registry. Fast Downward itself is optional:
// one test runs it when it is on PATH and skips with a visible message otherwise; the rest
// run against tests/support/fake-fast-downward.sh, a bash stand-in for its driver that
// answers with each of the driver's outcomes (plan, unsolvable, out of time/memory, crash,
// garbage, hang with a child process).

#include <signal.h>
#include <sys/types.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "planner/fast_downward.h"
#include "planner/planner_registry.h"
#include "support/planner_test_helpers.h"
#include "support/run_process.h"

using nesy::planner::FastDownwardOptions;
using nesy::planner::LimitKind;
using nesy::planner::SearchResult;
using nesy::planner::SearchStatus;
using nesy::test::resource_path;

namespace fs = std::filesystem;

namespace {

constexpr const char* kFake = NESY_FAKE_FD_PATH;

std::string domain_path() {
  return resource_path("domains/blocksworld.pddl");
}
std::string stack_path() {
  return resource_path("domains/examples/stack.pddl");
}

const nesy::test::Loaded& stack() {
  static const nesy::test::Loaded loaded = nesy::test::load_files(domain_path(), stack_path());
  return loaded;
}

// The stack problem under another name, for the fake's name-driven modes.
nesy::test::Loaded stack_named(const std::string& name) {
  std::string text = nesy::test::read_file(stack_path());
  const std::string from = "(problem stack)";
  text.replace(text.find(from), from.size(), "(problem " + name + ")");
  return nesy::test::load_texts(nesy::test::read_file(domain_path()), text);
}

// A process that exists and is not a zombie (a zombie has been killed; only its parent
// has not reaped it yet).
bool is_alive(pid_t pid) {
  if (::kill(pid, 0) != 0) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(stat, line);
  const auto close = line.rfind(')');
  return close == std::string::npos || close + 2 >= line.size() || line[close + 2] != 'Z';
}

// Waits for a killed process to disappear. The guard is for a broken kill, not a speed
// target: a SIGKILLed process ends at once.
bool gone(pid_t pid) {
  for (int i = 0; i < 1000 && is_alive(pid); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return !is_alive(pid);
}

std::string env(const char* name) {
  return qEnvironmentVariable(name).toStdString();
}

}  // namespace

class TestFastDownward : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  std::string saved_path_;
  std::string saved_tmpdir_;
  bool had_tmpdir_ = false;
  std::string tmp_;  // TMPDIR for the adapter's private folders, checked empty afterwards
  std::string log_;  // the fake's log
  int counter_ = 0;

  // "key: value" lines the fake logged under `key`.
  std::vector<std::string> logged(const std::string& key) const {
    std::vector<std::string> values;
    std::ifstream in(log_);
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind(key + ": ", 0) == 0) values.push_back(line.substr(key.size() + 2));
    }
    return values;
  }

  // Every process the fake logged (itself, its child) has ended, and its folder is gone.
  void verify_cleaned_up() const {
    for (const char* key : {"pid", "child"}) {
      for (const std::string& pid : logged(key)) QVERIFY2(gone(std::stoi(pid)), ("process survived: " + pid).c_str());
    }
    const auto cwd = logged("cwd");
    QVERIFY(!cwd.empty());
    for (const std::string& d : cwd) QVERIFY2(!fs::exists(d), ("private folder not removed: " + d).c_str());
    QVERIFY(fs::exists(tmp_));
    QVERIFY2(fs::is_empty(tmp_), "the adapter left files in TMPDIR");
  }

  FastDownwardOptions fake_options(const char* mode) const {
    qputenv("FAKE_FD_MODE", mode);
    FastDownwardOptions o;
    o.path = kFake;
    o.time_limit_seconds = 60;
    return o;
  }

  // A copy of the fake under `name` in a fresh folder, for PATH lookups.
  std::string fake_copy_dir(const char* name) {
    const std::string d = dir_.filePath(QString("bin%1").arg(++counter_)).toStdString();
    fs::create_directories(d);
    fs::copy_file(kFake, fs::path(d) / name);
    fs::permissions(fs::path(d) / name, fs::perms::owner_all);
    return d;
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    saved_path_ = env("PATH");
    had_tmpdir_ = qEnvironmentVariableIsSet("TMPDIR");
    saved_tmpdir_ = env("TMPDIR");
    QVERIFY2(::access(kFake, X_OK) == 0, "the fake Fast Downward is not executable");
  }

  void init() {
    ++counter_;
    tmp_ = dir_.filePath(QString("tmp%1").arg(counter_)).toStdString();
    fs::create_directories(tmp_);
    qputenv("TMPDIR", QByteArray::fromStdString(tmp_));
    log_ = dir_.filePath(QString("fake%1.log").arg(counter_)).toStdString();
    qputenv("FAKE_FD_LOG", QByteArray::fromStdString(log_));
    qunsetenv("FAKE_FD_MODE");
  }

  void cleanup() {
    qputenv("PATH", QByteArray::fromStdString(saved_path_));
    if (had_tmpdir_) {
      qputenv("TMPDIR", QByteArray::fromStdString(saved_tmpdir_));
    } else {
      qunsetenv("TMPDIR");
    }
    qunsetenv("FAKE_FD_MODE");
  }

  // --- Fast Downward absent, or the real one -------------------------------------------

  void notInstalledSaysSoPlainly() {
    const std::string empty = dir_.filePath("empty-bin").toStdString();
    fs::create_directories(empty);
    qputenv("PATH", QByteArray::fromStdString(empty));
    QVERIFY(!nesy::planner::find_fast_downward());
    const SearchResult r = nesy::planner::run_fast_downward(stack().domain, stack().problem, {});
    QCOMPARE(r.status, SearchStatus::Error);
    QCOMPARE(r.explanation,
             std::string("Fast Downward is not installed: fast-downward.py was not found on PATH (set --fd-path)"));
    QCOMPARE(r.planner, std::string("fast-downward --alias seq-opt-fdss-1"));
    QVERIFY(fs::is_empty(tmp_));

    // A --fd-path that is not there names it.
    FastDownwardOptions o;
    o.path = empty + "/fast-downward.py";
    const SearchResult wrong = nesy::planner::run_fast_downward(stack().domain, stack().problem, o);
    QCOMPARE(wrong.status, SearchStatus::Error);
    QVERIFY2(wrong.explanation.find(o.path) != std::string::npos, wrong.explanation.c_str());
  }

  void realFastDownwardWhenInstalled() {
    if (!nesy::planner::find_fast_downward()) QSKIP("Fast Downward not installed: skipping the real-FD test");
    FastDownwardOptions o;
    o.time_limit_seconds = 120;
    const SearchResult r = nesy::planner::run_fast_downward(stack().domain, stack().problem, o);
    QVERIFY2(r.status == SearchStatus::Solved, r.explanation.c_str());
    QCOMPARE(r.cost, 8);
    QCOMPARE(nesy::test::validated_cost(stack(), r.plan), std::optional<std::int64_t>(8));
    QVERIFY(r.stats.expanded > 0);
    QVERIFY(fs::is_empty(tmp_));
  }

  // --- Against the fake: each of the driver's outcomes ---------------------------------

  void solvedFromTrees() {
    const SearchResult r = nesy::planner::run_fast_downward(stack().domain, stack().problem, fake_options("solve"));
    QVERIFY2(r.status == SearchStatus::Solved, r.explanation.c_str());
    QCOMPARE(r.plan.size(), std::size_t{8});
    QCOMPARE(r.plan.front(), std::string("(unstack blue red)"));
    QCOMPARE(r.cost, 8);
    QCOMPARE(r.planner, std::string("fast-downward --alias seq-opt-fdss-1"));
    QCOMPARE(nesy::test::validated_cost(stack(), r.plan), std::optional<std::int64_t>(8));
    QCOMPARE(r.stats.expanded, std::uint64_t{9});
    QCOMPARE(r.stats.generated, std::uint64_t{25});
    QCOMPARE(r.stats.evaluated, std::uint64_t{20});
    // The driver got the alias, the time limit, and the two files in its private folder.
    const auto args = logged("args");
    QCOMPARE(args.size(), std::size_t{1});
    QCOMPARE(args[0], std::string("alias=seq-opt-fdss-1 time-limit=60s memory-limit= files=domain.pddl problem.pddl"));
    verify_cleaned_up();
  }

  void solvedFromFilesWithAliasAndMemoryLimit() {
    FastDownwardOptions o = fake_options("solve");
    o.alias = "lama-first";
    o.time_limit_seconds = 2.5;  // rounded up to whole seconds
    o.memory_limit_bytes = std::size_t{512} << 20;
    const SearchResult r = nesy::planner::run_fast_downward_files(domain_path(), stack_path(), o);
    QVERIFY2(r.status == SearchStatus::Solved, r.explanation.c_str());
    QCOMPARE(r.planner, std::string("fast-downward --alias lama-first"));
    QCOMPARE(nesy::test::validated_cost(stack(), r.plan), std::optional<std::int64_t>(8));
    QCOMPARE(logged("args").at(0),
             std::string("alias=lama-first time-limit=3s memory-limit=512M files=domain.pddl problem.pddl"));
    verify_cleaned_up();
  }

  void foundOnPathUnderEitherName() {
    for (const char* name : {"fast-downward.py", "fast-downward"}) {
      const std::string bin = fake_copy_dir(name);
      qputenv("PATH", QByteArray::fromStdString(bin + ":/usr/bin:/bin"));
      QCOMPARE(nesy::planner::find_fast_downward(), std::optional<std::string>(bin + "/" + name));
      FastDownwardOptions o = fake_options("solve");
      o.path.clear();
      const SearchResult r = nesy::planner::run_fast_downward(stack().domain, stack().problem, o);
      QVERIFY2(r.status == SearchStatus::Solved, r.explanation.c_str());
    }
    verify_cleaned_up();
  }

  void anytimeAliasGivesTheBestPlan() {
    FastDownwardOptions o = fake_options("anytime");
    o.alias = "seq-sat-lama-2011";
    const SearchResult r = nesy::planner::run_fast_downward(stack().domain, stack().problem, o);
    QVERIFY2(r.status == SearchStatus::Solved, r.explanation.c_str());  // exit 2: plan found, then out of time
    QCOMPARE(r.cost, 8);
    QCOMPARE(r.plan.size(), std::size_t{8});
    QCOMPARE(nesy::test::validated_cost(stack(), r.plan), std::optional<std::int64_t>(8));
    verify_cleaned_up();
  }

  void unsolvableCodesGiveUnsolvable() {
    for (const char* mode : {"unsolvable", "translate-unsolvable"}) {
      const SearchResult r = nesy::planner::run_fast_downward(stack().domain, stack().problem, fake_options(mode));
      QCOMPARE(r.status, SearchStatus::Unsolvable);
      QVERIFY(r.plan.empty());
      QVERIFY(!r.explanation.empty());
    }
    verify_cleaned_up();
  }

  void problemNameSelectsTheFakesBehaviour() {
    const nesy::test::Loaded l = stack_named("fake-unsolvable");
    FastDownwardOptions o = fake_options("");
    qunsetenv("FAKE_FD_MODE");
    const SearchResult r = nesy::planner::run_fast_downward(l.domain, l.problem, o);
    QCOMPARE(r.status, SearchStatus::Unsolvable);
    verify_cleaned_up();
  }

  void outOfTimeAndMemoryGiveLimits() {
    const SearchResult t =
        nesy::planner::run_fast_downward(stack().domain, stack().problem, fake_options("out-of-time"));
    QCOMPARE(t.status, SearchStatus::Limit);
    QCOMPARE(t.limit, LimitKind::Time);
    const SearchResult m =
        nesy::planner::run_fast_downward(stack().domain, stack().problem, fake_options("out-of-memory"));
    QCOMPARE(m.status, SearchStatus::Limit);
    QCOMPARE(m.limit, LimitKind::Memory);
    verify_cleaned_up();
  }

  void crashGivesErrorWithStderrTail() {
    const SearchResult r = nesy::planner::run_fast_downward(stack().domain, stack().problem, fake_options("crash"));
    QCOMPARE(r.status, SearchStatus::Error);
    QVERIFY2(r.explanation.find("exit code 32, search-critical-error") != std::string::npos, r.explanation.c_str());
    QVERIFY2(r.explanation.find("something went wrong in the fake search") != std::string::npos, r.explanation.c_str());
    verify_cleaned_up();
  }

  void garbageOrMissingPlanIsAnError() {
    const SearchResult g = nesy::planner::run_fast_downward(stack().domain, stack().problem, fake_options("garbage"));
    QCOMPARE(g.status, SearchStatus::Error);
    QVERIFY(g.plan.empty());
    QVERIFY2(g.explanation.find("sas_plan is not a plan") != std::string::npos, g.explanation.c_str());
    const SearchResult n = nesy::planner::run_fast_downward(stack().domain, stack().problem, fake_options("no-plan"));
    QCOMPARE(n.status, SearchStatus::Error);
    QVERIFY2(n.explanation.find("wrote no plan file") != std::string::npos, n.explanation.c_str());
    verify_cleaned_up();
  }

  void portfolioWithoutTimeLimitIsRefused() {
    FastDownwardOptions o = fake_options("solve");
    o.time_limit_seconds = 0;
    const SearchResult r = nesy::planner::run_fast_downward(stack().domain, stack().problem, o);
    QCOMPARE(r.status, SearchStatus::Error);
    QVERIFY2(r.explanation.find("exit code 36") != std::string::npos, r.explanation.c_str());
    QVERIFY2(r.explanation.find("need a time limit") != std::string::npos, r.explanation.c_str());
    verify_cleaned_up();
  }

  // --- The process tree dies on timeout and on cancel ----------------------------------

  void timeoutKillsTheWholeProcessGroup() {
    FastDownwardOptions o = fake_options("hang");
    o.time_limit_seconds = 1;  // the fake ignores it; the adapter kills the group
    o.kill_grace_seconds = 0;
    const SearchResult r = nesy::planner::run_fast_downward(stack().domain, stack().problem, o);
    QCOMPARE(r.status, SearchStatus::Limit);
    QCOMPARE(r.limit, LimitKind::Time);
    QCOMPARE(logged("child").size(), std::size_t{1});
    verify_cleaned_up();
  }

  void cancelKillsTheWholeProcessGroup() {
    FastDownwardOptions o = fake_options("hang");
    o.time_limit_seconds = 0;
    o.alias = "lama-first";  // no portfolio: runs without a time limit
    std::atomic<bool> cancel{false};
    o.cancel = &cancel;
    // Cancel once the fake has started its child (guarded, so a broken fake cannot hang us).
    std::thread canceller([&] {
      for (int i = 0; i < 3000 && logged("child").empty(); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      cancel = true;
    });
    const SearchResult r = nesy::planner::run_fast_downward(stack().domain, stack().problem, o);
    canceller.join();
    QCOMPARE(r.status, SearchStatus::Limit);
    QCOMPARE(r.limit, LimitKind::Cancelled);
    QCOMPARE(logged("child").size(), std::size_t{1});
    verify_cleaned_up();
  }

  // --- The registry --------------------------------------------------------------------

  void registryListsThePlannersWithOptions() {
    QCOMPARE(nesy::planner::planner_names(), (std::vector<std::string>{"astar", "gbfs", "lazy-gbfs", "fast-downward"}));
    const auto* astar = nesy::planner::find_planner("astar");
    QVERIFY(astar && astar->built_in);
    QCOMPARE(astar->option("heuristic")->default_value, std::string("lmcut"));
    QVERIFY(!astar->option("preferred-operators"));
    QCOMPARE(nesy::planner::find_planner("gbfs")->option("preferred-operators")->default_value, std::string("true"));
    const auto* fd = nesy::planner::find_planner("fast-downward");
    QVERIFY(fd && !fd->built_in);
    QCOMPARE(fd->option("alias")->default_value, std::string("seq-opt-fdss-1"));
    QVERIFY(fd->option("path") && fd->option("time-limit"));
    for (const auto& p : nesy::planner::planners()) {
      QVERIFY(!p.doc.empty());
      for (const auto& opt : p.options) QVERIFY2(!opt.doc.empty(), opt.name.c_str());
    }
    QVERIFY(nesy::planner::describe_planners().find("alias (default: seq-opt-fdss-1)") != std::string::npos);
    QVERIFY(!nesy::planner::find_planner("nope"));
  }

  void registryRunsEveryPlannerByName() {
    nesy::planner::SearchLimits limits;
    limits.time_seconds = 60;
    for (const char* engine : {"astar", "gbfs", "lazy-gbfs"}) {
      const std::string name = engine;
      nesy::planner::PlanResult details;
      const SearchResult r = nesy::planner::run_planner(
          name, stack().domain, stack().problem, {{"heuristic", name == "astar" ? "lmcut" : "ff"}}, limits, &details);
      QVERIFY2(r.status == SearchStatus::Solved, (name + ": " + r.explanation).c_str());
      QVERIFY(nesy::test::validated_cost(stack(), r.plan).has_value());
      QVERIFY(details.grounding.operators > 0);
      if (name == "astar") QCOMPARE(r.cost, 8);
    }
    qputenv("FAKE_FD_MODE", "solve");
    const SearchResult fd = nesy::planner::run_planner("fast-downward", stack().domain, stack().problem,
                                                       {{"path", kFake}, {"alias", "seq-opt-fdss-1"}}, limits);
    QVERIFY2(fd.status == SearchStatus::Solved, fd.explanation.c_str());
    QCOMPARE(nesy::test::validated_cost(stack(), fd.plan), std::optional<std::int64_t>(8));
    QVERIFY(logged("args").at(0).find("time-limit=60s") != std::string::npos);
    const SearchResult own_limit = nesy::planner::run_planner("fast-downward", stack().domain, stack().problem,
                                                              {{"path", kFake}, {"time-limit", "7"}}, limits);
    QVERIFY2(own_limit.status == SearchStatus::Solved, own_limit.explanation.c_str());
    QVERIFY(logged("args").at(1).find("time-limit=7s") != std::string::npos);
    verify_cleaned_up();

    QCOMPARE(nesy::planner::run_planner("nope", stack().domain, stack().problem, {}, limits).status,
             SearchStatus::Error);
    QCOMPARE(nesy::planner::run_planner("astar", stack().domain, stack().problem, {{"colour", "red"}}, limits).status,
             SearchStatus::Error);
    QCOMPARE(
        nesy::planner::run_planner("astar", stack().domain, stack().problem, {{"heuristic", "magic"}}, limits).status,
        SearchStatus::Error);
  }

  // --- nesyplan plan --planner / --fd-path / --alias / --list-planners -----------------

  void cliListsPlanners() {
    const auto r = nesy::test::run_process({nesy::test::cli_path(), "plan", "--list-planners"});
    QCOMPARE(r.exit_code, 0);
    for (const char* s : {"astar", "gbfs", "lazy-gbfs", "fast-downward", "seq-opt-fdss-1", "heuristic (default: lmcut)",
                          "preferred-operators"}) {
      QVERIFY2(r.out.find(s) != std::string::npos, s);
    }
    // Without --list-planners the files are still required.
    QCOMPARE(nesy::test::run_process({nesy::test::cli_path(), "plan"}).exit_code, 2);
  }

  void cliRunsTheFakeWithExitCodes() {
    const std::vector<std::string> base{nesy::test::cli_path(), "plan",      domain_path(), stack_path(), "--planner",
                                        "fast-downward",        "--fd-path", kFake,         "--json"};
    qputenv("FAKE_FD_MODE", "solve");
    auto r = nesy::test::run_process(base);
    QCOMPARE(r.exit_code, 0);
    const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object();
    QCOMPARE(o["status"].toString(), QString("solved"));
    QCOMPARE(o["cost"].toInt(), 8);
    QCOMPARE(o["plan"].toArray().size(), 8);
    QCOMPARE(o["planner"].toString(), QString("fast-downward --alias seq-opt-fdss-1"));
    QCOMPARE(o["expanded"].toInt(), 9);
    for (const char* key : {"generated", "search_time_s", "total_time_s"}) QVERIFY(o.contains(key));

    auto with_alias = base;
    with_alias.insert(with_alias.end(), {"--alias", "lama-first"});
    r = nesy::test::run_process(with_alias);
    QCOMPARE(r.exit_code, 0);
    QCOMPARE(QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object()["planner"].toString(),
             QString("fast-downward --alias lama-first"));

    qputenv("FAKE_FD_MODE", "unsolvable");
    QCOMPARE(nesy::test::run_process(base).exit_code, 3);
    qputenv("FAKE_FD_MODE", "out-of-time");
    r = nesy::test::run_process(base);
    QCOMPARE(r.exit_code, 4);
    QCOMPARE(QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object()["limit"].toString(), QString("time"));
    qputenv("FAKE_FD_MODE", "crash");
    QCOMPARE(nesy::test::run_process(base).exit_code, 1);
  }

  void cliSaysPlainlyWhenFastDownwardIsAbsent() {
    const std::string empty = dir_.filePath("empty-bin2").toStdString();
    fs::create_directories(empty);
    qputenv("PATH", QByteArray::fromStdString(empty));
    const auto r = nesy::test::run_process(
        {nesy::test::cli_path(), "plan", domain_path(), stack_path(), "--planner", "fast-downward"});
    QCOMPARE(r.exit_code, 1);
    QVERIFY2(r.out.find("Fast Downward is not installed: fast-downward.py was not found on PATH (set --fd-path)") !=
                 std::string::npos,
             r.out.c_str());
  }
};

QTEST_GUILESS_MAIN(TestFastDownward)
#include "tst_fast_downward.moc"
