#include "pddl/did_you_mean.h"

#include <algorithm>
#include <limits>
#include <optional>

namespace nesy::pddl {
namespace {

// `s` without '-', '_', ' ' and in lower case, or nothing once that is longer than
// kMaxSuggestedNameLength (it stops reading there, except over separators).
std::optional<std::string> normalized(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '-' || c == '_' || c == ' ') continue;
    if (out.size() == kMaxSuggestedNameLength) return std::nullopt;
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

std::size_t bounded_edit_distance(std::string_view a, std::string_view b, std::size_t limit) {
  const std::size_t n = a.size(), m = b.size();
  const std::size_t k = std::min(limit, std::max(n, m));  // the distance is at most max(n, m)
  const std::size_t over = k + 1;                         // "more than the limit"; cells are capped at it
  if ((n > m ? n - m : m - n) > k) return over;
  // Cells with |i - j| > k cost more than k on any alignment through them, so each row
  // computes only j in [i-k, i+k]; the cell just right of a row's band is kept at `over`
  // because the next row reads it from above.
  std::vector<std::size_t> prev2(m + 2, over), prev(m + 2, over), cur(m + 2, over);
  for (std::size_t j = 0; j <= std::min(m, k); ++j) prev[j] = j;
  std::size_t prev_min = 0;
  for (std::size_t i = 1; i <= n; ++i) {
    const std::size_t lo = i > k ? i - k : 1;
    const std::size_t hi = std::min(m, i + k);
    cur[lo - 1] = lo == 1 ? std::min(i, over) : over;
    std::size_t row_min = cur[lo - 1];
    for (std::size_t j = lo; j <= hi; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      std::size_t v = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) v = std::min(v, prev2[j - 2] + 1);
      cur[j] = std::min(v, over);
      row_min = std::min(row_min, cur[j]);
    }
    if (hi + 1 <= m) cur[hi + 1] = over;
    // Every later cell is reached through this row or, by a transposition, from the one
    // before; once both are over the limit, so is the result.
    if (row_min >= over && prev_min >= over) return over;
    prev_min = row_min;
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return std::min(prev[m], over);
}

std::string closest_name(std::string_view name, const std::vector<std::string_view>& candidates) {
  const std::optional<std::string> key_or = normalized(name);
  if (!key_or) return {};
  const std::string& key = *key_or;
  std::vector<std::optional<std::string>> others;
  others.reserve(candidates.size());
  for (std::string_view c : candidates) others.push_back(c == name ? std::nullopt : normalized(c));
  // Allow one edit per three characters: 'blok' → 'block', but not 'on' → 'in'.
  const std::size_t allowed = std::max<std::size_t>(1, key.size() / 3);
  std::string_view best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (!others[i]) continue;
    // Only a distance within the allowance can be suggested, and only one no worse than
    // the best so far can win: anything over that bound is not computed.
    const std::size_t bound = std::min(allowed, best_distance);
    const std::size_t d = bounded_edit_distance(key, *others[i], bound);
    if (d > bound) continue;
    const std::string_view c = candidates[i];
    if (d < best_distance || (d == best_distance && c < best)) {
      best_distance = d;
      best = c;
    }
  }
  if (!best.empty() && best_distance <= allowed && !(best_distance > 0 && key.size() <= 2)) return std::string(best);
  // Failing that, a name that is another one with something added or cut off, as LLMs
  // write them: 'red_block' for 'red', 'pick_up' for 'pick_up_object'. The shorter side must
  // have three characters, so 't1' never stands for 't10'; the closest in length wins.
  std::string_view affixed;
  std::size_t affixed_gap = std::numeric_limits<std::size_t>::max();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (!others[i]) continue;
    const std::string& other = *others[i];
    const std::string_view c = candidates[i];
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
