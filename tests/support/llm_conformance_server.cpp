#include "support/llm_conformance_server.h"

#include <httplib.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <thread>

namespace nesy::test {
namespace {

using nlohmann::json;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Standard base64 (RFC 4648), as data: URLs carry images; "" with ok = false on a bad byte.
std::string base64_decode(const std::string& text, bool& ok) {
  static const auto table = [] {
    std::array<int, 256> t{};
    t.fill(-1);
    const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (std::size_t i = 0; i < alphabet.size(); ++i) t[static_cast<unsigned char>(alphabet[i])] = static_cast<int>(i);
    return t;
  }();
  std::string out;
  out.reserve(text.size() / 4 * 3);
  unsigned bits = 0;
  int count = 0;
  ok = true;
  for (const char c : text) {
    if (c == '=') break;
    const int v = table[static_cast<unsigned char>(c)];
    if (v < 0) {
      ok = false;
      return {};
    }
    bits = (bits << 6) | static_cast<unsigned>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out.push_back(static_cast<char>((bits >> count) & 0xFF));
    }
  }
  return out;
}

// `text` cut into `n` pieces at UTF-8 character boundaries (fewer when it is short).
std::vector<std::string> cut(const std::string& text, int n) {
  std::vector<std::string> pieces;
  n = std::max(1, n);
  std::size_t start = 0;
  for (int i = 1; i <= n && start < text.size(); ++i) {
    std::size_t end = i == n ? text.size() : text.size() * static_cast<std::size_t>(i) / static_cast<std::size_t>(n);
    while (end < text.size() && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) ++end;
    if (end <= start) continue;
    pieces.push_back(text.substr(start, end - start));
    start = end;
  }
  if (pieces.empty()) pieces.push_back(text);
  return pieces;
}

int tokens_of(const std::string& text) {
  return static_cast<int>((text.size() + 3) / 4);
}

// The temperature as OpenAI prints it in its message ("does not support 0.2").
std::string number_text(const json& value) {
  if (value.is_number_integer()) return std::to_string(value.get<long long>());
  std::string s = value.dump();
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  return s;
}

struct Refusal {
  int status = 400;
  std::string body;
  std::string message;
};

// What the server answers a request it takes: the text, or the model's refusal.
struct Answer {
  std::string text;
  std::string reasoning;
  bool refusal = false;
};

}  // namespace

const char* profile_name(Profile profile) {
  switch (profile) {
    case Profile::OpenAiReasoning:
      return "openai-reasoning";
    case Profile::OpenAiChat:
      return "openai-chat";
    case Profile::Azure:
      return "azure";
    case Profile::OpenRouter:
      return "openrouter";
    case Profile::Vllm:
      return "vllm";
    case Profile::LlamaCpp:
      return "llamacpp";
    case Profile::Ollama:
      return "ollama";
    case Profile::Gemini:
      return "gemini";
    case Profile::Anthropic:
      return "anthropic";
  }
  return "?";
}

struct LlmConformanceServer::State {
  ConformanceOptions options;
  httplib::Server server;
  std::thread thread;
  int port = 0;
  mutable std::mutex mutex;
  mutable std::condition_variable changed;
  std::deque<std::string> queue;
  Brain brain;
  std::vector<ServedRequest> served;
  std::size_t sequence = 0;
  bool stopping = false;

  [[nodiscard]] bool reasoning_model() const {
    return options.reasoning_model.value_or(options.profile == Profile::OpenAiReasoning);
  }
  [[nodiscard]] bool vision() const { return options.vision.value_or(options.profile != Profile::LlamaCpp); }
  [[nodiscard]] bool openai_like() const {
    return options.profile == Profile::OpenAiReasoning || options.profile == Profile::OpenAiChat ||
           options.profile == Profile::Azure;
  }

  [[nodiscard]] std::string prefix() const {
    switch (options.profile) {
      case Profile::Azure:
        return "/openai/deployments/" + options.deployment;
      case Profile::OpenRouter:
        return "/api/v1";
      case Profile::Gemini:
        return "/v1beta/openai";
      default:
        return "/v1";
    }
  }

