# Qt Test suites, one executable per area, registered with ctest and labelled
# (unit, integration, gui, bench). Test data is found through NESY_TEST_DATA_DIR, never
# the working directory.

set(NESY_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# nesy_add_qtest(NAME LABELS l1 [l2...] SOURCES s1 [s2...] [LIBS lib...])
function(nesy_add_qtest name)
  cmake_parse_arguments(T "" "" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE nesyplan_bench nesyplan_core Qt6::Core Qt6::Test ${T_LIBS})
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
nesy_add_qtest(tst_pddl_did_you_mean LABELS unit SOURCES pddl/tst_pddl_did_you_mean.cpp)
nesy_add_qtest(tst_pddl_writer LABELS unit SOURCES pddl/tst_pddl_writer.cpp)
nesy_add_qtest(tst_pddl_validator LABELS unit SOURCES pddl/tst_pddl_validator.cpp)
nesy_add_qtest(tst_pddl_benchmarks LABELS integration SOURCES pddl/tst_pddl_benchmarks.cpp)
nesy_add_qtest(tst_pddl_robustness LABELS integration SOURCES pddl/tst_pddl_robustness.cpp)
nesy_add_qtest(tst_pddl_bad_corpus LABELS unit SOURCES pddl/tst_pddl_bad_corpus.cpp)
nesy_add_qtest(tst_pddl_invariants LABELS unit SOURCES pddl/tst_pddl_invariants.cpp)
nesy_add_qtest(tst_world LABELS unit SOURCES world/tst_world.cpp)
nesy_add_qtest(tst_session LABELS unit SOURCES session/tst_session.cpp)
nesy_add_qtest(tst_atomic_write LABELS unit SOURCES session/tst_atomic_write.cpp)
nesy_add_qtest(tst_robot_kinematics LABELS unit SOURCES robot/tst_robot_kinematics.cpp)
nesy_add_qtest(tst_robot_model LABELS unit SOURCES robot/tst_robot_model.cpp)
nesy_add_qtest(tst_robot_trajectory LABELS unit SOURCES robot/tst_robot_trajectory.cpp)
nesy_add_qtest(tst_robot_motion LABELS unit SOURCES robot/tst_robot_motion.cpp)
nesy_add_qtest(tst_exec_simulated LABELS integration SOURCES exec/tst_exec_simulated.cpp)
nesy_add_qtest(tst_exec_cli LABELS integration SOURCES exec/tst_exec_cli.cpp)
add_dependencies(tst_exec_cli nesyplan)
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
# The LLM suites talk to a real HTTP server on 127.0.0.1 (cpp-httplib), built once for all.
add_library(nesy_http_test_server STATIC support/http_test_server.cpp)
target_include_directories(nesy_http_test_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nesy_http_test_server PUBLIC nlohmann_json::nlohmann_json PRIVATE PkgConfig::httplib)
nesy_set_warnings(nesy_http_test_server)
nesy_add_qtest(tst_llm_http LABELS integration SOURCES llm/tst_llm_http.cpp LIBS nesy_http_test_server)
nesy_add_qtest(tst_llm_replay LABELS integration SOURCES llm/tst_llm_replay.cpp LIBS nesy_http_test_server)
nesy_add_qtest(tst_llm_cli LABELS integration SOURCES llm/tst_llm_cli.cpp LIBS nesy_http_test_server)
add_dependencies(tst_llm_cli nesyplan)
# A loopback server that behaves as each provider's endpoint (docs/llm.md "Providers").
add_library(nesy_llm_conformance_server STATIC support/llm_conformance_server.cpp)
target_link_libraries(nesy_llm_conformance_server PUBLIC nesy_http_test_server
                      PRIVATE PkgConfig::httplib opencv_core opencv_imgcodecs)
nesy_set_warnings(nesy_llm_conformance_server)
nesy_add_qtest(tst_llm_providers LABELS integration SOURCES llm/tst_llm_providers.cpp
               LIBS nesy_llm_conformance_server opencv_core opencv_imgcodecs opencv_imgproc)
nesy_add_qtest(tst_llm_wire LABELS unit SOURCES llm/tst_llm_wire.cpp)
nesy_add_qtest(tst_llm_stream LABELS unit SOURCES llm/tst_llm_stream.cpp LIBS opencv_imgcodecs)
nesy_add_qtest(tst_llm_extract LABELS unit SOURCES llm/tst_llm_extract.cpp)
nesy_add_qtest(tst_llm_prompts LABELS unit SOURCES llm/tst_llm_prompts.cpp)
nesy_add_qtest(tst_llm_accounting LABELS unit SOURCES llm/tst_llm_accounting.cpp)
nesy_add_qtest(tst_script_interpreter LABELS unit SOURCES script/tst_script_interpreter.cpp)
nesy_add_qtest(tst_script_corpus LABELS unit SOURCES script/tst_script_corpus.cpp)
nesy_add_qtest(tst_script_check_scaling LABELS unit SOURCES script/tst_script_check_scaling.cpp)
nesy_add_qtest(tst_script_translator LABELS integration SOURCES script/tst_script_translator.cpp)
nesy_add_qtest(tst_script_cli LABELS integration SOURCES script/tst_script_cli.cpp)
add_dependencies(tst_script_cli nesyplan)
nesy_add_qtest(tst_llm_sim LABELS unit SOURCES llm/tst_llm_sim.cpp)
nesy_add_qtest(tst_llm_sim_goals LABELS unit SOURCES llm/tst_llm_sim_goals.cpp)
nesy_add_qtest(tst_perception_http LABELS integration SOURCES perception/tst_perception_http.cpp
               LIBS nesy_http_test_server opencv_imgcodecs opencv_imgproc)
nesy_add_qtest(tst_perception_sources LABELS unit SOURCES perception/tst_perception_sources.cpp
               LIBS opencv_imgcodecs opencv_imgproc opencv_videoio)
nesy_add_qtest(tst_perception_render LABELS unit SOURCES perception/tst_perception_render.cpp)
nesy_add_qtest(tst_perception_detect LABELS integration SOURCES perception/tst_perception_detect.cpp)
nesy_add_qtest(tst_perception_cli LABELS integration SOURCES perception/tst_perception_cli.cpp)
add_dependencies(tst_perception_cli nesyplan)
nesy_add_qtest(tst_pipeline LABELS integration SOURCES pipeline/tst_pipeline.cpp)
nesy_add_qtest(tst_bench_report LABELS unit SOURCES pipeline/tst_bench_report.cpp LIBS opencv_imgcodecs)
nesy_add_qtest(tst_run_cli LABELS integration SOURCES pipeline/tst_run_cli.cpp LIBS nesy_http_test_server)
add_dependencies(tst_run_cli nesyplan)
# Dozens of whole runs of the binary: minutes under AddressSanitizer, past Qt Test's 5-minute default.
set_tests_properties(tst_run_cli PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=1200000")
# `nesyplan run` on the stacking demo through the conformance server (issue 23's bar).
nesy_add_qtest(tst_run_providers LABELS integration SOURCES pipeline/tst_run_providers.cpp
               LIBS nesy_llm_conformance_server)
add_dependencies(tst_run_providers nesyplan)
nesy_add_qtest(tst_pipeline_policy LABELS integration SOURCES pipeline/tst_pipeline_policy.cpp)
nesy_add_qtest(tst_pipeline_parts LABELS unit SOURCES pipeline/tst_pipeline_parts.cpp)
nesy_add_qtest(tst_operator_actions LABELS unit SOURCES pipeline/tst_operator_actions.cpp)
nesy_add_qtest(tst_plan_timeline LABELS unit SOURCES exec/tst_plan_timeline.cpp)
nesy_add_qtest(tst_pipeline_resume LABELS integration SOURCES pipeline/tst_pipeline_resume.cpp)
# The UR dispatch suites (issue 10) talk to a simulated UR controller on 127.0.0.1 (script port + RTDE).
add_library(nesy_fake_ur_controller STATIC support/fake_ur_controller.cpp)
target_include_directories(nesy_fake_ur_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nesy_fake_ur_controller PUBLIC nesyplan_core)
nesy_set_warnings(nesy_fake_ur_controller)
nesy_add_qtest(tst_rtde_protocol LABELS dispatch SOURCES exec/tst_rtde_protocol.cpp)
nesy_add_qtest(tst_fake_ur_controller LABELS dispatch SOURCES exec/tst_fake_ur_controller.cpp LIBS nesy_fake_ur_controller)
nesy_add_qtest(tst_ur_dispatch LABELS dispatch SOURCES exec/tst_ur_dispatch.cpp LIBS nesy_fake_ur_controller)
nesy_add_qtest(tst_dispatch_observation LABELS dispatch unit SOURCES exec/tst_dispatch_observation.cpp)
# The pipeline's Dispatch to two fake controllers: the stacking demo, every fault at every
# segment, the recovery, the approval. It measures halt latencies against a 100 ms bar over
# some minutes: alone, so a neighbouring suite's CPU use is not what it measures.
nesy_add_qtest(tst_pipeline_ur_dispatch LABELS dispatch SOURCES pipeline/tst_pipeline_ur_dispatch.cpp
  LIBS nesy_fake_ur_controller)
set_tests_properties(tst_pipeline_ur_dispatch PROPERTIES RUN_SERIAL TRUE TIMEOUT 1800)

add_subdirectory(architecture)  # the floors of core/, enforced (docs/architecture.md)

if(NESY_BUILD_GUI)
  add_subdirectory(gui)
  add_subdirectory(packaging)  # the .deb's contents, and the installed programs run
endif()
# Every build: the libFuzzer targets with NESY_FUZZ, else their replay under gcc (label fuzz).
add_subdirectory(fuzz)
