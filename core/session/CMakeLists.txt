# session: one operator's run as data (stages, attempts, approvals, log) and its file.
nesy_floor(NAME session
  SOURCES
    attempt_queries.cpp
    session_file.cpp
    stage.cpp
  FLOORS world platform
  PRIVATE absl::strings
)
