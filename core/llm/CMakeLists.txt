# llm: chat backends (HTTP, simulated, replay), prompts, cassettes, accounting.
nesy_floor(NAME llm
  SOURCES
    accounting.cpp
    backend_factory.cpp
    cassette.cpp
    chat_stream.cpp
    extract.cpp
    fault.cpp
    fingerprint.cpp
    http_backend.cpp
    image_fit.cpp
    openai_wire.cpp
    prompt_template.cpp
    prompt_values.cpp
    provider.cpp
    replay_backend.cpp
    sim_describe.cpp
    sim_goal_english.cpp
    sim_goal_grammar.cpp
    sim_goal_lexicon.cpp
    sim_goal_placements.cpp
    sim_goal_places.cpp
    sim_goal_reader.cpp
    sim_goal_things.cpp
    sim_goal_typos.cpp
    sim_goal_words.cpp
    sim_problem.cpp
    sim_program.cpp
    simulated_backend.cpp
    wire_parameters.cpp
  FLOORS about pddl platform world
  PUBLIC nlohmann_json::nlohmann_json absl::flat_hash_map
  PRIVATE opencv_imgproc absl::strings fmt::fmt
)
target_include_directories(nesyplan_llm SYSTEM PRIVATE ${OPENSSL_INCLUDE_DIR})
