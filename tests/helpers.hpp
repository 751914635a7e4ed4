#pragma once
// Small systems for tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string_view>

#include "creepdem/contact/forces.hpp"
#include "creepdem/integrate/integrator.hpp"
#include "creepdem/protocol/random.hpp"
#include "creepdem/protocol/sample_generation.hpp"
#include "creepdem/simulation/system.hpp"

namespace creepdem::testing {

constexpr double density = 2650.0;

// A system without walls, no damping, Table 1 springs, the given friction.
inline System free_system(double friction_coefficient = 0.0) {
  System s;
  s.walls.enabled = false;
  s.damping = 0.0;
  s.model.friction_values.set("contact.friction_coefficient", friction_coefficient);
  s.neighbours.set_skin(1e-4);
  return s;
}

// About 200 spheres generated in 8 x 8 x 16 mm (seed 3), Coulomb friction `friction`, before
// any stage: a sample small enough for tests of stages and stresses; between walls, or in a
// periodic cell of that box.
inline System small_sample(double friction, bool periodic = false) {
  System s;
  s.periodic = periodic;
  s.walls.enabled = !periodic;
  GenerationSettings g;
  g.box = {{0, 0, 0}, {0.008, 0.008, 0.016}};
  g.seed = 3;
  g.growth_steps = 5000;
  g.settle_steps = 2000;
  g.periodic = periodic;
  s.model.friction_values.set("contact.friction_coefficient", friction);
  const auto radii = place_spheres(s, g);
  s.time_step = 0.2 * critical_time_step(s.particles, s.max_stiffness());
  s.neighbours.set_skin(1.5e-4);
  grow_to_full_size(s, g, radii);
  return s;
}

// A sphere of radius `radius` pressed `overlap` into the bottom wall of a large box, under
// `rolling_law` with `wall_key` (the walls' mu_r or mu_t) set to `coefficient`, held in place
// and spun by a torque about one axis: tests integrate its spin alone (no damping), the
// engine gives the wall's moment.
struct SphereOnFloor {
  System s = free_system();
  double inertia;

  SphereOnFloor(int rolling_law, std::string_view wall_key, double coefficient, double radius, double overlap) {
    s.walls.enabled = true;
    s.walls.box = {{-0.01, -0.01, 0.0}, {0.01, 0.01, 0.02}};
    s.model.rolling = rolling_law;
    s.model.rolling_values.set(wall_key, coefficient);
    s.particles.add_sphere({0, 0, radius - overlap}, radius, density);
    inertia = 1.0 / s.particles.inverse_inertia[0];
    s.prepare();
  }

  // Spins the sphere about `axis` under `torque` for `steps` of `time_step`; returns the
  // largest angle it turned (rad).
  double spin(int axis, double torque, long steps, double time_step) {
    double angle = 0.0, largest = 0.0;
    for (long step = 0; step < steps; ++step) {
      compute_contact_forces(s.particles, s.neighbours, s.walls, s.near_walls, s.model, 1.0, time_step, s.pair_scratch);
      s.particles.angular_velocity[0][axis] += time_step * (s.particles.torque[0][axis] + torque) / inertia;
      angle += s.particles.angular_velocity[0][axis] * time_step;
      largest = std::max(largest, angle);
    }
    return largest;
  }
  // The wall's moment on the sphere.
  Vec3 moment() const { return s.near_walls.rolling_moment_of(wall_index(2, 0), 0); }
};

inline double sphere_mass(double radius) { return density * 4.0 / 3.0 * M_PI * radius * radius * radius; }

// A random gas of n spheres (radii 0.75-1 mm) in a cube of side `side`, without overlap, with
// random velocities up to `speed` and spins up to `spin`.
inline void fill_random_gas(System& s, std::size_t n, double side, double speed, double spin, std::uint64_t seed) {
  Random random(seed);
  while (s.particles.size() < n) {
    const double r = random.uniform(0.75e-3, 1.0e-3);
    const Vec3 c{random.uniform(r, side - r), random.uniform(r, side - r), random.uniform(r, side - r)};
    bool overlaps = false;
    for (std::size_t j = 0; j < s.particles.size() && !overlaps; ++j)
      overlaps = norm(s.particles.position[j] - c) < r + s.particles.radius[j];
    if (overlaps) continue;
    s.particles.add_sphere(c, r, density);
    s.particles.velocity.back() = {random.uniform(-speed, speed), random.uniform(-speed, speed), random.uniform(-speed, speed)};
    s.particles.angular_velocity.back() = {random.uniform(-spin, spin), random.uniform(-spin, spin), random.uniform(-spin, spin)};
  }
}

struct CollisionResult {
  double duration;     // s, first step in contact to first step apart
  double restitution;  // |relative normal speed after| / before
};

// Steps until the contact has come and gone; `gap` returns the surface gap (m), `speed` the
// normal approach speed (m/s).
template <typename Gap, typename Speed>
CollisionResult collide(System& s, Gap gap, Speed speed, long max_steps = 2000000) {
  s.prepare();
  const double approach = speed();
  double start = -1.0;
  for (long step = 0; step < max_steps; ++step) {
    s.step();
    const bool touching = gap() < 0.0;
    if (touching && start < 0.0) start = s.time;
    if (!touching && start >= 0.0) return {s.time - start, std::abs(speed()) / std::abs(approach)};
  }
  ADD_FAILURE() << "no collision";
  return {};
}

// The force on sphere j from sphere i split along their current normal and across it (N).
struct NormalAndShear {
  double normal, shear;
};

inline NormalAndShear force_parts(const System& s, std::size_t i, std::size_t j) {
  const Vec3 f = s.particles.force[j];
  const Vec3 branch = s.particles.position[j] - s.particles.position[i];
  const Vec3 unit_normal = branch * (1.0 / norm(branch));
  const double normal = dot(f, unit_normal);
  return {normal, norm(f - normal * unit_normal)};
}

}  // namespace creepdem::testing
