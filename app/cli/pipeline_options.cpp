#include "pipeline_options.h"

#include <string_view>

namespace nesy::cli {

void add_pipeline_options(CLI::App& app, PipelineOptions& o) {
  app.add_option("--llm", o.llm, "LLM backend: sim (simulated, the default), http, replay:FILE.cassette.json")
      ->capture_default_str();
  o.provider.base_url =
      app.add_option("--base-url", o.http.base_url, "http: endpoint prefix; /chat/completions is appended")
          ->capture_default_str();
  o.model_option = app.add_option("--model", o.http.model, "http: model name")->capture_default_str();
  o.provider.api_key_env =
      app.add_option("--api-key-env", o.http.api_key_env, "http: environment variable holding the API key")
          ->capture_default_str();
  add_provider_options(app, o.provider);
  app.add_option("--seed", o.seed, "sim: seed of the fault injection (and of the camera noise)")->capture_default_str();
  app.add_option("--sim-faults", o.sim_faults, "sim: paper (Table 1's rates) or none")
      ->check(CLI::IsMember({"paper", "none"}))
      ->capture_default_str();
  app.add_option("--repair-probability", o.repair_probability, "sim: chance a fix removes the fault")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--record", o.record, "append every LLM exchange to this cassette");
  app.add_option("--max-replans", o.replanning.max_replans, "re-prompts per loop after the first answer")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  app.add_flag("--fallback-translator", o.replanning.fallback_translator,
               "after the LLM's program attempts, try the built-in deterministic translator");
  app.add_option("--camera", o.camera, "simulated camera size WxH")->capture_default_str();
  app.add_option("--planner-time-limit", o.planner_time_limit, "seconds per planner run")->capture_default_str();
}

pipeline::PartsSpec to_parts_spec(const PipelineOptions& o) {
  pipeline::PartsSpec s;
  constexpr std::string_view kReplay = "replay:";
  if (o.llm.rfind(kReplay, 0) == 0) {
    s.llm = "replay";
    s.cassette = o.llm.substr(kReplay.size());
  } else {
    s.llm = o.llm;
  }
  llm::HttpSettings http = o.http;
  (void)apply_provider_options(o.provider, http);  // make_pipeline_parts reports its error
  s.base_url = http.base_url;
  if (o.model_option != nullptr && o.model_option->count() > 0) s.model = http.model;
  s.api_key_env = http.api_key_env;
  s.provider = http.provider;
  s.reasoning_effort = http.reasoning_effort;
  s.image_detail = http.image_detail;
  s.stream = http.stream;
  s.seed = o.seed;
  s.sim_faults = o.sim_faults;
  s.repair_probability = o.repair_probability;
  s.record = o.record;
  s.replanning = o.replanning;
  s.closed_loop = !o.open_loop;
  s.camera = o.camera;
  s.planner_time_limit = o.planner_time_limit;
  return s;
}

PipelineParts make_pipeline_parts(const PipelineOptions& o) {
  PipelineParts parts;
  llm::HttpSettings http = o.http;
  if (std::string error = apply_provider_options(o.provider, http); !error.empty()) {
    parts.error = std::move(error);
    return parts;
  }
  pipeline::BuiltParts built = pipeline::build_pipeline_parts(to_parts_spec(o));
  if (!built.ok()) {
    // The flag leads where the message names its value; a backend's message stands alone.
    parts.error = built.error.field == "camera" ? "--camera " + built.error.message : built.error.message;
    return parts;
  }
  parts.llm = std::move(built.input.llm);
  parts.robot = std::move(built.input.robot);
  parts.recorded = std::move(built.input.recorded);
  parts.settings = std::move(built.input.settings);
  parts.spec = std::move(built.backend);
  return parts;
}

}  // namespace nesy::cli
