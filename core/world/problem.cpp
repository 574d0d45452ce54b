#include "world/problem.h"

#include "pddl/writer.h"
#include "world/atoms.h"

namespace nesy::world {

pddl::Problem make_problem(const World& world, const StructuredGoal& goal, const ProblemOptions& options) {
  pddl::Problem problem;
  problem.name = options.name;
  problem.domain_name = options.domain_name;
  for (const Block& b : world.blocks) problem.objects.push_back(pddl::TypedName{b.id, {"block"}, {}, {}});
  for (const std::string& t : world.cell.table_objects())
    problem.objects.push_back(pddl::TypedName{t, {"table"}, {}, {}});
  problem.init = to_atoms(world);
  problem.goal = goal_condition(goal);
  return problem;
}

std::string problem_pddl(const World& world, const StructuredGoal& goal, const ProblemOptions& options) {
  return pddl::write_problem(make_problem(world, goal, options));
}

}  // namespace nesy::world
