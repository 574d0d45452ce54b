# Qt Test suites, one executable per area, registered with ctest and labelled
# (unit, integration, gui, bench). Test data is found through NESY_TEST_DATA_DIR, never
# the working directory.

set(NESY_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# nesy_add_qtest(NAME LABELS l1 [l2...] SOURCES s1 [s2...] [LIBS lib...])
function(nesy_add_qtest name)
  cmake_parse_arguments(T "" "" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE nesyplan_core Qt6::Core Qt6::Test ${T_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    NESY_TEST_DATA_DIR="${NESY_TEST_DATA_DIR}"
    NESY_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources"
    NESY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    NESY_CLI_PATH="$<TARGET_FILE:nesyplan>")
  nesy_set_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

nesy_add_qtest(tst_pddl_parser LABELS unit SOURCES pddl/tst_pddl_parser.cpp)
nesy_add_qtest(tst_pddl_checker LABELS unit SOURCES pddl/tst_pddl_checker.cpp)
nesy_add_qtest(tst_pddl_writer LABELS unit SOURCES pddl/tst_pddl_writer.cpp)
nesy_add_qtest(tst_pddl_validator LABELS unit SOURCES pddl/tst_pddl_validator.cpp)
nesy_add_qtest(tst_pddl_benchmarks LABELS integration SOURCES pddl/tst_pddl_benchmarks.cpp)
nesy_add_qtest(tst_pddl_robustness LABELS integration SOURCES pddl/tst_pddl_robustness.cpp)
nesy_add_qtest(tst_pddl_bad_corpus LABELS unit SOURCES pddl/tst_pddl_bad_corpus.cpp)
nesy_add_qtest(tst_pddl_invariants LABELS unit SOURCES pddl/tst_pddl_invariants.cpp)
nesy_add_qtest(tst_cli LABELS integration SOURCES pddl/tst_cli.cpp)
add_dependencies(tst_cli nesyplan)
nesy_add_qtest(tst_planner_deorder LABELS unit SOURCES planner/tst_planner_deorder.cpp)
nesy_add_qtest(tst_planner_grounding LABELS unit SOURCES planner/tst_planner_grounding.cpp)
nesy_add_qtest(tst_planner_state_encoding LABELS unit SOURCES planner/tst_planner_state_encoding.cpp)
nesy_add_qtest(tst_planner_heuristics LABELS unit SOURCES planner/tst_planner_heuristics.cpp)
nesy_add_qtest(tst_planner_search LABELS integration SOURCES planner/tst_planner_search.cpp)
nesy_add_qtest(tst_planner_cli LABELS integration SOURCES planner/tst_planner_cli.cpp)
add_dependencies(tst_planner_cli nesyplan)
nesy_add_qtest(tst_fast_downward LABELS integration SOURCES planner/tst_fast_downward.cpp)
target_compile_definitions(tst_fast_downward PRIVATE NESY_FAKE_FD_PATH="${CMAKE_CURRENT_SOURCE_DIR}/support/fake-fast-downward.sh")
add_dependencies(tst_fast_downward nesyplan)

if(NESY_BUILD_GUI)
  add_subdirectory(gui)
endif()
if(NESY_FUZZ)
  add_subdirectory(fuzz)
endif()
