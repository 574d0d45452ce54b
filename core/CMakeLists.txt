# The headless core, one static library per floor, lowest first (docs/architecture.md).
# No Qt here. A floor may include only the floors it names (cmake/NesyFloors.cmake).
include(NesyFloors)
add_subdirectory(platform)
add_subdirectory(about)
add_subdirectory(pddl)
add_subdirectory(world)
add_subdirectory(session)
add_subdirectory(planner)
add_subdirectory(robot)
add_subdirectory(perception)
add_subdirectory(llm)
add_subdirectory(script)
add_subdirectory(exec)
add_subdirectory(pipeline)
add_subdirectory(bench)

# What the window and the tests build on: every floor but bench.
add_library(nesyplan_core INTERFACE)
target_link_libraries(nesyplan_core INTERFACE nesyplan_pipeline)
