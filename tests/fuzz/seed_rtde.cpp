// Writes seeds for fuzz_rtde with the project's own encoder (exec/rtde_protocol.h), as the
// fake UR controller of tests/support and the driver speak it: both sides of a session
// (handshake, the driver's output recipe, start, data packages, a text message, pause), a
// recipe of every value type, setup replies naming unknown variables, the input recipe, and
// two broken streams (a size below the header, one above the limit). One file per stream.
//
//   fuzz_seed_rtde OUTDIR      (run by tests/fuzz/make_seeds.sh rtde)

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "exec/rtde_protocol.h"

namespace {

using namespace nesy::exec::rtde;

void append(Bytes& stream, const Bytes& packet) {
  stream.insert(stream.end(), packet.begin(), packet.end());
}

std::vector<std::string> type_names(const std::vector<ValueType>& types) {
  std::vector<std::string> names;
  for (ValueType t : types) names.emplace_back(value_type_name(t));
  return names;
}

Recipe driver_recipe() {
  Recipe r;
  r.id = 1;
  r.names = robot_state_variables();
  for (const std::string& n : r.names) r.types.push_back(*output_variable_type(n));
  return r;
}

std::vector<Value> driver_values(double t, RobotMode mode, SafetyMode safety, RuntimeState runtime) {
  return {t,
          Vector6d{0, -1.57, 1.57, -1.57, -1.57, 0},
          Vector6d{0.01, -1.5, 1.5, -1.5, -1.5, 0.1},
          static_cast<std::int32_t>(mode),
          static_cast<std::int32_t>(safety),
          static_cast<std::uint32_t>(runtime)};
}

Bytes client_side() {
  Bytes s;
  append(s, encode_protocol_version_request());
  append(s, encode_urcontrol_version_request());
  append(s, encode_setup_outputs_request({125, robot_state_variables()}));
  append(s, encode_setup_inputs_request({"input_bit_registers0_to_31", "speed_slider_fraction"}));
  append(s, encode_start_request());
  append(s, encode_text_message({"driver connected", "nesyplan", MessageLevel::Info}));
  append(s, encode_pause_request());
  return s;
}

Bytes controller_side() {
  const Recipe r = driver_recipe();
  Bytes s;
  append(s, encode_protocol_version_reply(true));
  append(s, encode_urcontrol_version_reply({5, 11, 0, 0}));
  append(s, encode_setup_outputs_reply({r.id, type_names(r.types)}));
  append(s, encode_start_reply(true));
  append(s,
         encode_data_package(r, driver_values(0.002, RobotMode::Running, SafetyMode::Normal, RuntimeState::Playing)));
  append(s, encode_data_package(
                r, driver_values(0.004, RobotMode::Running, SafetyMode::ProtectiveStop, RuntimeState::Paused)));
  append(s, encode_text_message({"Protective stop: collision", "C153A1", MessageLevel::Error}));
  append(s, encode_pause_reply(true));
  return s;
}

// A recipe of every value type, then a data package of it.
Bytes every_type() {
  Recipe r;
  r.id = 2;
  const std::vector<ValueType> types = {
      ValueType::Bool,   ValueType::Uint8,    ValueType::Uint32,   ValueType::Uint64,       ValueType::Int32,
      ValueType::Double, ValueType::Vector3d, ValueType::Vector6d, ValueType::Vector6Int32, ValueType::Vector6Uint32};
  std::vector<Value> values;
  for (std::size_t i = 0; i < types.size(); ++i) {
    r.names.push_back("v" + std::to_string(i));
    r.types.push_back(types[i]);
    values.push_back(zero_value(types[i]));
  }
  values[0] = true;
  values[5] = -0.5;
  Bytes s;
  append(s, encode_setup_outputs_reply({r.id, type_names(r.types)}));
  append(s, encode_data_package(r, values));
  return s;
}

Bytes refused() {
  Bytes s;
  append(s, encode_protocol_version_reply(false));
  append(s, encode_setup_outputs_reply({0, {"DOUBLE", std::string(kNotFound), "VECTOR6D"}}));
  append(s, encode_setup_inputs_reply({3, {std::string(kInUse), "DOUBLE"}}));
  append(s, encode_start_reply(false));
  return s;
}

void write(const std::string& dir, const char* name, const Bytes& bytes) {
  std::ofstream(dir + "/" + name, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seed_rtde OUTDIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  write(dir, "client.rtde", client_side());
  write(dir, "controller.rtde", controller_side());
  write(dir, "every-type.rtde", every_type());
  write(dir, "refused.rtde", refused());
  Bytes small = controller_side();
  append(small, {0x00, 0x02, 'U'});  // a size below the 3-byte header
  write(dir, "broken-small.rtde", small);
  Bytes large = client_side();
  append(large, {0x20, 0x00, 'U', 1});  // 8192 bytes: over the 4096-byte limit
  write(dir, "broken-large.rtde", large);
  return 0;
}
