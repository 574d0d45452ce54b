// The shared pipeline builder (issue 9): a PartsSpec's checks and their located errors,
// controller addresses, and the sim, http and replay parts built from a spec.
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>

#include "llm/cassette.h"
#include "pipeline/pipeline_parts.h"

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
    QTest::newRow("numeric with a letter") << "10.0.0.x:30002" << false;
    QTest::newRow("octet too large") << "10.0.0.256:30002" << false;
    QTest::newRow("three octets") << "10.0.0:30002" << false;
    QTest::newRow("no port") << "10.0.0.5" << false;
    QTest::newRow("port 0") << "10.0.0.5:0" << false;
    QTest::newRow("port too large") << "10.0.0.5:65536" << false;
    QTest::newRow("port not a number") << "10.0.0.5:ur" << false;
    QTest::newRow("empty host") << ":30002" << false;
    QTest::newRow("space") << "ur left:30002" << false;
    QTest::newRow("hyphen at the end") << "ur-:30002" << false;
    QTest::newRow("unbracketed ipv6") << "fe80::1:30002" << false;
  }

  void controllerAddresses() {
    QFETCH(QString, text);
    QFETCH(bool, valid);
    const auto parsed = nesy::pipeline::parse_controller_address(text.toStdString());
    QCOMPARE(parsed.has_value(), valid);
    if (parsed && text == "192.168.1.10:30002") {
      QCOMPARE(parsed->host, std::string("192.168.1.10"));
      QCOMPARE(parsed->port, 30002);
    }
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
    for (const char* field :
         {"camera", "base_url", "planner_options", "detector_url", "left_controller", "right_controller"}) {
      QVERIFY2(has_field(errors, field), field);
    }
    QVERIFY(!has_field(errors, "llm"));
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
    s.max_replans = 2;
    s.camera = "640x360";
    s.planner = "gbfs";
    s.planner_options = {{"heuristic", "ff"}};
    s.closed_loop = false;
    const auto built = build_pipeline_parts(s);
    QVERIFY2(built.ok(), built.error.located().c_str());
    QVERIFY(built.input.llm != nullptr && built.input.robot != nullptr);
    QCOMPARE(built.input.llm->name(), std::string("sim"));
    QCOMPARE(built.backend.sim.seed, std::uint64_t{7});
    QCOMPARE(built.input.settings.max_replans, 2);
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
    s.right_controller = "[fe80::1]:30012";
    QVERIFY(check_parts_spec(s).empty());
    QVERIFY(nesy::pipeline::unsupported_parts(s).empty());
    // The UR executor: each arm's controller, its script port as given, RTDE at 30004.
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
    QCOMPARE(cell->dispatch.script.speed_scaling, 0.25);  // the safety gate's default
    s.executor = "sim";
    QVERIFY(!build_pipeline_parts(s).input.settings.ur_cell.has_value());
    s.detector = "http";
    QCOMPARE(build_pipeline_parts(s).error.field, std::string("detector"));
  }
};

QTEST_APPLESS_MAIN(TstPipelineParts)
#include "tst_pipeline_parts.moc"
