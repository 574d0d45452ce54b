#include "world/scenario.h"

#include <algorithm>

#include "world/phrasing.h"
#include "world/problem.h"
#include "world/seeded_random.h"

namespace nesy::world {

namespace {

const std::vector<std::string>& palette() {
  static const std::vector<std::string> colours = {"red", "green", "blue", "yellow", "orange", "purple"};
  return colours;
}

// Blocks placed one by one, each on a free section or (sometimes) on top of a tower lower
// than the limit. Six sections hold up to six blocks even without stacking.
void arrange_randomly(World& world, SeededRandom& random, int max_height) {
  std::vector<std::string> sections;
  for (const TableSection& s : world.cell.sections) sections.push_back(s.id);
  for (std::size_t i = 0; i < world.blocks.size(); ++i) {
    std::vector<std::string> tops;  // blocks that may take one more on top
    for (const TableSection& s : world.cell.sections) {
      const std::vector<std::string> t = world.tower(s.id);
      if (!t.empty() && static_cast<int>(t.size()) < max_height) tops.push_back(t.back());
    }
    const std::vector<std::string> free = world.free_sections();
    if (!tops.empty() && (free.empty() || random.chance(0.35))) {
      world.blocks[i].on = Support::block(random.pick(tops));
    } else {
      world.blocks[i].on = Support::table(random.pick(free));
    }
  }
}

std::vector<Block> colour_blocks(SeededRandom& random, int count) {
  std::vector<std::string> colours = palette();
  random.shuffle(colours);
  std::vector<Block> blocks;
  for (int i = 0; i < count; ++i)
    blocks.push_back(
        Block{colours[static_cast<std::size_t>(i)], colours[static_cast<std::size_t>(i)], "", kBlockSize, {}});
  return blocks;
}

// True when every goal placement already holds: such a task asks for nothing.
bool already_true(const World& world, const StructuredGoal& goal) {
  return std::all_of(goal.placements.begin(), goal.placements.end(), [&](const GoalPlacement& p) {
    const Block* b = world.block(p.block);
    return b != nullptr && b->on == p.on;
  });
}

StructuredGoal pick_place_goal(const World& world, SeededRandom& random) {
  const Block& target = world.blocks[random.index(world.blocks.size())];
  return StructuredGoal{{GoalPlacement{target.id, Support::table(world.cell.basket.id)}}};
}

StructuredGoal stack_goal(const World& world, SeededRandom& random) {
  for (;;) {
    std::vector<std::string> order;
    for (const Block& b : world.blocks) order.push_back(b.id);
    random.shuffle(order);
    const std::string& section = world.cell.sections[random.index(world.cell.sections.size())].id;
    StructuredGoal goal;
    goal.placements.push_back(GoalPlacement{order.front(), Support::table(section)});
    for (std::size_t i = 1; i < order.size(); ++i)
      goal.placements.push_back(GoalPlacement{order[i], Support::block(order[i - 1])});
    if (!already_true(world, goal)) return goal;
  }
}

void rearrange_world(World& world, SeededRandom& random) {
  std::vector<std::string> colours = {"red", "green", "blue"};
  random.shuffle(colours);
  const char* const front_row[] = {"t4", "t5", "t6"};
  for (std::size_t i = 0; i < 3; ++i)
    world.blocks.push_back(Block{colours[i], colours[i], "", kBlockSize, Support::table(front_row[i])});
  std::vector<std::string> letters = {"X", "Y", "Z"};
  random.shuffle(letters);
  for (std::size_t i = 0; i < 3; ++i) {
    std::string id(1, static_cast<char>(letters[i][0] - 'A' + 'a'));
    world.blocks.push_back(Block{id, "white", letters[i], kBlockSize, Support::block(colours[i])});
  }
}

StructuredGoal rearrange_goal(const World& world, SeededRandom& random) {
  std::vector<std::string> bases, letters;
  for (const Block& b : world.blocks) (b.letter.empty() ? bases : letters).push_back(b.id);
  std::sort(letters.begin(), letters.end());  // goals list X, Y, Z in that order
  for (;;) {
    std::vector<std::string> targets = bases;
    random.shuffle(targets);
    StructuredGoal goal;
    for (std::size_t i = 0; i < letters.size(); ++i)
      goal.placements.push_back(GoalPlacement{letters[i], Support::block(targets[i])});
    // Sometimes a letter goes onto a free section instead ("letter blocks onto colour blocks / sections").
    if (random.chance(0.25)) {
      const std::vector<std::string> free = world.free_sections();
      goal.placements[random.index(goal.placements.size())].on = Support::table(random.pick(free));
    }
    if (!already_true(world, goal)) return goal;
  }
}

}  // namespace

Scenario generate_scenario(TaskKind kind, std::uint64_t seed, const ScenarioOptions& options) {
  // The kind is mixed into the seed so that seed 7 of two domains are unrelated problems.
  SeededRandom random(seed ^ (0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(kind) + 1)));
  Scenario scenario;
  Scene& scene = scenario.scene;
  scene.name = std::string(to_string(kind)) + "-" + std::to_string(seed);
  scene.world.cell = default_cell();
  Task task;
  task.id = scene.name;
  task.kind = kind;
  if (kind == TaskKind::Rearrange) {
    rearrange_world(scene.world, random);
    task.goal = rearrange_goal(scene.world, random);
  } else {
    const int most = std::clamp(options.max_blocks, 1, 6);  // six sections
    const int count = random.between(std::clamp(options.min_blocks, 1, most), most);
    scene.world.blocks = colour_blocks(random, count);
    arrange_randomly(scene.world, random, std::max(1, options.max_initial_height));
    task.goal = kind == TaskKind::PickPlace ? pick_place_goal(scene.world, random) : stack_goal(scene.world, random);
  }
  task.phrasings = phrase_goal(scene.world, kind, task.goal);
  scene.description = "generated " + std::string(to_string(kind)) + " scenario, seed " + std::to_string(seed);
  scenario.expected_goal = goal_atoms(task.goal);
  scenario.problem_pddl = problem_pddl(scene.world, task.goal, ProblemOptions{scene.name, "blocksworld"});
  scene.tasks.push_back(std::move(task));
  return scenario;
}

}  // namespace nesy::world
