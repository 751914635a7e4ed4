#pragma once
// Reproducible random numbers: mt19937_64 is fully specified by the standard, and the
// uniform mapping is written out here because std::uniform_real_distribution is not.
#include <cstdint>
#include <random>

namespace creepdem {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1) from the top 53 bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace creepdem
