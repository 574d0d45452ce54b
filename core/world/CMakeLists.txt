# world: the cell and what is on it: scenes, goals, atoms, the problem a world states.
nesy_floor(NAME world
  SOURCES
    atoms.cpp
    cell.cpp
    goal.cpp
    json_locate.cpp
    json_reader.cpp
    names.cpp
    object_label.cpp
    phrasing.cpp
    problem.cpp
    scenario.cpp
    scene_bounds.cpp
    scene_file.cpp
    section_move.cpp
    table_box.cpp
    world.cpp
  FLOORS pddl platform
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE absl::flat_hash_map fmt::fmt
)
