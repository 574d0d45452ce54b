#pragma once

// One backend from its name, as the CLI's --llm and the GUI's settings spell it:
// "sim" (the simulator), "http" (an OpenAI-compatible endpoint), "replay:FILE" (a
// cassette), optionally wrapped to record every exchange into a cassette.

#include <memory>
#include <string>
#include <vector>

#include "llm/chat.h"
#include "llm/http_settings.h"
#include "llm/simulated_backend.h"

namespace nesy::llm {

struct BackendSpec {
  std::string backend = "sim";  // sim | http | replay:FILE
  HttpSettings http;
  bool model_given = false;  // replay: without it, a cassette of one model replays as that model
  SimulatedConfig sim;
  std::string record;  // a cassette to append every exchange to; "" none
};

struct MadeBackend {
  std::shared_ptr<Backend> backend;  // null on error
  std::string model;                 // the model requests are addressed to
  std::string error;                 // one line
};

[[nodiscard]] MadeBackend make_backend(const BackendSpec& spec);

struct Provider;
// The preset's key header (Azure's api-key) where the settings keep the default, and its
// query parameters (Azure's api-version) the settings do not give.
void apply_provider(HttpSettings& http, const Provider& provider);

// The backend kinds make_backend() knows, as the settings dialog lists them: "sim", "http",
// "replay" (spelt "replay:FILE" in a BackendSpec).
[[nodiscard]] const std::vector<std::string>& backend_names();

}  // namespace nesy::llm
