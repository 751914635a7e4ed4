#pragma once
// Wall-clock seconds, for the force loop's phase times (OpenMP's clock; 0 without OpenMP).
#ifdef _OPENMP
#include <omp.h>
#endif

namespace creepdem {

inline double wall_seconds() {
#ifdef _OPENMP
  return omp_get_wtime();
#else
  return 0.0;
#endif
}

}  // namespace creepdem
