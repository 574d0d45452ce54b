// `nesyplan llm` as README "Command line" promises it, run as a process against a real HTTP server
// on 127.0.0.1: the reply and its usage on stdout, errors as one line on stderr with exit 1,
// cassettes recorded and replayed without the server.

#include <QByteArray>
#include <QtTest>
#include <algorithm>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "support/cli_test_helpers.h"
#include "support/http_test_server.h"
#include "support/run_process.h"

using nesy::test::cli_path;
using nesy::test::HttpTestServer;
using nesy::test::run_process;
using nlohmann::json;

namespace {

constexpr const char* kKeyEnv = "NESY_TEST_LLM_KEY";
constexpr const char* kKey = "sk-test-cli-SECRET-5150";

std::vector<std::string> llm_command(const HttpTestServer& server, std::vector<std::string> extra) {
  std::vector<std::string> args = {cli_path(), "llm",        "--base-url",    server.base_url(),
                                   "--model",  "test-model", "--api-key-env", kKeyEnv};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::size_t line_count(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace

class TestLlmCli : public QObject {
  Q_OBJECT

  nesy::test::TempFiles files_;

 private slots:
  void initTestCase() {
    // Inherited by the CLI processes: 127.0.0.1 never goes through a proxy.
    qputenv("no_proxy", "127.0.0.1,localhost");
    qputenv("NO_PROXY", "127.0.0.1,localhost");
    qputenv(kKeyEnv, kKey);
  }

  void printsTheReplyThenUsageAndLatency() {
    HttpTestServer server;
    server.push(nesy::test::chat_reply("Three blocks: red, green, blue."));
    const auto r = run_process(llm_command(server, {"--system", "Be brief.", "What is on the table?"}));
    QVERIFY2(r.exit_code == 0, r.err.c_str());
    QVERIFY2(r.out.rfind("Three blocks: red, green, blue.\n", 0) == 0, r.out.c_str());
    QVERIFY2(contains(r.out, "18 tokens (11 prompt + 7 completion)"), r.out.c_str());
    QVERIFY2(contains(r.out, " s, test-model via http"), r.out.c_str());
    QVERIFY2(contains(r.out, "finish_reason stop"), r.out.c_str());

    QCOMPARE(server.request_count(), std::size_t{1});
    const auto sent = server.requests()[0];
    QCOMPARE(sent.header("Authorization").value_or(""), std::string("Bearer ") + kKey);
    const json body = json::parse(sent.body);
    QCOMPARE(body["messages"][0], json({{"role", "system"}, {"content", "Be brief."}}));
    QCOMPARE(body["messages"][1], json({{"role", "user"}, {"content", "What is on the table?"}}));
  }

  void aReplyCannotDriveTheTerminal() {
    // issue 21 item 11: ESC [2J clears the screen, BEL rings, C1 CSI (U+009B) starts a
    // sequence as ESC [ does, CR overwrites the line. Shown as '?'; UTF-8 text stays.
    HttpTestServer server;
    server.push(nesy::test::chat_reply("red\x1b[2J\x07 block\xc2\x9b" "31m\r done, 파랑"));
    const auto r = run_process(llm_command(server, {"--no-stream", "What is on the table?"}));
    QVERIFY2(r.exit_code == 0, r.err.c_str());
    QVERIFY2(r.out.rfind("red?[2J? block?31m? done, 파랑\n", 0) == 0, r.out.c_str());
    for (const char c : r.out) QVERIFY2(c == '\n' || static_cast<unsigned char>(c) >= 0x20, r.out.c_str());
  }

  void attachesImages() {
    HttpTestServer server;
    server.push(nesy::test::chat_reply("a red block"));
    const std::string png = std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16) + std::string(300, '\xfe');
    const std::string image = files_.write("scene.png", png);
    QVERIFY(run_process(llm_command(server, {"--image", image, "Describe the scene."})).exit_code == 0);
    const json content = json::parse(server.requests().at(0).body)["messages"][0]["content"];
    QCOMPARE(content[0]["text"], json("Describe the scene."));
    const std::string url = content[1]["image_url"]["url"];
    const std::string prefix = "data:image/png;base64,";
    QVERIFY2(url.rfind(prefix, 0) == 0, url.substr(0, 40).c_str());
    QVERIFY(QByteArray::fromBase64(QByteArray::fromStdString(url.substr(prefix.size()))).toStdString() == png);
  }

  void anErrorIsOneLineOnStderrAndExitOne() {
    HttpTestServer server;
    server.push(nesy::test::error_reply(401, "Incorrect API key provided."));
    const auto r = run_process(llm_command(server, {"hi"}));
    QCOMPARE(r.exit_code, 1);
    QVERIFY2(r.out.empty(), r.out.c_str());
    QCOMPARE(line_count(r.err), std::size_t{1});
    QVERIFY2(r.err.rfind("nesyplan llm: error: llm.transport: HTTP 401", 0) == 0, r.err.c_str());
    QVERIFY2(contains(r.err, "Incorrect API key provided."), r.err.c_str());
    QVERIFY2(!contains(r.err, kKey), r.err.c_str());

    const auto missing = run_process(llm_command(server, {"--image", files_.path("none.png"), "hi"}));
    QCOMPARE(missing.exit_code, 1);
    QCOMPARE(line_count(missing.err), std::size_t{1});
    QVERIFY2(contains(missing.err, "cannot read image"), missing.err.c_str());
  }

  void jsonPrintsOneObject() {
    HttpTestServer server;
    server.push(nesy::test::chat_reply("{\"ok\": true}", "length"));
    server.push(nesy::test::error_reply(400, "max_tokens is too large"));
    const auto ok = run_process(llm_command(server, {"--json", "--json-mode", "hi"}));
    QCOMPARE(ok.exit_code, 0);
    const json reply = json::parse(ok.out);
    QCOMPARE(reply["text"], json("{\"ok\": true}"));
    QCOMPARE(reply["finish_reason"], json("length"));
    QCOMPARE(reply["usage"]["completion_tokens"], json(7));
    QCOMPARE(json::parse(server.requests().at(0).body)["response_format"]["type"], json("json_object"));

    const auto bad = run_process(llm_command(server, {"--json", "hi"}));
    QCOMPARE(bad.exit_code, 1);
    const json error = json::parse(bad.out)["error"];
    QCOMPARE(error["code"], json("llm.transport"));
    QCOMPARE(error["http_status"], json(400));
    QVERIFY(contains(error["message"].get<std::string>(), "max_tokens is too large"));
  }

  void recordsThenReplaysWithoutTheServer() {
    const std::string cassette = files_.path("cli.cassette.json");
    std::string recorded_out;
    {
      HttpTestServer server;
      server.push(nesy::test::chat_reply("recorded answer"));
      const auto r = run_process(llm_command(server, {"--record", cassette, "What is on the table?"}));
      QVERIFY2(r.exit_code == 0, r.err.c_str());
      recorded_out = r.out;
    }
    // No server any more; the cassette was recorded with --model test-model, and replay
    // takes the model from it.
    const auto r = run_process({cli_path(), "llm", "--llm", "replay:" + cassette, "What is on the table?"});
    QVERIFY2(r.exit_code == 0, r.err.c_str());
    QVERIFY2(r.out.rfind("recorded answer\n", 0) == 0, r.out.c_str());
    QVERIFY2(contains(r.out, "via replay"), r.out.c_str());

    const auto miss = run_process({cli_path(), "llm", "--llm", "replay:" + cassette, "Something else?"});
    QCOMPARE(miss.exit_code, 1);
    QCOMPARE(line_count(miss.err), std::size_t{1});
    QVERIFY2(contains(miss.err, "llm.format: no recorded reply in cassette"), miss.err.c_str());

    std::ifstream in(cassette);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    QVERIFY(contains(text, "recorded answer"));
    QVERIFY(!contains(text, kKey));
  }

  void badBackendAndUsage() {
    const auto unknown = run_process({cli_path(), "llm", "--llm", "gpt", "hi"});
    QCOMPARE(unknown.exit_code, 1);
    QVERIFY2(contains(unknown.err, "unknown backend 'gpt'"), unknown.err.c_str());
    QCOMPARE(run_process({cli_path(), "llm"}).exit_code, 2);  // no PROMPT

    // The simulator answers only pipeline requests that carry a scene; a bare prompt is refused
    // in one line, not answered with something made up.
    const auto sim = run_process({cli_path(), "llm", "--llm", "sim", "hi"});
    QCOMPARE(sim.exit_code, 1);
    QCOMPARE(line_count(sim.err), std::size_t{1});
    QVERIFY2(contains(sim.err, "simulated backend"), sim.err.c_str());
  }

  // With a scene, the simulator answers a stage from its ground truth, marked simulated.
  void simulatorAnswersFromAScene() {
    const std::string scene = std::string(NESY_RESOURCE_DIR) + "/scenes/stack.scene.json";
    const auto describe = run_process({cli_path(), "llm", "--llm", "sim", "--scene", scene, "What is on the table?"});
    QCOMPARE(describe.exit_code, 0);
    QVERIFY2(contains(describe.out, "The red block is on the green block.") && contains(describe.out, "(simulated)"),
             describe.out.c_str());
    const auto formulate = run_process({cli_path(), "llm", "--llm", "sim", "--scene", scene, "--purpose", "formulate",
                                        "--goal", "put blue on green on red on t6", "--json", "Write the problem"});
    QCOMPARE(formulate.exit_code, 0);
    QVERIFY2(contains(formulate.out, "(on-table red t6)") && contains(formulate.out, "\"simulated\":true"),
             formulate.out.c_str());
    // Any other wording of a goal is read against the scene…
    const auto free_form = run_process({cli_path(), "llm", "--llm", "sim", "--scene", scene, "--purpose", "formulate",
                                        "--goal", "please flip the tower upside down", "x"});
    QCOMPARE(free_form.exit_code, 0);
    QVERIFY2(contains(free_form.out, "(on-table blue t2)"), free_form.out.c_str());
    // …and one it cannot read is an error in one line, naming the word and goals it reads.
    const auto unknown = run_process({cli_path(), "llm", "--llm", "sim", "--scene", scene, "--purpose", "formulate",
                                      "--goal", "make a pyramid", "x"});
    QCOMPARE(unknown.exit_code, 1);
    QCOMPARE(line_count(unknown.err), std::size_t{1});
    QVERIFY2(contains(unknown.err, "llm.not-understood") && contains(unknown.err, "'pyramid'") &&
                 contains(unknown.err, "reverse the tower"),
             unknown.err.c_str());
    const auto missing = run_process({cli_path(), "llm", "--llm", "sim", "--scene", "/nonexistent.scene.json", "x"});
    QCOMPARE(missing.exit_code, 1);
    QCOMPARE(line_count(missing.err), std::size_t{1});
  }
};

QTEST_GUILESS_MAIN(TestLlmCli)
#include "tst_llm_cli.moc"
