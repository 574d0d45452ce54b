# The floors of core/ (docs/architecture.md), checked two ways:
#  - architecture_floor_includes reads every file of core/, widgets/ and app/ and fails on an
#    include of a floor the file's floor does not name (also through "../"), on Qt in core/,
#    and on widgets/ or app/ in core/;
#  - architecture_upward_include_fails builds a probe that sits on the pddl floor and includes
#    pipeline/pipeline.h: the build must refuse it with "No such file" (and a probe on the world
#    floor that includes pddl/ must build, so the test can tell the two apart).

# Each floor and every floor it may include (what it names, and what those name), for the script.
get_property(_floors GLOBAL PROPERTY NESY_FLOORS)
set(_table "")
foreach(_floor IN LISTS _floors)
  set(_open ${_floor})
  set(_seen "")
  while(_open)
    list(POP_FRONT _open _f)
    if(NOT _f IN_LIST _seen)
      list(APPEND _seen ${_f})
      get_property(_deps GLOBAL PROPERTY NESY_FLOOR_DEPS_${_f})
      list(APPEND _open ${_deps})
    endif()
  endwhile()
  list(JOIN _seen "," _seen_text)
  string(APPEND _table "${_floor}=${_seen_text}|")
endforeach()

add_test(NAME architecture_floor_includes
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} "-DFLOORS=${_table}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_floor_includes.cmake)
set_tests_properties(architecture_floor_includes PROPERTIES LABELS unit)

add_library(floor_probe_upward OBJECT EXCLUDE_FROM_ALL upward_include_probe.cpp)
target_link_libraries(floor_probe_upward PRIVATE nesyplan_pddl)
add_library(floor_probe_downward OBJECT EXCLUDE_FROM_ALL downward_include_probe.cpp)
target_link_libraries(floor_probe_downward PRIVATE nesyplan_world)
add_test(NAME architecture_upward_include_fails
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_probes.cmake)
# It runs the build tool in this build tree: never beside another test that does.
set_tests_properties(architecture_upward_include_fails PROPERTIES LABELS unit RUN_SERIAL TRUE TIMEOUT 300)

# docs/testing.md's label table against the tests of this build, and docs/architecture.md's
# map against the folders it describes.
add_test(NAME architecture_testing_labels
         COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DDOC=${PROJECT_SOURCE_DIR}/docs/testing.md -P ${CMAKE_CURRENT_SOURCE_DIR}/check_test_labels.cmake)
add_test(NAME architecture_map COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                                       -P ${CMAKE_CURRENT_SOURCE_DIR}/check_architecture_map.cmake)
set_tests_properties(architecture_testing_labels architecture_map PROPERTIES LABELS unit)
