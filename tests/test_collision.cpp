// Head-on collisions without damping against the closed form of a linear spring contact:
// duration pi sqrt(m_eff / kn) and coefficient of restitution 1.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"

namespace creepdem {
namespace {

using testing::collide;

TEST(Collision, TwoSpheresHeadOnMatchSpringPeriodAndRestitution) {
  System s = testing::free_system(0.5);
  const double r1 = 1e-3, r2 = 0.8e-3;
  s.particles.add_sphere({0, 0, 0}, r1, testing::density);
  s.particles.add_sphere({r1 + r2 + 1e-6, 0, 0}, r2, testing::density);
  s.particles.velocity[0] = {0.05, 0, 0};
  s.particles.velocity[1] = {-0.05, 0, 0};
  const double m1 = s.particles.mass[0], m2 = s.particles.mass[1];
  const double m_eff = m1 * m2 / (m1 + m2);
  // 1/2000 of the smallest period: the contact start and end are each found within dt.
  s.time_step = 0.001 * std::sqrt(m_eff / s.model.spring_values.real("contact.normal_stiffness"));
  const auto result = collide(
      s, [&] { return norm(s.particles.position[1] - s.particles.position[0]) - r1 - r2; },
      [&] { return s.particles.velocity[1].x - s.particles.velocity[0].x; });
  const double expected = M_PI * std::sqrt(m_eff / s.model.spring_values.real("contact.normal_stiffness"));
  // The duration is resolved to one step (0.03% of it); 1% is the bound asked for.
  EXPECT_NEAR(result.duration / expected, 1.0, 0.01);
  EXPECT_NEAR(result.restitution, 1.0, 0.005);
  // A head-on impact carries no tangential force: no spin.
  EXPECT_EQ(norm(s.particles.angular_velocity[0]), 0.0);
}

TEST(Collision, SphereOnWallMatchesSpringPeriodAndRestitution) {
  System s = testing::free_system();
  s.walls.enabled = true;
  s.walls.box = {{-0.01, -0.01, 0.0}, {0.01, 0.01, 0.02}};
  s.model.wall.normal_stiffness = 2e6;  // differs from kn, to check the wall's own stiffness is used
  const double r = 0.9e-3;
  s.particles.add_sphere({0, 0, r + 1e-6}, r, testing::density);
  s.particles.velocity[0] = {0, 0, -0.1};
  const double m = s.particles.mass[0];
  s.time_step = 0.001 * std::sqrt(m / *s.model.wall.normal_stiffness);
  const auto result = collide(
      s, [&] { return s.particles.position[0].z - r - s.walls.box.lower.z; },
      [&] { return s.particles.velocity[0].z; });
  const double expected = M_PI * std::sqrt(m / *s.model.wall.normal_stiffness);
  EXPECT_NEAR(result.duration / expected, 1.0, 0.01);
  EXPECT_NEAR(result.restitution, 1.0, 0.005);
}

TEST(Collision, LocalDampingGivesClosedFormRestitution) {
  // Local damping stiffens loading to (1+alpha) k and softens unloading to (1-alpha) k, so
  // energy balance gives e = sqrt((1 - alpha) / (1 + alpha)).
  System s = testing::free_system();
  s.damping = 0.3;
  const double r = 1e-3;
  s.particles.add_sphere({0, 0, 0}, r, testing::density);
  s.particles.add_sphere({2 * r + 1e-6, 0, 0}, r, testing::density);
  s.particles.velocity[0] = {0.05, 0, 0};
  s.particles.velocity[1] = {-0.05, 0, 0};
  s.time_step = 0.001 * std::sqrt(s.particles.mass[0] / 2e6);
  const auto result = collide(
      s, [&] { return norm(s.particles.position[1] - s.particles.position[0]) - 2 * r; },
      [&] { return s.particles.velocity[1].x - s.particles.velocity[0].x; });
  // Same 1%-of-duration resolution as the undamped cases.
  EXPECT_NEAR(result.restitution, std::sqrt(0.7 / 1.3), 0.01 * std::sqrt(0.7 / 1.3));
}

}  // namespace
}  // namespace creepdem
