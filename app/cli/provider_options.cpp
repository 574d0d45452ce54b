#include "provider_options.h"

#include <vector>

#include "llm/provider.h"

namespace nesy::cli {

void add_provider_options(CLI::App& app, ProviderOptions& o) {
  std::vector<std::string> ids;
  for (const llm::Provider& p : llm::providers()) ids.emplace_back(p.id);
  app.add_option("--provider", o.provider,
                 "http: the endpoint's provider preset (default: from --base-url's host; docs/llm.md)")
      ->check(CLI::IsMember(ids));
  app.add_option("--reasoning-effort", o.reasoning_effort, "http: reasoning_effort for reasoning models")
      ->check(CLI::IsMember(llm::reasoning_efforts()));
  app.add_flag("--stream,!--no-stream", o.stream, "stream replies as they arrive (default: on)");
  app.add_option("--image-detail", o.image_detail, "http: the image detail sent with images")
      ->check(CLI::IsMember(llm::image_details()))
      ->capture_default_str();
}

std::string apply_provider_options(const ProviderOptions& o, llm::HttpSettings& http) {
  http.provider = o.provider;
  http.reasoning_effort = o.reasoning_effort;
  http.stream = o.stream;
  http.image_detail = o.image_detail;
  if (o.provider.empty()) return {};
  const llm::Provider* p = llm::find_provider(o.provider);
  if (p == nullptr) return "unknown provider '" + o.provider + "' (" + llm::provider_ids() + ")";
  if (o.base_url == nullptr || o.base_url->count() == 0) {
    if (p->base_url.find("RESOURCE") != std::string_view::npos)
      return "--provider " + o.provider + " needs --base-url (the deployment's URL, " + std::string(p->base_url) + ")";
    http.base_url = p->base_url;
  }
  if (o.api_key_env == nullptr || o.api_key_env->count() == 0) http.api_key_env = p->api_key_env;
  return {};
}

}  // namespace nesy::cli
