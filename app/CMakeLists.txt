add_executable(nesyplan
  cli/main.cpp
  cli/check_command.cpp
  cli/validate_command.cpp
  cli/plan_command.cpp
  cli/bench_command.cpp
  cli/bench_planner.cpp
  cli/bench_ik.cpp
  cli/bench_motion.cpp
  cli/bench_perception.cpp
  cli/bench_replan.cpp
  cli/llm_command.cpp
  cli/pipeline_options.cpp
  cli/provider_options.cpp
  cli/run_command.cpp
  cli/script_command.cpp
)
target_link_libraries(nesyplan PRIVATE nesyplan_bench nesyplan_core CLI11::CLI11 fmt::fmt)
nesy_set_warnings(nesyplan)

if(NESY_BUILD_GUI)
  add_subdirectory(operator)
endif()
