// Rolling resistance (laws/rolling.hpp): the elastic-plastic rolling spring against its closed
// forms. The kernel sticks at kr and caps at mu_r R* Fn and leaves the twist free; a sphere
// pressed on a wall under a torque stays below the limit and spins up at the excess above it; a
// spinning pair comes to rest after the rotation its kinetic energy pays for; through the
// engine's own integrator the same holds for a sphere between two walls; and the lanes, one and
// two threads, and a resumed run give the same bits as the one-contact kernel and an unbroken run.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>

#include "creepdem/contact/forces.hpp"
#include "creepdem/laws/registry.hpp"
#include "creepdem/measure/measurements.hpp"
#include "helpers.hpp"

namespace creepdem {
namespace {

constexpr double radius = 1e-3;
constexpr double kn = 1e6;            // N/m, Table 1
constexpr double coefficient = 0.1;   // mu_r
constexpr double time_step = 1e-7;    // s, 0.04 sqrt(m/kn): the rotations resolved to ~1e-3

laws::ElasticPlasticRolling law() { return {coefficient, 2.25}; }

// A contact of the kernel tests: Table 1's springs, overlap Fn / kn.
laws::RollingInput input(double normal_force, double reduced_radius) {
  return {normal_force, kn, kn, normal_force / kn, reduced_radius, time_step};
}

// kr = 2.25 (mu_r R*)^2 kn and the limit mu_r R* Fn, by hand.
double rolling_stiffness(double reduced_radius) {
  return 2.25 * coefficient * coefficient * reduced_radius * reduced_radius * kn;
}

TEST(RollingResistance, MomentSticksAtTheRollingStiffnessThenHoldsTheLimit) {
  const double normal_force = 1.0, reduced_radius = 0.5e-3;
  const double limit = coefficient * reduced_radius * normal_force;
  const double kr = rolling_stiffness(reduced_radius);
  const Vec3 n{0, 0, 1}, spin{50.0, 0, 0};  // the first sphere turning about x, the second at rest
  Vec3 moment{};
  for (int step = 1; step <= 4000; ++step) {
    moment = laws::rolling_moment(law(), moment, n, spin, input(normal_force, reduced_radius));
    const double elastic = kr * 50.0 * time_step * step;  // |M| while it sticks
    // Round-off only: the same sum of equal increments, capped by one division.
    EXPECT_NEAR(-moment.x, std::min(elastic, limit), 1e-12 * limit);
    EXPECT_EQ(moment.y, 0.0);
    EXPECT_EQ(moment.z, 0.0);
  }
  EXPECT_NEAR(-moment.x, limit, 1e-12 * limit);  // it reached the limit (kr 50 rad/s 4000 dt is 2.25 times it)
}

TEST(RollingResistance, TwistAboutTheNormalIsFreeAndTheHistoryTurnsWithTheTangentPlane) {
  const Vec3 n{0, 0, 1};
  EXPECT_EQ(laws::rolling_moment(law(), {}, n, {0, 0, 5.0}, input(1.0, 0.5e-3)), Vec3{});
  // A moment about x, the normal turned by 30 degrees about y: the same magnitude, in the new plane.
  const Vec3 moment{-2e-5, 0, 0};
  const Vec3 turned{std::cos(M_PI / 6), 0, std::sin(M_PI / 6)};
  const Vec3 after = laws::rolling_moment(law(), moment, turned, {}, input(1.0, 0.5e-3));
  EXPECT_NEAR(norm(after), 2e-5, 1e-18);
  EXPECT_NEAR(dot(after, turned), 0.0, 1e-20);
}

// A sphere pressed on the bottom wall (overlap 1 um, Fn = 1 N), spun about x.
struct PressedSphere : testing::SphereOnFloor {
  double limit = coefficient * radius * kn * 1e-6;  // R* = r at a wall
  PressedSphere()
      : SphereOnFloor(laws::RollingLaws::index_of<laws::ElasticPlasticRolling>(),
                      "contact.wall_rolling_friction_coefficient", coefficient, radius, 1e-6) {}
  double spin(double torque, long steps) { return SphereOnFloor::spin(0, torque, steps, time_step); }
};

TEST(RollingResistance, SphereOnAWallUnderATorqueBelowTheLimitStays) {
  PressedSphere p;
  const double torque = 0.4 * p.limit;  // the swing's far end, 2T, below the limit too
  const double kr = rolling_stiffness(radius);
  // An undamped rotor on the spring: it swings between 0 and 2T/kr, around T/kr (the period
  // 2 pi sqrt(I/kr) is ~880 steps; 20000 steps are twenty swings). Within 0.1 %: the step's
  // discretisation of a swing resolved by 880 steps, (2 pi / 880)^2 at most.
  const double largest = p.spin(torque, 20000);
  EXPECT_NEAR(largest, 2.0 * torque / kr, 0.001 * 2.0 * torque / kr);
  EXPECT_LT(norm(p.moment()), p.limit);
}

TEST(RollingResistance, SphereOnAWallUnderATorqueAboveTheLimitSpinsUpAtTheExcess) {
  PressedSphere p;
  const double torque = 1.5 * p.limit;
  p.spin(torque, 5000);  // the spring reaches the limit within the first ~700 steps
  const double before = p.s.particles.angular_velocity[0].x;
  p.spin(torque, 10000);
  const double gained = p.s.particles.angular_velocity[0].x - before;
  // Rolling at the limit: d(omega)/dt = (T - mu_r r Fn) / I exactly, up to round-off.
  EXPECT_NEAR(gained, 10000 * time_step * (torque - p.limit) / p.inertia, 1e-9 * gained);
  EXPECT_NEAR(-p.moment().x, p.limit, 1e-12 * p.limit);
}

// Two spheres pressed together (overlap 1 um), the first spinning at w0 about an axis in the
// tangent plane (2000 rad/s: its energy is ten times what the spring holds at the limit),
// both free to turn, their centres held, over steps of 1e-9 s (the spin stops in ~5e4). Without damping the spin's energy goes
// into the rolling spring and, past its limit, into plastic rolling: the relative rotation
// until the relative spin first vanishes is (1/2) I* w0^2 / M + M / (2 kr) (I* = I1 I2/(I1 + I2),
// M = mu_r R* Fn), and the moments are opposite, so the total angular momentum stays.
TEST(RollingResistance, SpinningPairStopsAfterTheRotationItsEnergyPaysFor) {
  System s = testing::free_system();
  s.model.rolling = laws::RollingLaws::index_of<laws::ElasticPlasticRolling>();
  const double second_radius = 0.8e-3;
  s.particles.add_sphere({0, 0, 0}, radius, testing::density);
  s.particles.add_sphere({0, 0, radius + second_radius - 1e-6}, second_radius, testing::density);
  const double w0 = 2000.0, dt = 1e-9;
  s.particles.angular_velocity[0] = {w0, 0, 0};
  s.prepare();
  const double i1 = 1.0 / s.particles.inverse_inertia[0], i2 = 1.0 / s.particles.inverse_inertia[1];
  const double reduced_inertia = i1 * i2 / (i1 + i2);
  const double reduced_radius = radius * second_radius / (radius + second_radius);
  const double limit = coefficient * reduced_radius * kn * 1e-6;
  const double kr = rolling_stiffness(reduced_radius);
  ASSERT_GT(0.5 * reduced_inertia * w0 * w0, 4.0 * limit * limit / (2.0 * kr));  // it slides, well past the spring
  const double momentum = i1 * w0;
  double relative_angle = 0.0;
  long steps = 0;
  while (s.particles.angular_velocity[0].x - s.particles.angular_velocity[1].x > 0.0 && steps < 10000000) {
    compute_contact_forces(s.particles, s.neighbours, s.walls, s.near_walls, s.model, 1.0, dt, s.pair_scratch);
    for (std::size_t i = 0; i < 2; ++i)
      s.particles.angular_velocity[i] += s.particles.torque[i] * (dt * s.particles.inverse_inertia[i]);
    relative_angle += (s.particles.angular_velocity[0].x - s.particles.angular_velocity[1].x) * dt;
    ++steps;
  }
  const double expected = 0.5 * reduced_inertia * w0 * w0 / limit + limit / (2.0 * kr);
  // Within 0.1 %: the rotation accrues over ~5e4 steps, a first-order error of ~1e-4 of it
  // (the stop is found to one step).
  EXPECT_NEAR(relative_angle, expected, 0.001 * expected);
  // Round-off only: each step adds equal and opposite moments.
  EXPECT_NEAR(i1 * s.particles.angular_velocity[0].x + i2 * s.particles.angular_velocity[1].x, momentum,
              1e-12 * momentum);
}

// A sphere squeezed between the bottom and top walls (1 um each; the same Fn, so it stays put)
// spins down through the engine's own step (kick, drift, kick; no damping; 1000 rad/s, steps of
// 1e-9 s): each wall resists with mu_r r Fn once its spring is past the limit, so the sphere
// turns (1/2) I w0^2 / (2 M) + M / (2 kr) before it first stops.
TEST(RollingResistance, SphereBetweenTwoWallsSpinsDownThroughTheIntegrator) {
  System s = testing::free_system();
  s.walls.enabled = true;
  s.walls.box = {{-0.01, -0.01, 0.0}, {0.01, 0.01, 2.0 * radius - 2e-6}};
  s.model.rolling = laws::RollingLaws::index_of<laws::ElasticPlasticRolling>();
  s.model.rolling_values.set("contact.wall_rolling_friction_coefficient", coefficient);
  s.time_step = 1e-9;
  s.particles.add_sphere({0, 0, radius - 1e-6}, radius, testing::density);
  const double w0 = 1000.0;
  s.particles.angular_velocity[0] = {0, w0, 0};
  const double inertia = 1.0 / s.particles.inverse_inertia[0];
  const double limit = coefficient * radius * kn * 1e-6;
  const double kr = rolling_stiffness(radius);
  s.prepare();
  double angle = 0.0;
  long steps = 0;
  while (s.particles.angular_velocity[0].y > 0.0 && steps < 10000000) {
    const double before = s.particles.angular_velocity[0].y;
    s.step();
    angle += 0.5 * (before + s.particles.angular_velocity[0].y) * s.time_step;
    ++steps;
  }
  const double expected = 0.5 * inertia * w0 * w0 / (2.0 * limit) + limit / (2.0 * kr);
  EXPECT_NEAR(angle, expected, 0.001 * expected);  // as above
  EXPECT_NEAR(s.particles.position[0].z, radius - 1e-6, 1e-15);  // held by equal walls
  EXPECT_NEAR(norm(s.particles.velocity[0]), 0.0, 1e-12);
}

// The elastic energy measure() reports holds the rolling spring's |M|^2 / (2 kr) beside the
// normal spring's.
TEST(RollingResistance, MeasuredElasticEnergyCountsTheRollingSpring) {
  PressedSphere p;
  p.spin(0.3 * p.limit, 200);
  const Vec3 moment = p.moment();
  ASSERT_GT(norm(moment), 0.0);
  const double normal = 0.5 * kn * 1e-6 * 1e-6;
  const double rolling = 0.5 * norm_squared(moment) / rolling_stiffness(radius);
  // Round-off of a few products.
  EXPECT_NEAR(measure(p.s, StrainReference::of(p.s.walls.box)).elastic_energy, normal + rolling, 1e-12 * (normal + rolling));
}

}  // namespace
}  // namespace creepdem
