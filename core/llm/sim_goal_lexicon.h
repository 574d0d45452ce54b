#pragma once

// The goal reader's words (llm/sim_goal_reader.h; docs/llm-simulator.md, "Words"): what it
// skips as courtesy, and the kinds of word it reads — articles, block and basket nouns,
// colours, relations, positions, orders. Every other word it refuses, naming it (or reads
// as a slip of one of these: llm/sim_goal_typos.h). Internal to the reader.

#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>
#include <vector>

namespace nesy::llm::detail {

using Words = std::vector<std::string_view>;

inline bool in(std::string_view w, const Words& set) {
  return std::find(set.begin(), set.end(), w) != set.end();
}

// The lexicon. Words that carry no meaning for the goal (courtesy, verbs of moving, "the")
// are skipped; every other word must be read as something, or the goal is refused.
inline const Words kArticles = {"the", "a", "an"};
inline const Words kNegations = {"not",  "dont",   "doesnt",   "never", "no",      "without", "except", "nor",
                                 "cant", "cannot", "shouldnt", "wont",  "nothing", "none",    "unless", "neither"};
inline const Words kFillers = {
    "please", "pls", "plz", "u", "ur", "kindly", "could", "can", "would", "will", "you", "your", "i", "id", "ill", "im",
    "ive", "we", "lets", "let", "us", "me", "my", "our", "want", "wanna", "like", "need", "needs", "should", "must",
    "now", "just", "also", "so", "that", "thats", "which", "is", "are", "be", "being", "with", "as", "for", "okay",
    "ok", "hey", "hi", "hello", "robot", "thanks", "thank", "cheers", "carefully", "gently", "nicely", "quickly",
    "slowly", "again", "up", "down", "away", "all", "each", "every", "new", "goal", "task", "here", "this", "around",
    "thx", "thnx", "thanx", "ty", "asap", "currently", "presently", "sure", "yes", "maybe", "kind", "lot", "much",
    "mind", "basically", "simply", "actually", "really", "whichever", "unstack", "dismantle", "going", "running",
    "starting", "yo", "hiya", "heya", "buddy", "mate", "beginning", "rebuilt", "built", "its", "first", "second",
    "third", "fourth", "fifth", "sixth", "last", "instead", "too", "there", "following", "places", "positions",
    // verbs of moving and arranging
    "put", "place", "move", "drop", "set", "build", "make", "create", "form", "arrange", "rearrange", "sort", "lay",
    "get", "bring", "transfer", "take", "pick", "grab", "throw", "toss", "relocate", "shift", "carry", "deposit",
    "leave", "insert", "load", "have", "assemble", "pop", "slide", "line", "organise", "organize", "goes", "go", "sit",
    "sits", "stand", "stands", "end", "ends", "lift", "raise", "lower", "turn", "rebuild", "restack", "reorder",
    "reorganise", "reorganize", "placed", "moved", "ordered", "arranged", "sorted", "try", "do", "position",
    "reposition", "lie", "rest", "stay", "keep", "dropped", "positioned", "stick", "plop", "chuck", "dump", "shove",
    "send", "deliver", "return", "transport", "store", "stow", "putting", "placing", "moving", "getting"};
inline const Words kBlockNouns = {"block", "cube", "one", "piece", "object", "box"};
inline const Words kPluralNouns = {"blocks", "cubes", "ones", "pieces", "objects", "letters", "boxes"};
inline const Words kBasketWords = {"basket",    "bin",    "box",        "crate", "tray",
                                   "container", "bucket", "receptacle", "tub",   "bowl"};
inline const Words kSectionNouns = {"section", "spot",   "slot",  "position", "place",
                                    "sector",  "square", "field", "table"};
inline const Words kOrdinals = {"first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth"};
inline const Words kNumbers = {"zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine"};
inline const Words kColours = {"red",  "green",  "blue", "yellow", "orange",    "purple",  "white",  "black",
                               "pink", "brown",  "grey", "gray",   "cyan",      "magenta", "violet", "teal",
                               "gold", "silver", "navy", "lime",   "turquoise", "beige",   "maroon", "indigo"};
inline const Words kOnWords = {"on", "onto", "upon", "atop", "into", "in", "inside", "to", "at", "over", "above"};
inline const Words kUnderWords = {"under", "below", "beneath", "underneath"};
inline const Words kSeparatorWords = {"and",     "next",   "afterwards", "afterward",
                                      "finally", "lastly", "plus",       "thereafter"};
inline const Words kDirections = {"left",   "right",   "leftmost", "rightmost", "centre", "center",
                                  "middle", "central", "front",    "back",      "rear",   "far"};
inline const Words kPositionNouns = {"side",   "corner",  "end",  "edge", "area", "part", "row",
                                     "column", "section", "spot", "half", "hand", "place"};
inline const Words kStackWords = {"stack", "stacks", "tower", "towers", "pile", "heap", "stacked", "stacking", "piled"};
inline const Words kAlphabeticalWords = {"alphabetical", "alphabetically", "alphabetic", "alphabetize", "alphabetise",
                                         "alphabetized", "alphabetised",   "alphabet",   "ascending",   "abc"};
// Verbs after "to" ("I want you to put"): that "to" is not a relation.
inline const Words kVerbs = {"put",  "place",   "move", "drop",     "set",      "stack",   "build",
                             "make", "arrange", "sort", "take",     "pick",     "bring",   "get",
                             "lay",  "leave",   "swap", "exchange", "transfer", "relocate"};

inline bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

inline std::size_t number_of(std::string_view w) {
  if (all_digits(w) && w.size() < 3) return static_cast<std::size_t>(std::stoi(std::string(w)));
  const auto it = std::find(kNumbers.begin(), kNumbers.end(), w);
  return it == kNumbers.end() ? 0 : static_cast<std::size_t>(it - kNumbers.begin());
}

inline bool same_colour(const std::string& a, const std::string& b) {
  const auto grey = [](const std::string& c) { return c == "gray" ? std::string("grey") : c; };
  return grey(a) == grey(b);
}

// Every word the reader gives a meaning to or skips, for typo correction
// (llm/sim_goal_typos.h), and the negations it refuses.
[[nodiscard]] const std::vector<std::string_view>& vocabulary();
[[nodiscard]] const std::vector<std::string_view>& negations();
// The colour words it knows, in the scene or not.
[[nodiscard]] const std::vector<std::string_view>& colour_words();
// Words a goal typed without a space is split around: "redblock", "intothe".
[[nodiscard]] const std::vector<std::string_view>& compound_anchors();
// Groups of words it reads alike ("alphabetical", "alphabetically").
[[nodiscard]] const std::vector<const std::vector<std::string_view>*>& synonym_groups();

}  // namespace nesy::llm::detail
