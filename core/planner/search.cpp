#include "planner/search.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <queue>

#include "planner/heuristic.h"
#include "planner/run_budget.h"
#include "planner/state_registry.h"

namespace nesy::planner {
namespace {

constexpr StateId kNoState = ~StateId{0};

// CPU time of the calling thread: what Fast Downward reports as search time, and steady
// under load from other processes, unlike wall time.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}
constexpr OperatorId kNoOperator = ~OperatorId{0};

// Operators as bit masks over the packed state, for a fast applicability test.
class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const Task& task, std::size_t words) : task_(task), words_(words) {
    for (const Operator& op : task.operators) {
      Masks m;
      const auto add_mask = [&](std::vector<std::pair<std::uint32_t, Word>>& masks, const std::vector<FactId>& facts) {
        for (FactId f : facts) {
          const std::uint32_t w = f >> 6;
          const Word bit = Word{1} << (f & 63);
          if (!masks.empty() && masks.back().first == w) {
            masks.back().second |= bit;
          } else {
            masks.emplace_back(w, bit);
          }
        }
      };
      add_mask(m.pre, op.pre);  // facts are sorted, so words come in order
      add_mask(m.neg, op.neg_pre);
      masks_.push_back(std::move(m));
    }
  }

  void applicable(std::span<const Word> s, std::vector<OperatorId>& out) const {
    out.clear();
    for (OperatorId o = 0; o < masks_.size(); ++o) {
      const Masks& m = masks_[o];
      bool ok = true;
      for (const auto& [w, mask] : m.pre) {
        if ((s[w] & mask) != mask) {
          ok = false;
          break;
        }
      }
      if (!ok) continue;
      for (const auto& [w, mask] : m.neg) {
        if ((s[w] & mask) != 0) {
          ok = false;
          break;
        }
      }
      if (ok) out.push_back(o);
    }
  }

  void apply(std::span<const Word> s, OperatorId o, std::vector<Word>& out) const {
    out.assign(s.begin(), s.end());
    const Operator& op = task_.operators[o];
    for (FactId f : op.del) StateRegistry::clear(out, f);
    for (FactId f : op.add) StateRegistry::set(out, f);
  }

  [[nodiscard]] bool is_goal(std::span<const Word> s) const {
    for (FactId g : task_.goal) {
      if (!StateRegistry::test(s, g)) return false;
    }
    for (FactId g : task_.goal_false) {
      if (StateRegistry::test(s, g)) return false;
    }
    return true;
  }

  [[nodiscard]] std::size_t words() const { return words_; }

 private:
  struct Masks {
    std::vector<std::pair<std::uint32_t, Word>> pre, neg;
  };
  const Task& task_;
  std::size_t words_;
  std::vector<Masks> masks_;
};

struct Node {
  Cost g = 0;
  Cost h = 0;
  StateId parent = kNoState;
  OperatorId op = kNoOperator;
  bool closed = false;
};

// What every engine shares: the state space, limits, statistics, plan extraction.
class Engine {
 public:
  Engine(const Task& task, const SearchOptions& options, RunBudget& budget)
      : task_(task),
        options_(options),
        budget_(budget),
        registry_(task),
        successors_(task, registry_.words()),
        heuristic_(make_heuristic(options.heuristic, task)),
        start_(std::chrono::steady_clock::now()),
        start_cpu_(thread_cpu_seconds()) {
    if (heuristic_) heuristic_->set_budget(&budget_);
  }

  bool valid() const { return heuristic_ != nullptr; }

  SearchResult run() {
    SearchResult r = options_.algorithm == SearchAlgorithm::AStar ? astar() : greedy();
    r.stats = stats_;
    r.stats.search_seconds = elapsed();
    r.stats.search_cpu_seconds = thread_cpu_seconds() - start_cpu_;
    r.stats.peak_memory_bytes = std::max(peak_memory_, memory());
    (void)budget_.check();  // a last look at the resident set
    r.stats.peak_resident_growth_bytes = budget_.peak_resident_growth();
    r.stats.state_variables = registry_.packer().variables();
    r.stats.state_bits = registry_.packer().packed_bits();
    return r;
  }

 private:
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

  std::size_t memory() const { return registry_.memory_bytes() + nodes_.capacity() * sizeof(Node) + open_bytes_; }

