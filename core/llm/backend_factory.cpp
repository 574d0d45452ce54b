#include "llm/backend_factory.h"

#include "llm/cassette.h"
#include "llm/http_backend.h"
#include "llm/replay_backend.h"

namespace nesy::llm {

MadeBackend make_backend(const BackendSpec& spec) {
  MadeBackend out;
  out.model = spec.http.model;
  if (spec.backend == "http") {
    out.backend = std::make_shared<HttpBackend>(spec.http);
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
