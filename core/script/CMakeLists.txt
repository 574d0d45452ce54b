# script: the robot program: lexer, parser, static checks, the sandboxed interpreter, the rw API.
nesy_floor(NAME script
  SOURCES
    arity.cpp
    builtins.cpp
    effect_check.cpp
    error.cpp
    interpreter.cpp
    lexer.cpp
    parser.cpp
    plan_state.cpp
    program.cpp
    range.cpp
    recording_backend.cpp
    rw_api.cpp
    static_check.cpp
    symbolic_backend.cpp
    translator.cpp
    value.cpp
  FLOORS pddl world
  PRIVATE fmt::fmt
)
