#pragma once

// Universal Robots' Real-Time Data Exchange (RTDE), protocol version 2, as a pure codec:
// bytes in, packets out, and packets to bytes, for both sides (the driver's requests and a
// controller's replies, so the fake controller of the tests speaks the same code). No
// sockets here. Layouts follow UR's "Real-Time Data Exchange (RTDE) Guide"; see
// docs/dispatch.md for what is covered and the sources consulted.
//
// Every packet: uint16 size (of the whole packet, header included), uint8 type, payload.
// All numbers big-endian; doubles are IEEE 754 binary64. Strings carry no terminator: a
// string that ends a payload runs to the payload's end.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace nesy::exec::rtde {

using Bytes = std::vector<std::uint8_t>;

inline constexpr std::uint16_t kProtocolVersion = 2;
inline constexpr std::size_t kHeaderSize = 3;
// A controller's packets are small (a data package of every output is under 4 kB); a size
// field past this is taken as a stream out of step rather than as a packet to wait for.
inline constexpr std::size_t kDefaultMaxPacketSize = 4096;
// e-Series and UR-Series controllers stream outputs at up to the control loop's 500 Hz.
inline constexpr double kMaxFrequency = 500;

enum class PacketType : std::uint8_t {
  RequestProtocolVersion = 'V',      // 86
  GetUrcontrolVersion = 'v',         // 118
  TextMessage = 'M',                 // 77
  DataPackage = 'U',                 // 85
  ControlPackageSetupOutputs = 'O',  // 79
  ControlPackageSetupInputs = 'I',   // 73
  ControlPackageStart = 'S',         // 83
  ControlPackagePause = 'P',         // 80
};
[[nodiscard]] bool is_known_type(std::uint8_t type);
[[nodiscard]] std::string type_name(std::uint8_t type);  // "DATA_PACKAGE", "unknown 0x41"

// A whole packet as framed by the header; the payload is not interpreted yet.
struct Packet {
  std::uint8_t type = 0;
  Bytes payload;
  [[nodiscard]] bool is(PacketType t) const { return type == static_cast<std::uint8_t>(t); }
};

// A parse result: the value, or why there is none.
template <class T>
struct Result {
  std::optional<T> value;
  std::string error;
  [[nodiscard]] bool ok() const { return value.has_value(); }
  explicit operator bool() const { return ok(); }
  const T& operator*() const { return *value; }
  const T* operator->() const { return &*value; }
  static Result failure(std::string why) { return Result{std::nullopt, std::move(why)}; }
};

// ---- Framing ----------------------------------------------------------------------------

// Incremental framing of a byte stream: feed whatever a read returned, take whole packets.
// A size below the header's 3 bytes or above the limit breaks the stream (no resync is
// possible in RTDE): failed() turns true, error() says why, and next() yields nothing more.
class Decoder {
 public:
  explicit Decoder(std::size_t max_packet_size = kDefaultMaxPacketSize);
  void feed(std::span<const std::uint8_t> bytes);
  void feed(const void* data, std::size_t size);
  // The next whole packet; nullopt when more bytes are needed or the stream is broken.
  [[nodiscard]] std::optional<Packet> next();
  [[nodiscard]] bool failed() const { return !error_.empty(); }
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] std::size_t buffered() const { return buffer_.size() - read_; }

 private:
  std::size_t max_packet_size_;
  Bytes buffer_;
  std::size_t read_ = 0;  // bytes of buffer_ already taken
  std::string error_;
};

// Header + payload. Throws std::length_error when the packet would not fit the uint16 size.
[[nodiscard]] Bytes encode_packet(PacketType type, std::span<const std::uint8_t> payload);

// ---- Values and recipes -----------------------------------------------------------------

// The RTDE data types. The order is that of Value's alternatives.
enum class ValueType { Bool, Uint8, Uint32, Uint64, Int32, Double, Vector3d, Vector6d, Vector6Int32, Vector6Uint32 };
using Vector3d = std::array<double, 3>;
using Vector6d = std::array<double, 6>;
using Vector6Int32 = std::array<std::int32_t, 6>;
using Vector6Uint32 = std::array<std::uint32_t, 6>;
using Value = std::variant<bool, std::uint8_t, std::uint32_t, std::uint64_t, std::int32_t, double, Vector3d, Vector6d,
                           Vector6Int32, Vector6Uint32>;