  // An error body as this provider writes one. `type`, `code` and `param` are OpenAI's
  // fields; each provider keeps what it has of them.
  [[nodiscard]] Refusal error(int status, const std::string& message, const std::string& type = "",
                              const std::string& code = "", const std::string& param = "") const {
    const auto or_null = [](const std::string& s) { return s.empty() ? json(nullptr) : json(s); };
    json body;
    switch (options.profile) {
      case Profile::OpenAiReasoning:
      case Profile::OpenAiChat:
        body = {{"error",
                 {{"message", message},
                  {"type", type.empty() ? "invalid_request_error" : type},
                  {"param", or_null(param)},
                  {"code", or_null(code)}}}};
        break;
      case Profile::Azure:
        body = {{"error",
                 {{"code", code.empty() ? std::to_string(status) : code},
                  {"message", message},
                  {"param", or_null(param)},
                  {"type", or_null(type)}}}};
        break;
      case Profile::OpenRouter:
        body = {{"error", {{"message", message}, {"code", status}}}};
        break;
      case Profile::Vllm:
        body = {{"object", "error"},
                {"message", message},
                {"type", type.empty() ? "BadRequestError" : type},
                {"param", or_null(param)},
                {"code", status}};
        break;
      case Profile::LlamaCpp:
        body = {{"error",
                 {{"code", status}, {"message", message}, {"type", type.empty() ? "invalid_request_error" : type}}}};
        break;
      case Profile::Ollama:
        body = {{"error", {{"message", message}, {"type", "api_error"}, {"param", nullptr}, {"code", nullptr}}}};
        break;
      case Profile::Gemini:
        body = json::array(
            {{{"error",
               {{"code", status}, {"message", message}, {"status", code.empty() ? "INVALID_ARGUMENT" : code}}}}});
        break;
      case Profile::Anthropic:
        body = {{"type", "error"},
                {"error", {{"type", type.empty() ? "invalid_request_error" : type}, {"message", message}}}};
        break;
    }
    return {status, body.dump(), message};
  }

  [[nodiscard]] std::string bearer(const ReceivedRequest& r) const {
    const std::string auth = r.header("authorization").value_or("");
    return auth.rfind("Bearer ", 0) == 0 ? auth.substr(7) : std::string();
  }

  // The key as this profile reads it, "" when none came.
  [[nodiscard]] std::string received_key(const ReceivedRequest& r) const {
    if (options.profile == Profile::Azure) return r.header("api-key").value_or("");
    return bearer(r);
  }

  [[nodiscard]] std::optional<Refusal> check_key(const ReceivedRequest& r) const {
    if (options.echo_key == KeyEcho::InError) {
      const std::string key = received_key(r);
      const std::string said = "Incorrect API key provided: " + key +
                               ". You can find your API key at https://platform.openai.com/account/api-keys.";
      return options.profile == Profile::Gemini ? error(400, said)
                                                : error(401, said, "invalid_request_error", "invalid_api_key");
    }
    if (options.key.empty() || options.profile == Profile::Ollama) return std::nullopt;
    const std::string key = received_key(r);
    if (key == options.key) return std::nullopt;
    switch (options.profile) {
      case Profile::Azure:
        return error(401,
                     "Access denied due to invalid subscription key or wrong API endpoint. Make sure to provide a "
                     "valid key for an active subscription and use a correct regional API endpoint for your "
                     "resource.",
                     "", "401");
      case Profile::Gemini:
        return error(400, "API key not valid. Please pass a valid API key.", "", "INVALID_ARGUMENT");
      case Profile::Anthropic:
        return error(401, "invalid x-api-key", "authentication_error");
      case Profile::OpenRouter:
        return error(401, "No auth credentials found");
      case Profile::Vllm: {
        Refusal refusal{401, json{{"error", "Unauthorized"}}.dump(), "Unauthorized"};
        return refusal;
      }
      case Profile::LlamaCpp:
        return error(401, "Invalid API Key", "authentication_error");
      default:
        return key.empty() ? error(401,
                                   "You didn't provide an API key. You need to provide your API key in an "
                                   "Authorization header using Bearer auth (i.e. Authorization: Bearer YOUR_KEY).")
                           : error(401,
                                   "Incorrect API key provided. You can find your API key at "
                                   "https://platform.openai.com/account/api-keys.",
                                   "invalid_request_error", "invalid_api_key");
    }
  }

