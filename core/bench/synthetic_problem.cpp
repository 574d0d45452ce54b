#include "bench/synthetic_problem.h"

namespace nesy::pddl {

std::string synthetic_blocksworld_problem(std::size_t bytes) {
  constexpr std::size_t kTower = 8;
  // About 66 bytes of :objects, :init and :goal text per block.
  const std::size_t towers = bytes / (66 * kTower) + 1;
  const std::size_t blocks = towers * kTower;
  std::string out;
  out.reserve(bytes + bytes / 8);
  out += "; synthetic blocksworld problem for the parse benchmark\n";
  out += "(define (problem synthetic-" + std::to_string(blocks) + ")\n  (:domain blocksworld)\n  (:objects\n";
  for (std::size_t b = 0; b < blocks; ++b) out += "    b" + std::to_string(b) + " - block\n";
  for (std::size_t t = 0; t < towers; ++t) out += "    t" + std::to_string(t) + " - table\n";
  out += "  )\n  (:init\n    (arm-empty)\n";
  for (std::size_t t = 0; t < towers; ++t) {
    const std::size_t base = t * kTower;
    out += "    (on-table b" + std::to_string(base) + " t" + std::to_string(t) + ")\n";
    for (std::size_t k = 1; k < kTower; ++k) {
      out += "    (on b" + std::to_string(base + k) + " b" + std::to_string(base + k - 1) + ")\n";
    }
    out += "    (clear b" + std::to_string(base + kTower - 1) + ")\n";
  }
  out += "  )\n  (:goal (and\n";
  for (std::size_t t = 0; t < towers; ++t) {
    const std::size_t base = t * kTower;
    for (std::size_t k = 1; k < kTower; ++k) {
      out += "    (on b" + std::to_string(base + k - 1) + " b" + std::to_string(base + k) + ")\n";
    }
  }
  out += "  ))\n)\n";
  return out;
}

}  // namespace nesy::pddl
