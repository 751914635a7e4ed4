// The periodic cell: nearest images, the neighbour list over them, a packing's forces and
// stress unchanged by a translation, a contact kept as its spheres cross a face, a gas that
// conserves momentum and energy, the cell's stress as the Love-Weber sum, and its servo
// holding stress paths and creep.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include "creepdem/geometry/periodic_cell.hpp"
#include "creepdem/measure/measurements.hpp"
#include "creepdem/measure/touching_pairs.hpp"
#include "creepdem/protocol/random.hpp"
#include "creepdem/protocol/stage.hpp"
#include "affine_shear.hpp"
#include "helpers.hpp"
#include "pair_search.hpp"
#include "stage_runs.hpp"

namespace creepdem {
namespace {

constexpr double length = 0.01;  // m, the cubic cell of the small tests

// A cubic periodic cell of `length` with no spheres, no damping, Coulomb mu.
System empty_cell(double friction = 0.0) {
  System s = testing::free_system(friction);
  s.periodic = true;
  s.walls.box = {{0, 0, 0}, {length, length, length}};
  return s;
}

TEST(PeriodicCell, NearestImageLiesWithinHalfAPeriod) {
  const PeriodicCell cell = PeriodicCell::of({{0, 0, 0}, {2.0, 4.0, 8.0}}, {}, {});
  const Vec3 b = cell.nearest({1.5, -3.0, 3.9});
  EXPECT_DOUBLE_EQ(b.x, -0.5);  // 1.5 - 2
  EXPECT_DOUBLE_EQ(b.y, 1.0);   // -3 + 4
  EXPECT_DOUBLE_EQ(b.z, 3.9);   // already the nearest
  // Without periodicity every branch is itself, bit for bit, -0 and all.
  const PeriodicCell none;
  const Vec3 raw{-0.0, 1e300, -7.25};
  const Vec3 same = none.nearest(raw);
  EXPECT_EQ(std::memcmp(&raw, &same, sizeof(Vec3)), 0);
  EXPECT_FALSE(none.periodic());
}

TEST(PeriodicCell, WrappedPositionsLieInTheCell) {
  const PeriodicCell cell = PeriodicCell::of({{-1, 0, 0}, {1, 1, 1}}, {}, {});
  const Vec3 w = cell.wrapped({1.25, -0.25, 3.5});
  EXPECT_DOUBLE_EQ(w.x, -0.75);
  EXPECT_DOUBLE_EQ(w.y, 0.75);
  EXPECT_DOUBLE_EQ(w.z, 0.5);
}

TEST(PeriodicCell, AffineFieldCarriesTheFacesAtTheirVelocities) {
  const PeriodicCell cell = PeriodicCell::of({{0, 0, 0}, {1, 2, 4}}, {0.1, 0, -0.2}, {-0.1, 0.3, 0.2});
  const Vec3 lower = cell.affine_velocity_at({0, 0, 0}), upper = cell.affine_velocity_at({1, 2, 4});
  EXPECT_DOUBLE_EQ(lower.x, 0.1);
  EXPECT_DOUBLE_EQ(upper.x, -0.1);
  EXPECT_DOUBLE_EQ(upper.y, 0.3);
  EXPECT_DOUBLE_EQ(lower.z, -0.2);
  EXPECT_DOUBLE_EQ(upper.z, 0.2);
  EXPECT_DOUBLE_EQ(cell.rate.z, 0.1);  // (0.2 - -0.2) / 4
}

// Spheres at random in the cell (overlaps allowed): the list holds exactly the pairs whose
// nearest images lie within r_i + r_j + skin, as a search over all 27 images of every pair finds.
TEST(PeriodicCell, NeighbourListEqualsASearchOverImages) {
  System s = empty_cell();
  Random random(11);
  for (int n = 0; n < 400; ++n)
    s.particles.add_sphere({random.uniform(0, length), random.uniform(0, length), random.uniform(-0.5 * length, 1.5 * length)},
                           random.uniform(3e-4, 6e-4), testing::density);
  s.neighbours.set_skin(2e-4);
  s.prepare();
  const auto searched = testing::pairs_within(s.particles, 2e-4, [](const Vec3& branch) {
    Vec3 closest = branch;
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int c = -2; c <= 2; ++c) {  // z spans three cells' worth of positions
          const Vec3 image = branch + Vec3{a * length, b * length, c * length};
          if (norm(image) < norm(closest)) closest = image;
        }
    return closest;
  });
  EXPECT_GT(searched.size(), 100u);
  EXPECT_EQ(testing::listed_pairs(s), searched);
}

TEST(PeriodicCell, ACellShorterThanTwiceTheReachIsRefused) {
  System s = empty_cell();
  s.walls.box.upper.x = 2.5e-3;  // reach 2 x 1 mm + skin
  s.particles.add_sphere({1e-3, 5e-3, 5e-3}, 1e-3, testing::density);
  s.neighbours.set_skin(1e-4);
  try {
    s.prepare();
    FAIL() << "a cell of 2.5 mm took spheres of 1 mm radius";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("periodic cell is 0.0025 m wide across its faces normal to x"), std::string::npos) << e.what();
  }
}