  [[nodiscard]] std::optional<Refusal> check_model(const json& body) const {
    const std::string model = body.value("model", "");
    const bool served_model = options.models.empty() ||
                              std::find(options.models.begin(), options.models.end(), model) != options.models.end();
    switch (options.profile) {
      case Profile::OpenRouter:
        if (model.find('/') == std::string::npos) return error(400, model + " is not a valid model ID");
        break;
      case Profile::Vllm:
        if (!served_model) return error(404, "The model `" + model + "` does not exist.", "NotFoundError");
        break;
      case Profile::Ollama:
        if (!served_model) return error(404, "model \"" + model + "\" not found, try pulling it first");
        break;
      case Profile::Gemini:
        if (!served_model)
          return error(404,
                       "models/" + model +
                           " is not found for API version v1main, or is not supported for generateContent. Call "
                           "ListModels to see the list of available models and their supported methods.",
                       "", "NOT_FOUND");
        break;
      default:
        break;
    }
    return std::nullopt;
  }

  [[nodiscard]] std::optional<Refusal> check_parameters(const json& body, const ReceivedRequest& r) const {
    for (const std::string& field : options.unknown_fields) {
      if (!body.contains(field)) continue;
      if (options.profile == Profile::Gemini)
        return error(400, "Invalid JSON payload received. Unknown name \"" + field + "\": Cannot find field.");
      return error(400, "Unrecognized request argument supplied: " + field);
    }
    if (options.fastapi_extra_forbidden && body.contains("max_completion_tokens")) {
      const json detail = {{"detail",
                            {{{"type", "extra_forbidden"},
                              {"loc", {"body", "max_completion_tokens"}},
                              {"msg", "Extra inputs are not permitted"},
                              {"input", body["max_completion_tokens"]}}}}};
      return Refusal{422, detail.dump(), "max_completion_tokens: Extra inputs are not permitted"};
    }
    if (reasoning_model()) {
      if (body.contains("max_tokens"))
        return Refusal{400,
                       R"({"error":{"message":"Unsupported parameter: 'max_tokens' is not supported with this model. )"
                       R"(Use 'max_completion_tokens' instead.","type":"invalid_request_error","param":"max_tokens",)"
                       R"("code":"unsupported_parameter"}})",
                       "Unsupported parameter: 'max_tokens' is not supported with this model."};
      if (const auto t = body.find("temperature"); t != body.end() && !(t->is_number() && t->get<double>() == 1.0))
        return error(400,
                     "Unsupported value: 'temperature' does not support " + number_text(*t) +
                         " with this model. Only the default (1) value is supported.",
                     "invalid_request_error", "unsupported_value", "temperature");
    } else if (openai_like() && body.contains("reasoning_effort")) {
      return error(400, "Unsupported parameter: 'reasoning_effort' is not supported with this model.",
                   "invalid_request_error", "unsupported_parameter", "reasoning_effort");
    }
    switch (options.profile) {
      case Profile::LlamaCpp:
        if (body.contains("max_completion_tokens"))
          return Refusal{400,
                         R"({"error":{"message":"Unrecognized request argument supplied: max_completion_tokens"}})",
                         "Unrecognized request argument supplied: max_completion_tokens"};
        break;
      case Profile::Azure: {
        // Before 2024-09-01 the API did not know max_completion_tokens.
        const std::string version = r.query_value("api-version").value_or("");
        if (body.contains("max_completion_tokens") && version.substr(0, 10) < "2024-09-01")
          return error(400, "Unrecognized request argument supplied: max_completion_tokens", "invalid_request_error");
        break;
      }
      case Profile::Anthropic:
        if (const auto t = body.find("temperature");
            t != body.end() && t->is_number() && (t->get<double>() < 0 || t->get<double>() > 1))
          return error(400, "temperature: range: 0..1");
        break;
      default:
        break;
    }
    return std::nullopt;
  }

  [[nodiscard]] std::optional<Refusal> check_images(const json& body, std::vector<SentImage>& images) const {
    const auto messages = body.find("messages");
    if (messages == body.end() || !messages->is_array()) return error(400, "'messages' is a required property");
    for (std::size_t m = 0; m < messages->size(); ++m) {
      const json& content = (*messages)[m].value("content", json());
      if (!content.is_array()) continue;
      for (std::size_t p = 0; p < content.size(); ++p) {
        const json& part = content[p];
        if (!part.is_object() || part.value("type", "") != "image_url") continue;
        const json& image_url = part.value("image_url", json::object());
        const std::string url = image_url.value("url", "");
        SentImage image;
        image.detail = image_url.value("detail", "");
        const std::size_t semicolon = url.find(';'), comma = url.find(',');
        bool decoded = false;
        if (url.rfind("data:", 0) == 0 && semicolon != std::string::npos && comma != std::string::npos) {
          image.mime_type = url.substr(5, semicolon - 5);
          image.bytes = base64_decode(url.substr(comma + 1), decoded);
        }
        const std::string bytes = std::to_string(image.bytes.size());
        images.push_back(image);
        if (!vision()) {
          if (options.profile == Profile::LlamaCpp)
            return error(500,
                         "image input is not supported - hint: if this is unexpected, you may need to provide the "
                         "mmproj",
                         "server_error");
          if (options.profile == Profile::Vllm)
            return error(400, "Model does not support image inputs: it is not a multimodal model");
          return error(400, "Invalid content type. image_url is only supported by certain models.");
        }
        if (!decoded) return error(400, "Invalid image URL: not a base64 data: URL");
        if (options.profile != Profile::Anthropic) continue;
        const std::string where = "messages." + std::to_string(m) + ".content." + std::to_string(p) + ".image";
        if (image.bytes.size() > (std::size_t{5} << 20))
          return error(400, where + ".source.base64: image exceeds 5 MB maximum: " + bytes + " bytes > 5242880 bytes");
        cv::Mat pixels;
        try {
          const cv::Mat raw(1, static_cast<int>(image.bytes.size()), CV_8UC1, image.bytes.data());
          pixels = cv::imdecode(raw, cv::IMREAD_UNCHANGED);
        } catch (const cv::Exception&) {
          pixels.release();
        }
        if (pixels.empty()) return error(400, where + ".source.base64.data: Could not process image");
        if (std::max(pixels.cols, pixels.rows) > 8000)
          return error(400, where +
                                ".source.base64.data: At least one of the image dimensions exceed max allowed "
                                "size: 8000 pixels (the image is " +
                                std::to_string(pixels.cols) + "x" + std::to_string(pixels.rows) + ")");
      }
    }
    return std::nullopt;
  }

  [[nodiscard]] std::string reply_model(const json& body) const {
    if (!options.reply_model.empty()) return options.reply_model;
    if (options.profile == Profile::Azure) return "gpt-4o-2024-08-06";
    return body.value("model", "");
  }

  [[nodiscard]] bool returns_reasoning() const {
    return options.profile == Profile::Vllm || options.profile == Profile::OpenRouter ||
           options.profile == Profile::Ollama;
  }
  [[nodiscard]] const char* reasoning_field() const {
    return options.profile == Profile::Vllm ? "reasoning_content" : "reasoning";
  }

  [[nodiscard]] json usage(const json& body, const Answer& answer) const {
    int prompt = 0;
    for (const json& m : body.value("messages", json::array())) {
      const json& content = m.value("content", json());
      if (content.is_string()) prompt += tokens_of(content.get<std::string>());
      if (content.is_array())
        for (const json& part : content)
          prompt += part.value("type", "") == "text" ? tokens_of(part.value("text", "")) : 85;
    }
    const int reasoning = reasoning_model() ? options.reasoning_tokens : tokens_of(answer.reasoning);
    const int completion = tokens_of(answer.text) + reasoning;
    json u = {{"prompt_tokens", prompt}, {"completion_tokens", completion}, {"total_tokens", prompt + completion}};
    if (openai_like() || options.profile == Profile::OpenRouter)
      u["completion_tokens_details"] = {{"reasoning_tokens", reasoning}};
    return u;
  }

  [[nodiscard]] json content_json(const std::string& text) const {
    if (!options.content_parts) return text;
    return json::array({{{"type", "text"}, {"text", text}}});
  }

  [[nodiscard]] std::string whole_reply(const json& body, const Answer& a, std::size_t id) const {
    json message = {{"role", "assistant"}};
    if (a.refusal) {
      message["content"] = nullptr;
      message["refusal"] = a.text;
    } else {
      message["content"] = content_json(a.text);
      if (openai_like()) message["refusal"] = nullptr;
    }
    if (returns_reasoning() && !a.reasoning.empty()) message[reasoning_field()] = a.reasoning;
    if (options.profile == Profile::Vllm && a.reasoning.empty()) message["reasoning_content"] = nullptr;
    json choice = {{"index", 0}, {"message", std::move(message)}, {"finish_reason", "stop"}};
    if (options.profile == Profile::Azure)
      choice["content_filter_results"] = {{"hate", {{"filtered", false}, {"severity", "safe"}}}};
    json reply = {{"id", "chatcmpl-conformance-" + std::to_string(id)},
                  {"object", "chat.completion"},
                  {"created", 1767225600},
                  {"model", reply_model(body)},
                  {"choices", json::array({std::move(choice)})}};
    if (!options.no_usage) reply["usage"] = usage(body, a);
    if (options.profile == Profile::Azure)
      reply["prompt_filter_results"] = {{{"prompt_index", 0}, {"content_filter_results", json::object()}}};
    if (options.profile == Profile::LlamaCpp) reply["timings"] = {{"prompt_n", 12}, {"predicted_n", 7}};
    return reply.dump();
  }

  // The events of a streamed reply, and where a broken stream stops (events.size(): it does not).
  struct StreamPlan {
    std::vector<std::string> events;
    std::size_t cut = 0;
    std::size_t next = 0;
  };

  [[nodiscard]] StreamPlan stream_reply(const json& body, const Answer& a, std::size_t id) const {
    const bool include_usage = body.value("stream_options", json::object()).value("include_usage", false);
    const bool usage_chunk =
        !options.no_usage && (options.profile == Profile::OpenRouter ||
                              (include_usage && options.profile != Profile::Ollama &&
                               options.profile != Profile::LlamaCpp && options.profile != Profile::Gemini));
    // LlamaCpp and Gemini put usage on the chunk that finishes.
    const bool usage_on_finish =
        !options.no_usage && (options.profile == Profile::LlamaCpp || options.profile == Profile::Gemini);
    const std::string model = reply_model(body);
    const auto chunk = [&](json choices) {
      json c = {{"id", "chatcmpl-conformance-" + std::to_string(id)},
                {"object", "chat.completion.chunk"},
                {"created", 1767225600},
                {"model", model},
                {"choices", std::move(choices)}};
      if (include_usage && openai_like()) c["usage"] = nullptr;  // OpenAI's: usage: null on every chunk
      return c;
    };
    const auto event = [](const json& data) { return "data: " + data.dump() + "\n\n"; };
    const auto delta = [&](json d, json finish = nullptr) {
      json choice = {{"index", 0}, {"delta", std::move(d)}, {"finish_reason", std::move(finish)}};
      if (options.profile == Profile::Azure) choice["content_filter_results"] = json::object();
      return chunk(json::array({std::move(choice)}));
    };

    StreamPlan plan;
    if (options.profile == Profile::Azure) {
      plan.events.push_back(
          event({{"choices", json::array()},
                 {"created", 0},
                 {"id", ""},
                 {"model", ""},
                 {"object", ""},
                 {"prompt_filter_results",
                  {{{"prompt_index", 0},
                    {"content_filter_results", {{"hate", {{"filtered", false}, {"severity", "safe"}}}}}}}}}));
    }
    if (options.profile == Profile::OpenRouter) {
      plan.events.emplace_back(": OPENROUTER PROCESSING\n\n");
      plan.events.emplace_back(": OPENROUTER PROCESSING\n\n");
    }
    json opening = {{"role", "assistant"}, {"content", ""}};
    if (openai_like()) opening["refusal"] = nullptr;
    plan.events.push_back(event(delta(std::move(opening))));
    if (returns_reasoning() && !a.reasoning.empty())
      for (const std::string& piece : cut(a.reasoning, 2))
        plan.events.push_back(event(delta({{reasoning_field(), piece}, {"content", ""}})));
    const std::vector<std::string> pieces = cut(a.text, options.pieces);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      if (i == (pieces.size() + 1) / 2) plan.cut = plan.events.size();
      plan.events.push_back(
          event(delta(a.refusal ? json{{"refusal", pieces[i]}} : json{{"content", content_json(pieces[i])}})));
    }
    if (pieces.size() == 1) plan.cut = plan.events.size();
    json finish = delta(json::object(), "stop");
    if (usage_on_finish) finish["usage"] = usage(body, a);
    if (options.profile == Profile::LlamaCpp) finish["timings"] = {{"prompt_n", 12}, {"predicted_n", 7}};
    plan.events.push_back(event(finish));
    if (usage_chunk) {
      json last = chunk(json::array());
      last["usage"] = usage(body, a);
      plan.events.push_back(event(last));
    }
    plan.events.emplace_back("data: [DONE]\n\n");
    if (options.stream_end == StreamEnd::Done) plan.cut = plan.events.size();
    return plan;
  }

  // Waits `interval`, cut short when the server stops; false when it did.
  bool pause(std::chrono::milliseconds interval) {
    std::unique_lock lock(mutex);
    if (interval.count() > 0) changed.wait_for(lock, interval, [this] { return stopping; });
    return !stopping;
  }

  void record(ServedRequest request) {
    const std::lock_guard lock(mutex);
    served.push_back(std::move(request));
    changed.notify_all();
  }

  void handle(const httplib::Request& req, httplib::Response& res) {
    ServedRequest s;
    s.http.method = req.method;
    s.http.path = req.path;
    for (const auto& [name, value] : req.headers) s.http.headers.emplace_back(lower(name), value);
    for (const auto& [name, value] : req.params) s.http.query.emplace_back(name, value);
    s.http.body = req.body;
    s.http.received = std::chrono::steady_clock::now();
    s.body = json::parse(req.body, nullptr, /*allow_exceptions=*/false);

    std::size_t id = 0;
    {
      const std::lock_guard lock(mutex);
      id = ++sequence;
    }
    const auto refuse = [&](const Refusal& r) {
      s.status = r.status;
      s.error = r.message;
      res.status = r.status;
      res.set_content(r.body, "application/json");
      record(std::move(s));
    };

    std::optional<Refusal> refusal;
    if (req.path != prefix() + "/chat/completions") {
      refusal = options.profile == Profile::Azure ? error(404, "Resource not found", "", "404")
                                                  : error(404, "Not Found: " + req.path);
    } else if (options.profile == Profile::Azure && !req.has_param("api-version")) {
      refusal = error(404, "Resource not found", "", "404");
    }
    if (!refusal) refusal = check_key(s.http);
    if (!refusal && !s.body.is_object()) refusal = error(400, "We could not parse the JSON body of your request.");
    if (!refusal) refusal = check_model(s.body);
    if (!refusal) refusal = check_parameters(s.body, s.http);
    if (!refusal) refusal = check_images(s.body, s.images);
    if (refusal) return refuse(*refusal);

    std::optional<std::string> text;
    {
      std::unique_lock lock(mutex);
      if (brain) {
        const Brain b = brain;
        lock.unlock();
        text = b(s.body);
      } else if (!queue.empty()) {
        text = std::move(queue.front());
        queue.pop_front();
      }
    }
    if (!text) return refuse(error(400, "conformance server: no answer for this request"));

    Answer answer{*text, returns_reasoning() ? options.reasoning : std::string(), options.refusal};
    if (options.echo_key == KeyEcho::InReply) {
      const std::string key = received_key(s.http);
      answer.text += " (you sent the key " + key + ")";
      if (!answer.reasoning.empty()) answer.reasoning += " The key was " + key + ".";
    }
    s.status = 200;
    if (!s.body.value("stream", false)) {
      res.set_content(whole_reply(s.body, answer, id), "application/json");
      record(std::move(s));
      return;
    }
    s.streamed = true;
    auto plan = std::make_shared<StreamPlan>(stream_reply(s.body, answer, id));
    record(std::move(s));
    res.set_header("Cache-Control", "no-cache");
    const StreamEnd end = options.stream_end;
    const std::chrono::milliseconds interval = options.piece_interval;
    res.set_chunked_content_provider("text/event-stream",
                                     [this, plan, end, interval](std::size_t, httplib::DataSink& sink) {
                                       if (plan->next > 0 && !pause(interval)) return false;
                                       if (plan->next >= plan->cut) {
                                         if (end == StreamEnd::DroppedMidReply)
                                           return false;  // the connection drops, no last chunk
                                         sink.done();
                                         return true;
                                       }
                                       const std::string& e = plan->events[plan->next++];
                                       return sink.write(e.data(), e.size());
                                     });
  }
};

