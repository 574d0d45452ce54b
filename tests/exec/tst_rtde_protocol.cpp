// The RTDE codec (exec/rtde_protocol.h) against byte arrays written by hand from the RTDE
// guide's layouts, so a bug shared by the encoder and the decoder cannot pass.

#include <QtTest/QtTest>

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <string>

#include "exec/rtde_protocol.h"

namespace rtde = nesy::exec::rtde;

namespace {

rtde::Bytes bytes(std::initializer_list<int> list) {
  rtde::Bytes out;
  for (int b : list) out.push_back(static_cast<std::uint8_t>(b));
  return out;
}

rtde::Bytes with_text(rtde::Bytes head, const std::string& text) {
  head.insert(head.end(), text.begin(), text.end());
  return head;
}

// Decodes exactly one packet from `wire`.
rtde::Packet one_packet(const rtde::Bytes& wire) {
  rtde::Decoder d;
  d.feed(wire);
  auto p = d.next();
  if (!p) qFatal("no packet decoded: %s", d.error().c_str());
  if (d.buffered() != 0) qFatal("bytes left after one packet");
  return *p;
}

// The recipe of the data package test: one value of most types.
rtde::Recipe mixed_recipe() {
  rtde::Recipe r;
  r.id = 1;
  r.names = {"timestamp", "runtime_state", "robot_mode", "flag", "bits", "actual_q"};
  r.types = {rtde::ValueType::Double, rtde::ValueType::Uint32, rtde::ValueType::Int32,
             rtde::ValueType::Bool,   rtde::ValueType::Uint64, rtde::ValueType::Vector6d};
  return r;
}

// timestamp 1.5, runtime_state 2, robot_mode -1, flag true, bits 0x0102030405060708,
// actual_q [1, 0, -2, 0.5, 0, 0]: 3 + 1 + 8 + 4 + 4 + 1 + 8 + 48 = 77 bytes.
rtde::Bytes mixed_wire() {
  return bytes({0x00, 0x4D, 0x55, 0x01,                          // size 77, 'U', recipe 1
                0x3F, 0xF8, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // 1.5
                0x00, 0x00, 0x00, 0x02,                          // UINT32 2
                0xFF, 0xFF, 0xFF, 0xFF,                          // INT32 -1
                0x01,                                            // BOOL true
                0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08,  // UINT64
                0x3F, 0xF0, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // 1.0
                0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // 0.0
                0xC0, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // -2.0
                0x3F, 0xE0, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // 0.5
                0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // 0.0
                0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00});
}

}  // namespace

class TestRtdeProtocol : public QObject {
  Q_OBJECT

 private slots:
  void handshakeRequestsMatchTheGuide() {
    QCOMPARE(rtde::encode_protocol_version_request(2), bytes({0x00, 0x05, 'V', 0x00, 0x02}));
    QCOMPARE(rtde::encode_urcontrol_version_request(), bytes({0x00, 0x03, 'v'}));
    QCOMPARE(rtde::encode_start_request(), bytes({0x00, 0x03, 'S'}));
    QCOMPARE(rtde::encode_pause_request(), bytes({0x00, 0x03, 'P'}));
    // 125 Hz is 0x405F400000000000; the names follow without a terminator.
    const auto setup = rtde::encode_setup_outputs_request({125.0, {"timestamp", "actual_q"}});
    QCOMPARE(setup, with_text(bytes({0x00, 0x1D, 'O', 0x40, 0x5F, 0x40, 0, 0, 0, 0, 0}), "timestamp,actual_q"));
    QCOMPARE(rtde::encode_setup_inputs_request({"speed_slider_mask"}),
             with_text(bytes({0x00, 0x14, 'I'}), "speed_slider_mask"));
  }

