#include "llm/fingerprint.h"

#include <openssl/evp.h>

#include <array>
#include <stdexcept>

#include "llm/openai_wire.h"
#include "platform/shared_library.h"

namespace nesy::llm {
namespace {

// OpenSSL's digest, from libcrypto loaded on first use: linking it would cost every
// `nesyplan` start ~4 ms (platform/shared_library.h), for the replay backend alone.
struct Crypto {
  platform::SharedLibrary library{"libcrypto.so.3"};
  decltype(&::EVP_Digest) digest = nullptr;
  decltype(&::EVP_sha256) sha256 = nullptr;
  bool ok = library.resolve(digest, "EVP_Digest") && library.resolve(sha256, "EVP_sha256");
};

}  // namespace

std::string sha256_hex(std::string_view bytes) {
  static const Crypto crypto;
  if (!crypto.ok) throw std::runtime_error("SHA-256 unavailable: " + crypto.library.error());
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  // EVP_Digest fails only when OpenSSL cannot allocate or has no SHA-256 at all.
  if (crypto.digest(bytes.data(), bytes.size(), digest.data(), &length, crypto.sha256(), nullptr) != 1)
    throw std::runtime_error("OpenSSL: SHA-256 unavailable");
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(2 * length);
  for (unsigned int i = 0; i < length; ++i) {
    hex += kHex[digest[i] >> 4];
    hex += kHex[digest[i] & 0xF];
  }
  return hex;
}

nlohmann::json canonical_request(const Request& request, const std::string& model) {
  nlohmann::json messages = nlohmann::json::array();
  for (const Message& m : request.messages) {
    nlohmann::json images = nlohmann::json::array();
    for (const Image& image : m.images)
      images.push_back(
          {{"mime_type", image.mime_type}, {"bytes", image.bytes.size()}, {"sha256", sha256_hex(image.bytes)}});
    messages.push_back({{"role", wire::role_name(m.role)}, {"text", m.text}, {"images", std::move(images)}});
  }
  return {{"fingerprint_version", kFingerprintVersion},
          {"model", model},
          {"messages", std::move(messages)},
          {"temperature", request.temperature},
          {"max_tokens", request.max_tokens},
          {"stop", request.stop},
          {"json_mode", request.json_mode}};
}

std::string request_fingerprint(const Request& request, const std::string& model) {
  // Invalid UTF-8 is replaced (as on the wire) rather than thrown on.
  return sha256_hex(canonical_request(request, model).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

}  // namespace nesy::llm
