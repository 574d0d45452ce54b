# nesyplan_core: the headless library. No Qt here (DESIGN.md §2); everything that computes.
add_library(nesyplan_core STATIC
  about/build_info.cpp
  about/resource_path.cpp
  exec/cell_view.cpp
  exec/execution_trace.cpp
  exec/motion_benchmark.cpp
  exec/rtde_protocol.cpp
  exec/simulated_executor.cpp
  llm/accounting.cpp
  llm/backend_factory.cpp
  llm/cassette.cpp
  llm/extract.cpp
  llm/fault.cpp
  llm/fingerprint.cpp
  llm/http_backend.cpp
  llm/openai_wire.cpp
  llm/prompt_template.cpp
  llm/prompt_values.cpp
  llm/replay_backend.cpp
  llm/sim_describe.cpp
  llm/sim_problem.cpp
  llm/sim_program.cpp
  llm/simulated_backend.cpp
  pddl/analysis.cpp
  pddl/ast.cpp
  pddl/checker.cpp
  pddl/declaration_parser.cpp
  pddl/define_form.cpp
  pddl/diagnostic.cpp
  pddl/diagnostic_format.cpp
  pddl/did_you_mean.cpp
  pddl/domain_index.cpp
  pddl/domain_parser.cpp
  pddl/formula_parser.cpp
  pddl/invariant_check.cpp
  pddl/invariants.cpp
  pddl/lexer.cpp
  pddl/object_index.cpp
  pddl/parse_benchmark.cpp
  pddl/parser.cpp
  pddl/plan_parser.cpp
  pddl/plan_validator.cpp
  pddl/problem_parser.cpp
  pddl/source_text.cpp
  pddl/synthetic_problem.cpp
  pddl/utf8.cpp
  pddl/writer.cpp
  perception/camera_geometry.cpp
  perception/colour_detector.cpp
  perception/colour_table.cpp
  perception/detector_query.cpp
  perception/frame.cpp
  perception/frame_files.cpp
  perception/frame_sources.cpp
  perception/glyph_reader.cpp
  perception/grasp.cpp
  perception/http_detector.cpp
  perception/http_detector_wire.cpp
  perception/http_post.cpp
  perception/lifting.cpp
  perception/perceived_atoms.cpp
  perception/perception_benchmark.cpp
  perception/rle.cpp
  perception/sim_camera.cpp
  perception/simulated_source.cpp
  perception/video_source.cpp
  pipeline/bench_chart.cpp
  pipeline/bench_report.cpp
  pipeline/pipeline.cpp
  pipeline/pipeline_parts.cpp
  pipeline/pipeline_resume.cpp
  pipeline/problem_check.cpp
  pipeline/replan_benchmark.cpp
  pipeline/run_summary.cpp
  pipeline/scene_perception.cpp
  pipeline/stage.cpp
  pipeline/watched_execution.cpp
  planner/deorder.cpp
  planner/fast_downward.cpp
  planner/grounding.cpp
  planner/h2_mutexes.cpp
  planner/heuristic.cpp
  planner/lm_cut.cpp
  planner/planner.cpp
  planner/planner_registry.cpp
  planner/relaxation_heuristic.cpp
  planner/search.cpp
  planner/search_result.cpp
  planner/state_packer.cpp
  planner/state_registry.cpp
  platform/atomic_write.cpp
  platform/curl_library.cpp
  platform/curl_transfer.cpp
  platform/http_error_body.cpp
  platform/http_retry.cpp
  platform/png_encoder.cpp
  platform/process_memory.cpp
  platform/shared_library.cpp
  platform/subprocess.cpp
  robot/cartesian_path.cpp
  robot/cell_motion.cpp
  robot/collision_world.cpp
  robot/joint_motion_planner.cpp
  robot/mesh.cpp
  robot/robot_model.cpp
  robot/trajectory.cpp
  robot/ur_kinematics.cpp
  robot/urdf_source.cpp
  script/arity.cpp
  script/builtins.cpp
  script/effect_check.cpp
  script/error.cpp
  script/interpreter.cpp
  script/lexer.cpp
  script/parser.cpp
  script/plan_state.cpp
  script/program.cpp
  script/range.cpp
  script/recording_backend.cpp
  script/rw_api.cpp
  script/static_check.cpp
  script/symbolic_backend.cpp
  script/translator.cpp
  script/value.cpp
  session/session_file.cpp
  world/atoms.cpp
  world/cell.cpp
  world/goal.cpp
  world/json_reader.cpp
  world/object_label.cpp
  world/phrasing.cpp
  world/problem.cpp
  world/scenario.cpp
  world/scene_file.cpp
  world/section_move.cpp
  world/world.cpp
)
# Public headers are included as "pddl/parse.h", "about/build_info.h", ...
target_include_directories(nesyplan_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(nesyplan_core SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
# libcurl and libcrypto: headers only. The libraries are loaded on first use
# (platform/shared_library.h): linked, they cost every process start ~20 ms.
target_include_directories(nesyplan_core SYSTEM PRIVATE ${CURL_INCLUDE_DIRS} ${OPENSSL_INCLUDE_DIR})
target_link_libraries(nesyplan_core
  PUBLIC nlohmann_json::nlohmann_json absl::flat_hash_map absl::flat_hash_set absl::hash
         Eigen3::Eigen  # robot/ur_kinematics.h takes and returns Eigen poses
         opencv_core    # perception/frame.h: frames are cv::Mat
  # urdfdom::urdfdom_model brings console_bridge and TinyXML, which robot/urdf_source.cpp uses directly.
  PRIVATE ${OMPL_LIBRARIES} fcl assimp::assimp urdfdom::urdfdom_model
          opencv_imgproc opencv_imgcodecs opencv_videoio PNG::PNG absl::strings fmt::fmt ${CMAKE_DL_LIBS})
target_compile_definitions(nesyplan_core PRIVATE
  NESY_SOURCE_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources"
  NESY_INSTALLED_RESOURCE_DIR="${CMAKE_INSTALL_PREFIX}/share/nesyplan"
  NESY_ASSIMP_VERSION="${assimp_VERSION}")
nesy_set_warnings(nesyplan_core)
