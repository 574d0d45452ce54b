#pragma once

// One-letter typos in the operator's goal, for the simulated LLM's goal reader
// (llm/sim_goal_reader.h; docs/llm-simulator.md, "Typos"). A word the reader does not know
// is read as the one word of its vocabulary a single slip away — a letter dropped, doubled
// or added, changed, or two neighbours swapped ("gren", "bluee", "redd", "alphabeticaly") —
// because that is what a person typing fast does and what a model would read through. It
// is not corrected, and the goal is refused naming it, when that guess could be wrong:
//   - the word is an English word in its own right ("read", "greed", "light", "lower"):
//     the operator may have meant it, and it would be read as something else;
//   - two vocabulary words are a slip away ("gre": green or grey), or a negation is one
//     ("nto": not or onto) — dropping a "not" would invert the goal;
//   - the word is short (both it and the correction under four letters: "rde", "bed"),
//     where one letter is too much of the word to be sure;
//   - it is a single letter or a section id (t7): those are names, not words.
// Internal to the reader.

#include <string>
#include <string_view>
#include <vector>

namespace nesy::llm::detail {

struct TypoGuess {
  std::string word;  // the vocabulary word it is read as; "" when it is not corrected
  // When not corrected although words are a slip away: "did you mean 'green' or 'grey'?"
  std::string hint;
};

// `vocabulary`: every word the reader gives a meaning to (or skips as courtesy);
// `negations`: words it refuses, which a slip must never turn into or away from;
// `unlikely`: words that lose to any other word a slip away — the colours no block in the
// scene has ("gren" is green, not grey, where there is a green block and no grey one);
// `synonyms`: groups of words read alike, so that a slip between two of one group is no
// doubt ("alphabeticaly": alphabetical or alphabetically).
[[nodiscard]] TypoGuess correct_typo(std::string_view word, const std::vector<std::string_view>& vocabulary,
                                     const std::vector<std::string_view>& negations,
                                     const std::vector<std::string_view>& unlikely,
                                     const std::vector<const std::vector<std::string_view>*>& synonyms);

// Two words typed without the space between them ("redblock", "intothe"): the one way to
// split `word` into two vocabulary words, one of them an `anchor` (a colour, a block or
// basket noun, "the"); empty when there is none or more than one, or the word is English.
[[nodiscard]] std::vector<std::string> split_compound(std::string_view word,
                                                      const std::vector<std::string_view>& vocabulary,
                                                      const std::vector<std::string_view>& anchors);

}  // namespace nesy::llm::detail
