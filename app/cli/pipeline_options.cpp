#include "pipeline_options.h"

#include <cstdio>

namespace nesy::cli {

void add_pipeline_options(CLI::App& app, PipelineOptions& o) {
  app.add_option("--llm", o.llm, "LLM backend: sim (simulated, the default), http, replay:FILE.cassette.json")
      ->capture_default_str();
  app.add_option("--base-url", o.http.base_url, "http: endpoint prefix; /chat/completions is appended")
      ->capture_default_str();
  o.model_option = app.add_option("--model", o.http.model, "http: model name")->capture_default_str();
  app.add_option("--api-key-env", o.http.api_key_env, "http: environment variable holding the API key")
      ->capture_default_str();
  app.add_option("--seed", o.seed, "sim: seed of the fault injection (and of the camera noise)")->capture_default_str();
  app.add_option("--sim-faults", o.sim_faults, "sim: paper (Table 1's rates) or none")
      ->check(CLI::IsMember({"paper", "none"}))
      ->capture_default_str();
  app.add_option("--repair-probability", o.repair_probability, "sim: chance a fix removes the fault")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--record", o.record, "append every LLM exchange to this cassette");
  app.add_option("--max-replans", o.max_replans, "re-prompts per loop after the first answer")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  app.add_flag("--fallback-translator", o.fallback_translator,
               "after the LLM's program attempts, try the built-in deterministic translator");
  app.add_option("--camera", o.camera, "simulated camera size WxH")->capture_default_str();
  app.add_option("--planner-time-limit", o.planner_time_limit, "seconds per planner run")->capture_default_str();
}

PipelineParts make_pipeline_parts(const PipelineOptions& o) {
  PipelineParts parts;
  int width = 0, height = 0;
  char tail = 0;
  if (std::sscanf(o.camera.c_str(), "%dx%d%c", &width, &height, &tail) != 2 || width < 64 || height < 36 ||
      width > 8192 || height > 8192) {
    parts.error = "--camera '" + o.camera + "' is not WxH (e.g. 1280x720)";
    return parts;
  }
  parts.spec.backend = o.llm;
  parts.spec.http = o.http;
  parts.spec.model_given = o.model_option != nullptr && o.model_option->count() > 0;
  parts.spec.sim.seed = o.seed;
  parts.spec.sim.repair_probability = o.repair_probability;
  if (o.sim_faults == "none") parts.spec.sim.rates = llm::FaultRates();
  parts.spec.record = o.record;
  llm::MadeBackend made = llm::make_backend(parts.spec);
  if (!made.backend) {
    parts.error = made.error;
    return parts;
  }
  parts.llm = std::move(made.backend);
  try {
    parts.robot = std::make_shared<const robot::RobotModel>(robot::load_robot_model(robot::default_robot_model_path()));
  } catch (const std::exception& e) {
    parts.error = e.what();
    return parts;
  }
  pipeline::PipelineSettings& s = parts.settings;
  s.max_replans = o.max_replans;
  s.fallback_translator = o.fallback_translator;
  s.closed_loop = !o.open_loop;
  s.camera.width = width;
  s.camera.height = height;
  s.camera.seed = o.seed;
  s.planner_time_limit = o.planner_time_limit;
  session::Settings& r = parts.recorded;
  r.llm_backend = o.llm;
  r.llm_model = made.model;
  if (o.llm == "http") {
    r.llm_base_url = o.http.base_url;
    r.llm_api_key_env = o.http.api_key_env;  // the variable's name, never its value
  }
  r.llm_seed = o.seed;
  r.max_replans = o.max_replans;
  r.fallback_translator = o.fallback_translator;
  r.planner = "astar-lmcut";
  r.detector = "colour";
  return parts;
}

}  // namespace nesy::cli
