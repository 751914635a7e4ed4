// The spheres listed near each wall include every sphere touching it, through sphere motion,
// wall motion and the rebuilds both trigger: the sphere-wall loop visits only the listed ones.
#include <gtest/gtest.h>

#include <algorithm>

#include "creepdem/simulation/system.hpp"
#include "helpers.hpp"

namespace creepdem {
namespace {

TEST(WallNeighbours, ListEveryTouchingSphereAsSpheresAndWallsMove) {
  Random random(11);
  System s;
  const double side = 0.015;
  for (int i = 0; i < 800; ++i)
    s.particles.add_sphere({random.uniform(0, side), random.uniform(0, side), random.uniform(0, side)},
                           random.uniform(0.5e-3, 1.0e-3), testing::density);
  s.walls.box = {{0, 0, 0}, {side, side, side}};
  s.neighbours.set_skin(1e-4);
  s.prepare();
  long builds = s.neighbours.build_count(), touching_seen = 0;
  for (int step = 0; step < 300; ++step) {
    for (auto& x : s.particles.position)
      x += Vec3{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)} * 1e-5;
    // Walls creep in and out by up to 1/8 of the skin a step: rebuilds come from both causes.
    for (int a = 0; a < 3; ++a) {
      s.walls.box.lower[a] += random.uniform(-1, 1) * 1.25e-5;
      s.walls.box.upper[a] += random.uniform(-1, 1) * 1.25e-5;
    }
    s.update_neighbours();
    for (int axis = 0; axis < 3; ++axis)
      for (int side_index = 0; side_index < 2; ++side_index) {
        const auto& listed = s.near_walls.spheres_near(wall_index(axis, side_index));
        ASSERT_TRUE(std::is_sorted(listed.begin(), listed.end()));
        for (std::uint32_t i = 0; i < s.particles.size(); ++i) {
          if (wall_contact(s.walls.box, s.particles.position[i], s.particles.radius[i], axis, side_index)
                  .normal_overlap <= 0.0)
            continue;
          ++touching_seen;
          ASSERT_TRUE(std::binary_search(listed.begin(), listed.end(), i))
              << "sphere " << i << " touches wall " << wall_index(axis, side_index) << " unlisted, step " << step;
        }
      }
  }
  EXPECT_GT(s.neighbours.build_count() - builds, 20);  // the check ran across many rebuilds
  EXPECT_GT(touching_seen, 10000);                     // and saw many wall contacts
}

TEST(WallNeighbours, AWallMovingAloneTriggersARebuild) {
  // Spheres at rest: only the wall's own motion (beyond half the skin) can make a new contact.
  System s;
  s.particles.add_sphere({0.005, 0.005, 0.005}, 1e-3, testing::density);
  s.walls.box = {{0, 0, 0}, {0.01, 0.01, 0.01}};
  s.neighbours.set_skin(1e-4);
  s.prepare();
  EXPECT_TRUE(s.near_walls.spheres_near(wall_index(0, 1)).empty());
  s.walls.box.upper.x = 0.005 + 1e-3 - 1e-6;  // now overlapping the sphere by 1 um
  s.update_neighbours();
  EXPECT_EQ(s.near_walls.spheres_near(wall_index(0, 1)).size(), 1u);
}

// The sphere-wall histories lie beside the spheres listed near each wall, so a rebuild must
// carry each history to its sphere's new place in the list. A sphere slides along a frictional
// wall with the lists rebuilt every step; half way, a sphere of lower index joins the same wall,
// which moves the first one's place in the list. Both shears must be the elastic closed form
// |Fs| = ks v dt n over their own n steps in contact (far below mu Fn, so no slip).
TEST(WallNeighbours, HistoriesFollowTheirSpheresThroughRebuilds) {
  System s;
  s.damping = 0.0;
  s.model.wall_friction_coefficient = 0.5;
  const double side = 0.01, r = 1e-3, overlap = 1e-5, speed = 1e-3, dt = 1e-6;
  s.walls.box = {{0, 0, 0}, {side, side, side}};
  s.neighbours.set_skin(1e-4);
  s.particles.add_sphere({0.004, 0.005, 0.0075}, r, testing::density);             // joins later
  s.particles.add_sphere({side - r + overlap, 0.005, 0.0025}, r, testing::density);  // slides from the start
  const int wall = wall_index(0, 1);
  const double increment = s.model.spring_values.real("contact.tangential_stiffness") * speed * dt;  // N of shear a step
  const double normal_force = s.model.spring_values.real("contact.normal_stiffness") * overlap;  // walls' kn: unset, kn
  ASSERT_LT(300 * increment, 0.1 * s.model.wall_friction_coefficient * normal_force);
  s.particles.velocity[1] = {0, speed, 0};
  for (int step = 1; step <= 300; ++step) {
    if (step == 151) {
      s.particles.position[0].x = side - r + overlap;
      s.particles.velocity[0] = {0, speed, 0};
    }
    // Positions moved by hand (the test sees the contact law alone), lists rebuilt every step.
    for (std::size_t i = 0; i < 2; ++i) s.particles.position[i].y += s.particles.velocity[i].y * dt;
    s.build_lists();
    ASSERT_EQ(s.near_walls.states_near(wall).size(), s.near_walls.spheres_near(wall).size());
    compute_contact_forces(s.particles, s.neighbours, s.walls, s.near_walls, s.model, 1.0, dt, s.pair_scratch);
    // Round-off: n additions of one increment, each rounding by at most half an ulp.
    const double tolerance = 1e-12 * step * increment;
    EXPECT_NEAR(std::abs(s.particles.force[1].y), step * increment, tolerance) << "step " << step;
    EXPECT_NEAR(std::abs(s.particles.force[0].y), step > 150 ? (step - 150) * increment : 0.0, tolerance)
        << "step " << step;
    EXPECT_NEAR(s.particles.force[1].x, -normal_force, 1e-9 * normal_force);
  }
  EXPECT_EQ(s.near_walls.spheres_near(wall).size(), 2u);
  const ContactState* history = s.near_walls.state_of(wall, 1);
  ASSERT_NE(history, nullptr);
  EXPECT_NEAR(norm(history->shear_force), 300 * increment, 300e-12 * increment);
  EXPECT_EQ(s.near_walls.state_of(wall_index(0, 0), 1), nullptr);  // not near the other x wall
}

}  // namespace
}  // namespace creepdem
