# One static library per core floor (docs/architecture.md, "Floors"). A floor sees its own
# headers and those of the floors it names (and theirs), nothing else: each floor's headers are
# reachable only through a directory of the build tree that holds a link to that one floor, and a
# target gets that directory only by linking the floor. So `#include "pipeline/pipeline.h"` in
# core/pddl is a "No such file" compile error, not a convention (tests/architecture shows it).
#
#   nesy_floor(NAME world SOURCES a.cpp b.cpp FLOORS pddl platform PUBLIC <libs> PRIVATE <libs>)
function(nesy_floor)
  cmake_parse_arguments(F "" "NAME" "SOURCES;FLOORS;PUBLIC;PRIVATE" ${ARGN})
  set(target nesyplan_${F_NAME})
  add_library(${target} STATIC ${F_SOURCES})
  set(view ${PROJECT_BINARY_DIR}/floors/${F_NAME})
  file(MAKE_DIRECTORY ${view})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${view}/${F_NAME} SYMBOLIC)
  target_include_directories(${target} PUBLIC ${view})
  foreach(floor IN LISTS F_FLOORS)
    if(NOT TARGET nesyplan_${floor})
      message(FATAL_ERROR "floor '${F_NAME}' names '${floor}', which is not defined below it")
    endif()
    target_link_libraries(${target} PUBLIC nesyplan_${floor})
  endforeach()
  target_link_libraries(${target} PUBLIC ${F_PUBLIC} PRIVATE ${F_PRIVATE})
  nesy_set_warnings(${target})
  set_property(GLOBAL APPEND PROPERTY NESY_FLOORS ${F_NAME})
  set_property(GLOBAL PROPERTY NESY_FLOOR_DEPS_${F_NAME} "${F_FLOORS}")
endfunction()
