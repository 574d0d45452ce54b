// Token and cost accounting: prices per model from settings, per attempt and per session,
// and a model without a price is "unknown", never free.

#include <QtTest>

#include "llm/accounting.h"

using namespace nesy::llm;

namespace {

Response reply(const std::string& model, int in, int out) {
  Response r;
  r.model = model;
  r.backend = "http";
  r.usage = {in, out};
  return r;
}

PriceTable prices() {
  std::string error;
  const auto t = PriceTable::from_json(
      nlohmann::json::parse(R"({"gpt-4-turbo": {"input_per_million": 10, "output_per_million": 30}})"), error);
  if (!t) qFatal("%s", error.c_str());
  return *t;
}

}  // namespace

class TestLlmAccounting : public QObject {
  Q_OBJECT

 private slots:
  void pricedAttempt() {
    const AttemptCost c = cost_of(prices(), reply("gpt-4-turbo", 1000, 500));
    QVERIFY(c.usd.has_value());
    QCOMPARE(*c.usd, (10.0 * 1000 + 30.0 * 500) / 1e6);
    QCOMPARE(c.usage.total(), 1500);
  }

  void unknownModelCountsTokensButHasNoCost() {
    Account account(prices());
    account.add(reply("gpt-4-turbo", 1000, 500));
    const AttemptCost& c = account.add(reply("my-local-llama", 2000, 100));
    QVERIFY(!c.usd.has_value());
    QCOMPARE(account.total_usage().prompt_tokens, 3000);
    QCOMPARE(account.total_usage().completion_tokens, 600);
    QVERIFY(!account.total_usd().has_value());
    QCOMPARE(account.unpriced_attempts(), std::size_t{1});
    QCOMPARE(account.priced_usd(), 0.025);
    QCOMPARE(account.summary(), std::string("2 attempts, 3,600 tokens (3,000 in, 600 out), cost unknown (no price for "
                                            "'my-local-llama'; $0.0250 for the rest)"));
    QCOMPARE(format_usd(account.total_usd()), std::string("unknown"));
  }

  void sessionTotal() {
    Account account(prices());
    for (int i = 0; i < 3; ++i) account.add(reply("gpt-4-turbo", 1000, 100));
    QCOMPARE(account.attempts().size(), std::size_t{3});
    QVERIFY(account.total_usd().has_value());
    QVERIFY(std::abs(*account.total_usd() - 0.039) < 1e-12);
    QCOMPARE(account.summary(), std::string("3 attempts, 3,300 tokens (3,000 in, 300 out), $0.0390"));
  }

  void datedModelNamesAreNotGuessed() {
    QVERIFY(!cost_of(prices(), reply("gpt-4-turbo-2024-04-09", 10, 10)).usd.has_value());
  }

  void theSimulatorIsFree() {
    Response r = reply("nesyplan-sim", 800, 200);
    r.backend = "sim";
    Account account;  // default prices
    QCOMPARE(account.add(r).usd, std::optional<double>(0.0));
    QCOMPARE(account.summary(), std::string("1 attempt, 1,000 tokens (800 in, 200 out), $0.0000"));
  }

  void badSettingsNameTheKey_data() {
    QTest::addColumn<QString>("json");
    QTest::addColumn<QString>("error");
    QTest::newRow("not an object") << "[1]"
                                   << "llm.prices: expected an object of models";
    QTest::newRow("entry") << R"({"m": 3})"
                           << "llm.prices.m: expected {";
    QTest::newRow("key") << R"({"m": {"input": 1, "output_per_million": 2}})"
                         << "llm.prices.m.input: unknown key";
    QTest::newRow("negative") << R"({"m": {"input_per_million": -1, "output_per_million": 2}})"
                              << "llm.prices.m.input_per_million: expected a price";
    QTest::newRow("string") << R"({"m": {"input_per_million": "1", "output_per_million": 2}})"
                            << "llm.prices.m.input_per_million: expected a price";
    QTest::newRow("missing") << R"({"m": {"input_per_million": 1}})"
                             << "llm.prices.m: both";
  }

  void badSettingsNameTheKey() {
    QFETCH(QString, json);
    QFETCH(QString, error);
    std::string message;
    QVERIFY(!PriceTable::from_json(nlohmann::json::parse(json.toStdString()), message).has_value());
    QVERIFY2(message.rfind(error.toStdString(), 0) == 0, message.c_str());
  }

  void formatting() {
    QCOMPARE(format_usd(0.0123), std::string("$0.0123"));
    QCOMPARE(format_usd(0.000015), std::string("$0.000015"));
    QCOMPARE(format_tokens(1234567), std::string("1,234,567"));
    QCOMPARE(format_tokens(999), std::string("999"));
  }
};

QTEST_APPLESS_MAIN(TestLlmAccounting)
#include "tst_llm_accounting.moc"
