# Developer tools, built on request only (not by `ninja` alone).

# nesyplan-robot-generator OUT_DIR: writes resources/robot (the dual-UR5e URDF and its meshes).
add_executable(nesyplan-robot-generator EXCLUDE_FROM_ALL robot_model_generator.cpp)
target_link_libraries(nesyplan-robot-generator PRIVATE nesyplan_core)  # kUr5eDh, world::default_cell()
nesy_set_warnings(nesyplan-robot-generator)

# tst_robot_model checks that the committed resources/robot files are this program's output.
if(TARGET tst_robot_model)
  add_dependencies(tst_robot_model nesyplan-robot-generator)
  target_compile_definitions(tst_robot_model PRIVATE
    NESY_ROBOT_GENERATOR_PATH="$<TARGET_FILE:nesyplan-robot-generator>")
endif()
