#include "exec/rtde_protocol.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace nesy::exec::rtde {
namespace {

// Big-endian writing into a payload.
class Writer {
 public:
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { be(v, 2); }
  void u32(std::uint32_t v) { be(v, 4); }
  void u64(std::uint64_t v) { be(v, 8); }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void text(std::string_view s) { out_.insert(out_.end(), s.begin(), s.end()); }
  void value(const Value& v);
  Bytes take() { return std::move(out_); }

 private:
  void be(std::uint64_t v, int bytes) {
    for (int i = bytes - 1; i >= 0; --i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  Bytes out_;
};

void Writer::value(const Value& v) {
  std::visit(
      [this](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) {
          u8(x ? 1 : 0);
        } else if constexpr (std::is_same_v<T, std::uint8_t>) {
          u8(x);
        } else if constexpr (std::is_same_v<T, std::uint32_t>) {
          u32(x);
        } else if constexpr (std::is_same_v<T, std::uint64_t>) {
          u64(x);
        } else if constexpr (std::is_same_v<T, std::int32_t>) {
          i32(x);
        } else if constexpr (std::is_same_v<T, double>) {
          f64(x);
        } else if constexpr (std::is_same_v<T, Vector3d> || std::is_same_v<T, Vector6d>) {
          for (double d : x) f64(d);
        } else if constexpr (std::is_same_v<T, Vector6Int32>) {
          for (std::int32_t d : x) i32(d);
        } else {
          for (std::uint32_t d : x) u32(d);
        }
      },
      v);
}

// Bounds-checked big-endian reading of a payload: a read past the end sets `overrun` and
// returns zero, so parsers check once at the end.
class Reader {
 public:
  explicit Reader(const Bytes& bytes) : bytes_(bytes) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(be(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(be(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(be(4)); }
  std::uint64_t u64() { return be(8); }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  double f64() { return std::bit_cast<double>(u64()); }
  std::string text(std::size_t n) {
    if (!has(n)) return {};
    std::string s(bytes_.begin() + static_cast<std::ptrdiff_t>(pos_),
                  bytes_.begin() + static_cast<std::ptrdiff_t>(pos_ + n));
    pos_ += n;
    return s;
  }
  std::string rest() { return text(remaining()); }
  Value value(ValueType type);
  [[nodiscard]] std::size_t remaining() const { return bytes_.size() - pos_; }
  [[nodiscard]] bool overrun() const { return overrun_; }

 private:
  bool has(std::size_t n) {
    if (overrun_ || remaining() < n) {
      overrun_ = true;
      return false;
    }
    return true;
  }
  std::uint64_t be(int n) {
    if (!has(static_cast<std::size_t>(n))) return 0;
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v = (v << 8) | bytes_[pos_++];
    return v;
  }
  const Bytes& bytes_;
  std::size_t pos_ = 0;
  bool overrun_ = false;
};

Value Reader::value(ValueType type) {
  switch (type) {
    case ValueType::Bool:
      return u8() != 0;
    case ValueType::Uint8:
      return u8();
    case ValueType::Uint32:
      return u32();
    case ValueType::Uint64:
      return u64();
    case ValueType::Int32:
      return i32();
    case ValueType::Double:
      return f64();
    case ValueType::Vector3d: {
      Vector3d v{};
      for (double& d : v) d = f64();
      return v;
    }
    case ValueType::Vector6d: {
      Vector6d v{};
      for (double& d : v) d = f64();
      return v;
    }
    case ValueType::Vector6Int32: {
      Vector6Int32 v{};
      for (std::int32_t& d : v) d = i32();
      return v;
    }
    case ValueType::Vector6Uint32: {
      Vector6Uint32 v{};
      for (std::uint32_t& d : v) d = u32();
      return v;
    }
  }
  return false;
}

// One comma between each two parts, also around an empty part: split(join(x)) == x for every
// list but {""}, and join(split(s)) == s for every s.
std::string join(const std::vector<std::string>& parts) {
  std::string s;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) s += ',';
    s += parts[i];
  }
  return s;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> parts;
  if (s.empty()) return parts;
  std::size_t start = 0;
  while (true) {
    const auto comma = s.find(',', start);
    parts.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return parts;
}

// "expected DATA_PACKAGE, got TEXT_MESSAGE" when the type is wrong, else "".
std::string type_mismatch(const Packet& packet, PacketType expected) {
  if (packet.is(expected)) return {};
  return "expected " + type_name(static_cast<std::uint8_t>(expected)) + ", got " + type_name(packet.type);
}

std::string length_error(const Packet& packet, std::size_t expected) {
  return type_name(packet.type) + ": payload of " + std::to_string(packet.payload.size()) + " bytes, expected " +
         std::to_string(expected);
}

Bytes packet_of(PacketType type, Writer& w) {
  const Bytes payload = w.take();
  return encode_packet(type, payload);
}

Bytes setup_reply(PacketType type, const SetupReply& reply) {
  Writer w;
  w.u8(reply.recipe_id);
  w.text(join(reply.types));
  return packet_of(type, w);
}

Result<SetupReply> parse_setup_reply(const Packet& packet, PacketType type) {
  if (auto e = type_mismatch(packet, type); !e.empty()) return Result<SetupReply>::failure(e);
  if (packet.payload.empty()) return Result<SetupReply>::failure(length_error(packet, 1));
  Reader r(packet.payload);
  SetupReply reply;
  reply.recipe_id = r.u8();
  reply.types = split(r.rest());
  return {reply, {}};
}

Bytes empty_packet(PacketType type) {
  return encode_packet(type, {});
}

Bytes accepted_packet(PacketType type, bool accepted) {
  Writer w;
  w.u8(accepted ? 1 : 0);
  return packet_of(type, w);
}

}  // namespace

bool is_known_type(std::uint8_t type) {
  switch (type) {
    case 'V':
    case 'v':
    case 'M':
    case 'U':
    case 'O':
    case 'I':
    case 'S':
    case 'P':
      return true;
    default:
      return false;
  }
}

std::string type_name(std::uint8_t type) {
  switch (type) {
    case 'V':
      return "REQUEST_PROTOCOL_VERSION";
    case 'v':
      return "GET_URCONTROL_VERSION";
    case 'M':
      return "TEXT_MESSAGE";
    case 'U':
      return "DATA_PACKAGE";
    case 'O':
      return "CONTROL_PACKAGE_SETUP_OUTPUTS";
    case 'I':
      return "CONTROL_PACKAGE_SETUP_INPUTS";
    case 'S':
      return "CONTROL_PACKAGE_START";
    case 'P':
      return "CONTROL_PACKAGE_PAUSE";
    default: {
      static constexpr char kHex[] = "0123456789abcdef";
      return std::string("unknown 0x") + kHex[type >> 4] + kHex[type & 15];
    }
  }
}

// ---- Decoder ----------------------------------------------------------------------------

Decoder::Decoder(std::size_t max_packet_size) : max_packet_size_(std::max(max_packet_size, kHeaderSize)) {}

void Decoder::feed(std::span<const std::uint8_t> bytes) {
  if (failed()) return;  // nothing after a broken frame means anything
  // Drop what was taken before growing, so a long stream does not grow the buffer.
  if (read_ > 0 && read_ >= buffer_.size() / 2) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(read_));
    read_ = 0;
  }
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

void Decoder::feed(const void* data, std::size_t size) {
  feed(std::span<const std::uint8_t>(static_cast<const std::uint8_t*>(data), size));
}

std::optional<Packet> Decoder::next() {
  if (failed() || buffered() < kHeaderSize) return std::nullopt;
  const std::uint8_t* p = buffer_.data() + read_;
  const std::size_t size = (static_cast<std::size_t>(p[0]) << 8) | p[1];
  if (size < kHeaderSize) {
    error_ = "RTDE packet size " + std::to_string(size) + " is smaller than its 3-byte header";
    return std::nullopt;
  }
  if (size > max_packet_size_) {
    error_ = "RTDE packet size " + std::to_string(size) + " (type " + type_name(p[2]) + ") exceeds the limit of " +
             std::to_string(max_packet_size_) + " bytes";
    return std::nullopt;
  }
  if (buffered() < size) return std::nullopt;
  Packet packet;
  packet.type = p[2];
  packet.payload.assign(p + kHeaderSize, p + size);
  read_ += size;
  if (read_ == buffer_.size()) {
    buffer_.clear();
    read_ = 0;
  }
  return packet;
}

Bytes encode_packet(PacketType type, std::span<const std::uint8_t> payload) {
  const std::size_t size = kHeaderSize + payload.size();
  if (size > 0xFFFF) throw std::length_error("RTDE packet of " + std::to_string(size) + " bytes exceeds 65535");
  Bytes out;
  out.reserve(size);
  out.push_back(static_cast<std::uint8_t>(size >> 8));
  out.push_back(static_cast<std::uint8_t>(size & 0xFF));
  out.push_back(static_cast<std::uint8_t>(type));
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

// ---- Values -----------------------------------------------------------------------------

namespace {
struct TypeInfo {
  ValueType type;
  std::string_view name;
  std::size_t size;
};
constexpr std::array<TypeInfo, 10> kTypes = {{
    {ValueType::Bool, "BOOL", 1},
    {ValueType::Uint8, "UINT8", 1},
    {ValueType::Uint32, "UINT32", 4},
    {ValueType::Uint64, "UINT64", 8},
    {ValueType::Int32, "INT32", 4},
    {ValueType::Double, "DOUBLE", 8},
    {ValueType::Vector3d, "VECTOR3D", 24},
    {ValueType::Vector6d, "VECTOR6D", 48},
    {ValueType::Vector6Int32, "VECTOR6INT32", 24},
    {ValueType::Vector6Uint32, "VECTOR6UINT32", 24},
}};

struct OutputInfo {
  std::string_view name;
  ValueType type;
};
// From the RTDE guide's output table (the subset a joint-space driver and its tests use).
constexpr OutputInfo kOutputs[] = {
    {"timestamp", ValueType::Double},
    {"target_q", ValueType::Vector6d},
    {"target_qd", ValueType::Vector6d},
    {"target_qdd", ValueType::Vector6d},
    {"target_current", ValueType::Vector6d},
    {"target_moment", ValueType::Vector6d},
    {"actual_q", ValueType::Vector6d},
    {"actual_qd", ValueType::Vector6d},
    {"actual_current", ValueType::Vector6d},
    {"joint_control_output", ValueType::Vector6d},
    {"actual_TCP_pose", ValueType::Vector6d},
    {"actual_TCP_speed", ValueType::Vector6d},
    {"actual_TCP_force", ValueType::Vector6d},
    {"target_TCP_pose", ValueType::Vector6d},
    {"target_TCP_speed", ValueType::Vector6d},
    {"actual_digital_input_bits", ValueType::Uint64},
    {"joint_temperatures", ValueType::Vector6d},
    {"actual_execution_time", ValueType::Double},
    {"robot_mode", ValueType::Int32},
    {"joint_mode", ValueType::Vector6Int32},
    {"safety_mode", ValueType::Int32},
    {"safety_status", ValueType::Int32},
    {"actual_tool_accelerometer", ValueType::Vector3d},
    {"speed_scaling", ValueType::Double},
    {"target_speed_fraction", ValueType::Double},
    {"actual_momentum", ValueType::Double},
    {"actual_main_voltage", ValueType::Double},
    {"actual_robot_voltage", ValueType::Double},
    {"actual_robot_current", ValueType::Double},
    {"actual_joint_voltage", ValueType::Vector6d},
    {"actual_digital_output_bits", ValueType::Uint64},
    {"runtime_state", ValueType::Uint32},
    {"elbow_position", ValueType::Vector3d},
    {"elbow_velocity", ValueType::Vector3d},
    {"robot_status_bits", ValueType::Uint32},
    {"safety_status_bits", ValueType::Uint32},
    {"output_bit_registers0_to_31", ValueType::Uint32},
    {"output_bit_registers32_to_63", ValueType::Uint32},
    {"payload", ValueType::Double},
};
}  // namespace

std::string_view value_type_name(ValueType type) {
  return kTypes[static_cast<std::size_t>(type)].name;
}

std::optional<ValueType> value_type_from_name(std::string_view name) {
  for (const auto& t : kTypes)
    if (t.name == name) return t.type;
  return std::nullopt;
}

std::size_t value_size(ValueType type) {
  return kTypes[static_cast<std::size_t>(type)].size;
}

ValueType type_of(const Value& value) {
  return static_cast<ValueType>(value.index());
}

Value zero_value(ValueType type) {
  switch (type) {
    case ValueType::Bool:
      return false;
    case ValueType::Uint8:
      return std::uint8_t{0};
    case ValueType::Uint32:
      return std::uint32_t{0};
    case ValueType::Uint64:
      return std::uint64_t{0};
    case ValueType::Int32:
      return std::int32_t{0};
    case ValueType::Double:
      return 0.0;
    case ValueType::Vector3d:
      return Vector3d{};
    case ValueType::Vector6d:
      return Vector6d{};
    case ValueType::Vector6Int32:
      return Vector6Int32{};
    case ValueType::Vector6Uint32:
      return Vector6Uint32{};
  }
  return false;
}

std::optional<ValueType> output_variable_type(std::string_view name) {
  for (const auto& o : kOutputs)
    if (o.name == name) return o.type;
  return std::nullopt;
}

std::optional<std::size_t> Recipe::index_of(std::string_view name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  return std::nullopt;
}

std::size_t Recipe::payload_size() const {
  std::size_t n = 0;
  for (ValueType t : types) n += value_size(t);
  return n;
}

// ---- Encoders ---------------------------------------------------------------------------

Bytes encode_protocol_version_request(std::uint16_t version) {
  Writer w;
  w.u16(version);
  return packet_of(PacketType::RequestProtocolVersion, w);
}

Bytes encode_urcontrol_version_request() {
  return empty_packet(PacketType::GetUrcontrolVersion);
}

Bytes encode_setup_outputs_request(const SetupOutputsRequest& request) {
  Writer w;
  w.f64(request.frequency);
  w.text(join(request.names));
  return packet_of(PacketType::ControlPackageSetupOutputs, w);
}

Bytes encode_setup_inputs_request(const std::vector<std::string>& names) {
  Writer w;
  w.text(join(names));
  return packet_of(PacketType::ControlPackageSetupInputs, w);
}

Bytes encode_start_request() {
  return empty_packet(PacketType::ControlPackageStart);
}
Bytes encode_pause_request() {
  return empty_packet(PacketType::ControlPackagePause);
}

Bytes encode_protocol_version_reply(bool accepted) {
  return accepted_packet(PacketType::RequestProtocolVersion, accepted);
}

Bytes encode_urcontrol_version_reply(const ControllerVersion& version) {
  Writer w;
  w.u32(version.major);
  w.u32(version.minor);
  w.u32(version.bugfix);
  w.u32(version.build);
  return packet_of(PacketType::GetUrcontrolVersion, w);
}

Bytes encode_setup_outputs_reply(const SetupReply& reply) {
  return setup_reply(PacketType::ControlPackageSetupOutputs, reply);
}
Bytes encode_setup_inputs_reply(const SetupReply& reply) {
  return setup_reply(PacketType::ControlPackageSetupInputs, reply);
}
Bytes encode_start_reply(bool accepted) {
  return accepted_packet(PacketType::ControlPackageStart, accepted);
}
Bytes encode_pause_reply(bool accepted) {
  return accepted_packet(PacketType::ControlPackagePause, accepted);
}

Bytes encode_text_message(const TextMessage& message) {
  // The lengths are uint8: longer texts are cut, as a controller's own messages are short.
  const std::string_view text = std::string_view(message.message).substr(0, 255);
  const std::string_view source = std::string_view(message.source).substr(0, 255);
  Writer w;
  w.u8(static_cast<std::uint8_t>(text.size()));
  w.text(text);
  w.u8(static_cast<std::uint8_t>(source.size()));
  w.text(source);
  w.u8(static_cast<std::uint8_t>(message.level));
  return packet_of(PacketType::TextMessage, w);
}

Bytes encode_data_package(const Recipe& recipe, const std::vector<Value>& values) {
  if (values.size() != recipe.types.size())
    throw std::invalid_argument("RTDE data package: " + std::to_string(values.size()) + " values for a recipe of " +
                                std::to_string(recipe.types.size()));
  Writer w;
  w.u8(recipe.id);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (type_of(values[i]) != recipe.types[i])
      throw std::invalid_argument("RTDE data package: '" + (i < recipe.names.size() ? recipe.names[i] : "?") + "' is " +
                                  std::string(value_type_name(recipe.types[i])) + ", given " +
                                  std::string(value_type_name(type_of(values[i]))));
    w.value(values[i]);
  }
  return packet_of(PacketType::DataPackage, w);
}

// ---- Parsers ----------------------------------------------------------------------------

Result<std::uint16_t> parse_protocol_version_request(const Packet& packet) {
  if (auto e = type_mismatch(packet, PacketType::RequestProtocolVersion); !e.empty())
    return Result<std::uint16_t>::failure(e);
  if (packet.payload.size() != 2) return Result<std::uint16_t>::failure(length_error(packet, 2));
  Reader r(packet.payload);
  return {r.u16(), {}};
}

Result<bool> parse_protocol_version_reply(const Packet& packet) {
  return parse_accepted_reply(packet, PacketType::RequestProtocolVersion);
}

Result<ControllerVersion> parse_urcontrol_version_reply(const Packet& packet) {
  if (auto e = type_mismatch(packet, PacketType::GetUrcontrolVersion); !e.empty())
    return Result<ControllerVersion>::failure(e);
  if (packet.payload.size() != 16) return Result<ControllerVersion>::failure(length_error(packet, 16));
  Reader r(packet.payload);
  ControllerVersion v;
  v.major = r.u32();
  v.minor = r.u32();
  v.bugfix = r.u32();
  v.build = r.u32();
  return {v, {}};
}

Result<SetupOutputsRequest> parse_setup_outputs_request(const Packet& packet) {
  if (auto e = type_mismatch(packet, PacketType::ControlPackageSetupOutputs); !e.empty())
    return Result<SetupOutputsRequest>::failure(e);
  if (packet.payload.size() < 8)
    return Result<SetupOutputsRequest>::failure(type_name(packet.type) + ": payload of " +
                                                std::to_string(packet.payload.size()) +
                                                " bytes, shorter than its 8-byte frequency");
  Reader r(packet.payload);
  SetupOutputsRequest request;
  request.frequency = r.f64();
  request.names = split(r.rest());
  return {request, {}};
}

Result<std::vector<std::string>> parse_setup_inputs_request(const Packet& packet) {
  if (auto e = type_mismatch(packet, PacketType::ControlPackageSetupInputs); !e.empty())
    return Result<std::vector<std::string>>::failure(e);
  Reader r(packet.payload);
  return {split(r.rest()), {}};
}

Result<SetupReply> parse_setup_outputs_reply(const Packet& packet) {
  return parse_setup_reply(packet, PacketType::ControlPackageSetupOutputs);
}

Result<SetupReply> parse_setup_inputs_reply(const Packet& packet) {
  return parse_setup_reply(packet, PacketType::ControlPackageSetupInputs);
}

Result<bool> parse_accepted_reply(const Packet& packet, PacketType expected) {
  if (auto e = type_mismatch(packet, expected); !e.empty()) return Result<bool>::failure(e);
  if (packet.payload.size() != 1) return Result<bool>::failure(length_error(packet, 1));
  return {packet.payload[0] != 0, {}};
}

Result<bool> parse_empty_request(const Packet& packet, PacketType expected) {
  if (auto e = type_mismatch(packet, expected); !e.empty()) return Result<bool>::failure(e);
  if (!packet.payload.empty()) return Result<bool>::failure(length_error(packet, 0));
  return {true, {}};
}

Result<TextMessage> parse_text_message(const Packet& packet) {
  if (auto e = type_mismatch(packet, PacketType::TextMessage); !e.empty()) return Result<TextMessage>::failure(e);
  Reader r(packet.payload);
  TextMessage m;
  m.message = r.text(r.u8());
  m.source = r.text(r.u8());
  const std::uint8_t level = r.u8();
  if (r.overrun() || r.remaining() != 0)
    return Result<TextMessage>::failure("TEXT_MESSAGE: lengths do not match its payload of " +
                                        std::to_string(packet.payload.size()) + " bytes");
  if (level > 3) return Result<TextMessage>::failure("TEXT_MESSAGE: unknown warning level " + std::to_string(level));
  m.level = static_cast<MessageLevel>(level);
  return {m, {}};
}

Result<std::uint8_t> data_package_recipe_id(const Packet& packet) {
  if (auto e = type_mismatch(packet, PacketType::DataPackage); !e.empty()) return Result<std::uint8_t>::failure(e);
  if (packet.payload.empty()) return Result<std::uint8_t>::failure("DATA_PACKAGE: empty payload, no recipe id");
  return {packet.payload[0], {}};
}

Result<DataPackage> parse_data_package(const Packet& packet, const Recipe& recipe) {
  const auto id = data_package_recipe_id(packet);
  if (!id) return Result<DataPackage>::failure(id.error);
  if (*id != recipe.id)
    return Result<DataPackage>::failure("DATA_PACKAGE of recipe " + std::to_string(*id) + ", expected recipe " +
                                        std::to_string(recipe.id));
  if (packet.payload.size() != 1 + recipe.payload_size())
    return Result<DataPackage>::failure(length_error(packet, 1 + recipe.payload_size()));
  Reader r(packet.payload);
  DataPackage data;
  data.recipe_id = r.u8();
  data.values.reserve(recipe.types.size());
  for (ValueType t : recipe.types) data.values.push_back(r.value(t));
  return {std::move(data), {}};
}

Result<Recipe> make_recipe(const std::vector<std::string>& names, const SetupReply& reply) {
  if (names.size() != reply.types.size())
    return Result<Recipe>::failure("the controller answered " + std::to_string(reply.types.size()) + " types for " +
                                   std::to_string(names.size()) + " variables");
  Recipe recipe;
  recipe.id = reply.recipe_id;
  recipe.names = names;
  std::string bad;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto t = value_type_from_name(reply.types[i]);
    if (!t) {
      bad += (bad.empty() ? "" : ", ") + names[i] + " (" + reply.types[i] + ")";
      continue;
    }
    recipe.types.push_back(*t);
  }
  if (!bad.empty()) return Result<Recipe>::failure("variables the controller does not provide: " + bad);
  return {std::move(recipe), {}};
}

std::vector<std::string> robot_state_variables() {
  return {std::string(var::kTimestamp), std::string(var::kActualQ),    std::string(var::kTargetQ),
          std::string(var::kRobotMode), std::string(var::kSafetyMode), std::string(var::kRuntimeState)};
}

Result<RobotState> robot_state(const DataPackage& data, const Recipe& recipe) {
  const auto timestamp = value_of<double>(data, recipe, var::kTimestamp);
  const auto actual = value_of<Vector6d>(data, recipe, var::kActualQ);
  const auto target = value_of<Vector6d>(data, recipe, var::kTargetQ);
  const auto robot_mode = value_of<std::int32_t>(data, recipe, var::kRobotMode);
  const auto safety_mode = value_of<std::int32_t>(data, recipe, var::kSafetyMode);
  const auto runtime = value_of<std::uint32_t>(data, recipe, var::kRuntimeState);
  if (!timestamp || !actual || !target || !robot_mode || !safety_mode || !runtime)
    return Result<RobotState>::failure(
        "the data package lacks one of timestamp, actual_q, target_q, robot_mode, safety_mode, runtime_state");
  RobotState s;
  s.timestamp = *timestamp;
  s.actual_q = *actual;
  s.target_q = *target;
  s.robot_mode = static_cast<RobotMode>(*robot_mode);
  s.safety_mode = static_cast<SafetyMode>(*safety_mode);
  s.runtime_state = static_cast<RuntimeState>(*runtime);
  return {s, {}};
}

}  // namespace nesy::exec::rtde
