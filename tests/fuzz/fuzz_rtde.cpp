// Fuzz target for the RTDE codec (core/exec/rtde_protocol): the input is a byte stream as a
// controller (or a client) would send it, framed by rtde::Decoder, and every packet is given
// to each parser its type byte allows. A SETUP_OUTPUTS reply whose types all exist sets the
// recipe that later DATA_PACKAGEs are read with (as the driver does); before one, the
// driver's own recipe (robot_state_variables, id 1) is used.
//
// Beyond "no crash, no sanitizer report, no leak, no hang", a broken invariant is
// __builtin_trap() (libFuzzer saves the input):
//  - framing does not depend on how the stream arrives: fed whole, or in pieces whose sizes
//    come from the input, the decoder yields the same packets and stops at the same error;
//  - each packet re-encoded (encode_packet) is exactly the bytes it was framed from, and
//    the packets are the input's prefix, in order;
//  - a packet a parser accepts encodes back (with the matching encoder) to exactly its
//    bytes — except a boolean byte other than 0 or 1, which reads as true and is written as
//    1: there, the encoding must read back as the same value and encode to itself;
//  - a data package of the driver's recipe gives a robot_state.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "exec/rtde_protocol.h"

namespace {

using namespace nesy::exec::rtde;

[[noreturn]] void fail(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "fuzz_rtde: invariant broken: %s\n%s\n", what, detail.c_str());
  __builtin_trap();
}

Bytes framed(const Packet& p) {
  return encode_packet(static_cast<PacketType>(p.type), p.payload);
}

Packet unframe(const Bytes& bytes) {
  Decoder d;
  d.feed(bytes);
  std::optional<Packet> p = d.next();
  if (!p || d.buffered() != 0) fail("an encoder's output does not frame as one packet");
  return *p;
}

void expect_bytes(const Bytes& encoded, const Packet& packet, const char* what) {
  if (encoded != framed(packet)) fail(what);
}

Recipe driver_recipe() {
  Recipe r;
  r.id = 1;
  r.names = robot_state_variables();
  for (const std::string& n : r.names) r.types.push_back(*output_variable_type(n));
  return r;
}

bool has_bool(const Recipe& r) {
  for (ValueType t : r.types)
    if (t == ValueType::Bool) return true;
  return false;
}

void check_data_package(const Packet& packet, const Recipe& recipe, bool is_driver_recipe) {
  const Result<DataPackage> data = parse_data_package(packet, recipe);
  if (!data) return;
  if (data->values.size() != recipe.types.size()) fail("a data package with another number of values");
  const Bytes encoded = encode_data_package(recipe, data->values);
  if (!has_bool(recipe)) {
    expect_bytes(encoded, packet, "DATA_PACKAGE does not encode back to its bytes");
  } else {
    const Result<DataPackage> reread = parse_data_package(unframe(encoded), recipe);
    if (!reread || encode_data_package(recipe, reread->values) != encoded)
      fail("DATA_PACKAGE: its encoding does not read back to itself");
  }
  if (is_driver_recipe && !robot_state(*data, recipe)) fail("robot_state refuses a package of the driver's recipe");
}

