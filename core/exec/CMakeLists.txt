# exec: running a program: simulated execution with motion, the trace, UR dispatch over RTDE.
nesy_floor(NAME exec
  SOURCES
    cell_view.cpp
    dispatch_observation.cpp
    dispatch_result.cpp
    dispatch_steps.cpp
    execution_trace.cpp
    plan_timeline.cpp
    rtde_protocol.cpp
    simulated_executor.cpp
    ur_connection.cpp
    ur_dispatcher.cpp
    urscript.cpp
    workspace_box.cpp
  FLOORS pddl perception planner robot script world
  PRIVATE fmt::fmt
)
