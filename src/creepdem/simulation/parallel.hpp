#pragma once
// When loops go parallel. Below this many spheres a loop is too short to repay waking the
// OpenMP threads (each parallel region costs microseconds); results are the same either way.
#include <cstdint>

namespace creepdem {

inline constexpr std::int64_t min_parallel_spheres = 2000;

}  // namespace creepdem