  // Checked at every expansion: a clock read and a few additions, nothing next to one
  // expansion's heuristic evaluations (a single expansion on depot p22 generates hundreds
  // of LM-cut evaluations, so checking every 256 overshot a 5 s limit by 95 s).
  LimitKind check_limits(Cost f, Cost h) {
    if (options_.limits.expansions != 0 && stats_.expanded >= options_.limits.expansions) {
      budget_.stop(LimitKind::Expansions);
    }
    const std::size_t bytes = memory();
    peak_memory_ = std::max(peak_memory_, bytes);
    budget_.note_table_bytes(bytes);
    if (const LimitKind limit = budget_.check(); limit != LimitKind::None) return limit;
    if (options_.progress && (stats_.expanded & 0xFFF) == 0) {
      options_.progress(SearchProgress{stats_.expanded, stats_.generated, f, h, elapsed()});
    }
    return LimitKind::None;
  }

  StateId register_state(std::span<const Word> s, bool& inserted) {
    const StateId id = registry_.insert(s, inserted);
    if (inserted) nodes_.emplace_back();
    return id;
  }

  // Registers and evaluates the initial state (h = kDeadEnd when the goal is relaxed-unreachable).
  StateId register_initial_state() {
    std::vector<Word> buffer(registry_.words(), 0);
    for (FactId f : task_.init) StateRegistry::set(buffer, f);
    bool inserted = false;
    const StateId init = register_state(buffer, inserted);
    nodes_[init].h = evaluate(buffer);
    stats_.initial_h = nodes_[init].h;
    return init;
  }

  Cost evaluate(std::span<const Word> state) {
    ++stats_.evaluated;
    return heuristic_->evaluate(state);
  }

  SearchResult solved(StateId goal, const char* name) {
    SearchResult r;
    r.status = SearchStatus::Solved;
    r.planner = std::string(name) + "(" + options_.heuristic + ")";
    for (StateId s = goal; nodes_[s].parent != kNoState; s = nodes_[s].parent) r.operators.push_back(nodes_[s].op);
    std::reverse(r.operators.begin(), r.operators.end());
    for (OperatorId o : r.operators) {
      r.plan.push_back(task_.operators[o].name);
      r.cost += task_.unit_cost ? 1 : task_.operators[o].cost;
    }
    return r;
  }

  SearchResult stopped(LimitKind limit, const char* name) {
    SearchResult r;
    r.status = SearchStatus::Limit;
    r.limit = limit;
    r.planner = std::string(name) + "(" + options_.heuristic + ")";
    r.explanation = std::string("stopped at the ") + to_string(limit) + " limit after " +
                    std::to_string(stats_.expanded) + " expansions";
    return r;
  }

  // The open list ran empty. States were pruned only where even the delete relaxation
  // cannot reach the goal (h = dead end, safe for every heuristic here), so this is a
  // proof that no plan exists.
  SearchResult exhausted(const char* name) {
    SearchResult r;
    r.planner = std::string(name) + "(" + options_.heuristic + ")";
    r.status = SearchStatus::Unsolvable;
    r.explanation = "no plan exists: all " + std::to_string(registry_.size()) +
                    " reachable states were explored (states from which even the delete relaxation cannot reach "
                    "the goal were pruned)";
    return r;
  }

  SearchResult astar();
  SearchResult greedy();

  const Task& task_;
  const SearchOptions& options_;
  RunBudget& budget_;
  StateRegistry registry_;
  SuccessorGenerator successors_;
  std::unique_ptr<Heuristic> heuristic_;
  std::vector<Node> nodes_;
  SearchStatistics stats_;
  std::size_t open_bytes_ = 0;
  std::size_t peak_memory_ = 0;
  std::chrono::steady_clock::time_point start_;
  double start_cpu_;
};