// Every parser the packet's type allows; `recipe` may be replaced by a setup reply.
void check_packet(const Packet& packet, Recipe& recipe, bool& is_driver_recipe) {
  switch (packet.type) {
    case 'V':
      if (const auto v = parse_protocol_version_request(packet))
        expect_bytes(encode_protocol_version_request(*v), packet, "protocol version request");
      if (const auto a = parse_protocol_version_reply(packet); a && packet.payload[0] <= 1)
        expect_bytes(encode_protocol_version_reply(*a), packet, "protocol version reply");
      break;
    case 'v':
      if (const auto v = parse_urcontrol_version_reply(packet))
        expect_bytes(encode_urcontrol_version_reply(*v), packet, "urcontrol version reply");
      if (parse_empty_request(packet, PacketType::GetUrcontrolVersion))
        expect_bytes(encode_urcontrol_version_request(), packet, "urcontrol version request");
      break;
    case 'M':
      if (const auto m = parse_text_message(packet)) expect_bytes(encode_text_message(*m), packet, "text message");
      break;
    case 'O':
      if (const auto r = parse_setup_outputs_request(packet))
        expect_bytes(encode_setup_outputs_request(*r), packet, "setup outputs request");
      if (const auto r = parse_setup_outputs_reply(packet)) {
        expect_bytes(encode_setup_outputs_reply(*r), packet, "setup outputs reply");
        std::vector<std::string> names;
        for (std::size_t i = 0; i < r->types.size(); ++i) names.push_back("v" + std::to_string(i));
        if (const auto made = make_recipe(names, *r)) {
          recipe = *made;
          is_driver_recipe = false;
        }
      }
      break;
    case 'I':
      if (const auto r = parse_setup_inputs_request(packet))
        expect_bytes(encode_setup_inputs_request(*r), packet, "setup inputs request");
      if (const auto r = parse_setup_inputs_reply(packet))
        expect_bytes(encode_setup_inputs_reply(*r), packet, "setup inputs reply");
      break;
    case 'S':
    case 'P': {
      const auto type = static_cast<PacketType>(packet.type);
      if (parse_empty_request(packet, type))
        expect_bytes(type == PacketType::ControlPackageStart ? encode_start_request() : encode_pause_request(), packet,
                     "start/pause request");
      if (const auto a = parse_accepted_reply(packet, type); a && packet.payload[0] <= 1)
        expect_bytes(type == PacketType::ControlPackageStart ? encode_start_reply(*a) : encode_pause_reply(*a), packet,
                     "start/pause reply");
      break;
    }
    case 'U':
      check_data_package(packet, recipe, is_driver_recipe);
      break;
    default:
      if (is_known_type(packet.type)) fail("a known type this target does not handle");
      break;
  }
}

struct Framing {
  std::vector<Packet> packets;
  std::string error;
};

// Feeds `stream` in pieces of the sizes `piece` gives (all at once when it gives 0).
template <class Piece>
Framing frame(std::span<const std::uint8_t> stream, Piece piece) {
  Framing out;
  Decoder decoder;
  std::size_t at = 0;
  while (at < stream.size()) {
    std::size_t n = piece(at);
    if (n == 0 || n > stream.size() - at) n = stream.size() - at;
    decoder.feed(stream.subspan(at, n));
    at += n;
    while (std::optional<Packet> p = decoder.next()) out.packets.push_back(std::move(*p));
  }
  out.error = decoder.error();
  if (decoder.failed() != !out.error.empty()) fail("failed() and error() disagree");
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> stream(data, size);
  const Framing whole = frame(stream, [](std::size_t) { return std::size_t{0}; });
  // Piece sizes 1..8 from the stream's own bytes: deterministic per input, and varied.
  const Framing pieces =
      frame(stream, [&](std::size_t at) { return static_cast<std::size_t>(1 + (stream[at] * 7 + at) % 8); });
  if (whole.error != pieces.error || whole.packets.size() != pieces.packets.size())
    fail("framing depends on how the stream arrives", whole.error + " / " + pieces.error);

  Recipe recipe = driver_recipe();
  bool is_driver_recipe = true;
  std::size_t offset = 0;
  for (std::size_t i = 0; i < whole.packets.size(); ++i) {
    const Packet& p = whole.packets[i];
    if (p.type != pieces.packets[i].type || p.payload != pieces.packets[i].payload)
      fail("framing depends on how the stream arrives");
    const Bytes bytes = framed(p);
    if (offset + bytes.size() > size || !std::equal(bytes.begin(), bytes.end(), data + offset))
      fail("a packet does not re-encode to the bytes it was framed from");
    offset += bytes.size();
    check_packet(p, recipe, is_driver_recipe);
  }
  return 0;
}
