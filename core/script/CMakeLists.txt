# script: the robot program: lexer, parser, static checks, the sandboxed interpreter, the rw API.
nesy_floor(NAME script
  SOURCES
    arity.cpp
    builtins.cpp
    effect_check.cpp
    error.cpp
    interpreter.cpp
    interpreter_calls.cpp
    interpreter_expressions.cpp
    interpreter_indexing.cpp
    interpreter_operators.cpp
    interpreter_statements.cpp
    lexer.cpp
    parser.cpp
    parser_errors.cpp
    parser_expressions.cpp
    parser_statements.cpp
    parser_strings.cpp
    plan_state.cpp
    program.cpp
    range.cpp
    recording_backend.cpp
    rw_api.cpp
    static_check.cpp
    string_escapes.cpp
    symbolic_backend.cpp
    translator.cpp
    utf8.cpp
    value.cpp
  FLOORS pddl world
  PRIVATE fmt::fmt
)