// A cell compressed until it is too narrow for its images stops the run, with the length and
// what to change, before any force is computed on it.
TEST(PeriodicCell, ACellCompressedTooShortStopsTheRun) {
  System s = empty_cell();
  s.particles.add_sphere({5e-3, 5e-3, 5e-3}, 1e-3, testing::density);
  s.neighbours.set_skin(1e-4);
  s.time_step = 1e-6;
  s.prepare();
  s.walls.set_inward_speed(0, 10.0);  // 2e-5 m a step off the length
  try {
    for (int step = 0; step < 1000; ++step) s.step();
    FAIL() << "the cell reached " << s.walls.box.length(0) << " m";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("periodic cell has narrowed to"), std::string::npos) << e.what();
    EXPECT_GT(s.walls.box.length(0), 2.0 * 2.1e-3 - 2.1e-5);  // stopped at the first step past the limit
  }
}

System isotropic_periodic_sample() { return testing::isotropic_sample(true); }

// The cell's stress, the servo's input, is the contacts' Love-Weber stress as measured, to
// round-off (the same sums, in another order).
TEST(PeriodicCell, CellStressIsTheLoveWeberStress) {
  const System s = isotropic_periodic_sample();
  const Measurement m = measure(s, StrainReference::of(s.walls.box));
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(m.wall_stress[a], m.contact_stress[static_cast<std::size_t>(a)], 1e-12 * 2e5);
    EXPECT_NEAR(m.wall_stress[a], 2e5, 0.005 * 2e5);  // the stage's tolerance
  }
  EXPECT_EQ(m.wall_contacts, 0);
  EXPECT_GT(m.coordination_number, 4.0);
  // No walls: the porosity is the cell's, free of the wall zone (about 0.45 at this size with walls).
  EXPECT_LT(m.porosity, 0.41);
}

// Every sphere moved by the same vector (not a multiple of the cell's lengths): each sphere's
// force and the cell's stress are those of the packing where it was. Positions of about 0.03 m
// carry absolute errors of about 1e-18 m into overlaps of about 1e-6 m, hence 1e-9 of the
// mean contact force (the net forces of a packing at rest are far smaller).
TEST(PeriodicCell, TranslatedPackingGivesTheSameForcesAndStress) {
  const System s = isotropic_periodic_sample();
  System moved = s;
  const Vec3 shift{0.37 * s.walls.box.length(0), -1.3 * s.walls.box.length(1), 2.1 * s.walls.box.length(2)};
  for (Vec3& x : moved.particles.position) x += shift;
  moved.prepare();
  System still = s;
  still.prepare();
  double mean_force = 0.0;
  long contacts = 0;
  for_each_touching_pair(still, [&](const TouchingPair& c) {
    mean_force += c.normal_force;
    ++contacts;
  });
  double largest_contact = 0.0;
  for (std::size_t k = 0; k < still.neighbours.pair_count(); ++k)
    largest_contact = std::max(largest_contact, norm(still.neighbours.state()[k].shear_force));
  ASSERT_GT(largest_contact, 0.0);  // histories carried into both
  mean_force /= static_cast<double>(contacts);
  ASSERT_GT(mean_force, 0.0);
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    EXPECT_LT(norm(moved.particles.force[i] - still.particles.force[i]), 1e-9 * mean_force) << i;
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(moved.walls.stress(a), still.walls.stress(a), 1e-9 * 2e5);
}

