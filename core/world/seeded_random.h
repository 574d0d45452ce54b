#pragma once

// The seeded randomness of generators and the simulated LLM. std::uniform_*_distribution
// and std::shuffle are implementation-defined, so the same seed would give different
// scenarios with libstdc++ and libc++; these mappings are fixed, so a seed names the same
// scenario everywhere.

#include <cstddef>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace nesy::world {

class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, n); n > 0. The modulo bias is below 2^-50 for the small n used here.
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(engine_() % n); }
  // Uniform in [lo, hi].
  int between(int lo, int hi) { return lo + static_cast<int>(index(static_cast<std::size_t>(hi - lo + 1))); }
  // Uniform in [0, 1) with 53 random bits.
  double real() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  bool chance(double p) { return real() < p; }

  template <typename T>
  void shuffle(std::vector<T>& items) {  // Fisher-Yates
    for (std::size_t i = items.size(); i > 1; --i) std::swap(items[i - 1], items[index(i)]);
  }
  template <typename T>
  const T& pick(const std::vector<T>& items) {
    return items[index(items.size())];
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace nesy::world
