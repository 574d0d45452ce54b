#pragma once

// Tokens and money per attempt and per session. Prices come from settings, per model and
// per million input / output tokens, because they change more often than releases do.
// A model without a price still has its tokens counted, and its cost is "unknown" — never
// 0, which would read as "free" in a benchmark table.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "llm/chat.h"

namespace nesy::llm {

struct ModelPrice {
  double input_per_million = 0;   // USD per 1,000,000 prompt tokens
  double output_per_million = 0;  // USD per 1,000,000 completion tokens
  friend bool operator==(const ModelPrice&, const ModelPrice&) = default;
};

class PriceTable {
 public:
  // Only the simulated backend's model, which costs nothing.
  static PriceTable defaults();
  // Settings' `llm.prices`: {"MODEL": {"input_per_million": N, "output_per_million": N}, ...}.
  // Models are matched exactly: "gpt-4-turbo-2024-04-09" is not "gpt-4-turbo" (servers
  // report dated names; list both if both appear). `error` names the bad key.
  static std::optional<PriceTable> from_json(const nlohmann::json& prices, std::string& error);

  void set(std::string model, ModelPrice price) { prices_[std::move(model)] = price; }
  [[nodiscard]] const ModelPrice* find(std::string_view model) const;

 private:
  std::map<std::string, ModelPrice, std::less<>> prices_;
};

struct AttemptCost {
  std::string model;
  std::string backend;
  Usage usage;
  std::optional<double> usd;  // nullopt: no price for the model, or no usage reported
};

[[nodiscard]] AttemptCost cost_of(const PriceTable& prices, const Response& response);

// The attempts of one session, in order.
class Account {
 public:
  explicit Account(PriceTable prices = PriceTable::defaults()) : prices_(std::move(prices)) {}

  const AttemptCost& add(const Response& response);

  [[nodiscard]] const std::vector<AttemptCost>& attempts() const { return attempts_; }
  [[nodiscard]] Usage total_usage() const;
  // nullopt as soon as one attempt has no price: a partial sum is not the session's cost.
  [[nodiscard]] std::optional<double> total_usd() const;
  [[nodiscard]] double priced_usd() const;                // the sum over the attempts that have a price
  [[nodiscard]] std::size_t unpriced_attempts() const;    // no price, or no usage reported
  [[nodiscard]] std::size_t unreported_attempts() const;  // the server reported no usage
  // "3 attempts, 1,204 tokens (900 in, 304 out, of which 256 reasoning), $0.0123" or
  // "..., cost unknown (no price for 'my-model'; $0.0100 for the rest)"; attempts whose
  // server reported no usage are counted apart ("and 1 attempt of unknown tokens").
  [[nodiscard]] std::string summary() const;

 private:
  PriceTable prices_;
  std::vector<AttemptCost> attempts_;
};

// "$0.0123" (6 decimals below a cent), or "unknown".
[[nodiscard]] std::string format_usd(std::optional<double> usd);
// 1204 → "1,204".
[[nodiscard]] std::string format_tokens(long long tokens);

}  // namespace nesy::llm
