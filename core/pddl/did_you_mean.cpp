#include "pddl/did_you_mean.h"

#include <algorithm>
#include <limits>

namespace nesy::pddl {
namespace {

std::string normalized(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (c == '-' || c == '_' || c == ' ') continue;
    out += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  }
  return out;
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Optimal string alignment (Levenshtein plus adjacent transpositions), three rows.
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::size_t> prev2(m + 1), prev(m + 1), cur(m + 1);
  for (std::size_t j = 0; j <= m; ++j) prev[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) cur[j] = std::min(cur[j], prev2[j - 2] + 1);
    }
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return prev[m];
}

std::string closest_name(std::string_view name, const std::vector<std::string_view>& candidates) {
  const std::string key = normalized(name);
  std::string_view best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (std::string_view c : candidates) {
    if (c == name) continue;
    const std::size_t d = edit_distance(key, normalized(c));
    if (d < best_distance || (d == best_distance && c < best)) {
      best_distance = d;
      best = c;
    }
  }
  // Allow one edit per three characters: 'blok' → 'block', but not 'on' → 'in'.
  const std::size_t allowed = std::max<std::size_t>(1, key.size() / 3);
  if (!best.empty() && best_distance <= allowed && !(best_distance > 0 && key.size() <= 2)) return std::string(best);
  // Failing that, a name that is another one with something added or cut off, as LLMs
  // write them: 'red_block' for 'red', 'pick_up' for 'pick_up_object'. The shorter side must
  // have three characters, so 't1' never stands for 't10'; the closest in length wins.
  std::string_view affixed;
  std::size_t affixed_gap = std::numeric_limits<std::size_t>::max();
  for (std::string_view c : candidates) {
    if (c == name) continue;
    const std::string other = normalized(c);
    const std::string& shorter = other.size() < key.size() ? other : key;
    const std::string& longer = other.size() < key.size() ? key : other;
    if (shorter.size() < 3 || shorter == longer) continue;
    if (longer.compare(0, shorter.size(), shorter) != 0 &&
        longer.compare(longer.size() - shorter.size(), shorter.size(), shorter) != 0)
      continue;
    const std::size_t gap = longer.size() - shorter.size();
    if (gap < affixed_gap || (gap == affixed_gap && c < affixed)) {
      affixed_gap = gap;
      affixed = c;
    }
  }
  return std::string(affixed);
}

std::string did_you_mean(std::string_view name, const std::vector<std::string_view>& candidates) {
  const std::string best = closest_name(name, candidates);
  return best.empty() ? std::string() : "did you mean '" + best + "'?";
}

}  // namespace nesy::pddl
