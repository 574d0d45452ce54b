# pipeline: the stages and both LLM loops, the operator's actions and their policy, resume.
nesy_floor(NAME pipeline
  SOURCES
    operator_actions.cpp
    pipeline.cpp
    pipeline_approval.cpp
    pipeline_edits.cpp
    pipeline_execution.cpp
    pipeline_llm_loop.cpp
    pipeline_parts.cpp
    pipeline_resume.cpp
    problem_check.cpp
    run_summary.cpp
    scene_perception.cpp
    shipped_text.cpp
    watched_execution.cpp
  FLOORS about exec llm pddl perception planner platform robot script session world
  PRIVATE opencv_imgproc absl::strings fmt::fmt
)