SearchResult Engine::astar() {
  // Open list entries (f, h, order, state): smallest f, then smallest h, then the first
  // generated (Fast Downward's tie-breaking; on IPC blocks it expands fewer states than
  // last-generated-first: 12,721 instead of 13,762 on probBLOCKS-9-0).
  struct Entry {
    Cost f, h;
    std::uint64_t order;
    StateId state;
    bool operator>(const Entry& o) const {
      if (f != o.f) return f > o.f;
      if (h != o.h) return h > o.h;
      return order > o.order;
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  std::uint64_t order = 0;

  const StateId init = register_initial_state();
  const Cost h0 = nodes_[init].h;
  // A limit hit inside the first evaluation leaves h0 meaningless: not a proof of anything.
  if (budget_.hit() != LimitKind::None) return stopped(budget_.hit(), "astar");
  if (h0 == Heuristic::kDeadEnd) return exhausted("astar");
  open.push({h0, h0, order++, init});
  bool inserted = false;

  std::vector<OperatorId> applicable;
  std::vector<Word> parent(registry_.words()), child;
  while (!open.empty()) {
    open_bytes_ = open.size() * sizeof(Entry);
    const Entry top = open.top();
    open.pop();
    Node& node = nodes_[top.state];
    if (node.closed || top.f > node.g + node.h) continue;  // stale entry
    // An evaluation cut short by a limit may have ordered this entry: stop before trusting it.
    if (budget_.hit() != LimitKind::None) return stopped(budget_.hit(), "astar");
    registry_.get(top.state, parent);
    if (successors_.is_goal(parent)) return solved(top.state, "astar");
    node.closed = true;
    ++stats_.expanded;
    if (const LimitKind limit = check_limits(top.f, top.h); limit != LimitKind::None) return stopped(limit, "astar");

    const Cost g = nodes_[top.state].g;
    successors_.applicable(parent, applicable);
    for (OperatorId o : applicable) {
      successors_.apply(parent, o, child);
      ++stats_.generated;
      const StateId id = register_state(child, inserted);
      const Cost child_g = g + (task_.unit_cost ? 1 : task_.operators[o].cost);
      Node& c = nodes_[id];
      if (inserted) {
        const Cost h = evaluate(child);
        nodes_[id].h = h;
        if (h == Heuristic::kDeadEnd) {
          nodes_[id].closed = true;
          continue;
        }
      } else if (child_g >= c.g || c.h == Heuristic::kDeadEnd) {
        continue;
      } else if (c.closed) {
        ++stats_.reopened;
        c.closed = false;
      }
      Node& n = nodes_[id];
      n.g = child_g;
      n.parent = top.state;
      n.op = o;
      open.push({child_g + n.h, n.h, order++, id});
    }
  }
  return exhausted("astar");
}

SearchResult Engine::greedy() {
  // Two open lists when the heuristic gives preferred operators (Fast Downward's
  // "boosted dual queue"): states reached by a preferred operator get their own queue,
  // which is served more often while it keeps making progress.
  struct Entry {
    Cost h;
    std::uint64_t order;
    StateId state;
    OperatorId op;  // lazy: the operator still to apply to `state` (kNoOperator: none)
    bool operator>(const Entry& o) const { return h != o.h ? h > o.h : order > o.order; }
  };
  using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;
  Queue regular, preferred;
  std::uint64_t order = 0;
  int priority_boost = 0;
  const bool lazy = options_.algorithm == SearchAlgorithm::LazyGreedy;
  const bool use_preferred = options_.preferred_operators;
  const char* name = lazy ? "lazy-gbfs" : "gbfs";

  const StateId init = register_initial_state();
  const Cost h0 = nodes_[init].h;
  if (budget_.hit() != LimitKind::None) return stopped(budget_.hit(), name);
  if (h0 == Heuristic::kDeadEnd) return exhausted(name);
  Cost best_h = h0;
  bool inserted = false;

  std::vector<OperatorId> applicable;
  std::vector<char> is_preferred(task_.operators.size(), 0);
  std::vector<Word> state(registry_.words()), child;

  // Expands `id` (already evaluated, h = nodes_[id].h), whose facts are `parent`: pushes
  // its successors.
  const auto expand = [&](StateId id, const std::vector<Word>& parent) {
    const Cost h = nodes_[id].h;
    const std::vector<OperatorId> pref = use_preferred ? heuristic_->preferred() : std::vector<OperatorId>{};
    for (OperatorId o : pref) is_preferred[o] = 1;
    successors_.applicable(parent, applicable);
    for (OperatorId o : applicable) {
      ++stats_.generated;
      if (lazy) {
        // Evaluated when popped, with the parent's h as its priority.
        (is_preferred[o] ? preferred : regular).push({h, order++, id, o});
        continue;
      }
      successors_.apply(parent, o, child);
      const StateId c = register_state(child, inserted);
      if (!inserted) continue;
      nodes_[c].parent = id;
      nodes_[c].op = o;
      nodes_[c].g = nodes_[id].g + (task_.unit_cost ? 1 : task_.operators[o].cost);
      const Cost ch = evaluate(child);
      nodes_[c].h = ch;
      if (ch == Heuristic::kDeadEnd) continue;
      if (ch < best_h) {
        best_h = ch;
        priority_boost += 1000;
      }
      if (is_preferred[o]) preferred.push({ch, order, c, kNoOperator});
      regular.push({ch, order++, c, kNoOperator});
    }
    for (OperatorId o : pref) is_preferred[o] = 0;
  };

  registry_.get(init, state);
  if (successors_.is_goal(state)) return solved(init, name);
  expand(init, state);
  nodes_[init].closed = true;
  ++stats_.expanded;
  bool take_preferred = false;
  while (!regular.empty() || !preferred.empty()) {
    open_bytes_ = (regular.size() + preferred.size()) * sizeof(Entry);
    // Alternate between the queues; a boost after progress favours the preferred one.
    Queue* q = nullptr;
    if (!preferred.empty() && (priority_boost > 0 || take_preferred || regular.empty())) {
      q = &preferred;
      if (priority_boost > 0) --priority_boost;
    } else {
      q = regular.empty() ? &preferred : &regular;
    }
    take_preferred = !take_preferred;
    const Entry e = q->top();
    q->pop();

    StateId id = e.state;
    if (lazy && e.op != kNoOperator) {
      registry_.get(e.state, state);
      successors_.apply(state, e.op, child);
      id = register_state(child, inserted);
      if (!inserted) continue;
      state.swap(child);
      nodes_[id].parent = e.state;
      nodes_[id].op = e.op;
      nodes_[id].g = nodes_[e.state].g + (task_.unit_cost ? 1 : task_.operators[e.op].cost);
      nodes_[id].h = evaluate(state);
      if (nodes_[id].h == Heuristic::kDeadEnd) continue;
      if (nodes_[id].h < best_h) {
        best_h = nodes_[id].h;
        priority_boost += 1000;
      }
    } else if (nodes_[id].closed) {
      continue;
    } else {
      registry_.get(id, state);
    }
    if (budget_.hit() != LimitKind::None) return stopped(budget_.hit(), name);
    if (successors_.is_goal(state)) return solved(id, name);
    nodes_[id].closed = true;
    ++stats_.expanded;
    if (const LimitKind limit = check_limits(best_h, nodes_[id].h); limit != LimitKind::None)
      return stopped(limit, name);
    // Eager search evaluated this state when it was generated; its preferred operators
    // are those of the heuristic's last evaluation, so evaluate it again (as Fast
    // Downward does). Lazy search has just evaluated it.
    if (!lazy && use_preferred) (void)evaluate(state);
    expand(id, state);
  }
  return exhausted(name);
}

}  // namespace

std::optional<SearchAlgorithm> parse_algorithm(const std::string& name) {
  if (name == "astar") return SearchAlgorithm::AStar;
  if (name == "gbfs" || name == "eager-gbfs") return SearchAlgorithm::EagerGreedy;
  if (name == "lazy-gbfs") return SearchAlgorithm::LazyGreedy;
  return std::nullopt;
}

std::string to_string(SearchAlgorithm algorithm) {
  switch (algorithm) {
    case SearchAlgorithm::AStar:
      return "astar";
    case SearchAlgorithm::EagerGreedy:
      return "gbfs";
    case SearchAlgorithm::LazyGreedy:
      return "lazy-gbfs";
  }
  return "astar";
}

SearchResult search(const Task& task, const SearchOptions& options) {
  RunBudget budget(options.limits);
  return search(task, options, budget);
}

SearchResult search(const Task& task, const SearchOptions& options, RunBudget& budget) {
  Engine engine(task, options, budget);
  if (!engine.valid()) {
    SearchResult r;
    r.status = SearchStatus::Error;
    r.explanation = "unknown heuristic '" + options.heuristic + "'";
    return r;
  }
  return engine.run();
}

}  // namespace nesy::planner
