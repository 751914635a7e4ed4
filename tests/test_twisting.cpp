// Twisting resistance (contact.rolling_law = "elastic_plastic_twisting", laws/rolling.hpp):
// the spring about the normal against its closed forms. The kernel sticks at kt = 0.5 ks a^2
// and caps at (2/3) mu_t a Fn, a = sqrt(R* delta), and rolls as elastic_plastic does; a sphere
// pressed on a wall under a torque about the normal stays below the limit and spins up at the
// excess above it; the measured elastic energy counts the twisting spring.
#include <gtest/gtest.h>

#include <cmath>

#include "creepdem/contact/forces.hpp"
#include "creepdem/laws/registry.hpp"
#include "creepdem/measure/measurements.hpp"
#include "helpers.hpp"

namespace creepdem {
namespace {

constexpr double radius = 1e-3;
constexpr double kn = 1e6, ks = 1e6;  // N/m, Table 1
constexpr double overlap = 1e-6;      // m: Fn = 1 N
constexpr double coefficient = 0.5;   // mu_t
constexpr double time_step = 1e-7;    // s

laws::ElasticPlasticTwisting law() { return {{0.1, 2.25}, coefficient}; }

laws::RollingInput input(double reduced_radius) {
  return {kn * overlap, kn, ks, overlap, reduced_radius, time_step};
}

// kt and the limit by hand.
double twisting_stiffness(double reduced_radius) { return 0.5 * ks * reduced_radius * overlap; }
double twisting_limit(double reduced_radius) {
  return 2.0 / 3.0 * coefficient * std::sqrt(reduced_radius * overlap) * kn * overlap;
}

TEST(TwistingResistance, MomentSticksAtTheTwistingStiffnessThenHoldsTheLimit) {
  const double reduced_radius = 0.5e-3;
  const double kt = twisting_stiffness(reduced_radius), limit = twisting_limit(reduced_radius);
  const Vec3 n{0, 0, 1}, spin{0, 0, 200.0};  // the first sphere turning about the normal
  Vec3 moment{};
  for (int step = 1; step <= 4000; ++step) {
    moment = laws::rolling_moment(law(), moment, n, spin, input(reduced_radius));
    const double elastic = kt * 200.0 * time_step * step;
    // Round-off only: the same sum of equal increments, then the cap itself.
    EXPECT_NEAR(-moment.z, std::min(elastic, limit), 1e-12 * limit) << step;
    EXPECT_EQ(moment.x, 0.0);
    EXPECT_EQ(moment.y, 0.0);
  }
  // Reached (kt 200 rad/s 4000 dt is 2.7 times it), to the round-off of the limit's products.
  EXPECT_NEAR(-moment.z, limit, 1e-15 * limit);
}

// Without spin about the normal and with a history in the tangent plane, the rolling part is
// elastic_plastic's, bit for bit.
TEST(TwistingResistance, RollsAsElasticPlasticWithoutTwist) {
  const Vec3 n{0, 0, 1}, spin{30.0, -20.0, 0.0};
  Vec3 twisting{}, rolling{};
  for (int step = 0; step < 3000; ++step) {
    twisting = laws::rolling_moment(law(), twisting, n, spin, input(0.5e-3));
    rolling = laws::rolling_moment(law().rolling, rolling, n, spin, input(0.5e-3));
    ASSERT_EQ(twisting, rolling) << step;
  }
}

// The normal turned by 30 degrees about y: the history keeps its magnitude, shared between its
// rolling part and its part about the new normal.
TEST(TwistingResistance, TheHistoryKeepsItsMagnitudeWhenTheContactTurns) {
  const Vec3 moment{-2e-5, 0, 1e-5};
  const Vec3 turned{std::sin(M_PI / 6), 0, std::cos(M_PI / 6)};
  const Vec3 after = laws::rolling_moment(law(), moment, turned, {}, input(0.5e-3));
  EXPECT_NEAR(norm(after), norm(moment), 1e-18);
}

// A sphere pressed on the bottom wall (overlap 1 um), spun about the wall's normal z.
struct TwistedSphere : testing::SphereOnFloor {
  TwistedSphere()
      : SphereOnFloor(laws::RollingLaws::index_of<laws::ElasticPlasticTwisting>(),
                      "contact.wall_twisting_friction_coefficient", coefficient, radius, overlap) {}
  double spin(double torque, long steps) { return SphereOnFloor::spin(2, torque, steps, time_step); }
};

TEST(TwistingResistance, SphereOnAWallUnderATorqueBelowTheLimitStays) {
  TwistedSphere t;
  const double limit = twisting_limit(radius), kt = twisting_stiffness(radius);
  const double torque = 0.4 * limit;  // the swing's far end, 2T, below the limit too
  // An undamped rotor on the spring: between 0 and 2T/kt (period 2 pi sqrt(I/kt), ~5,900
  // steps; 40,000 steps are seven swings). Within 0.1 %: the step's discretisation of a
  // swing resolved by 5,900 steps, (2 pi / 5900)^2, and the largest angle's sampling.
  const double largest = t.spin(torque, 40000);
  EXPECT_NEAR(largest, 2.0 * torque / kt, 0.001 * 2.0 * torque / kt);
  EXPECT_LT(std::abs(t.moment().z), limit);
}

TEST(TwistingResistance, SphereOnAWallUnderATorqueAboveTheLimitSpinsUpAtTheExcess) {
  TwistedSphere t;
  const double limit = twisting_limit(radius);
  const double torque = 1.5 * limit;
  t.spin(torque, 10000);  // the spring reaches the limit within the first ~1,500 steps
  const double before = t.s.particles.angular_velocity[0].z;
  t.spin(torque, 10000);
  const double gained = t.s.particles.angular_velocity[0].z - before;
  // Twisting at the limit: d(omega)/dt = (T - (2/3) mu_t a Fn) / I exactly, up to round-off.
  EXPECT_NEAR(gained, 10000 * time_step * (torque - limit) / t.inertia, 1e-9 * gained);
  EXPECT_NEAR(std::abs(t.moment().z), limit, 1e-12 * limit);
}

// The elastic energy measure() reports holds the twisting spring's Mt^2 / (2 kt) beside the
// normal spring's.
TEST(TwistingResistance, MeasuredElasticEnergyCountsTheTwistingSpring) {
  TwistedSphere t;
  t.spin(0.3 * twisting_limit(radius), 500);
  const double twist = t.moment().z;
  ASSERT_NE(twist, 0.0);
  const double normal = 0.5 * kn * overlap * overlap;
  const double twisting = 0.5 * twist * twist / twisting_stiffness(radius);
  // Round-off of a few products.
  EXPECT_NEAR(measure(t.s, StrainReference::of(t.s.walls.box)).elastic_energy, normal + twisting,
              1e-12 * (normal + twisting));
}

}  // namespace
}  // namespace creepdem
