#pragma once

// The flags that name an endpoint's provider and how to talk to it, shared by `nesyplan
// llm`, `run` and `bench replan` (docs/llm.md "Providers"): --provider, --reasoning-effort,
// --stream / --no-stream and --image-detail. A provider given fills in its base URL and
// key variable where --base-url and --api-key-env are not.

#include <CLI/CLI.hpp>
#include <string>

#include "llm/http_settings.h"

namespace nesy::cli {

struct ProviderOptions {
  std::string provider;  // "" takes the base URL's
  std::string reasoning_effort;
  bool stream = true;
  std::string image_detail = "auto";
  CLI::Option* base_url = nullptr;     // set by whoever registers --base-url
  CLI::Option* api_key_env = nullptr;  // likewise --api-key-env
};

void add_provider_options(CLI::App& app, ProviderOptions& options);

// `http` with the options applied; "" or the one-line reason they cannot be (Azure's
// preset has no usable URL of its own: its deployment's must be given).
[[nodiscard]] std::string apply_provider_options(const ProviderOptions& options, llm::HttpSettings& http);

}  // namespace nesy::cli
