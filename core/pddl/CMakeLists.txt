# pddl: PDDL text: lexer, parser with source ranges, checker, invariants, writer, plan validator.
nesy_floor(NAME pddl
  SOURCES
    analysis.cpp
    ast.cpp
    checker.cpp
    declaration_parser.cpp
    define_form.cpp
    diagnostic.cpp
    diagnostic_format.cpp
    did_you_mean.cpp
    domain_index.cpp
    domain_parser.cpp
    formula_parser.cpp
    invariant_check.cpp
    invariants.cpp
    lexer.cpp
    object_index.cpp
    parser.cpp
    plan_parser.cpp
    plan_validator.cpp
    problem_parser.cpp
    source_text.cpp
    utf8.cpp
    writer.cpp
  PUBLIC absl::flat_hash_map absl::flat_hash_set
  PRIVATE nlohmann_json::nlohmann_json
)
