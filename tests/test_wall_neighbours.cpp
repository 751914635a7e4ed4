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

}  // namespace
}  // namespace creepdem
