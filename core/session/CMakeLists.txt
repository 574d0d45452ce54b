# session: one operator's run as data (stages, attempts, approvals, log) and its file.
nesy_floor(NAME session
  SOURCES
    session_file.cpp
  FLOORS world platform
  PRIVATE absl::strings
)
