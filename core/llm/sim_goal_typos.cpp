#include "llm/sim_goal_typos.h"

#include <algorithm>
#include <cctype>

#include "llm/sim_goal_english.h"

namespace nesy::llm::detail {

namespace {

// One slip: a letter added, dropped or changed, or two neighbouring letters swapped
// (Damerau's four kinds of typing error).
bool one_slip(std::string_view a, std::string_view b) {
  if (a == b) return false;
  if (a.size() == b.size()) {
    std::size_t first = 0;
    while (a[first] == b[first]) ++first;
    std::size_t last = a.size() - 1;
    while (a[last] == b[last]) --last;
    if (first == last) return true;                                          // changed
    return last == first + 1 && a[first] == b[last] && a[last] == b[first];  // swapped
  }
  if (a.size() < b.size()) std::swap(a, b);
  if (a.size() != b.size() + 1) return false;
  std::size_t i = 0;
  while (i < b.size() && a[i] == b[i]) ++i;
  return a.substr(i + 1) == b.substr(i);  // one letter of a dropped gives b
}

// Short words: one letter is too much of a three-letter word to be sure ("bed" for "red"),
// but two of its letters swapped are still all of it ("teh", "adn").
bool long_enough(std::string_view typed, std::string_view word) {
  if (typed.size() == 3 && word.size() == 3) {
    std::size_t first = 0;
    while (first < 3 && typed[first] == word[first]) ++first;
    return first < 2 && typed[first] == word[first + 1] && typed[first + 1] == word[first] &&
           typed.substr(first + 2) == word.substr(first + 2);
  }
  return std::min(typed.size(), word.size()) >= 3 && std::max(typed.size(), word.size()) >= 4;
}

bool letters_only(std::string_view w) {
  return std::all_of(w.begin(), w.end(), [](unsigned char c) { return std::isalpha(c) != 0; });
}

}  // namespace

TypoGuess correct_typo(std::string_view word, const std::vector<std::string_view>& vocabulary,
                       const std::vector<std::string_view>& negations, const std::vector<std::string_view>& unlikely,
                       const std::vector<const std::vector<std::string_view>*>& synonyms) {
  // A word of the vocabulary is no slip, even where the reader did not expect it.
  if (word.size() < 3 || !letters_only(word) || is_english_word(word) ||
      std::find(vocabulary.begin(), vocabulary.end(), word) != vocabulary.end())
    return {};
  const auto slips = [&](const std::vector<std::string_view>& words) {
    std::vector<std::string_view> out;
    for (std::string_view w : words)
      if (long_enough(word, w) && one_slip(word, w) && std::find(out.begin(), out.end(), w) == out.end())
        out.push_back(w);
    return out;
  };
  std::vector<std::string_view> near = slips(vocabulary);
  const auto is_unlikely = [&](std::string_view w) {
    return std::find(unlikely.begin(), unlikely.end(), w) != unlikely.end();
  };
  if (std::any_of(near.begin(), near.end(), [&](std::string_view w) { return !is_unlikely(w); }))
    std::erase_if(near, is_unlikely);
  const std::vector<std::string_view> negation = slips(negations);
  const auto one_meaning = [&] {
    return std::any_of(synonyms.begin(), synonyms.end(), [&](const std::vector<std::string_view>* group) {
      return std::all_of(near.begin(), near.end(), [&](std::string_view w) {
        return std::find(group->begin(), group->end(), w) != group->end();
      });
    });
  };
  if (near.size() > 1 && negation.empty() && one_meaning()) near.resize(1);
  if (near.size() == 1 && negation.empty()) return {std::string(near.front()), {}};
  std::vector<std::string_view> all = near;
  all.insert(all.end(), negation.begin(), negation.end());
  if (all.size() < 2) return {};
  std::string hint = "did you mean ";
  for (std::size_t i = 0; i < all.size(); ++i)
    hint += (i == 0 ? "'" : i + 1 == all.size() ? " or '" : ", '") + std::string(all[i]) + "'";
  return {{}, hint + "?"};
}

std::vector<std::string> split_compound(std::string_view word, const std::vector<std::string_view>& vocabulary,
                                        const std::vector<std::string_view>& anchors) {
  if (!letters_only(word) || is_english_word(word)) return {};
  const auto known = [](const std::vector<std::string_view>& list, std::string_view w) {
    return std::find(list.begin(), list.end(), w) != list.end();
  };
  std::vector<std::string> found;
  for (std::size_t cut = 2; cut + 2 <= word.size(); ++cut) {
    const std::string_view a = word.substr(0, cut), b = word.substr(cut);
    if (known(vocabulary, a) && known(vocabulary, b) && (known(anchors, a) || known(anchors, b))) {
      if (!found.empty()) return {};
      found = {std::string(a), std::string(b)};
    }
  }
  return found;
}

}  // namespace nesy::llm::detail
