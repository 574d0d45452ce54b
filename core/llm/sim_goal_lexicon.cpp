#include "llm/sim_goal_lexicon.h"

namespace nesy::llm::detail {

const std::vector<std::string_view>& vocabulary() {
  static const std::vector<std::string_view> all = [] {
    // Words the scanner reads only inside phrases ("upside down", "from the bottom up").
    const Words phrase_words = {
        "upside",   "bottom",   "top",       "base",        "between",      "followed",   "order",     "sequence",
        "same",     "where",    "stands",    "stood",       "after",        "then",       "from",      "well",
        "very",     "upward",   "upwards",   "downwards",   "distant",      "remote",     "most",      "swap",
        "exchange", "switch",   "trade",     "interchange", "reverse",      "reversed",   "backwards", "opposite",
        "invert",   "inverted", "flip",      "flipped",     "respectively", "everything", "these",     "those",
        "they",     "them",     "it",        "its",         "their",        "closest",    "nearest",   "closer",
        "nearer",   "farthest", "furthest",  "farther",     "further",      "letter",     "lettered",  "colour",
        "color",    "coloured", "colored",   "plain",       "whole",        "entire",     "current",   "existing",
        "complete", "topmost",  "uppermost", "highest",     "bottommost",   "lowest",     "lowermost", "counting",
        "inside",   "ontop",    "keeping",   "descending",  "standing",     "sitting",    "lying",     "sits",
        "thats",    "which",    "both"};
    std::vector<std::string_view> out;
    for (const Words* list : {&kArticles, &kFillers, &kBlockNouns, &kPluralNouns, &kBasketWords, &kSectionNouns,
                              &kOrdinals, &kNumbers, &kColours, &kOnWords, &kUnderWords, &kSeparatorWords, &kDirections,
                              &kPositionNouns, &kVerbs, &kStackWords, &kAlphabeticalWords, &phrase_words})
      for (std::string_view w : *list)
        if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
    return out;
  }();
  return all;
}

const std::vector<std::string_view>& negations() {
  return kNegations;
}

const std::vector<std::string_view>& colour_words() {
  return kColours;
}

const std::vector<std::string_view>& compound_anchors() {
  static const std::vector<std::string_view> all = [] {
    std::vector<std::string_view> out = {"the"};
    for (const Words* list : {&kColours, &kBlockNouns, &kPluralNouns, &kBasketWords})
      out.insert(out.end(), list->begin(), list->end());
    return out;
  }();
  return all;
}

const std::vector<const std::vector<std::string_view>*>& synonym_groups() {
  static const std::vector<const std::vector<std::string_view>*> all = {&kAlphabeticalWords, &kBasketWords,
                                                                        &kStackWords, &kUnderWords};
  return all;
}

}  // namespace nesy::llm::detail