  void controllerRepliesMatchTheGuide() {
    QCOMPARE(rtde::encode_protocol_version_reply(true), bytes({0x00, 0x04, 'V', 0x01}));
    QCOMPARE(rtde::encode_protocol_version_reply(false), bytes({0x00, 0x04, 'V', 0x00}));
    QCOMPARE(rtde::encode_urcontrol_version_reply({5, 11, 2, 108}),
             bytes({0x00, 0x13, 'v', 0, 0, 0, 5, 0, 0, 0, 11, 0, 0, 0, 2, 0, 0, 0, 108}));
    QCOMPARE(rtde::encode_setup_outputs_reply({1, {"DOUBLE", "VECTOR6D"}}),
             with_text(bytes({0x00, 0x13, 'O', 0x01}), "DOUBLE,VECTOR6D"));
    QCOMPARE(rtde::encode_start_reply(true), bytes({0x00, 0x04, 'S', 0x01}));
    QCOMPARE(rtde::encode_pause_reply(true), bytes({0x00, 0x04, 'P', 0x01}));
    QCOMPARE(rtde::encode_text_message({"hi", "ctl", rtde::MessageLevel::Warning}),
             bytes({0x00, 0x0B, 'M', 0x02, 'h', 'i', 0x03, 'c', 't', 'l', 0x02}));
  }

  void parsesHandWrittenPackets() {
    QCOMPARE(*rtde::parse_protocol_version_request(one_packet(bytes({0x00, 0x05, 'V', 0x00, 0x02}))), 2);
    QVERIFY(*rtde::parse_protocol_version_reply(one_packet(bytes({0x00, 0x04, 'V', 0x01}))));
    QVERIFY(!*rtde::parse_protocol_version_reply(one_packet(bytes({0x00, 0x04, 'V', 0x00}))));
    const auto v = rtde::parse_urcontrol_version_reply(
        one_packet(bytes({0x00, 0x13, 'v', 0, 0, 0, 5, 0, 0, 0, 11, 0, 0, 0, 2, 0, 0, 1, 0})));
    QVERIFY(v.ok());
    QCOMPARE(v->major, 5u);
    QCOMPARE(v->minor, 11u);
    QCOMPARE(v->bugfix, 2u);
    QCOMPARE(v->build, 256u);

    const auto request = rtde::parse_setup_outputs_request(
        one_packet(with_text(bytes({0x00, 0x1D, 'O', 0x40, 0x5F, 0x40, 0, 0, 0, 0, 0}), "timestamp,actual_q")));
    QVERIFY(request.ok());
    QCOMPARE(request->frequency, 125.0);
    QCOMPARE(request->names, (std::vector<std::string>{"timestamp", "actual_q"}));

    const auto reply =
        rtde::parse_setup_outputs_reply(one_packet(with_text(bytes({0x00, 0x13, 'O', 0x07}), "DOUBLE,VECTOR6D")));
    QVERIFY(reply.ok());
    QCOMPARE(reply->recipe_id, 7);
    QCOMPARE(reply->types, (std::vector<std::string>{"DOUBLE", "VECTOR6D"}));

    QVERIFY(
        *rtde::parse_accepted_reply(one_packet(bytes({0x00, 0x04, 'S', 0x01})), rtde::PacketType::ControlPackageStart));
    QVERIFY(
        rtde::parse_empty_request(one_packet(bytes({0x00, 0x03, 'P'})), rtde::PacketType::ControlPackagePause).ok());

    const auto text =
        rtde::parse_text_message(one_packet(bytes({0x00, 0x0B, 'M', 0x02, 'h', 'i', 0x03, 'c', 't', 'l', 0x01})));
    QVERIFY(text.ok());
    QCOMPARE(text->message, std::string("hi"));
    QCOMPARE(text->source, std::string("ctl"));
    QCOMPARE(text->level, rtde::MessageLevel::Error);
  }

