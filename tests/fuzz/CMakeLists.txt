# Fuzz targets, one per reader (docs/testing.md, "Fuzzing"): fuzz_<name>.cpp defines
# LLVMFuzzerTestOneInput for pddl, script, scene, session, reply and rtde.
#  - NESY_FUZZ=ON (clang, the fuzz preset): the libFuzzer binaries fuzz_<name>.
#      cmake --preset fuzz && cmake --build --preset fuzz --target fuzz_scene
#      tests/fuzz/run_fuzz.sh scene 600
#  - every other build (gcc: CI's release and asan presets): fuzz_<name>_replay, the same
#    function under replay_main.cpp, a driver without coverage feedback.
# Either way the ctest fuzz_<name>_replay (label fuzz) runs the target over its seeds
# (made by make_seeds.sh) and tests/fuzz/regressions/<name>/; the replay driver then runs a
# fixed number of seeded mutations, so CI's sanitizer run checks every target's invariants.

set(NESY_FUZZ_NAMES pddl script scene session reply rtde)
get_filename_component(NESY_FUZZ_RESOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../resources ABSOLUTE)

# The RTDE codec and the reply extractor are each one pure source file of their floor (no
# sockets, no JSON, nothing of the floors below): compiled into their targets (and the RTDE
# seed tool), so that these do not build robot, planner and perception (OMPL, FCL) or the
# LLM backends for them.
set(NESY_RTDE_SOURCE ${PROJECT_SOURCE_DIR}/core/exec/rtde_protocol.cpp)
set(NESY_RTDE_INCLUDE ${PROJECT_BINARY_DIR}/floors/exec)
set(NESY_EXTRACT_SOURCE ${PROJECT_SOURCE_DIR}/core/llm/extract.cpp)
set(NESY_EXTRACT_INCLUDE ${PROJECT_BINARY_DIR}/floors/llm)

# What each target links: its reader's floor only.
set(NESY_FUZZ_LIBS_pddl nesyplan_pddl nlohmann_json::nlohmann_json)
set(NESY_FUZZ_LIBS_script nesyplan_script)
set(NESY_FUZZ_LIBS_scene nesyplan_world)
set(NESY_FUZZ_LIBS_session nesyplan_session)
set(NESY_FUZZ_LIBS_reply "")
set(NESY_FUZZ_LIBS_rtde "")

# Mutations per CI run and the time cap (a sanitizer build is cut short by the cap, which the
# log says): about 1 s of CPU each in the release build (docs/testing.md has the measured cost).
set(NESY_FUZZ_MUTATIONS_pddl 8000)
set(NESY_FUZZ_MUTATIONS_script 30000)
set(NESY_FUZZ_MUTATIONS_scene 30000)
set(NESY_FUZZ_MUTATIONS_session 8000)
set(NESY_FUZZ_MUTATIONS_reply 50000)
set(NESY_FUZZ_MUTATIONS_rtde 200000)
if(NESY_SANITIZE)
  set(NESY_FUZZ_SECONDS 15)
else()
  set(NESY_FUZZ_SECONDS 8)
endif()

if(NESY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "NESY_FUZZ needs clang (libFuzzer); the fuzz preset uses clang++-14")
  endif()
  set(NESY_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  # The libraries under test (every core floor) get coverage instrumentation and the
  # sanitizers too, or libFuzzer would be blind inside them. (target_compile_options on a
  # target of another directory is allowed.) The INTERFACE link options let anything else
  # that links the instrumented libraries in this build tree (the CLI, the Qt Test suites,
  # the seed tools) still link.
  get_property(_nesy_floors GLOBAL PROPERTY NESY_FLOORS)
  foreach(_floor IN LISTS _nesy_floors)
    target_compile_options(nesyplan_${_floor} PRIVATE -fsanitize=fuzzer-no-link ${NESY_FUZZ_SANITIZERS})
    target_link_options(nesyplan_${_floor} INTERFACE -fsanitize=address,undefined)
  endforeach()
endif()

foreach(name IN LISTS NESY_FUZZ_NAMES)
  if(NESY_FUZZ)
    set(exe fuzz_${name})
    add_executable(${exe} fuzz_${name}.cpp)
    target_compile_options(${exe} PRIVATE -fsanitize=fuzzer ${NESY_FUZZ_SANITIZERS})
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer -fsanitize=address,undefined)
  else()
    set(exe fuzz_${name}_replay)
    add_executable(${exe} fuzz_${name}.cpp replay_main.cpp)
  endif()
  target_link_libraries(${exe} PRIVATE ${NESY_FUZZ_LIBS_${name}})
  target_compile_definitions(${exe} PRIVATE NESY_FUZZ_RESOURCE_DIR="${NESY_FUZZ_RESOURCE_DIR}")
  nesy_set_warnings(${exe})
  set(NESY_FUZZ_EXE_${name} ${exe})
endforeach()
target_sources(${NESY_FUZZ_EXE_rtde} PRIVATE ${NESY_RTDE_SOURCE})
target_include_directories(${NESY_FUZZ_EXE_rtde} PRIVATE ${NESY_RTDE_INCLUDE})
target_sources(${NESY_FUZZ_EXE_reply} PRIVATE ${NESY_EXTRACT_SOURCE})
target_include_directories(${NESY_FUZZ_EXE_reply} PRIVATE ${NESY_EXTRACT_INCLUDE})

# Seeds that are written by the project's own encoders (make_seeds.sh runs them).
add_executable(fuzz_seed_session seed_session.cpp)
target_link_libraries(fuzz_seed_session PRIVATE nesyplan_session)
target_compile_definitions(fuzz_seed_session PRIVATE NESY_FUZZ_RESOURCE_DIR="${NESY_FUZZ_RESOURCE_DIR}")
nesy_set_warnings(fuzz_seed_session)
add_executable(fuzz_seed_rtde seed_rtde.cpp ${NESY_RTDE_SOURCE})
target_include_directories(fuzz_seed_rtde PRIVATE ${NESY_RTDE_INCLUDE})
nesy_set_warnings(fuzz_seed_rtde)

foreach(name IN LISTS NESY_FUZZ_NAMES)
  set(inputs ${CMAKE_CURRENT_BINARY_DIR}/seeds/${name})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})  # a new folder needs a re-run of cmake
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  if(NESY_FUZZ)
    set(run $<TARGET_FILE:fuzz_${name}> -runs=0)  # -runs=0: each input once, no mutation
  else()
    set(run $<TARGET_FILE:fuzz_${name}_replay> --mutations ${NESY_FUZZ_MUTATIONS_${name}} --max-seconds
            ${NESY_FUZZ_SECONDS})
  endif()
  # sh: make the seeds (quietly), then run the target over them and the regressions.
  add_test(NAME fuzz_${name}_replay
           COMMAND sh -c "\"$1\" \"$2\" \"$3\" \"$4\" >/dev/null && shift 4 && exec \"$@\"" sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.sh ${name} ${CMAKE_CURRENT_BINARY_DIR}/seeds/${name}
                   ${CMAKE_CURRENT_BINARY_DIR} ${run} ${inputs}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fuzz_${name}_replay PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