// Spheres carried by the cell's deformation alone (no velocity of their own, held by infinite
// mass): each contact's tangential displacement over a step, from the affine field's velocity
// across its branch, is the change of its branch that the affine drift made (in the cell before
// the step), to second order in the step's strain (3e-6 here: 1e-6 of it bounds the difference).
TEST(PeriodicCell, AffineDeformationShearsEachContactByItsBranchesChange) {
  System s = isotropic_periodic_sample();
  testing::hold_still(s);
  const std::vector<Vec3> before = s.particles.position;
  s.walls.set_inward_speed(2, 0.05);   // z shortening, x lengthening, y fixed: strains of about
  s.walls.set_inward_speed(0, -0.03);  // 3e-6 a step, far above round-off
  const PeriodicCell old_cell = s.cell();
  s.step();
  EXPECT_GT(testing::expect_slip_is_the_branch_change(s, before, old_cell, 1e-6), 300);
}

// Two spheres touching across the x faces, carried along x at the same speed (held by infinite
// mass) through the face and beyond: their pair stays listed through every rebuild, with its
// shear history, and its normal force stays the overlap's.
TEST(PeriodicCell, AContactCrossingAFaceKeepsItsHistory) {
  System s = empty_cell(0.5);
  const double r = 1e-3, overlap = 1e-6;
  s.particles.add_sphere({length - 0.5e-3, 5e-3, 5e-3}, r, testing::density);
  s.particles.add_sphere({2 * r - overlap - 0.5e-3, 5e-3, 5e-3}, r, testing::density);
  for (std::size_t i = 0; i < 2; ++i) {
    s.particles.inverse_mass[i] = s.particles.inverse_inertia[i] = 0.0;
    s.particles.velocity[i] = {10.0, 0.0, 0.0};
  }
  s.neighbours.set_skin(1e-4);
  s.time_step = 1e-7;
  s.prepare();
  ASSERT_EQ(s.neighbours.pair_count(), 1u);
  const double normal = norm(s.particles.force[0]);
  ASSERT_GT(normal, 0.0);
  const Vec3 shear{0.0, 0.2 * normal, 0.0};  // within mu Fn: it sticks
  s.neighbours.state()[0].shear_force = shear;
  const long builds = s.neighbours.build_count();
  for (int step = 0; step < 3000; ++step) s.step();  // 3 mm: both cross x = L
  EXPECT_GT(s.particles.position[0].x, length);
  EXPECT_GT(s.neighbours.build_count(), builds + 10);
  ASSERT_EQ(s.neighbours.pair_count(), 1u);
  EXPECT_NEAR(norm(s.neighbours.state()[0].shear_force - shear), 0.0, 1e-9 * norm(shear));
  // The second sphere is pushed along +x by the overlap's force, and dragged by the history.
  EXPECT_NEAR(s.particles.force[1].x, normal, 1e-6 * normal);
  EXPECT_NEAR(s.particles.force[1].y, shear.y, 1e-6 * normal);
}

// A dilute frictionless gas in a fixed cell, no damping: momentum is conserved to round-off
// (each contact's forces are equal and opposite, also across the faces), and the energy to the
// integrator's O((dt/t_c)^2) error (5e-3 bounds it at dt = 0.05 t_c).
TEST(PeriodicCell, GasConservesMomentumAndEnergy) {
  System s = empty_cell(0.0);
  Random random(5);
  const double r = 5e-4;
  while (s.particles.size() < 150) {
    const Vec3 x{random.uniform(0, length), random.uniform(0, length), random.uniform(0, length)};
    bool apart = true;
    for (const Vec3& y : s.particles.position)
      apart = apart && norm(s.cell().nearest(y - x)) > 2.05 * r;
    if (apart) s.particles.add_sphere(x, r, testing::density);
  }
  for (Vec3& v : s.particles.velocity) v = {random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
  s.neighbours.set_skin(2e-4);
  s.time_step = 0.05 * critical_time_step(s.particles, s.max_stiffness());
  s.prepare();
  const auto momentum = [&] {
    Vec3 total;
    for (std::size_t i = 0; i < s.particles.size(); ++i) total += s.particles.mass[i] * s.particles.velocity[i];
    return total;
  };
  const auto energy = [&] {
    const Measurement m = measure(s, StrainReference::of(s.walls.box));
    return m.kinetic_energy + m.elastic_energy;
  };
  const Vec3 p0 = momentum();
  const double e0 = energy();
  double scale = 0.0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) scale += s.particles.mass[i] * norm(s.particles.velocity[i]);
  const long steps = std::lround(2.0 * length / s.time_step);  // two cell lengths at 1 m/s
  for (long step = 0; step < steps; ++step) s.step();
  EXPECT_LT(norm(momentum() - p0), 1e-12 * scale);
  EXPECT_NEAR(energy(), e0, 5e-3 * e0);
  // It was a gas that collided, and crossed the faces.
  long across = 0;
  for (const Vec3& x : s.particles.position)
    across += x.x < 0 || x.x > length || x.y < 0 || x.y > length || x.z < 0 || x.z > length;
  EXPECT_GT(across, 20);
  EXPECT_GT(s.neighbours.build_count(), 10);
}

