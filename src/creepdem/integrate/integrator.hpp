#pragma once
// Explicit central-difference time stepping (velocity Verlet: half kick, drift, forces,
// half kick) with local non-viscous damping F_d = -alpha |F| sign(v) per component.
#include <cmath>
#include <cstdint>

#include "creepdem/particles/particles.hpp"
#include "creepdem/simulation/parallel.hpp"

namespace creepdem {

// One component of the damped force: the damping opposes the motion, never reverses the load.
// The sign as arithmetic, not branches: velocity signs are random, so branches mispredict.
inline double damped(double load, double speed, double damping) {
  const double sign = static_cast<double>(speed > 0.0) - static_cast<double>(speed < 0.0);
  return load - damping * std::abs(load) * sign;
}

// v += dt_half * F_damped / m for translations and rotations. Defined in integrator.cpp,
// compiled for several vector widths (same bits on each).
void kick(Particles& particles, double half_step, double damping);

inline void drift(Particles& particles, double time_step) {
  const auto n = static_cast<std::int64_t>(particles.size());
#pragma omp parallel for schedule(static) if (n >= min_parallel_spheres)
  for (std::int64_t i = 0; i < n; ++i) particles.position[i] += time_step * particles.velocity[i];
}

// The critical time step estimate sqrt(m_min / k_max) (s); multiply by a safety factor.
inline double critical_time_step(const Particles& particles, double max_stiffness) {
  double min_mass = INFINITY;
  for (double m : particles.mass) min_mass = std::min(min_mass, m);
  return std::sqrt(min_mass / max_stiffness);
}

}  // namespace creepdem
