// The thread count does not change results: each pair's force is computed on its own and each
// sphere sums its pairs in a fixed order, so 1 and 2 threads agree bit for bit.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "creepdem/integrate/integrator.hpp"
#include "creepdem/protocol/sample_generation.hpp"
#include "creepdem/walls/servo.hpp"

namespace creepdem {
namespace {

System dense_sample(laws::FrictionLawKind friction) {
  System s;
  GenerationSettings g;
  g.box = {{0, 0, 0}, {0.02, 0.02, 0.04}};  // Table 1: 3353 spheres
  g.seed = 9;
  g.growth_steps = 3000;
  g.settle_steps = 500;
  const auto radii = place_spheres(s, g);
  s.time_step = 0.2 * critical_time_step(s.particles, s.max_stiffness());
  s.neighbours.set_skin(1.5e-4);
  grow_to_full_size(s, g, radii);
  s.model.friction = friction;
  return s;
}

// 2,000 steps of platen compression with servo lateral walls.
System compress(System s, int threads) {
  omp_set_num_threads(threads);
  const std::array<AxisControl, 3> controls = {AxisControl{WallControl::stress, 1e6, 0, 0},
                                               AxisControl{WallControl::stress, 1e6, 0, 0},
                                               AxisControl{WallControl::velocity, 0, 0.001, 0}};
  for (int k = 0; k < 2000; ++k) {
    apply_wall_controls(s.walls, controls, ServoSettings{}, s.time_step, s.time);
    s.step();
  }
  omp_set_num_threads(omp_get_num_procs());
  return s;
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

class ThreadCount : public ::testing::TestWithParam<laws::FrictionLawKind> {};

TEST_P(ThreadCount, OneAndTwoThreadsAgreeBitForBit) {
  const System start = dense_sample(GetParam());
  ASSERT_GT(start.particles.size(), 2000u);  // above min_parallel_spheres: the threads share the work
  const System one = compress(start, 1);
  const System two = compress(start, 2);
  EXPECT_TRUE(same_bits(one.particles.position, two.particles.position));
  EXPECT_TRUE(same_bits(one.particles.velocity, two.particles.velocity));
  EXPECT_TRUE(same_bits(one.particles.angular_velocity, two.particles.angular_velocity));
  for (int w = 0; w < wall_count; ++w) EXPECT_EQ(one.walls.loads.normal_force[w], two.walls.loads.normal_force[w]);
  // The run did something: the platens moved and contacts slid.
  EXPECT_NE(one.walls.box.upper.z, start.walls.box.upper.z);
}

INSTANTIATE_TEST_SUITE_P(
    Laws, ThreadCount,
                         ::testing::Values(laws::FrictionLawKind::coulomb, laws::FrictionLawKind::rate_process,
                                           laws::FrictionLawKind::rate_process_paper),
    [](const auto& law) { return std::string(laws::friction_laws[static_cast<int>(law.param)].name); });

}  // namespace
}  // namespace creepdem
