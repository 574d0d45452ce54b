# planner: grounding, heuristics, search; the Fast Downward back end.
nesy_floor(NAME planner
  SOURCES
    deorder.cpp
    fast_downward.cpp
    grounding.cpp
    h2_mutexes.cpp
    heuristic.cpp
    lm_cut.cpp
    planner.cpp
    planner_registry.cpp
    relaxation_heuristic.cpp
    run_budget.cpp
    search.cpp
    search_result.cpp
    state_packer.cpp
    state_registry.cpp
  FLOORS pddl platform
  PUBLIC absl::flat_hash_map absl::flat_hash_set absl::hash absl::inlined_vector nlohmann_json::nlohmann_json
)
