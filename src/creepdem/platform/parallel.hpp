#pragma once
// When loops go parallel. Below this many spheres a loop is too short to repay waking the
// OpenMP threads (each parallel region costs microseconds); results are the same either way.
#include <cstdint>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace creepdem {

inline constexpr std::int64_t min_parallel_spheres = 2000;

// The threads a step of this many spheres runs on: all OpenMP offers, or one below
// min_parallel_spheres. Call outside parallel regions.
inline int thread_team_size(std::int64_t spheres) {
#ifdef _OPENMP
  return spheres < min_parallel_spheres ? 1 : omp_get_max_threads();
#else
  (void)spheres;
  return 1;
#endif
}

}  // namespace creepdem