using testing::Recorded;
using testing::run;

// Drained triaxial compression in the cell (its z length shortened at 12.5 %/s, x and y under
// 200 kPa), then creep with all three stresses held where it ended: the servo holds each
// within 0.5 % at every measurement past the first (its lag is a fraction of one step's error).
TEST(PeriodicCell, ServoHoldsTheStressesInShearingAndCreep) {
  System s = isotropic_periodic_sample();
  StageSettings shear;
  shear.name = "triaxial";
  const AxisControl lateral{WallControl::stress, 2e5, 0, 0};
  shear.controls = {lateral, lateral, AxisControl{WallControl::velocity, 0, 1e-3, 0}};
  shear.max_duration = 0.04;  // 0.5 % of axial strain at 12.5 %/s
  const Recorded sheared = run(s, shear);
  ASSERT_GT(sheared.rows.size(), 20u);
  for (std::size_t n = 5; n < sheared.rows.size(); ++n)
    for (int a = 0; a < 2; ++a) EXPECT_NEAR(sheared.rows[n].wall_stress[a], 2e5, 0.005 * 2e5) << n;
  const Measurement& end = sheared.outcome.last;
  EXPECT_GT(end.deviator_stress, 1e5);  // the sample took load
  EXPECT_LT(end.volumetric_strain, end.axial_strain);  // and the cell widened (drained shearing)

  StageSettings creep;
  creep.name = "creep";
  for (auto& c : creep.controls) c = {WallControl::stress, 0, 0, 0};
  creep.hold_axial_stress = creep.hold_lateral_stress = true;
  creep.max_duration = 0.01;
  const Recorded held = run(s, creep);
  ASSERT_GT(held.rows.size(), 10u);
  for (std::size_t n = 1; n < held.rows.size(); ++n)
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(held.rows[n].wall_stress[a], end.wall_stress[a], 0.005 * end.wall_stress[a]) << n;
}

// Anisotropic consolidation at K = 0.5 in the cell ends on its targets.
TEST(PeriodicCell, AnisotropicConsolidationEndsOnTarget) {
  System s = isotropic_periodic_sample();
  StageSettings k;
  k.name = "K consolidation";
  const AxisControl lateral{WallControl::stress_ratio, 0, 0, 0, 0.5};
  k.controls = {lateral, lateral, AxisControl{WallControl::stress, 8e5, 0, 0}};
  k.max_duration = 0.2;
  k.stop_at_target_stress = true;
  const Recorded r = run(s, k);
  ASSERT_EQ(r.outcome.end, StageEnd::target_reached);
  EXPECT_NEAR(r.outcome.last.wall_stress.z, 8e5, 0.005 * 8e5);
  for (int a = 0; a < 2; ++a) EXPECT_NEAR(r.outcome.last.wall_stress[a], 4e5, 0.005 * 8e5);
}

// Constant-volume shearing: the lateral lengths follow the axial one so that the cell keeps
// its volume to round-off (1e-6 of it).
TEST(PeriodicCell, ConstantVolumeShearingKeepsTheVolume) {
  System s = isotropic_periodic_sample();
  StageSettings stage;
  stage.name = "undrained";
  const AxisControl lateral{WallControl::constant_volume, 0, 0, 0};
  stage.controls = {lateral, lateral, AxisControl{WallControl::velocity, 0, 1e-3, 0}};
  stage.max_duration = 0.04;
  const double volume = s.walls.box.volume();
  const Recorded r = run(s, stage);
  for (const Measurement& m : r.rows) EXPECT_NEAR(m.volume, volume, 1e-6 * volume);
  EXPECT_GT(r.outcome.last.axial_strain, 4e-3);
}

}  // namespace
}  // namespace creepdem
