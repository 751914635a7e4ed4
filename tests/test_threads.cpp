// The thread count does not change results: each pair's force is computed on its own and each
// sphere sums its pairs in a fixed order, so 1 and 2 threads agree bit for bit.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <random>
#include <stdexcept>

#include "creepdem/platform/avx2_records.hpp"
#include "creepdem/platform/avx512_records.hpp"
#include "creepdem/integrate/integrator.hpp"
#include "creepdem/measure/measurements.hpp"
#include "creepdem/particles/spatial_order.hpp"
#include "creepdem/protocol/sample_generation.hpp"
#include "creepdem/protocol/stage.hpp"
#include "creepdem/walls/servo.hpp"

namespace creepdem {
namespace {

template <typename Normal = laws::LinearNormal, typename Tangential = laws::LinearTangential>
System dense_sample(int friction, bool periodic = false) {
  System s;
  s.periodic = periodic;
  s.walls.enabled = !periodic;
  s.model.normal = laws::NormalLaws::index_of<Normal>();
  s.model.tangential = laws::TangentialLaws::index_of<Tangential>();
  GenerationSettings g;
  g.box = {{0, 0, 0}, {0.02, 0.02, 0.04}};  // Table 1: 3353 spheres
  g.seed = 9;
  g.growth_steps = 3000;
  g.settle_steps = 500;
  g.periodic = periodic;
  const auto radii = place_spheres(s, g);
  s.time_step = 0.2 * critical_time_step(s.particles, laws::largest_stiffness(s.model, 0.5 * g.diameter_max));
  s.neighbours.set_skin(1.5e-4);
  grow_to_full_size(s, g, radii);
  s.model.friction = friction;
  return s;
}

// Platen compression with servo lateral walls.
const std::array<AxisControl, 3> platen_compression = {AxisControl{WallControl::stress, 1e6, 0, 0},
                                                           AxisControl{WallControl::stress, 1e6, 0, 0},
                                                           AxisControl{WallControl::velocity, 0, 0.001, 0}};

// 2,000 steps of it; all but the last open the next (System::step_opening_next).
System compress(System s, int threads, int steps = 2000) {
  omp_set_num_threads(threads);
  run_controlled_steps(s, platen_compression, ServoSettings{}, steps, 0.0);
  omp_set_num_threads(omp_get_num_procs());
  return s;
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

// Every friction law of the list, by its place there.
class ThreadCount : public ::testing::TestWithParam<int> {};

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
  // The memory target, contacts and threads' workspace included: under 1 KiB a
  // sphere (capacities of every per-sphere and per-pair array; ~770-810 bytes when written).
  const double spheres = static_cast<double>(start.particles.size());
  EXPECT_LT(static_cast<double>(one.memory_bytes()) / spheres, 1024.0);
  EXPECT_LT(static_cast<double>(two.memory_bytes()) / spheres, 1024.0);
}

// The same under Hertz-Mindlin springs, whose stiffness each contact computes from its overlap.
TEST(ThreadCount, HertzMindlinAgreesOnOneAndTwoThreads) {
  const System start =
      dense_sample<laws::HertzNormal, laws::MindlinTangential>(laws::friction_law_index<laws::EyringSlider>);
  const System one = compress(start, 1, 1000);
  const System two = compress(start, 2, 1000);
  EXPECT_TRUE(same_bits(one.particles.position, two.particles.position));
  EXPECT_TRUE(same_bits(one.particles.velocity, two.particles.velocity));
  EXPECT_TRUE(same_bits(one.particles.angular_velocity, two.particles.angular_velocity));
  for (int w = 0; w < wall_count; ++w) EXPECT_EQ(one.walls.loads.normal_force[w], two.walls.loads.normal_force[w]);
  EXPECT_NE(one.walls.box.upper.z, start.walls.box.upper.z);
}

// In a periodic cell: the branches to the nearest images, the affine drift of a deforming cell
// and its stress sums (per sphere, the cross pairs' from their slots, then per group in order),
// which the servo reads at every step, agree too.
TEST(ThreadCount, PeriodicCellAgreesOnOneAndTwoThreads) {
  const System start = dense_sample(laws::friction_law_index<laws::EyringSlider>, true);
  const System one = compress(start, 1, 1000);
  const System two = compress(start, 2, 1000);
  ASSERT_FALSE(two.pair_scratch.cross_pair.empty());
  if (avx512_available() || avx2_available()) {  // the vector paths take the images as the portable ones do
    allow_avx512(false);
    allow_avx2(false);
    const System portable = compress(start, 1, 1000);
    allow_avx512(true);
    allow_avx2(true);
    EXPECT_TRUE(same_bits(one.particles.position, portable.particles.position));
    EXPECT_TRUE(same_bits(one.particles.velocity, portable.particles.velocity));
  }
  EXPECT_TRUE(same_bits(one.particles.position, two.particles.position));
  EXPECT_TRUE(same_bits(one.particles.velocity, two.particles.velocity));
  EXPECT_TRUE(same_bits(one.particles.angular_velocity, two.particles.angular_velocity));
  for (int w = 0; w < wall_count; ++w) {
    EXPECT_EQ(one.walls.loads.normal_force[w], two.walls.loads.normal_force[w]);
    EXPECT_EQ(one.walls.loads.stiffness[w], two.walls.loads.stiffness[w]);
  }
  EXPECT_TRUE(one.walls.box.lower == two.walls.box.lower && one.walls.box.upper == two.walls.box.upper);
  EXPECT_NE(one.walls.box.upper.z, start.walls.box.upper.z);
  EXPECT_NE(one.walls.box.upper.x, start.walls.box.upper.x);  // the servo moved the lateral faces
}

// Simple shear of the cell (its tilt at a rate, sigma_zz held): the same bits on one and two
// threads, tilt and shear stress included.
TEST(ThreadCount, TiltingCellAgreesOnOneAndTwoThreads) {
  const System start = dense_sample(laws::friction_law_index<laws::EyringSlider>, true);
  const std::array<AxisControl, 3> held = {AxisControl{}, AxisControl{}, AxisControl{WallControl::stress, 1e6, 0, 0}};
  const auto sheared = [&](int threads) {
    System s = start;
    omp_set_num_threads(threads);
    run_controlled_steps(s, held, ServoSettings{}, 1000, 0.0, CellShearControl{ShearControl::rate, 20.0, 0.0, 0.0});
    omp_set_num_threads(omp_get_num_procs());
    return s;
  };
  const System one = sheared(1), two = sheared(2);
  ASSERT_NE(one.tilt, 0.0);
  EXPECT_TRUE(same_bits(one.particles.position, two.particles.position));
  EXPECT_TRUE(same_bits(one.particles.velocity, two.particles.velocity));
  EXPECT_TRUE(same_bits(one.particles.angular_velocity, two.particles.angular_velocity));
  EXPECT_EQ(one.tilt, two.tilt);
  EXPECT_EQ(one.shear_stress(), two.shear_stress());
  EXPECT_GT(one.shear_stress(), 0.0);
}

// The same with rolling resistance (and twisting), whose moments a cross pair leaves in its
// slot for its row's sphere beside the shear force's.
void expect_rolling_law_agrees_on_one_and_two_threads(int rolling_law) {
  System start = dense_sample(laws::friction_law_index<laws::EyringSlider>);
  start.model.rolling = rolling_law;
  start.model.rolling_values.set("contact.wall_rolling_friction_coefficient", 0.05);
  const System one = compress(start, 1, 1000);
  const System two = compress(start, 2, 1000);
  ASSERT_FALSE(two.pair_scratch.cross_pair.empty());
  EXPECT_TRUE(same_bits(one.particles.position, two.particles.position));
  EXPECT_TRUE(same_bits(one.particles.angular_velocity, two.particles.angular_velocity));
  EXPECT_TRUE(same_bits(one.neighbours.rolling_moment(), two.neighbours.rolling_moment()));
  for (int w = 0; w < wall_count; ++w) EXPECT_EQ(one.walls.loads.normal_force[w], two.walls.loads.normal_force[w]);
  double largest = 0.0;
  for (const Vec3& m : one.neighbours.rolling_moment()) largest = std::max(largest, norm(m));
  EXPECT_GT(largest, 0.0);
}

TEST(ThreadCount, RollingResistanceAgreesOnOneAndTwoThreads) {
  expect_rolling_law_agrees_on_one_and_two_threads(laws::RollingLaws::index_of<laws::ElasticPlasticRolling>());
}

TEST(ThreadCount, TwistingResistanceAgreesOnOneAndTwoThreads) {
  expect_rolling_law_agrees_on_one_and_two_threads(laws::RollingLaws::index_of<laws::ElasticPlasticTwisting>());
}

// From 16,384 spheres the pair loop fetches data ahead and the cross pairs read their row
// spheres from the copies that the other thread writes as it moves them (PairContributions::
// ghost_*): the Table 1 sample tiled 2 x 2 x 2 (26,824 spheres) takes that path, on one thread
// and on two, with the same bits. The tiles' seams are not in equilibrium: 60 steps are enough
// to move every sphere without letting the seams' overlaps grow.
TEST(ThreadCount, LargeSampleAgreesOnOneAndTwoThreads) {
  const System start = tiled_sample(dense_sample(laws::friction_law_index<laws::EyringSlider>), 2, 2650.0, 2e-3);
  ASSERT_GE(start.particles.size(), 16384u);  // pair_sweep.cpp's prefetch_from_spheres
  const System one = compress(start, 1, 60);
  const System two = compress(start, 2, 60);
  ASSERT_FALSE(two.pair_scratch.cross_pair.empty());
  EXPECT_TRUE(same_bits(one.particles.position, two.particles.position));
  EXPECT_TRUE(same_bits(one.particles.velocity, two.particles.velocity));
  EXPECT_TRUE(same_bits(one.particles.angular_velocity, two.particles.angular_velocity));
  for (int w = 0; w < wall_count; ++w) EXPECT_EQ(one.walls.loads.normal_force[w], two.walls.loads.normal_force[w]);
  EXPECT_FALSE(same_bits(one.particles.position, start.particles.position));
}

// The vector paths (AVX-512 lane copies and contact test by eight, AVX2 lane copies) only move
// data and make the same decisions: with them off, on one thread and on two (where every pair
// goes through the portable test, cross pairs' stand-in reads too), with AVX2 alone, and with
// every path the CPU has, on two threads, the same bits.
TEST_P(ThreadCount, PortableAndVectorPathsAgreeBitForBit) {
  if (!avx512_available() && !avx2_available()) GTEST_SKIP() << "this CPU has neither AVX-512 nor AVX2";
  const System start = dense_sample(GetParam());
  const bool had_avx512 = avx512_available();
  allow_avx512(false);
  allow_avx2(false);
  const System portable = compress(start, 1, 1000);
  const System portable_two = compress(start, 2, 1000);
  allow_avx2(true);
  const System avx2 = compress(start, 1, 1000);
  allow_avx512(true);
  const System vector = compress(start, 2, 1000);
  EXPECT_EQ(avx512_available(), had_avx512);
  for (const System* other : {&portable_two, &avx2, &vector}) {
    EXPECT_TRUE(same_bits(portable.particles.position, other->particles.position));
    EXPECT_TRUE(same_bits(portable.particles.velocity, other->particles.velocity));
    EXPECT_TRUE(same_bits(portable.particles.angular_velocity, other->particles.angular_velocity));
  }
  EXPECT_NE(portable.walls.box.upper.z, start.walls.box.upper.z);
}

// Threads split the rows into blocks; a pair joining two blocks is solved by the later one's
// thread, and its row's sphere adds its share last. With the spheres numbered at random half
// the pairs are such pairs, and with
// three threads on two cores the blocks are more than the cores: still the same bits.
TEST(ThreadCount, AnyNumberingAndThreeThreadsAgreeBitForBit) {
  System start = dense_sample(laws::friction_law_index<laws::Coulomb>);
  std::vector<std::uint32_t> order(start.particles.size());
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), std::mt19937(5));
  renumber(start.particles, order);
  start.near_walls.clear();  // its histories are listed by the old numbers
  start.prepare();
  const System one = compress(start, 1, 300);
  const System two = compress(start, 2, 300);
  const System three = compress(start, 3, 300);
  // The hard case: a third of the pairs or more join the blocks (a boundary in space: a few percent).
  ASSERT_GT(two.pair_scratch.cross_pair.size(), two.neighbours.pair_count() / 3);
  // The cross pairs have a slot each, and the other pairs none.
  const auto& slots = two.pair_scratch.cross_slot;
  const auto has_slot = [](std::uint32_t slot) { return slot != no_cross_slot; };
  EXPECT_EQ(two.pair_scratch.cross_force_on_second.size(),
            static_cast<std::size_t>(std::count_if(slots.begin(), slots.end(), has_slot)));
  EXPECT_LT(two.pair_scratch.cross_pair.size(), two.neighbours.pair_count());
  EXPECT_TRUE(same_bits(one.particles.position, two.particles.position));
  EXPECT_TRUE(same_bits(one.particles.position, three.particles.position));
  EXPECT_TRUE(same_bits(one.particles.angular_velocity, three.particles.angular_velocity));
  EXPECT_NE(one.walls.box.upper.z, start.walls.box.upper.z);
}

