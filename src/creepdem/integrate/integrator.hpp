#pragma once
// Explicit central-difference time stepping (velocity Verlet: half kick, drift, forces,
// half kick) with local non-viscous damping F_d = -alpha |F| sign(v) per component.
//
// The loops share their spheres among the threads of an enclosing OpenMP team (each thread
// calls them; `omp for` over blocks of spheres) or run whole on one thread outside any
// parallel region. Every sphere's update is its own, so the result does not depend on the team size.
#include <cmath>
#include <cstdint>

#include "creepdem/geometry/periodic_cell.hpp"
#include "creepdem/particles/list_reference.hpp"
#include "creepdem/particles/particles.hpp"

namespace creepdem {

// One component of the damped force: the damping opposes the motion, never reverses the load.
// The sign as arithmetic, not branches: velocity signs are random, so branches mispredict.
inline double damped(double load, double speed, double damping) {
  const double sign = static_cast<double>(speed > 0.0) - static_cast<double>(speed < 0.0);
  return load - damping * std::abs(load) * sign;
}

// `kicks` half kicks v += dt_half * F_damped / m, for translations and rotations, with the same
// forces: each component kicked in registers, stored once. Two are this step's close and the
// next one's open (close_step): the same operations, in the same order, as two single kicks.
template <int kicks>
inline void kick_sphere_repeatedly(Particles& particles, std::size_t i, double half_step, double damping) {
  const double a = half_step * particles.inverse_mass[i];
  const double b = half_step * particles.inverse_inertia[i];
  Vec3& v = particles.velocity[i];
  Vec3& w = particles.angular_velocity[i];
  const Vec3& f = particles.force[i];
  const Vec3& t = particles.torque[i];
  const auto kicked = [damping](double load, double speed, double factor) {
    for (int k = 0; k < kicks; ++k) speed = speed + factor * damped(load, speed, damping);
    return speed;
  };
  v.x = kicked(f.x, v.x, a);
  v.y = kicked(f.y, v.y, a);
  v.z = kicked(f.z, v.z, a);
  w.x = kicked(t.x, w.x, b);
  w.y = kicked(t.y, w.y, b);
  w.z = kicked(t.z, w.z, b);
}

inline void kick_sphere(Particles& particles, std::size_t i, double half_step, double damping) {
  kick_sphere_repeatedly<1>(particles, i, half_step, damping);
}

// The spheres in contiguous blocks, [start[b], start[b+1]) for b < count, one block per
// `omp for` iteration: the force loop's blocks, so that each thread drifts the spheres whose
// pairs it then computes, in its own cache (moving a cache line between cores costs more than
// the kick of a sphere on this kind of VM).
struct SphereBlocks {
  const std::uint32_t* start;
  std::int64_t count;
};

// The half kick of spheres [first, last), on the calling thread. Defined in integrator.cpp,
// compiled for several vector widths (same bits on each).
void kick_spheres(Particles& particles, std::uint32_t first, std::uint32_t last, double half_step, double damping);

// Two half kicks (kick_sphere_repeatedly<2>) of spheres [first, last), on the calling thread.
void kick_spheres_twice(Particles& particles, std::uint32_t first, std::uint32_t last, double half_step,
                        double damping);

// The half kick, for all spheres, shared by the team in `blocks`. No barrier at its end: a
// thread's blocks are the same in every such loop over the same blocks, so only a loop over
// other data must wait.
void kick(Particles& particles, double half_step, double damping, const SphereBlocks& blocks);

// The drift over the full step of spheres [first, last), on the calling thread. True if some
// sphere broke the list's rebuild rule.
bool drift_spheres(Particles& particles, std::uint32_t first, std::uint32_t last, double time_step,
                   const ListReference& reference);

// How a step ends for the spheres a thread has just finished: the closing half kick and, where
// the next step follows at once (System::step_opening_next), that step's opening too (its half
// kick with the same forces, its drift, the list's rule as it stands after this step).
// Both steps have the same time step (System::step_opening_next refuses a change).
struct StepClosing {
  double time_step, damping;  // s, -
  const ListReference* next_reference = nullptr;  // null: the step ends here
  int* next_moved_too_far = nullptr;  // shared by the team: set to 1 if a sphere broke the rule
};

// Spheres per chunk when the next step opens at once: 2048 spheres' kinematics, forces,
// masses and list references (~360 KB) stay in the L2 cache from one pass to the next, and
// the passes' streams run longer (at 219k, 2048 over 512 read 1.18 and 1.13 side by side,
// 1.18 and 0.85 one run at a time). A caller may close chunk by chunk too, to read each chunk
// again while it is in cache.
inline constexpr std::uint32_t closing_chunk = 2048;

// The closing of spheres [first, last), on the calling thread. Opening the next step, it runs
// the closing and the next kick in one pass (kick_spheres_twice), then the drift, chunk by
// chunk, so that each pass finds its chunk in cache: the same operations on each sphere, in
// the same order, as a closing kick now and an opening (kick_and_drift) at the next step. It
// then clears their forces and torques for the next step's sums. True if some sphere broke
// the rule.
bool close_step(Particles& particles, std::uint32_t first, std::uint32_t last, const StepClosing& closing);

// The step's opening for all spheres: half kick with the last forces, drift over the full
// step, and the list's rebuild rule. Sets `moved_too_far` (shared by the team) to 1 if some
// sphere broke the rule, and leaves it alone otherwise; a barrier must follow before it is read.
void kick_and_drift(Particles& particles, double half_step, double damping, double time_step,
                    const ListReference& reference, const SphereBlocks& blocks, int& moved_too_far);

// The affine part of the drift in a deforming periodic cell: each sphere carried by the cell's
// field over the step, x += u(x) dt, u as `cell` gives it (the cell before it moves), then the
// list's rule read again; shared by the team in `blocks`, the drift's blocks. Sets
// `moved_too_far` as kick_and_drift does. The velocities stay relative to the field (their
// equation of motion has no term in the field's rate: quasi-static deformation).
void drift_affinely(Particles& particles, const PeriodicCell& cell, double time_step, const ListReference& reference,
                    const SphereBlocks& blocks, int& moved_too_far);

// The critical time step estimate sqrt(m_min / k_max) (s); multiply by a safety factor.
inline double critical_time_step(const Particles& particles, double max_stiffness) {
  double min_mass = INFINITY;
  for (double m : particles.mass) min_mass = std::min(min_mass, m);
  return std::sqrt(min_mass / max_stiffness);
}

}  // namespace creepdem
