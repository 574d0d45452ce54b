#pragma once

// The options `nesyplan run` and `nesyplan bench replan` share: which LLM backend, the
// simulator's seed and fault rates, the replanning limit and fallback, the planner's time
// limit, closed-loop perception and the camera size; and the parts built from them by
// pipeline::build_pipeline_parts, the builder the operator window uses too.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>

#include "llm/backend_factory.h"
#include "pipeline/pipeline_parts.h"
#include "pipeline/pipeline_settings.h"
#include "provider_options.h"
#include "robot/robot_model.h"
#include "session/session.h"

namespace nesy::cli {

struct PipelineOptions {
  std::string llm = "sim";
  llm::HttpSettings http;
  ProviderOptions provider;
  CLI::Option* model_option = nullptr;
  std::uint64_t seed = 1;
  std::string sim_faults = "paper";  // paper | none
  double repair_probability = 0.4;
  std::string record;
  session::ReplanLimits replanning;
  bool open_loop = false;  // registered by `run` only (the benchmark has --closed-loop)
  std::string camera = "1280x720";
  double planner_time_limit = 60;
};

void add_pipeline_options(CLI::App& app, PipelineOptions& options);

// The flags as the builder's spec: --llm replay:FILE becomes llm "replay" and its cassette;
// --model counts only when given.
[[nodiscard]] pipeline::PartsSpec to_parts_spec(const PipelineOptions& options);

struct PipelineParts {
  std::shared_ptr<llm::Backend> llm;
  std::shared_ptr<const robot::RobotModel> robot;
  session::Settings recorded;
  pipeline::PipelineSettings settings;
  llm::BackendSpec spec;  // to build another backend like this one (the benchmark, per problem)
  std::string error;      // one line; the rest is unset
};

[[nodiscard]] PipelineParts make_pipeline_parts(const PipelineOptions& options);

}  // namespace nesy::cli