// The neighbour skin is a cost, not a model parameter: a pair is listed before it can touch,
// and each sphere sums its contacts in partner order whatever else is listed, so any skin gives
// the same bits. A skin ten times thinner rebuilds the lists far more often, so this also
// checks that the rebuild rule never lets a contact go unlisted.
TEST(NeighbourSkin, ChangesNoResult) {
  const System start = dense_sample(laws::friction_law_index<laws::EyringSlider>);
  System thin = start;
  thin.neighbours.set_skin(start.neighbours.skin() / 10);  // rebuilt at the next step
  const long builds_before = thin.neighbours.build_count();
  const System wide_after = compress(start, 1, 1000);
  const System thin_after = compress(thin, 2, 1000);
  EXPECT_GT(thin_after.neighbours.build_count() - builds_before, 1);
  EXPECT_LT(thin_after.neighbours.pair_count(), wide_after.neighbours.pair_count());
  EXPECT_TRUE(same_bits(wide_after.particles.position, thin_after.particles.position));
  EXPECT_TRUE(same_bits(wide_after.particles.velocity, thin_after.particles.velocity));
  EXPECT_TRUE(same_bits(wide_after.particles.angular_velocity, thin_after.particles.angular_velocity));
  for (int w = 0; w < wall_count; ++w)
    EXPECT_EQ(wide_after.walls.loads.normal_force[w], thin_after.walls.loads.normal_force[w]);
}