LlmConformanceServer::LlmConformanceServer(ConformanceOptions options) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.options = std::move(options);
  s.server.Post(".*", [&s](const httplib::Request& req, httplib::Response& res) { s.handle(req, res); });
  s.server.set_keep_alive_timeout(1);  // stop() waits for idle keep-alive connections
  s.server.set_tcp_nodelay(true);      // each event leaves when written, as a streaming server sends it
  s.port = s.server.bind_to_any_port("127.0.0.1");
  if (s.port <= 0) throw std::runtime_error("conformance server: cannot bind 127.0.0.1");
  s.thread = std::thread([&s] { s.server.listen_after_bind(); });
  // Until the loop runs, server.stop() does nothing (see HttpTestServer).
  for (int i = 0; i < 5000 && !s.server.is_running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (!s.server.is_running()) throw std::runtime_error("conformance server: the listening thread did not start");
}

LlmConformanceServer::~LlmConformanceServer() {
  stop();
}

void LlmConformanceServer::stop() {
  {
    const std::lock_guard lock(state_->mutex);
    state_->stopping = true;
  }
  state_->changed.notify_all();
  state_->server.stop();
  if (state_->thread.joinable()) state_->thread.join();
}

int LlmConformanceServer::port() const {
  return state_->port;
}

std::string LlmConformanceServer::root_url() const {
  return "http://127.0.0.1:" + std::to_string(state_->port);
}