  // Found by fuzz_rtde (tests/fuzz/regressions/rtde/): the names' join dropped the comma
  // after an empty name, so ",NOT_FOUND" was written back as "NOT_FOUND" — one name fewer.
  void emptyNamesKeepTheirCommas() {
    for (const std::string text : {",NOT_FOUND,VECTOR6D", "a,,b", ",", "a,", ",,"}) {
      const rtde::Bytes wire = with_text(bytes({0x00, static_cast<int>(3 + text.size()), 'I'}), text);
      const auto names = rtde::parse_setup_inputs_request(one_packet(wire));
      QVERIFY(names.ok());
      QCOMPARE(names->size(), static_cast<std::size_t>(std::count(text.begin(), text.end(), ',') + 1));
      QCOMPARE(rtde::encode_setup_inputs_request(*names), wire);
      const auto request = rtde::parse_setup_outputs_request(one_packet(
          with_text(bytes({0x00, static_cast<int>(11 + text.size()), 'O', 0x40, 0x5F, 0x40, 0, 0, 0, 0, 0}), text)));
      QVERIFY(request.ok());
      QCOMPARE(
          rtde::encode_setup_outputs_request(*request),
          with_text(bytes({0x00, static_cast<int>(11 + text.size()), 'O', 0x40, 0x5F, 0x40, 0, 0, 0, 0, 0}), text));
      const auto reply = rtde::parse_setup_outputs_reply(
          one_packet(with_text(bytes({0x00, static_cast<int>(4 + text.size()), 'O', 0x07}), text)));
      QVERIFY(reply.ok());
      QCOMPARE(rtde::encode_setup_outputs_reply(*reply),
               with_text(bytes({0x00, static_cast<int>(4 + text.size()), 'O', 0x07}), text));
    }
  }

