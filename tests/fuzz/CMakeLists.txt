# libFuzzer targets (NESY_FUZZ=ON, clang only): see docs/testing.md, "Fuzzing".
#   cmake --preset fuzz && cmake --build --preset fuzz --target fuzz_pddl
#   tests/fuzz/run_fuzz.sh 600

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "NESY_FUZZ needs clang (libFuzzer); the fuzz preset uses clang++-14")
endif()

set(NESY_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# The libraries under test (every core floor) get coverage instrumentation and the sanitizers
# too, or libFuzzer would be blind inside them. (target_compile_options on a target of another
# directory is allowed.) The INTERFACE link options let anything else that links the
# instrumented libraries in this build tree (the CLI, the Qt Test suites) still link.
get_property(_nesy_floors GLOBAL PROPERTY NESY_FLOORS)
foreach(_floor IN LISTS _nesy_floors)
  target_compile_options(nesyplan_${_floor} PRIVATE -fsanitize=fuzzer-no-link ${NESY_FUZZ_SANITIZERS})
  target_link_options(nesyplan_${_floor} INTERFACE -fsanitize=address,undefined)
endforeach()

add_executable(fuzz_pddl fuzz_pddl.cpp)
target_link_libraries(fuzz_pddl PRIVATE nesyplan_core nlohmann_json::nlohmann_json)
get_filename_component(NESY_FUZZ_RESOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../resources ABSOLUTE)
target_compile_definitions(fuzz_pddl PRIVATE NESY_FUZZ_RESOURCE_DIR="${NESY_FUZZ_RESOURCE_DIR}")
target_compile_options(fuzz_pddl PRIVATE -fsanitize=fuzzer ${NESY_FUZZ_SANITIZERS})
target_link_options(fuzz_pddl PRIVATE -fsanitize=fuzzer -fsanitize=address,undefined)
nesy_set_warnings(fuzz_pddl)

# Smoke tests, label "fuzz" (only in this build): every seed, and every saved reproducer in
# regressions/, run once through the target (-runs=0 executes a corpus without mutating).
add_test(NAME fuzz_pddl_seeds
         COMMAND sh -c "\"$1\" \"$2\" && \"$3\" -runs=0 \"$2\"" sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.sh ${CMAKE_CURRENT_BINARY_DIR}/seeds $<TARGET_FILE:fuzz_pddl>)
set_tests_properties(fuzz_pddl_seeds PROPERTIES LABELS fuzz)
file(GLOB NESY_FUZZ_REGRESSIONS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*)
list(FILTER NESY_FUZZ_REGRESSIONS EXCLUDE REGEX "\\.md$")
if(NESY_FUZZ_REGRESSIONS)
  add_test(NAME fuzz_pddl_regressions COMMAND fuzz_pddl ${NESY_FUZZ_REGRESSIONS})
  set_tests_properties(fuzz_pddl_regressions PROPERTIES LABELS fuzz)
endif()

# The robot-program sandbox (issue 5): lexer, parser, static check, interpreter + rw API.
add_executable(fuzz_script fuzz_script.cpp)
target_link_libraries(fuzz_script PRIVATE nesyplan_core)
target_compile_options(fuzz_script PRIVATE -fsanitize=fuzzer ${NESY_FUZZ_SANITIZERS})
target_link_options(fuzz_script PRIVATE -fsanitize=fuzzer -fsanitize=address,undefined)
nesy_set_warnings(fuzz_script)
