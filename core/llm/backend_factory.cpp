#include "llm/backend_factory.h"

#include <algorithm>

#include "llm/cassette.h"
#include "llm/http_backend.h"
#include "llm/provider.h"
#include "llm/replay_backend.h"

namespace nesy::llm {

void apply_provider(HttpSettings& http, const Provider& provider) {
  if (http.api_key_header == HttpSettings{}.api_key_header) http.api_key_header = provider.api_key_header;
  for (const auto& [key, value] : provider.query) {
    const bool given = std::any_of(http.query.begin(), http.query.end(), [&](const auto& q) { return q.first == key; });
    if (!given) http.query.emplace_back(key, value);
  }
}

MadeBackend make_backend(const BackendSpec& spec) {
  MadeBackend out;
  out.model = spec.http.model;
  if (spec.backend == "http") {
    HttpSettings http = spec.http;
    const Provider* provider = resolve_provider(http.provider, http.base_url);
    if (provider == nullptr) return {nullptr, {}, "unknown provider '" + http.provider + "' (" + provider_ids() + ")"};
    apply_provider(http, *provider);
    out.backend = std::make_shared<HttpBackend>(std::move(http));
  } else if (spec.backend.rfind("replay:", 0) == 0) {
    const std::string path = spec.backend.substr(7);
    if (!spec.record.empty()) return {nullptr, {}, "recording a replay would record the recording"};
    const CassetteRead read = read_cassette(path);
    if (!read.cassette) return {nullptr, {}, read.error};
    if (const auto models = cassette_models(*read.cassette); !spec.model_given && models.size() == 1)
      out.model = models[0];
    out.backend = std::make_shared<ReplayBackend>(*read.cassette, out.model, path);
  } else if (spec.backend == "sim") {
    try {
      out.backend = std::make_shared<SimulatedBackend>(spec.sim);
    } catch (const std::invalid_argument& e) {
      return {nullptr, {}, e.what()};
    }
    out.model = kSimulatedModel;
  } else {
    return {nullptr, {}, "unknown backend '" + spec.backend + "' (http, replay:FILE or sim)"};
  }
  if (!spec.record.empty()) {
    std::string error;
    auto recorder = RecordingBackend::open(out.backend, spec.record, out.model, error);
    if (!recorder) return {nullptr, {}, error};
    out.backend = std::move(recorder);
  }
  return out;
}

const std::vector<std::string>& backend_names() {
  static const std::vector<std::string> names = {kSimulatedBackend, "http", "replay"};
  return names;
}

}  // namespace nesy::llm
