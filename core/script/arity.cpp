#include "script/arity.h"

#include <fmt/format.h>

#include <algorithm>

namespace nesy::script {

namespace {

std::string plural(std::size_t n, std::string_view word) {
  return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}

std::string_view number_word(int n) {
  static constexpr std::string_view kWords[] = {"no", "one", "two", "three"};
  return n >= 0 && n < 4 ? kWords[n] : "several";
}

// "'a'", "'a' and 'b'", "'a', 'b', and 'c'": CPython's list of missing parameters.
std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += names.size() == 2 ? " and " : (i + 1 == names.size() ? ", and " : ", ");
    out += "'" + names[i] + "'";
  }
  return out;
}

}  // namespace

std::optional<std::string> arity_error(std::string_view name, const Signature& sig, std::size_t positional,
                                       const std::vector<std::string>& keywords) {
  using Style = Signature::Style;
  for (const std::string& k : keywords) {
    const bool named_param =
        sig.style == Style::Named && std::find(sig.params.begin(), sig.params.end(), k) != sig.params.end();
    if (!named_param && std::find(sig.keywords.begin(), sig.keywords.end(), k) == sig.keywords.end()) {
      if (sig.keywords.empty() && sig.style != Style::Named)
        return fmt::format("{}() takes no keyword arguments", name);
      return fmt::format("{}() got an unexpected keyword argument '{}'", name, k);
    }
  }
  const auto given = static_cast<int>(positional);
  switch (sig.style) {
    case Style::Any:
      return std::nullopt;
    case Style::Exactly:
      if (given == sig.min) return std::nullopt;
      return fmt::format("{}() takes exactly {} argument{} ({} given)", name, number_word(sig.min),
                         sig.min == 1 ? "" : "s", given);
    case Style::AtMost:
      if (given > sig.max)
        return fmt::format("{}() takes at most {} ({} given)", name, plural(sig.max, "argument"), given);
      if (given < sig.min) {
        return fmt::format("{}() missing required argument '{}' (pos {})", name,
                           sig.params.empty() ? "number" : sig.params[0], given + 1);
      }
      return std::nullopt;
    case Style::Expected:
      if (given < sig.min)
        return fmt::format("{} expected at least {}, got {}", name, plural(sig.min, "argument"), given);
      if (sig.max >= 0 && given > sig.max) {
        return fmt::format("{} expected at most {}, got {}", name, plural(sig.max, "argument"), given);
      }
      return std::nullopt;
    case Style::Named: {
      const std::size_t n = sig.params.size();
      if (positional > n) {
        return fmt::format("{}() takes {} positional argument{} but {} {} given", name, n, n == 1 ? "" : "s",
                           positional, positional == 1 ? "was" : "were");
      }
      std::vector<std::string> missing;
      for (std::size_t i = positional; i < n; ++i) {
        if (std::find(keywords.begin(), keywords.end(), sig.params[i]) == keywords.end())
          missing.push_back(sig.params[i]);
      }
      for (std::size_t i = 0; i < positional; ++i) {
        if (std::find(keywords.begin(), keywords.end(), sig.params[i]) != keywords.end()) {
          return fmt::format("{}() got multiple values for argument '{}'", name, sig.params[i]);
        }
      }
      if (!missing.empty()) {
        return fmt::format("{}() missing {} required positional argument{}: {}", name, missing.size(),
                           missing.size() == 1 ? "" : "s", quoted_list(missing));
      }
      return std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace nesy::script
