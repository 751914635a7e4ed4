// A sphere pressed on another at constant overlap and pulled sideways: the tangential force
// grows as ks * u while sticking, then stays exactly at mu * Fn while sliding.
#include <gtest/gtest.h>

#include <cmath>

#include "creepdem/contact/forces.hpp"
#include "helpers.hpp"

namespace creepdem {
namespace {

TEST(Tangential, StickThenSlipAtCoulombLimit) {
  const double mu = 0.5, r = 1e-3, overlap = 3e-6;  // Fn = 3 N
  System s = testing::free_system(mu);
  s.particles.add_sphere({0, 0, 0}, r, testing::density);
  s.particles.add_sphere({2 * r - overlap, 0, 0}, r, testing::density);
  s.neighbours.build(s.particles);
  // Drive the second sphere along y at a fixed speed; positions are moved by hand, so the
  // test sees the contact law alone.
  const double speed = 1e-3, dt = 1e-6;  // 1 nm a step: slip starts after 1500 steps
  s.particles.velocity[1] = {0, speed, 0};
  const double ks = s.model.spring_values.real("contact.tangential_stiffness");
  bool slid = false;
  for (int step = 1; step <= 3000; ++step) {
    s.particles.position[1].y += speed * dt;
    compute_contact_forces(s.particles, s.neighbours, s.walls, s.near_walls, s.model, 1.0, dt, s.pair_scratch);
    const auto [normal_force, shear] = testing::force_parts(s, 0, 1);
    const Vec3 branch = s.particles.position[1] - s.particles.position[0];
    const double limit = mu * normal_force;
    const double elastic = ks * speed * dt * step;
    if (elastic < limit * (1 - 1e-9)) {
      // Sticking: ks governs. The only departure is the normal tilting by theta ~ u/d < 1e-3,
      // which shortens the tangential increments by cos(theta): relative error < 1e-6.
      EXPECT_NEAR(shear, elastic, 1e-6 * limit) << "step " << step;
      EXPECT_LT(dot(s.neighbours.state()[0].shear_force, Vec3{0, 1, 0}), 0.0);  // it resists the motion
    } else {
      slid = true;
      // Sliding: the cap is applied exactly (round-off only).
      EXPECT_NEAR(shear, limit, 1e-12 * limit) << "step " << step;
    }
    // Normal force is the linear spring of the current overlap (round-off only).
    EXPECT_NEAR(normal_force, s.model.spring_values.real("contact.normal_stiffness") * (2 * r - norm(branch)), 1e-12 * normal_force);
  }
  EXPECT_TRUE(slid);
  // Slip recorded: total slip = pulled distance - elastic stretch mu Fn / ks.
  const ContactState& state = s.neighbours.state()[0];
  const double pulled = 3000 * speed * dt;
  EXPECT_NEAR(state.accumulated_slip, pulled - mu * s.model.spring_values.real("contact.normal_stiffness") * overlap / ks, 1e-3 * pulled);
  // The overlap shrinks as the sphere moves off-axis (by u du / d a step), lowering mu Fn and
  // adding slip of relative size ~ mu kn u / (ks d) ~ 1e-3 on top of the pulling speed.
  EXPECT_NEAR(state.sliding_speed, speed, 2e-3 * speed);
}

TEST(Tangential, RigidRotationOfPairKeepsShearMagnitude) {
  // Rotating the contact normal must turn the stored force, not shrink or grow it.
  const Vec3 tilted_normal{std::cos(0.1), std::sin(0.1), 0};
  const Vec3 shear = laws::rotated_into_tangent_plane({0, 2.0, 0}, tilted_normal);
  EXPECT_NEAR(norm(shear), 2.0, 1e-15);
  EXPECT_NEAR(dot(shear, tilted_normal), 0.0, 1e-15);
  // No force stays none; a force along the normal has nothing left in the plane.
  EXPECT_EQ(laws::rotated_into_tangent_plane({}, tilted_normal), Vec3{});
  EXPECT_EQ(norm(laws::rotated_into_tangent_plane({1.0, 0, 0}, {1.0, 0, 0})), 0.0);
}

}  // namespace
}  // namespace creepdem