std::string LlmConformanceServer::base_url() const {
  return root_url() + state_->prefix();
}

const ConformanceOptions& LlmConformanceServer::options() const {
  return state_->options;
}

void LlmConformanceServer::push_reply(std::string text) {
  const std::lock_guard lock(state_->mutex);
  state_->queue.push_back(std::move(text));
}

void LlmConformanceServer::set_brain(Brain brain) {
  const std::lock_guard lock(state_->mutex);
  state_->brain = std::move(brain);
}

std::vector<ServedRequest> LlmConformanceServer::requests() const {
  const std::lock_guard lock(state_->mutex);
  return state_->served;
}

std::size_t LlmConformanceServer::request_count() const {
  const std::lock_guard lock(state_->mutex);
  return state_->served.size();
}

std::size_t LlmConformanceServer::refused_count() const {
  const std::lock_guard lock(state_->mutex);
  return static_cast<std::size_t>(std::count_if(state_->served.begin(), state_->served.end(),
                                                [](const ServedRequest& r) { return r.status != 200; }));
}

bool LlmConformanceServer::wait_for_requests(std::size_t count, double guard_seconds) const {
  std::unique_lock lock(state_->mutex);
  return state_->changed.wait_for(lock, std::chrono::duration<double>(guard_seconds),
                                  [&] { return state_->served.size() >= count; });
}

}  // namespace nesy::test
