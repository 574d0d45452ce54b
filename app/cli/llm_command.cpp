// `nesyplan llm`: one prompt to a backend, the reply printed (README "Command line"). For checking
// that an endpoint, a key and a model work before a session depends on them, and for
// recording cassettes by hand.

#include <fmt/format.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "llm/backend_factory.h"
#include "llm/simulation_context.h"
#include "platform/terminal_text.h"
#include "provider_options.h"
#include "world/scene_file.h"

namespace nesy::cli {
namespace {

struct LlmOptions {
  std::string backend = "http";  // http | replay:FILE | sim
  llm::HttpSettings http;
  ProviderOptions provider;
  bool model_given = false;
  std::vector<std::string> headers;  // "Name: value"
  std::vector<std::string> query;    // "name=value"
  std::vector<std::string> images;
  std::string system;
  std::string record;
  double timeout = 120;
  int max_tokens = 1024;
  double temperature = 0;
  bool json_mode = false;
  bool json = false;
  std::string prompt;
  // The simulator's ground truth: what the pipeline would hand it beside the prompt.
  std::string scene;
  std::string purpose = "describe";
  std::string goal;
  std::uint64_t seed = 1;
};

// Every failure is one line on stderr and exit 1 (2 is CLI11's, for usage).
int fail(const std::string& message) {
  std::cerr << "nesyplan llm: error: " << message << "\n";
  return kExitErrors;
}

std::string image_mime_type(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
  if (ext == ".webp") return "image/webp";
  if (ext == ".gif") return "image/gif";
  return "image/png";
}

// Splits "Name: value" / "name=value"; false when `separator` is missing or the name empty.
bool split_pair(const std::string& text, char separator, std::pair<std::string, std::string>& out) {
  const std::size_t at = text.find(separator);
  if (at == std::string::npos || at == 0) return false;
  std::string value = text.substr(at + 1);
  if (separator == ':') value.erase(0, value.find_first_not_of(' '));
  out = {text.substr(0, at), value};
  return true;
}

int run_llm(LlmOptions o) {
  for (const std::string& h : o.headers) {
    std::pair<std::string, std::string> header;
    if (!split_pair(h, ':', header)) return fail(fmt::format("--header '{}' is not 'Name: value'", h));
    o.http.extra_headers.push_back(std::move(header));
  }
  for (const std::string& q : o.query) {
    std::pair<std::string, std::string> parameter;
    if (!split_pair(q, '=', parameter)) return fail(fmt::format("--query '{}' is not 'name=value'", q));
    o.http.query.push_back(std::move(parameter));
  }

  llm::Request request;
  request.purpose = "cli";
  request.timeout_seconds = o.timeout;
  request.max_tokens = o.max_tokens;
  request.temperature = o.temperature;
  request.json_mode = o.json_mode;
  if (!o.system.empty()) request.messages.push_back({llm::Role::System, o.system, {}});
  llm::Message user{llm::Role::User, o.prompt, {}};
  for (const std::string& path : o.images) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail(fmt::format("cannot read image {}", path));
    std::ostringstream bytes;
    bytes << in.rdbuf();
    user.images.push_back({image_mime_type(path), bytes.str()});
  }
  request.messages.push_back(std::move(user));

  if (std::string error = apply_provider_options(o.provider, o.http); !error.empty()) return fail(error);
  // Streamed, the reply is printed as it arrives (not with --json: one object is printed).
  // What the model says is printed through a filter: a control character in a reply (ESC,
  // BEL, a C1 CSI) would act on the operator's terminal.
  bool printed_stream = false;
  bool ended_line = true;
  platform::TerminalText stream_text;
  if (o.provider.stream && !o.json) {
    request.on_stream = [&](const llm::StreamDelta& piece) {
      const std::string text = stream_text.feed(piece.text);
      if (text.empty()) return;
      std::cout << text << std::flush;
      printed_stream = true;
      ended_line = text.back() == '\n';
    };
  }

  llm::BackendSpec spec;
  spec.backend = o.backend;
  spec.http = o.http;
  spec.sim.stream = o.provider.stream;
  spec.model_given = o.model_given;
  spec.sim.seed = o.seed;
  spec.record = o.record;
  if (o.backend.rfind("replay:", 0) == 0 && !o.record.empty())
    return fail("--record with --llm replay would record the recording");
  const llm::MadeBackend made = llm::make_backend(spec);
  if (!made.backend) return fail(made.error);
  const std::shared_ptr<llm::Backend>& backend = made.backend;
  // The simulator answers the pipeline's prompts from a scene's ground truth, never from
  // the prompt: without --scene it has nothing to answer from, and says so itself.
  if (o.backend == "sim" && !o.scene.empty()) {
    world::SceneLoad load = world::load_scene(o.scene);
    if (!load.ok()) return fail(load.error);
    auto context = std::make_shared<llm::SimulationContext>();
    context->world = load.scene->world;
    context->tasks = load.scene->tasks;
    context->goal_text = o.goal;
    request.simulation = std::move(context);
    request.purpose = o.purpose;
  }
  const llm::Result result = backend->complete(request);
  if (o.json) {
    nlohmann::json out;
    if (result.ok()) {
      const llm::Response& r = *result.response;
      nlohmann::json usage = {{"prompt_tokens", r.usage.prompt_tokens},
                              {"completion_tokens", r.usage.completion_tokens},
                              {"reasoning_tokens", r.usage.reasoning_tokens}};
      if (!r.usage.reported) usage = nullptr;  // unknown, not zero
      out = {{"ok", true},
             {"text", r.text},
             {"finish_reason", r.finish_reason},
             {"usage", std::move(usage)},
             {"latency_seconds", r.latency_seconds},
             {"model", r.model},
             {"backend", r.backend},
             {"simulated", r.simulated},
             {"streamed", r.streamed},
             {"notes", r.notes}};
      if (!r.reasoning.empty()) out["reasoning"] = r.reasoning;
      if (r.streamed) out["first_token_seconds"] = r.first_token_seconds;
    } else {
      out = {{"ok", false},
             {"error",
              {{"code", result.error.code},
               {"message", result.error.message},
               {"http_status", result.error.http_status},
               {"attempts", result.error.attempts}}}};
    }
    std::cout << out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return result.ok() ? kExitOk : kExitErrors;
  }
  if (const std::string rest = stream_text.finish(); !rest.empty()) {
    std::cout << rest;
    ended_line = false;
  }
  if (printed_stream && !ended_line) std::cout << "\n";
  if (!result.ok()) {
    // What streamed before the failure was not an answer.
    if (printed_stream) std::cerr << "nesyplan llm: the reply above is incomplete\n";
    return fail(fmt::format("{}: {}", result.error.code, platform::terminal_safe(result.error.message)));
  }