[[nodiscard]] std::string_view value_type_name(ValueType type);                      // "VECTOR6D"
[[nodiscard]] std::optional<ValueType> value_type_from_name(std::string_view name);  // nullopt: NOT_FOUND, IN_USE, ...
[[nodiscard]] std::size_t value_size(ValueType type);                                // bytes on the wire
[[nodiscard]] ValueType type_of(const Value& value);
[[nodiscard]] Value zero_value(ValueType type);

// What a setup reply says for a name the controller does not know, or an input another
// client already writes.
inline constexpr std::string_view kNotFound = "NOT_FOUND";
inline constexpr std::string_view kInUse = "IN_USE";

// The output variables the driver reads (names and types as the RTDE guide lists them).
namespace var {
inline constexpr std::string_view kTimestamp = "timestamp";         // DOUBLE, s since the controller started
inline constexpr std::string_view kActualQ = "actual_q";            // VECTOR6D, joint positions, rad
inline constexpr std::string_view kTargetQ = "target_q";            // VECTOR6D, commanded joint positions, rad
inline constexpr std::string_view kActualQd = "actual_qd";          // VECTOR6D, joint velocities, rad/s
inline constexpr std::string_view kTargetQd = "target_qd";          // VECTOR6D
inline constexpr std::string_view kRobotMode = "robot_mode";        // INT32, RobotMode
inline constexpr std::string_view kSafetyMode = "safety_mode";      // INT32, SafetyMode
inline constexpr std::string_view kRuntimeState = "runtime_state";  // UINT32, RuntimeState
inline constexpr std::string_view kSpeedScaling = "speed_scaling";  // DOUBLE, 0..1
inline constexpr std::string_view kTargetSpeedFraction = "target_speed_fraction";  // DOUBLE, the speed slider
}  // namespace var

// The type of a documented controller output (a subset of the guide's table: the joint,
// mode, status and I/O-bit outputs); nullopt for a name outside it (a real controller would
// answer NOT_FOUND for a name it does not have).
[[nodiscard]] std::optional<ValueType> output_variable_type(std::string_view name);

// robot_mode (the guide: "Robot mode", INT32; values as in its Robot Mode table).
enum class RobotMode : std::int32_t {
  NoController = -1,
  Disconnected = 0,
  ConfirmSafety = 1,
  Booting = 2,
  PowerOff = 3,
  PowerOn = 4,
  Idle = 5,
  Backdrive = 6,
  Running = 7,  // powered, brakes released, ready to run programs
  UpdatingFirmware = 8,
};
// safety_mode (the guide: "Safety mode", INT32).
enum class SafetyMode : std::int32_t {
  Normal = 1,
  Reduced = 2,
  ProtectiveStop = 3,
  Recovery = 4,
  SafeguardStop = 5,
  SystemEmergencyStop = 6,
  RobotEmergencyStop = 7,
  Violation = 8,
  Fault = 9,
  ValidateJointId = 10,
  UndefinedSafetyMode = 11,
  AutomaticModeSafeguardStop = 12,
  SystemThreePositionEnablingStop = 13,
};
// runtime_state (the guide: "Program state", UINT32). The guide gives no value table; these
// are the values UR's client library and PolyScope's dashboard use (and users confirmed on
// hardware): a program is running exactly when the state is Playing.
enum class RuntimeState : std::uint32_t {
  Stopping = 0,
  Stopped = 1,
  Playing = 2,
  Pausing = 3,
  Paused = 4,
  Resuming = 5,
};

// A configured output recipe: the names the client asked for and the types the controller
// answered, in order. Data packages of this recipe carry exactly these values.
struct Recipe {
  std::uint8_t id = 0;
  std::vector<std::string> names;
  std::vector<ValueType> types;
  [[nodiscard]] std::optional<std::size_t> index_of(std::string_view name) const;
  [[nodiscard]] std::size_t payload_size() const;  // values only, without the recipe id
};

// ---- Messages ---------------------------------------------------------------------------

struct ControllerVersion {
  std::uint32_t major = 0, minor = 0, bugfix = 0, build = 0;
};

// TEXT_MESSAGE, both directions (protocol 2): uint8 length, message, uint8 length, source,
// uint8 warning level.
enum class MessageLevel : std::uint8_t { Exception = 0, Error = 1, Warning = 2, Info = 3 };
struct TextMessage {
  std::string message;
  std::string source;
  MessageLevel level = MessageLevel::Info;
};

struct SetupOutputsRequest {
  double frequency = 0;  // Hz
  std::vector<std::string> names;
};
struct SetupReply {  // CONTROL_PACKAGE_SETUP_OUTPUTS / _INPUTS from the controller
  std::uint8_t recipe_id = 0;
  std::vector<std::string> types;  // one per requested name: "DOUBLE", ..., or NOT_FOUND / IN_USE
};

