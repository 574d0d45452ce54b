# pipeline: the stages and both LLM loops, the operator's actions and their policy, resume.
nesy_floor(NAME pipeline
  SOURCES
    pipeline.cpp
    pipeline_parts.cpp
    pipeline_resume.cpp
    plan_timeline.cpp
    problem_check.cpp
    run_summary.cpp
    scene_perception.cpp
    stage.cpp
    watched_execution.cpp
  FLOORS about exec llm pddl perception planner platform robot script session world
  PRIVATE opencv_imgproc absl::strings fmt::fmt
)