  const llm::Response& r = *result.response;
  for (const std::string& note : r.notes) std::cerr << "nesyplan llm: note: " << platform::terminal_safe(note) << "\n";
  if (!r.streamed || !printed_stream) {
    const std::string text = platform::terminal_safe(r.text);
    std::cout << text << (text.empty() || text.back() != '\n' ? "\n" : "");
  }
  const std::string tokens =
      r.usage.reported
          ? fmt::format("{} tokens ({} prompt + {} completion{})", r.usage.total(), r.usage.prompt_tokens,
                        r.usage.completion_tokens,
                        r.usage.reasoning_tokens > 0 ? fmt::format(", {} of it reasoning", r.usage.reasoning_tokens)
                                                     : std::string())
          : std::string("tokens unknown (the server reported no usage)");
  const std::string streamed =
      r.streamed ? fmt::format(", first token after {:.2f} s", r.first_token_seconds) : std::string();
  std::cout << fmt::format("-- {}, {:.2f} s{}, {} via {}{}, finish_reason {}\n", tokens, r.latency_seconds, streamed,
                           platform::terminal_safe(r.model), r.backend, r.simulated ? " (simulated)" : "",
                           r.finish_reason.empty() ? "none" : platform::terminal_safe(r.finish_reason));
  if (r.finish_reason == "length")
    std::cerr << "nesyplan llm: warning: the reply was cut at --max-tokens " << o.max_tokens << "\n";
  return kExitOk;
}

}  // namespace

Command add_llm_command(CLI::App& app) {
  auto o = std::make_shared<LlmOptions>();
  CLI::App* sub = app.add_subcommand("llm", "Send one prompt to an LLM backend and print the reply");
  sub->add_option("PROMPT", o->prompt, "the user message")->required();
  sub->add_option("--llm", o->backend, "backend: http, replay:FILE.cassette.json or sim")->capture_default_str();
  o->provider.base_url =
      sub->add_option("--base-url", o->http.base_url, "endpoint prefix; /chat/completions is appended")
          ->capture_default_str();
  CLI::Option* model = sub->add_option("--model", o->http.model, "model name")->capture_default_str();
  o->provider.api_key_env =
      sub->add_option("--api-key-env", o->http.api_key_env, "environment variable holding the API key")
          ->capture_default_str();
  add_provider_options(*sub, o->provider);
  sub->add_option("--api-key-header", o->http.api_key_header,
                  "header for the key: Authorization sends 'Bearer KEY', others (Azure: api-key) the bare key")
      ->capture_default_str();
  sub->add_option("--header", o->headers, "extra request header 'Name: value' (not for secrets)");
  sub->add_option("--query", o->query, "URL query parameter name=value (Azure: api-version=2024-06-01)");
  sub->add_option("--image", o->images, "attach an image (PNG, JPEG, ...) to the prompt");
  sub->add_option("--system", o->system, "a system message before the prompt");
  sub->add_option("--record", o->record, "append the exchange to this cassette");
  sub->add_option("--timeout", o->timeout, "seconds for the whole request, retries included")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--max-tokens", o->max_tokens, "reply length limit")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--temperature", o->temperature, "sampling temperature")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 2.0));
  sub->add_flag("--json-mode", o->json_mode, "ask for a JSON object (response_format json_object)");
  sub->add_flag("--json", o->json, "print the reply or the error as one JSON object");
  sub->add_option("--scene", o->scene, "sim: the scene file whose ground truth the simulator answers from");
  sub->add_option("--purpose", o->purpose, "sim with --scene: the pipeline stage to answer (describe, formulate)")
      ->capture_default_str()
      ->check(CLI::IsMember({"describe", "formulate"}));
  sub->add_option("--goal", o->goal, "sim, formulate: the operator's goal (a scene phrasing or its goal language)");
  sub->add_option("--seed", o->seed, "sim: the seed of its fault injection")->capture_default_str();
  sub->footer(
      "The API key is read from the environment variable named by --api-key-env, never from the\n"
      "command line. Exit status: 0 reply printed, 1 LLM or input error, 2 usage.");
  return [o, model] {
    o->model_given = model->count() > 0;
    return run_llm(*o);
  };
}

}  // namespace nesy::cli