  void dataPackageBothWays() {
    const auto recipe = mixed_recipe();
    const std::vector<rtde::Value> values = {1.5,
                                             std::uint32_t{2},
                                             std::int32_t{-1},
                                             true,
                                             std::uint64_t{0x0102030405060708ULL},
                                             rtde::Vector6d{1, 0, -2, 0.5, 0, 0}};
    QCOMPARE(rtde::encode_data_package(recipe, values), mixed_wire());

    const auto packet = one_packet(mixed_wire());
    QCOMPARE(*rtde::data_package_recipe_id(packet), 1);
    const auto data = rtde::parse_data_package(packet, recipe);
    QVERIFY2(data.ok(), data.error.c_str());
    QCOMPARE(rtde::value_of<double>(*data, recipe, "timestamp"), std::optional<double>(1.5));
    QCOMPARE(rtde::value_of<std::uint32_t>(*data, recipe, "runtime_state"), std::optional<std::uint32_t>(2));
    QCOMPARE(rtde::value_of<std::int32_t>(*data, recipe, "robot_mode"), std::optional<std::int32_t>(-1));
    QCOMPARE(rtde::value_of<bool>(*data, recipe, "flag"), std::optional<bool>(true));
    QCOMPARE(rtde::value_of<std::uint64_t>(*data, recipe, "bits"), std::optional<std::uint64_t>(0x0102030405060708ULL));
    const auto q = rtde::value_of<rtde::Vector6d>(*data, recipe, "actual_q");
    QVERIFY(q.has_value());
    QCOMPARE((*q)[2], -2.0);
    QCOMPARE((*q)[3], 0.5);
    // Typed access refuses another type and an absent name rather than reinterpreting.
    QVERIFY(!rtde::value_of<double>(*data, recipe, "runtime_state"));
    QVERIFY(!rtde::value_of<double>(*data, recipe, "target_q"));

    // Values that do not fit the recipe are a programming error of the sender.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)rtde::encode_data_package(recipe, {1.5}));
    auto wrong = values;
    wrong[1] = 2.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)rtde::encode_data_package(recipe, wrong));
  }

  void dataPackageChecksRecipeAndLength() {
    const auto recipe = mixed_recipe();
    auto other_id = mixed_wire();
    other_id[3] = 2;
    const auto a = rtde::parse_data_package(one_packet(other_id), recipe);
    QVERIFY(!a.ok());
    QVERIFY2(a.error.find("recipe 2") != std::string::npos, a.error.c_str());

    // One byte short of the recipe: the size field says 76, the last double lacks a byte.
    auto short_wire = mixed_wire();
    short_wire.pop_back();
    short_wire[1] = 0x4C;
    const auto b = rtde::parse_data_package(one_packet(short_wire), recipe);
    QVERIFY(!b.ok());
    QVERIFY2(b.error.find("payload of 73 bytes, expected 74") != std::string::npos, b.error.c_str());
    QVERIFY(!rtde::data_package_recipe_id(one_packet(bytes({0x00, 0x03, 'U'}))).ok());
  }

  void robotStateFromTheDriversRecipe() {
    const auto names = rtde::robot_state_variables();
    QCOMPARE(names.size(), std::size_t{6});
    rtde::SetupReply reply{3, {}};
    for (const auto& n : names) reply.types.emplace_back(rtde::value_type_name(*rtde::output_variable_type(n)));
    QCOMPARE(reply.types, (std::vector<std::string>{"DOUBLE", "VECTOR6D", "VECTOR6D", "INT32", "INT32", "UINT32"}));
    const auto recipe = rtde::make_recipe(names, reply);
    QVERIFY2(recipe.ok(), recipe.error.c_str());
    QCOMPARE(recipe->payload_size(), std::size_t{8 + 48 + 48 + 4 + 4 + 4});
    const std::vector<rtde::Value> values = {2.25,
                                             rtde::Vector6d{0.1, 0.2, 0.3, 0.4, 0.5, 0.6},
                                             rtde::Vector6d{},
                                             std::int32_t{7},
                                             std::int32_t{3},
                                             std::uint32_t{2}};
    const auto data = rtde::parse_data_package(one_packet(rtde::encode_data_package(*recipe, values)), *recipe);
    QVERIFY(data.ok());
    const auto state = rtde::robot_state(*data, *recipe);
    QVERIFY2(state.ok(), state.error.c_str());
    QCOMPARE(state->timestamp, 2.25);
    QCOMPARE(state->actual_q[5], 0.6);
    QCOMPARE(state->robot_mode, rtde::RobotMode::Running);
    QCOMPARE(state->safety_mode, rtde::SafetyMode::ProtectiveStop);
    QCOMPARE(state->runtime_state, rtde::RuntimeState::Playing);
    // The enum values are the guide's (and the client library's) numbers.
    QCOMPARE(static_cast<int>(rtde::RobotMode::NoController), -1);
    QCOMPARE(static_cast<int>(rtde::SafetyMode::Normal), 1);
    QCOMPARE(static_cast<int>(rtde::SafetyMode::RobotEmergencyStop), 7);
    QCOMPARE(static_cast<unsigned>(rtde::RuntimeState::Stopped), 1u);
  }

  void notFoundRecipesAreRefused() {
    const std::vector<std::string> names = {"timestamp", "actual_qq", "actual_q"};
    const auto packet = one_packet(with_text(bytes({0x00, 0x1D, 'O', 0x00}), "DOUBLE,NOT_FOUND,VECTOR6D"));
    const auto reply = rtde::parse_setup_outputs_reply(packet);
    QVERIFY(reply.ok());
    const auto recipe = rtde::make_recipe(names, *reply);
    QVERIFY(!recipe.ok());
    QVERIFY2(recipe.error.find("actual_qq (NOT_FOUND)") != std::string::npos, recipe.error.c_str());
    QVERIFY(!rtde::make_recipe({"timestamp"}, *reply).ok());  // 3 types for 1 name
    QVERIFY(!rtde::make_recipe({"a"}, rtde::SetupReply{1, {"IN_USE"}}).ok());
    QVERIFY(!rtde::output_variable_type("actual_qq"));
    QCOMPARE(*rtde::output_variable_type("runtime_state"), rtde::ValueType::Uint32);
  }

  void partialFeedsAcrossPacketBoundaries() {
    rtde::Bytes stream = rtde::encode_protocol_version_reply(true);
    const auto data = mixed_wire();
    stream.insert(stream.end(), data.begin(), data.end());
    const auto start = rtde::encode_start_reply(true);
    stream.insert(stream.end(), start.begin(), start.end());

    // Byte by byte: a packet appears exactly when its last byte arrives.
    rtde::Decoder d;
    std::vector<rtde::Packet> got;
    std::vector<std::size_t> at;
    for (std::size_t i = 0; i < stream.size(); ++i) {
      d.feed(&stream[i], 1);
      while (auto p = d.next()) {
        got.push_back(*p);
        at.push_back(i + 1);
      }
    }
    QVERIFY(!d.failed());
    QCOMPARE(got.size(), std::size_t{3});
    QCOMPARE(at, (std::vector<std::size_t>{4, 81, 85}));
    QVERIFY(got[1].is(rtde::PacketType::DataPackage));
    QCOMPARE(got[1].payload.size(), std::size_t{74});

    // Chunks that split the header itself.
    rtde::Decoder e;
    e.feed(stream.data(), 5);  // a whole packet and the first byte of the next header
    QVERIFY(e.next().has_value());
    QVERIFY(!e.next().has_value());
    e.feed(stream.data() + 5, 70);
    QVERIFY(!e.next().has_value());
    e.feed(stream.data() + 75, stream.size() - 75);
    QVERIFY(e.next().has_value());
    QVERIFY(e.next().has_value());
    QVERIFY(!e.next().has_value());
    QCOMPARE(e.buffered(), std::size_t{0});
  }

  void malformedSizesBreakTheStream() {
    rtde::Decoder small;
    small.feed(bytes({0x00, 0x02, 'V', 0x00, 0x04, 'V', 0x01}));
    QVERIFY(!small.next().has_value());
    QVERIFY(small.failed());
    QVERIFY2(small.error().find("smaller than its 3-byte header") != std::string::npos, small.error().c_str());
    small.feed(rtde::encode_start_reply(true));  // nothing after a broken frame is trusted
    QVERIFY(!small.next().has_value());

    rtde::Decoder big;  // 0xFFFF announced: refused at once, not waited for
    big.feed(bytes({0xFF, 0xFF, 'U', 0x01}));
    QVERIFY(!big.next().has_value());
    QVERIFY(big.failed());
    QVERIFY2(big.error().find("exceeds the limit") != std::string::npos, big.error().c_str());

    rtde::Decoder limited(16);
    limited.feed(mixed_wire());
    QVERIFY(!limited.next().has_value());
    QVERIFY(limited.failed());

    // A well-framed packet of the wrong length is the parser's error, never an overread.
    QVERIFY(!rtde::parse_protocol_version_reply(one_packet(bytes({0x00, 0x05, 'V', 0x01, 0x00}))).ok());
    QVERIFY(!rtde::parse_urcontrol_version_reply(one_packet(bytes({0x00, 0x07, 'v', 0, 0, 0, 5}))).ok());
    QVERIFY(!rtde::parse_setup_outputs_request(one_packet(bytes({0x00, 0x06, 'O', 0x40, 0x5F, 0x40}))).ok());
    QVERIFY(!rtde::parse_setup_outputs_reply(one_packet(bytes({0x00, 0x03, 'O'}))).ok());
    // Text lengths that run past the payload.
    const auto text = rtde::parse_text_message(one_packet(bytes({0x00, 0x07, 'M', 0x20, 'h', 'i', 0x00})));
    QVERIFY(!text.ok());
    QVERIFY2(text.error.find("lengths") != std::string::npos, text.error.c_str());
    QVERIFY(!rtde::parse_text_message(one_packet(bytes({0x00, 0x03, 'M'}))).ok());
  }

  void unknownTypesAreFramedButNotParsed() {
    rtde::Decoder d;
    d.feed(bytes({0x00, 0x04, 'A', 0x01, 0x00, 0x04, 'S', 0x01}));
    const auto unknown = d.next();
    QVERIFY(unknown.has_value());
    QCOMPARE(unknown->type, std::uint8_t{'A'});
    QVERIFY(!rtde::is_known_type(unknown->type));
    QCOMPARE(rtde::type_name(unknown->type), std::string("unknown 0x41"));
    const auto parsed = rtde::parse_accepted_reply(*unknown, rtde::PacketType::ControlPackageStart);
    QVERIFY(!parsed.ok());
    QVERIFY2(parsed.error.find("got unknown 0x41") != std::string::npos, parsed.error.c_str());
    // The stream stays in step: the next packet is read normally.
    const auto start = d.next();
    QVERIFY(start.has_value());
    QVERIFY(*rtde::parse_accepted_reply(*start, rtde::PacketType::ControlPackageStart));
  }
};

QTEST_GUILESS_MAIN(TestRtdeProtocol)
#include "tst_rtde_protocol.moc"