struct DataPackage {
  std::uint8_t recipe_id = 0;
  std::vector<Value> values;  // in recipe order
};

// Client → controller.
[[nodiscard]] Bytes encode_protocol_version_request(std::uint16_t version = kProtocolVersion);
[[nodiscard]] Bytes encode_urcontrol_version_request();
[[nodiscard]] Bytes encode_setup_outputs_request(const SetupOutputsRequest& request);
[[nodiscard]] Bytes encode_setup_inputs_request(const std::vector<std::string>& names);
[[nodiscard]] Bytes encode_start_request();
[[nodiscard]] Bytes encode_pause_request();
// Controller → client.
[[nodiscard]] Bytes encode_protocol_version_reply(bool accepted);
[[nodiscard]] Bytes encode_urcontrol_version_reply(const ControllerVersion& version);
[[nodiscard]] Bytes encode_setup_outputs_reply(const SetupReply& reply);
[[nodiscard]] Bytes encode_setup_inputs_reply(const SetupReply& reply);
[[nodiscard]] Bytes encode_start_reply(bool accepted);
[[nodiscard]] Bytes encode_pause_reply(bool accepted);
// Both directions.
[[nodiscard]] Bytes encode_text_message(const TextMessage& message);
// Throws std::invalid_argument when the values do not match the recipe's types.
[[nodiscard]] Bytes encode_data_package(const Recipe& recipe, const std::vector<Value>& values);

// Parsing checks the type byte and the exact payload length; errors say what was wrong.
[[nodiscard]] Result<std::uint16_t> parse_protocol_version_request(const Packet& packet);
[[nodiscard]] Result<bool> parse_protocol_version_reply(const Packet& packet);
[[nodiscard]] Result<ControllerVersion> parse_urcontrol_version_reply(const Packet& packet);
[[nodiscard]] Result<SetupOutputsRequest> parse_setup_outputs_request(const Packet& packet);
[[nodiscard]] Result<std::vector<std::string>> parse_setup_inputs_request(const Packet& packet);
[[nodiscard]] Result<SetupReply> parse_setup_outputs_reply(const Packet& packet);
[[nodiscard]] Result<SetupReply> parse_setup_inputs_reply(const Packet& packet);
// START / PAUSE replies: uint8 accepted.
[[nodiscard]] Result<bool> parse_accepted_reply(const Packet& packet, PacketType expected);
// An empty-payload request (GET_URCONTROL_VERSION, START, PAUSE): ok when type and length fit.
[[nodiscard]] Result<bool> parse_empty_request(const Packet& packet, PacketType expected);
[[nodiscard]] Result<TextMessage> parse_text_message(const Packet& packet);
// The recipe id of a DATA_PACKAGE (its first payload byte), without decoding the values.
[[nodiscard]] Result<std::uint8_t> data_package_recipe_id(const Packet& packet);
[[nodiscard]] Result<DataPackage> parse_data_package(const Packet& packet, const Recipe& recipe);

// The recipe from the names a client asked for and the controller's reply: fails when the
// counts differ or a name came back NOT_FOUND / IN_USE / as an unknown type (the error
// names them).
[[nodiscard]] Result<Recipe> make_recipe(const std::vector<std::string>& names, const SetupReply& reply);

// Typed access to one value of a data package: nullopt when the recipe has no such name or
// the value is of another type.
template <class T>
[[nodiscard]] std::optional<T> value_of(const DataPackage& data, const Recipe& recipe, std::string_view name) {
  const auto i = recipe.index_of(name);
  if (!i || *i >= data.values.size()) return std::nullopt;
  if (const T* v = std::get_if<T>(&data.values[*i])) return *v;
  return std::nullopt;
}

// What the driver reads each cycle, from a recipe that has the six variables of var::
// (timestamp, actual_q, target_q, robot_mode, safety_mode, runtime_state).
struct RobotState {
  double timestamp = 0;
  Vector6d actual_q{};
  Vector6d target_q{};
  RobotMode robot_mode = RobotMode::NoController;
  SafetyMode safety_mode = SafetyMode::UndefinedSafetyMode;
  RuntimeState runtime_state = RuntimeState::Stopped;
};
[[nodiscard]] Result<RobotState> robot_state(const DataPackage& data, const Recipe& recipe);
// The names robot_state needs, in the order the driver asks for them.
[[nodiscard]] std::vector<std::string> robot_state_variables();

}  // namespace nesy::exec::rtde
