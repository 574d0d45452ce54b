# ctest -R architecture_upward_include_fails: builds the two probes of CMakeLists.txt.
cmake_minimum_required(VERSION 3.25)
function(build_probe target out_result out_log)
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target ${target}
                  RESULT_VARIABLE result OUTPUT_VARIABLE log ERROR_VARIABLE log)
  set(${out_result} ${result} PARENT_SCOPE)
  set(${out_log} "${log}" PARENT_SCOPE)
endfunction()

build_probe(floor_probe_downward down_result down_log)
if(NOT down_result EQUAL 0)
  message(FATAL_ERROR "the world-floor probe including pddl/ did not build:\n${down_log}")
endif()

build_probe(floor_probe_upward up_result up_log)
if(up_result EQUAL 0)
  message(FATAL_ERROR "a pddl-floor file including pipeline/pipeline.h compiled: the floors are not enforced")
endif()
if(NOT up_log MATCHES "pipeline/pipeline\\.h: No such file")
  message(FATAL_ERROR "the pddl-floor probe failed, but not for its upward include:\n${up_log}")
endif()
message(STATUS "upward include refused as it should be: pipeline/pipeline.h: No such file")