// The same steps, each ended on its own (System::step).
System compress_step_by_step(System s, int threads, int steps) {
  omp_set_num_threads(threads);
  for (int k = 0; k < steps; ++k) {
    apply_wall_controls(s.walls, platen_compression, ServoSettings{}, s.time_step, s.time);
    s.step();
  }
  omp_set_num_threads(omp_get_num_procs());
  return s;
}

// step_opening_next() runs each sphere's closing kick and the next step's kick and drift in
// one pass: the same operations in the same order as two plain steps, so the same bits. A thin
// skin makes the fused drift decide many rebuilds of the list.
TEST(StepOpeningNext, ChangesNoBitOfPlainSteps) {
  System start = dense_sample(laws::friction_law_index<laws::EyringSlider>);
  start.neighbours.set_skin(start.neighbours.skin() / 10);  // rebuilt at the next step
  const long builds_before = start.neighbours.build_count();
  for (int threads : {1, 2}) {
    const System plain = compress_step_by_step(start, threads, 600);
    const System fused = compress(start, threads, 600);
    EXPECT_GT(fused.neighbours.build_count() - builds_before, 5) << threads;
    EXPECT_EQ(fused.neighbours.build_count(), plain.neighbours.build_count()) << threads;
    EXPECT_FALSE(fused.spheres_ahead());
    EXPECT_EQ(fused.step_count, plain.step_count);
    EXPECT_EQ(fused.time, plain.time);
    EXPECT_TRUE(same_bits(plain.particles.position, fused.particles.position)) << threads;
    EXPECT_TRUE(same_bits(plain.particles.velocity, fused.particles.velocity)) << threads;
    EXPECT_TRUE(same_bits(plain.particles.angular_velocity, fused.particles.angular_velocity)) << threads;
    EXPECT_TRUE(same_bits(plain.particles.force, fused.particles.force)) << threads;
    for (int w = 0; w < wall_count; ++w)
      EXPECT_EQ(plain.walls.loads.normal_force[w], fused.walls.loads.normal_force[w]) << threads;
  }
  // Half a step ahead, the spheres are not there to be measured; a plain step brings them back.
  System ahead = start;
  ahead.step_opening_next();
  ASSERT_TRUE(ahead.spheres_ahead());
  EXPECT_THROW(measure(ahead, StrainReference::of(ahead.walls.box)), std::logic_error);
  ahead.step();
  EXPECT_NO_THROW(measure(ahead, StrainReference::of(ahead.walls.box)));
  // The drift into the next step used this time step: changing it in between is refused.
  ahead.step_opening_next();
  ahead.time_step *= 0.5;
  EXPECT_THROW(ahead.step(), std::logic_error);
}

INSTANTIATE_TEST_SUITE_P(
    Laws, ThreadCount, ::testing::Range(0, static_cast<int>(laws::FrictionLaws::size)),
    [](const auto& law) { return std::string(laws::FrictionLaws::names[static_cast<std::size_t>(law.param)]); });

}  // namespace
}  // namespace creepdem
