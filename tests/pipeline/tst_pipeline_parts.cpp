// The shared pipeline builder (issue 9): a PartsSpec's checks and their located errors,
// controller addresses (host[:script_port[:rtde_port]]) and the settings-over-scene rule
// for the UR cell (issue 10), and the sim, http and replay parts built from a spec.
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>

#include "llm/cassette.h"
#include "pipeline/pipeline_parts.h"
#include "world/cell.h"

using nesy::pipeline::build_pipeline_parts;
using nesy::pipeline::check_parts_spec;
using nesy::pipeline::PartsError;
using nesy::pipeline::PartsSpec;

namespace {

bool has_field(const std::vector<PartsError>& errors, const std::string& field) {
  return std::any_of(errors.begin(), errors.end(), [&field](const PartsError& e) { return e.field == field; });
}

}  // namespace

class TstPipelineParts : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;

 private slots:
  void controllerAddresses_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<bool>("valid");
    QTest::newRow("ipv4") << "192.168.1.10:30002" << true;
    QTest::newRow("name") << "ur-left.cell.local:30002" << true;
    QTest::newRow("one numeric label") << "3.cell.local:30004" << true;
    QTest::newRow("ipv6") << "[fe80::1]:30002" << true;
    QTest::newRow("localhost") << "localhost:30002" << true;
    QTest::newRow("host only") << "10.0.0.5" << true;
    QTest::newRow("ipv6 only") << "[fe80::1]" << true;
    QTest::newRow("both ports") << "127.0.0.1:41000:41001" << true;
    QTest::newRow("ipv6 both ports") << "[::1]:41000:41001" << true;
    QTest::newRow("numeric with a letter") << "10.0.0.x:30002" << false;
    QTest::newRow("octet too large") << "10.0.0.256:30002" << false;
    QTest::newRow("three octets") << "10.0.0:30002" << false;
    QTest::newRow("empty") << "" << false;
    QTest::newRow("port 0") << "10.0.0.5:0" << false;
    QTest::newRow("port too large") << "10.0.0.5:65536" << false;
    QTest::newRow("port not a number") << "10.0.0.5:ur" << false;
    QTest::newRow("empty script port") << "10.0.0.5:" << false;
    QTest::newRow("rtde port too large") << "10.0.0.5:30002:70000" << false;
    QTest::newRow("rtde port 0") << "10.0.0.5:30002:0" << false;
    QTest::newRow("empty rtde port") << "10.0.0.5:30002:" << false;
    QTest::newRow("no script port before rtde") << "10.0.0.5::30004" << false;
    QTest::newRow("three ports") << "[fe80::1]:1:2:3" << false;
    QTest::newRow("empty host") << ":30002" << false;
    QTest::newRow("space") << "ur left:30002" << false;
    QTest::newRow("hyphen at the end") << "ur-:30002" << false;
    QTest::newRow("unbracketed ipv6") << "fe80::1:30002" << false;
    QTest::newRow("ipv4 in brackets") << "[10.0.0.5]:30002" << false;
    QTest::newRow("unclosed bracket") << "[fe80::1:30002" << false;
  }

  void controllerAddresses() {
    QFETCH(QString, text);
    QFETCH(bool, valid);
    const auto parsed = nesy::pipeline::parse_controller_address(text.toStdString());
    QCOMPARE(parsed.has_value(), valid);
    // One parser: the reason is empty exactly when the address parses.
    QCOMPARE(nesy::pipeline::controller_address_problem(text.toStdString()).empty(), valid);
  }

  // Ports not given are the UR defaults; given, they are kept; the host loses its brackets.
  void controllerAddressesKeepTheirPorts() {
    using nesy::pipeline::ControllerAddress;
    using nesy::pipeline::parse_controller_address;
    QCOMPARE(*parse_controller_address("192.168.1.10"), (ControllerAddress{"192.168.1.10", 30002, 30004}));
    QCOMPARE(*parse_controller_address("192.168.1.10:30012"), (ControllerAddress{"192.168.1.10", 30012, 30004}));
    QCOMPARE(*parse_controller_address("127.0.0.1:41000:41001"), (ControllerAddress{"127.0.0.1", 41000, 41001}));
    QCOMPARE(*parse_controller_address("[fe80::1]:1:65535"), (ControllerAddress{"fe80::1", 1, 65535}));
  }

  // Each problem says which part is wrong, so the dialog's tooltip can tell the operator.
  void controllerAddressProblemsSayWhatIsWrong_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("problem");
    QTest::newRow("rtde") << "10.0.0.5:30002:70000"
                          << "the RTDE port '70000' is not in 1…65535";
    QTest::newRow("script") << "10.0.0.5:0"
                            << "the script port '0' is not in 1…65535";
    QTest::newRow("not a number") << "10.0.0.5:ur"
                                  << "the script port 'ur' is not a number";
    QTest::newRow("empty rtde") << "10.0.0.5:30002:"
                                << "the RTDE port is empty";
    QTest::newRow("no host") << ":30002"
                             << "no host";
    QTest::newRow("ipv4") << "10.0.0.x:30002"
                          << "'10.0.0.x' is not an IPv4 address";
    QTest::newRow("name") << "ur left"
                          << "'ur left' is not a host name";
    QTest::newRow("ipv6") << "fe80::1:30002"
                          << "an IPv6 address goes in brackets";
    QTest::newRow("too many") << "[::1]:1:2:3"
                              << "more than two ports";
  }

  void controllerAddressProblemsSayWhatIsWrong() {
    QFETCH(QString, text);
    QFETCH(QString, problem);
    const std::string said = nesy::pipeline::controller_address_problem(text.toStdString());
    QVERIFY2(said.rfind(problem.toStdString(), 0) == 0, said.c_str());
  }

  void theDefaultsAreValid() {
    QVERIFY(check_parts_spec(PartsSpec{}).empty());
    QVERIFY(nesy::pipeline::unsupported_parts(PartsSpec{}).empty());
  }

  void malformedValuesAreLocated() {
    PartsSpec s;
    s.camera = "12x";
    s.llm = "http";
    s.base_url = "ftp://x";
    s.planner = "gbfs";
    s.planner_options = {{"heuristic", "magic"}, {"colour", "blue"}};
    s.detector = "http";
    s.detector_url = "";
    s.executor = "ur";
    s.left_controller = "10.0.0.x:30002";
    const auto errors = check_parts_spec(s);
    for (const char* field : {"camera", "base_url", "planner_options", "detector_url", "left_controller"}) {
      QVERIFY2(has_field(errors, field), field);
    }
    QVERIFY(!has_field(errors, "llm"));
    // An empty address is the scene file's: no error for the UR executor.
    QVERIFY(!has_field(errors, "right_controller"));
    s.right_controller = "10.0.0.5:30002:70000";
    const auto again = check_parts_spec(s);
    const auto right =
        std::find_if(again.begin(), again.end(), [](const PartsError& e) { return e.field == "right_controller"; });
    QVERIFY(right != again.end());
    QVERIFY2(right->message.find("'10.0.0.5:30002:70000' is not a controller address: the RTDE port '70000' is "
                                 "not in 1…65535") == 0,
             right->message.c_str());
    // The camera first, as the CLI has always reported it.
    QCOMPARE(errors.front().field, std::string("camera"));
    QCOMPARE(errors.front().located(), std::string("camera: '12x' is not WxH (e.g. 1280x720)"));
    // The simulator's fields are not looked at for another backend.
    s.sim_faults = "some";
    QVERIFY(!has_field(check_parts_spec(s), "sim_faults"));
    s.llm = "sim";
    QVERIFY(has_field(check_parts_spec(s), "sim_faults"));
  }

  void unknownNamesAreRefused() {
    PartsSpec s;
    s.llm = "gpt";
    s.planner = "dijkstra";
    s.detector = "eyes";
    s.executor = "hands";
    const auto errors = check_parts_spec(s);
    for (const char* field : {"llm", "planner", "detector", "executor"}) QVERIFY2(has_field(errors, field), field);
    // The backend's message is make_backend's own, as `nesyplan run --llm gpt` prints it.
    const auto built = build_pipeline_parts(s);
    QCOMPARE(built.error.field, std::string("llm"));
    QCOMPARE(built.error.message, std::string("unknown backend 'gpt' (http, replay:FILE or sim)"));
  }

  void simPartsAreBuilt() {
    PartsSpec s;
    s.seed = 7;
    s.sim_faults = "none";
    s.replanning.max_replans = 2;
    s.camera = "640x360";
    s.planner = "gbfs";
    s.planner_options = {{"heuristic", "ff"}};
    s.closed_loop = false;
    const auto built = build_pipeline_parts(s);
    QVERIFY2(built.ok(), built.error.located().c_str());
    QVERIFY(built.input.llm != nullptr && built.input.robot != nullptr);
    QCOMPARE(built.input.llm->name(), std::string("sim"));
    QCOMPARE(built.backend.sim.seed, std::uint64_t{7});
    QCOMPARE(built.input.settings.replanning.max_replans, 2);
    QCOMPARE(built.input.recorded.replanning, built.input.settings.replanning);
    QCOMPARE(built.input.settings.camera.width, 640);
    QCOMPARE(built.input.settings.camera.height, 360);
    QCOMPARE(built.input.settings.camera.seed, std::uint64_t{7});
    QCOMPARE(built.input.settings.planner, std::string("gbfs"));
    QCOMPARE(built.input.settings.planner_options.at("heuristic"), std::string("ff"));
    QVERIFY(!built.input.settings.closed_loop);
    QCOMPARE(built.input.recorded.planner, std::string("gbfs-ff"));
    QCOMPARE(built.input.recorded.llm_model, std::string("nesyplan-sim"));
    QVERIFY(built.input.recorded.llm_base_url.empty());  // not an HTTP run
  }

  void httpPartsNameTheKeyVariableOnly() {
    qputenv("NESY_TST_PARTS_KEY", "sk-secret-value");
    PartsSpec s;
    s.llm = "http";
    s.base_url = "http://127.0.0.1:9/v1";
    s.api_key_env = "NESY_TST_PARTS_KEY";
    const auto built = build_pipeline_parts(s);
    QVERIFY2(built.ok(), built.error.located().c_str());
    QVERIFY(built.api_key_set);
    QCOMPARE(built.input.recorded.llm_backend, std::string("http"));
    QCOMPARE(built.input.recorded.llm_model, std::string("gpt-4o-mini"));  // no model given: the default
    QCOMPARE(built.input.recorded.llm_api_key_env, std::string("NESY_TST_PARTS_KEY"));
    QCOMPARE(built.input.recorded.llm_base_url, s.base_url);
    qunsetenv("NESY_TST_PARTS_KEY");
    QVERIFY(!build_pipeline_parts(s).api_key_set);
  }

  void replayPartsAreBuiltAndAMissingCassetteIsLocated() {
    QVERIFY(dir_.isValid());
    const std::string path = dir_.filePath("empty.cassette.json").toStdString();
    QCOMPARE(nesy::llm::write_cassette(path, {}), std::string());
    PartsSpec s;
    s.llm = "replay";
    s.cassette = path;
    s.model = "m1";
    const auto built = build_pipeline_parts(s);
    QVERIFY2(built.ok(), built.error.located().c_str());
    QCOMPARE(built.input.recorded.llm_backend, "replay:" + path);
    QCOMPARE(built.input.recorded.llm_model, std::string("m1"));
    QVERIFY(built.backend.model_given);

    s.cassette = dir_.filePath("none.cassette.json").toStdString();
    const auto missing = build_pipeline_parts(s);
    QCOMPARE(missing.error.field, std::string("cassette"));
    QVERIFY2(missing.error.message.find(s.cassette) != std::string::npos, missing.error.message.c_str());
    s.cassette.clear();
    QCOMPARE(build_pipeline_parts(s).error.field, std::string("cassette"));
    s.cassette = path;
    s.record = dir_.filePath("again.cassette.json").toStdString();
    QCOMPARE(build_pipeline_parts(s).error.located(),
             std::string("record: recording a replay would record the recording"));
  }

  void unsupportedPartsAreRefusedByTheBuilder() {
    PartsSpec s;
    s.executor = "ur";
    s.left_controller = "192.168.1.10:30002";
    s.right_controller = "[fe80::1]:30012:30014";
    QVERIFY(check_parts_spec(s).empty());
    QVERIFY(nesy::pipeline::unsupported_parts(s).empty());
    // The UR executor: each arm's controller, its ports as given, 30004 for RTDE when not.
    const auto built = build_pipeline_parts(s);
    QVERIFY2(built.ok(), built.error.located().c_str());
    const auto& cell = built.input.settings.ur_cell;
    QVERIFY(cell.has_value());
    QCOMPARE(cell->arms.size(), std::size_t{2});
    QCOMPARE(cell->arms.at("left").host, std::string("192.168.1.10"));
    QCOMPARE(cell->arms.at("left").script_port, 30002);
    QCOMPARE(cell->arms.at("left").rtde_port, 30004);
    QCOMPARE(cell->arms.at("right").host, std::string("fe80::1"));
    QCOMPARE(cell->arms.at("right").script_port, 30012);
    QCOMPARE(cell->arms.at("right").rtde_port, 30014);
    QCOMPARE(cell->dispatch.script.speed_scaling, 0.25);  // the safety gate's default
    s.executor = "sim";
    QVERIFY(!build_pipeline_parts(s).input.settings.ur_cell.has_value());
    s.detector = "http";
    QCOMPARE(build_pipeline_parts(s).error.field, std::string("detector"));
  }

  // An arm without an address in the settings is left out of the UR cell, for the scene.
  void anEmptyAddressLeavesTheArmToTheScene() {
    PartsSpec s;
    s.executor = "ur";
    s.right_controller = "127.0.0.1:41000:41001";
    QVERIFY(check_parts_spec(s).empty());
    const auto built = build_pipeline_parts(s);
    QVERIFY2(built.ok(), built.error.located().c_str());
    const auto& cell = built.input.settings.ur_cell;
    QVERIFY(cell.has_value());
    QCOMPARE(cell->arms.size(), std::size_t{1});
    QCOMPARE(cell->arms.at("right").rtde_port, 41001);
    s.right_controller.clear();  // neither: still a UR cell, with no arm yet
    const auto none = build_pipeline_parts(s);
    QVERIFY2(none.ok(), none.error.located().c_str());
    QVERIFY(none.input.settings.ur_cell.has_value() && none.input.settings.ur_cell->arms.empty());
  }

  // The gripper snippets are the cell's hardware, not its address: the scene's go with its
  // controller, and also to an arm whose address the settings gave (the settings give only
  // addresses), unless that endpoint already has its own.
  void theScenesGripperSnippetsReachTheEndpoints() {
    nesy::world::Cell cell = nesy::world::default_cell();
    cell.arms[0].controller =
        nesy::world::ArmController{"10.0.0.1", 30002, 30004, "rq_open_and_wait()", "rq_close_and_wait()"};  // left
    cell.arms[1].controller =
        nesy::world::ArmController{"10.0.0.2", 30002, 30004, std::nullopt, "set_tool_digital_out(0, True)"};
    nesy::pipeline::PipelineSettings::UrCell ur;
    ur.arms["left"] = nesy::exec::UrEndpoint{"127.0.0.1", 41000, 41001};  // the settings': an address only
    nesy::pipeline::add_scene_controllers(ur, cell);
    const nesy::exec::UrEndpoint& left = ur.arms.at("left");
    QCOMPARE(left.host, std::string("127.0.0.1"));                                  // the settings' address…
    QCOMPARE(left.gripper_open, std::optional<std::string>("rq_open_and_wait()"));  // …the scene's gripper
    QCOMPARE(left.gripper_close, std::optional<std::string>("rq_close_and_wait()"));
    const nesy::exec::UrEndpoint& right = ur.arms.at("right");
    QCOMPARE(right.host, std::string("10.0.0.2"));
    QVERIFY(!right.gripper_open);  // unset: the dispatcher's UrScriptSettings snippet
    QCOMPARE(right.gripper_close, std::optional<std::string>("set_tool_digital_out(0, True)"));
    // An endpoint's own snippet is kept; the one it lacks still comes from the scene.
    ur.arms["left"] = nesy::exec::UrEndpoint{"127.0.0.1", 41000, 41001, std::nullopt, "my_close()"};
    nesy::pipeline::add_scene_controllers(ur, cell);
    QCOMPARE(ur.arms.at("left").gripper_close, std::optional<std::string>("my_close()"));
    QCOMPARE(ur.arms.at("left").gripper_open, std::optional<std::string>("rq_open_and_wait()"));
  }

  void settingsBeatTheSceneAndTheSceneFillsTheGaps() {
    nesy::world::Cell cell = nesy::world::default_cell();
    QCOMPARE(cell.arms.size(), std::size_t{2});
    cell.arms[0].controller = nesy::world::ArmController{"10.0.0.1", 30102, 30104};  // left
    cell.arms[1].controller = nesy::world::ArmController{"10.0.0.2", 30202, 30204};  // right
    nesy::pipeline::PipelineSettings::UrCell ur;
    ur.arms["left"] = nesy::exec::UrEndpoint{"127.0.0.1", 41000, 41001};  // the settings'
    nesy::pipeline::add_scene_controllers(ur, cell);
    QCOMPARE(ur.arms.size(), std::size_t{2});
    QCOMPARE(ur.arms.at("left").host, std::string("127.0.0.1"));  // the settings win
    QCOMPARE(ur.arms.at("left").script_port, 41000);
    QCOMPARE(ur.arms.at("left").rtde_port, 41001);
    QCOMPARE(ur.arms.at("right").host, std::string("10.0.0.2"));  // the scene fills the gap
    QCOMPARE(ur.arms.at("right").script_port, 30202);
    QCOMPARE(ur.arms.at("right").rtde_port, 30204);
    QVERIFY(nesy::pipeline::arms_without_controller(ur, cell).empty());
    // Called again (before another dispatch), nothing changes.
    nesy::pipeline::add_scene_controllers(ur, cell);
    QCOMPARE(ur.arms.at("left").host, std::string("127.0.0.1"));
    QCOMPARE(ur.arms.size(), std::size_t{2});
  }

  void anArmWithNeitherIsReported() {
    nesy::world::Cell cell = nesy::world::default_cell();  // no arm names a controller
    nesy::pipeline::PipelineSettings::UrCell ur;
    QCOMPARE(nesy::pipeline::arms_without_controller(ur, cell), (std::vector<std::string>{"left", "right"}));
    cell.arms[1].controller = nesy::world::ArmController{"ur-right.cell.local", 30002, 30004};
    nesy::pipeline::add_scene_controllers(ur, cell);
    QCOMPARE(nesy::pipeline::arms_without_controller(ur, cell), (std::vector<std::string>{"left"}));
    QCOMPARE(ur.arms.at("right").host, std::string("ur-right.cell.local"));
    ur.arms["left"] = nesy::exec::UrEndpoint{"127.0.0.1", 41000, 41001};
    QVERIFY(nesy::pipeline::arms_without_controller(ur, cell).empty());
  }
};

QTEST_APPLESS_MAIN(TstPipelineParts)
#include "tst_pipeline_parts.moc"
