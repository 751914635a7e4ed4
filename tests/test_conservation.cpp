// Invariants of the undamped equations of motion: energy (mu = 0, elastic walls) and linear
// and angular momentum (mu > 0, no walls).
#include <gtest/gtest.h>

#include <cmath>

#include "creepdem/measure/measurements.hpp"
#include "helpers.hpp"

namespace creepdem {
namespace {

double total_energy(const System& s) {
  const Measurement m = measure(s, StrainReference::of(s.walls.box));
  return m.kinetic_energy + m.elastic_energy;
}

TEST(Conservation, DenseGasKeepsEnergyOverHundredThousandSteps) {
  System s = testing::free_system(0.0);
  s.walls.enabled = true;
  const double side = 0.011;
  s.walls.box = {{0, 0, 0}, {side, side, side}};
  testing::fill_random_gas(s, 150, side, 2.0, 0.0, 7);  // solid fraction 0.32: frequent collisions
  // The energy error is the integrator's: measured on this gas it falls as dt^2.5 (1.7e-3,
  // 2.8e-4, 4.6e-5 for 0.1, 0.05, 0.025 sqrt(m/k)); 0.05 leaves a margin of 3.5 under 0.1%.
  s.time_step = 0.05 * critical_time_step(s.particles, s.max_stiffness());
  s.prepare();
  const double initial = total_energy(s);
  double worst = 0.0;
  long contacts_sampled = 0;
  for (long step = 1; step <= 100000; ++step) {
    s.step();
    if (step % 1000 == 0) {
      worst = std::max(worst, std::abs(total_energy(s) - initial) / initial);
      contacts_sampled += measure(s, StrainReference::of(s.walls.box)).sphere_contacts;
    }
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(contacts_sampled, 100);  // the gas is dense enough to be a real test
}

struct Momenta {
  Vec3 linear, angular;
  double linear_scale = 0, angular_scale = 0;  // sums of magnitudes, for relative round-off
};

Momenta momenta(const System& s) {
  Momenta m;
  const Particles& p = s.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 linear = p.mass[i] * p.velocity[i];
    const Vec3 orbital = cross(p.position[i], linear);
    const Vec3 spin = (1.0 / p.inverse_inertia[i]) * p.angular_velocity[i];
    m.linear += linear;
    m.angular += orbital + spin;
    m.linear_scale += norm(linear);
    m.angular_scale += norm(orbital) + norm(spin);
  }
  return m;
}

TEST(Conservation, FrictionalCollisionsConserveLinearAndAngularMomentum) {
  System s = testing::free_system(0.5);
  const double side = 0.012;
  testing::fill_random_gas(s, 150, side, 0.5, 500.0, 11);
  s.time_step = 0.2 * critical_time_step(s.particles, s.max_stiffness());
  s.prepare();
  const Momenta before = momenta(s);
  long sliding_seen = 0;
  for (long step = 1; step <= 20000; ++step) {
    s.step();
    if (step % 500 == 0) {
      const Measurement m = measure(s, StrainReference::of(s.walls.box));
      sliding_seen += static_cast<long>(m.sliding_fraction * static_cast<double>(m.sphere_contacts));
    }
  }
  const Momenta after = momenta(s);
  EXPECT_GT(sliding_seen, 0);  // friction was active
  // Forces and moments cancel pair by pair; what remains is summation round-off (~1e-16 per term).
  EXPECT_LT(norm(after.linear - before.linear), 1e-12 * before.linear_scale);
  EXPECT_LT(norm(after.angular - before.angular), 1e-12 * before.angular_scale);
}

}  // namespace
}  // namespace creepdem
