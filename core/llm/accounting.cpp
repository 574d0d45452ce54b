#include "llm/accounting.h"

#include <fmt/format.h>

#include <cmath>
#include <set>

namespace nesy::llm {

PriceTable PriceTable::defaults() {
  PriceTable table;
  table.set("nesyplan-sim", ModelPrice{0, 0});
  return table;
}

std::optional<PriceTable> PriceTable::from_json(const nlohmann::json& prices, std::string& error) {
  if (!prices.is_object()) {
    error = "llm.prices: expected an object of models";
    return std::nullopt;
  }
  PriceTable table = defaults();
  for (const auto& [model, entry] : prices.items()) {
    const std::string where = "llm.prices." + model;
    if (!entry.is_object()) {
      error = where + ": expected {\"input_per_million\": N, \"output_per_million\": N}";
      return std::nullopt;
    }
    ModelPrice price;
    std::set<std::string> seen;
    for (const auto& [key, value] : entry.items()) {
      double* field = key == "input_per_million"    ? &price.input_per_million
                      : key == "output_per_million" ? &price.output_per_million
                                                    : nullptr;
      if (field == nullptr) {
        error = where + "." + key + ": unknown key (expected input_per_million, output_per_million)";
        return std::nullopt;
      }
      if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0) {
        error = where + "." + key + ": expected a price in USD per million tokens, a number >= 0";
        return std::nullopt;
      }
      *field = value.get<double>();
      seen.insert(key);
    }
    if (seen.size() != 2) {
      error = where + ": both input_per_million and output_per_million are needed";
      return std::nullopt;
    }
    table.set(model, price);
  }
  return table;
}

const ModelPrice* PriceTable::find(std::string_view model) const {
  const auto it = prices_.find(model);
  return it == prices_.end() ? nullptr : &it->second;
}

AttemptCost cost_of(const PriceTable& prices, const Response& response) {
  AttemptCost cost{response.model, response.backend, response.usage, std::nullopt};
  // Reasoning tokens are output tokens (OpenAI bills them so and counts them in
  // completion_tokens). Without usage the cost is as unknown as the tokens.
  if (!response.usage.reported) return cost;
  if (const ModelPrice* p = prices.find(response.model)) {
    cost.usd = (p->input_per_million * response.usage.prompt_tokens +
                p->output_per_million * response.usage.completion_tokens) /
               1e6;
  }
  return cost;
}

const AttemptCost& Account::add(const Response& response) {
  attempts_.push_back(cost_of(prices_, response));
  return attempts_.back();
}

Usage Account::total_usage() const {
  Usage total;
  for (const AttemptCost& a : attempts_) {
    total.prompt_tokens += a.usage.prompt_tokens;
    total.completion_tokens += a.usage.completion_tokens;
    total.reasoning_tokens += a.usage.reasoning_tokens;
    total.reported = total.reported && a.usage.reported;
  }
  return total;
}

std::optional<double> Account::total_usd() const {
  if (unpriced_attempts() > 0) return std::nullopt;
  return priced_usd();
}

double Account::priced_usd() const {
  double sum = 0;
  for (const AttemptCost& a : attempts_) sum += a.usd.value_or(0);
  return sum;
}

std::size_t Account::unpriced_attempts() const {
  std::size_t n = 0;
  for (const AttemptCost& a : attempts_) n += a.usd ? 0 : 1;
  return n;
}

std::size_t Account::unreported_attempts() const {
  std::size_t n = 0;
  for (const AttemptCost& a : attempts_) n += a.usage.reported ? 0 : 1;
  return n;
}

std::string Account::summary() const {
  const Usage u = total_usage();
  const std::size_t unreported = unreported_attempts();
  std::string out =
      fmt::format("{} attempt{}, {} tokens ({} in, {} out", attempts_.size(), attempts_.size() == 1 ? "" : "s",
                  format_tokens(u.total()), format_tokens(u.prompt_tokens), format_tokens(u.completion_tokens));
  if (u.reasoning_tokens > 0) out += fmt::format(", of which {} reasoning", format_tokens(u.reasoning_tokens));
  out += ")";
  if (unreported > 0) out += fmt::format(" and {} attempt{} of unknown tokens", unreported, unreported == 1 ? "" : "s");
  out += ", ";
  if (const auto total = total_usd()) return out + format_usd(total);
  std::set<std::string> unpriced;
  for (const AttemptCost& a : attempts_) {
    if (!a.usd && a.usage.reported) unpriced.insert("'" + a.model + "'");
  }
  std::string models;
  for (const std::string& m : unpriced) models += (models.empty() ? "" : ", ") + m;
  out += "cost unknown (";
  if (!models.empty()) out += "no price for " + models;
  if (unreported > 0) out += std::string(models.empty() ? "" : "; ") + "no usage reported";
  if (unpriced_attempts() < attempts_.size()) out += "; " + format_usd(priced_usd()) + " for the rest";
  return out + ")";
}

std::string format_usd(std::optional<double> usd) {
  if (!usd) return "unknown";
  return *usd >= 0.01 || *usd == 0 ? fmt::format("${:.4f}", *usd) : fmt::format("${:.6f}", *usd);
}

std::string format_tokens(long long tokens) {
  std::string digits = std::to_string(tokens < 0 ? -tokens : tokens);
  for (int i = static_cast<int>(digits.size()) - 3; i > 0; i -= 3) digits.insert(static_cast<std::size_t>(i), ",");
  return (tokens < 0 ? "-" : "") + digits;
}

}  // namespace nesy::llm
