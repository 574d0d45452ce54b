// The goal reader (llm/sim_goal_reader.h): words (sim_goal_words.h) to items, slips read
// through (sim_goal_typos.h), items to placements by the grammar (sim_goal_grammar.h), and
// the goal checked as a whole.
#include "llm/sim_goal_reader.h"

#include <algorithm>

#include "llm/sim_goal_grammar.h"
#include "llm/sim_goal_lexicon.h"
#include "llm/sim_goal_places.h"
#include "llm/sim_goal_typos.h"
#include "llm/sim_goal_words.h"
#include "world/phrasing.h"

namespace nesy::llm {

namespace {

using world::GoalPlacement;
using world::Support;

// A block's support before the block; otherwise the order given. A cycle is left as it
// is for check_goal to report.
std::vector<GoalPlacement> supports_first(std::vector<GoalPlacement> rest) {
  std::vector<GoalPlacement> out;
  while (!rest.empty()) {
    const auto ready = std::find_if(rest.begin(), rest.end(), [&](const GoalPlacement& p) {
      return p.on.kind != Support::Kind::Block ||
             std::none_of(rest.begin(), rest.end(), [&](const GoalPlacement& q) { return q.block == p.on.id; });
    });
    if (ready == rest.end()) break;
    out.push_back(*ready);
    rest.erase(ready);
  }
  out.insert(out.end(), rest.begin(), rest.end());
  return out;
}

GoalReading refused(std::string problem) {
  return {std::nullopt, std::move(problem), {}};
}

// At most this many slips are read through in one goal: more, and the words are more likely
// another sentence than this one mistyped.
constexpr int kMaxTypos = 2;

// The items of the words; a word it does not know may be a slip of one it does, or two words
// typed as one (llm/sim_goal_typos.h): read it so and read the sentence again. The slips
// read through are added to `corrections`.
detail::Items read_through_slips(const world::World& world, std::vector<detail::Word> words,
                                 std::vector<std::string>& corrections) {
  std::vector<std::string_view> absent;  // colours no block has: the weaker reading of a slip
  for (std::string_view c : detail::colour_words())
    if (std::none_of(world.blocks.begin(), world.blocks.end(), [&](const world::Block& b) {
          return b.colour == c || (c == "gray" && b.colour == "grey") || (c == "grey" && b.colour == "gray");
        }))
      absent.push_back(c);
  detail::Items items = detail::read_items(world, words);
  while (!items.error.empty() && items.unknown) {
    const std::size_t at = *items.unknown;
    detail::Word& w = words[at];
    const detail::TypoGuess guess =
        detail::correct_typo(w.text, detail::vocabulary(), detail::negations(), absent, detail::synonym_groups());
    const std::vector<std::string> halves =
        guess.word.empty() && guess.hint.empty()
            ? detail::split_compound(w.text, detail::vocabulary(), detail::compound_anchors())
            : std::vector<std::string>{};
    if (guess.word.empty() && halves.empty()) {
      if (!guess.hint.empty()) items.error += " (" + guess.hint + ")";
      return items;
    }
    if (static_cast<int>(corrections.size()) == kMaxTypos) {
      items.error += " (after " + std::to_string(kMaxTypos) + " slips read through, it reads no more)";
      return items;
    }
    if (halves.empty()) {
      corrections.push_back("'" + w.typed + "' as '" + guess.word + "'");
      w.text = guess.word;
    } else {  // the second half reads but prints nothing of its own
      corrections.push_back("'" + w.typed + "' as '" + halves[0] + " " + halves[1] + "'");
      w.text = halves[0];
      detail::Word second{halves[1], "", false, false};
      words.insert(words.begin() + static_cast<std::ptrdiff_t>(at) + 1, std::move(second));
    }
    items = detail::read_items(world, words);
  }
  return items;
}

}  // namespace

GoalReading read_goal(const world::World& world, std::string_view text) {
  const std::vector<detail::Word> words = detail::split_words(text);
  if (std::all_of(words.begin(), words.end(), [](const detail::Word& w) { return w.mark; }))
    return refused("the goal is empty");
  std::vector<std::string> corrections;
  detail::Items items = read_through_slips(world, words, corrections);
  if (!items.error.empty()) return refused(items.error);
  detail::Grammar grammar(world, std::move(items.items));
  std::vector<GoalPlacement> placements = grammar.run();
  // A message that quotes nothing of the goal ("it does not say what goes where") names it whole.
  if (!grammar.error().empty())
    return refused(grammar.error().find('\'') == std::string::npos ? "'" + std::string(text) + "': " + grammar.error()
                                                                   : grammar.error());
  if (placements.empty()) return refused("'" + std::string(text) + "' does not say what goes where");
  world::StructuredGoal goal{supports_first(std::move(placements))};
  if (const world::Issues issues = world::check_goal(world, goal); !issues.empty())
    return refused("the goal contradicts itself: " + issues.front().message);
  return {std::move(goal), {}, std::move(corrections)};
}

}  // namespace nesy::llm
