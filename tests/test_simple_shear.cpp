// Simple shear of a periodic cell (its tilt): the nearest image and the wrap over the tilted
// lattice, the neighbour list over it, forces unchanged by a shift of a sphere along the tilted
// edge, the affine shear of every contact, the shear stress as the Love-Weber sum, shearing at
// a rate under a held normal stress, the servo holding a shear stress in creep, and the
// scenario's refusal of a tilt between walls.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "creepdem/analysis/creep_rate.hpp"
#include "creepdem/geometry/periodic_cell.hpp"
#include "creepdem/io/scenario.hpp"
#include "creepdem/measure/measurements.hpp"
#include "creepdem/protocol/random.hpp"
#include "creepdem/protocol/stage.hpp"
#include "affine_shear.hpp"
#include "helpers.hpp"
#include "pair_search.hpp"
#include "scenario_errors.hpp"
#include "stage_runs.hpp"

namespace creepdem {
namespace {

constexpr double length = 0.01;  // m, the cubic cell of the small tests

// A cell 2 x 3 x 4 (arbitrary units) tilted by `tilt`.
PeriodicCell tilted_cell(double tilt) { return PeriodicCell::of({{0, 0, 0}, {2.0, 3.0, 4.0}}, {}, {}, tilt); }

// The shortest of b + i a + j b + k c over the lattice's nearby vectors, by search.
Vec3 shortest_by_search(const PeriodicCell& cell, double tilt, const Vec3& branch) {
  Vec3 best = branch;
  for (int k = -3; k <= 3; ++k)
    for (int j = -3; j <= 3; ++j)
      for (int i = -4; i <= 4; ++i) {
        const Vec3 image = branch + Vec3{i * cell.period.x + k * tilt, j * cell.period.y, k * cell.period.z};
        if (norm(image) < norm(best)) best = image;
      }
  return best;
}

// For any branch whose nearest image is shorter than half the cell's narrowest width (any
// branch a contact can have), nearest() is the shortest over the lattice, to round-off; the
// tilt is held reduced, and tilt - Lx gives the same lattice.
TEST(SimpleShear, NearestImageOfATiltedCellIsTheShortestOverItsLattice) {
  Random random(5);
  for (const double tilt : {0.0, 0.3, 0.9, 1.7, -2.6}) {
    const PeriodicCell cell = tilted_cell(tilt);
    EXPECT_LE(std::abs(cell.tilt), 1.0 + 1e-15) << tilt;  // Lx / 2
    EXPECT_NEAR(cell.tilt, tilted_cell(tilt - 2.0).tilt, 1e-15);
    const Vec3 widths = cell.widths();
    const double half_width = 0.5 * std::min({widths.x, widths.y, widths.z});
    int tried = 0;
    for (int n = 0; n < 2000; ++n) {
      const Vec3 branch{random.uniform(-6, 6), random.uniform(-6, 6), random.uniform(-9, 9)};
      const Vec3 searched = shortest_by_search(cell, tilt, branch);
      if (norm(searched) >= half_width) continue;
      ++tried;
      const Vec3 nearest = cell.nearest(branch);
      EXPECT_LT(norm(nearest - searched), 1e-12) << tilt << " " << n;
    }
    EXPECT_GT(tried, 20) << tilt;
  }
}

// wrapped() moves a point by a lattice vector into the tilted cell: its own frame's coordinates
// (unsheared) lie in [origin, origin + period).
TEST(SimpleShear, WrappedPositionsLieInTheTiltedCell) {
  const PeriodicCell cell = tilted_cell(0.7);
  Random random(9);
  for (int n = 0; n < 500; ++n) {
    const Vec3 x{random.uniform(-7, 7), random.uniform(-7, 7), random.uniform(-11, 11)};
    const Vec3 w = cell.wrapped(x);
    const Vec3 own = cell.unsheared(w);
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(own[a], 0.0) << n;
      EXPECT_LT(own[a], cell.period[a]) << n;
    }
    // x - w = i a + j b + k c with whole i, j, k.
    const Vec3 d = x - w;
    const double k = d.z / cell.period.z, j = d.y / cell.period.y, i = (d.x - k * cell.tilt) / cell.period.x;
    for (const double turns : {i, j, k}) EXPECT_NEAR(turns, std::round(turns), 1e-9) << n;
  }
}

// A cubic periodic cell of `length`, tilted by `tilt`, with no spheres, no damping.
System empty_tilted_cell(double tilt) {
  System s = testing::free_system(0.0);
  s.periodic = true;
  s.walls.box = {{0, 0, 0}, {length, length, length}};
  s.tilt = tilt;
  return s;
}

// Spheres at random (overlaps allowed) in a tilted cell, tilts below and above Lx / 2: the list
// holds exactly the pairs whose nearest images lie within r_i + r_j + skin, as a search over the
// lattice's images finds.
TEST(SimpleShear, NeighbourListOfATiltedCellEqualsASearchOverImages) {
  for (const double tilt : {0.37 * length, 0.81 * length}) {
    System s = empty_tilted_cell(tilt);
    Random random(11);
    for (int n = 0; n < 400; ++n)
      s.particles.add_sphere({random.uniform(-length, 2 * length), random.uniform(0, length), random.uniform(0, length)},
                             random.uniform(3e-4, 6e-4), testing::density);
    s.neighbours.set_skin(2e-4);
    s.prepare();
    const PeriodicCell cell = s.cell();
    const auto searched = testing::pairs_within(
        s.particles, 2e-4, [&](const Vec3& branch) { return shortest_by_search(cell, tilt, branch); });
    EXPECT_GT(searched.size(), 100u) << tilt;
    EXPECT_EQ(testing::listed_pairs(s), searched) << tilt;
  }
}

System isotropic_periodic_sample() { return testing::isotropic_sample(true); }

// Shearing at `rate` (1/s) for `duration` (s), the normal stress sigma_zz held at 200 kPa, the
// cell's x and y lengths fixed (the simple shear apparatus' rigid ring).
testing::Recorded shear_at_rate(System& s, double rate, double duration) {
  StageSettings stage;
  stage.name = "simple shear";
  stage.controls = {AxisControl{}, AxisControl{}, AxisControl{WallControl::stress, 2e5, 0, 0}};
  stage.shear = {ShearControl::rate, rate, 0.0, 0.0};
  stage.max_duration = duration;
  return testing::run(s, stage);
}

// A sample sheared in its cell, then each sphere moved by an edge of the tilted cell, (tilt, 0,
// Lz) or (Lx, 0, 0): every force stays what it was (to 1e-9 of the mean contact force, the
// round-off of positions of 0.01-0.03 m in overlaps of 1e-6 m), as the lattice says it must.
TEST(SimpleShear, ASphereMovedByAnEdgeOfTheTiltedCellFeelsTheSameForces) {
  System s = isotropic_periodic_sample();
  shear_at_rate(s, 0.5, 0.02);
  ASSERT_GT(std::abs(s.cell().tilt), 1e-5);
  System moved = s;
  const PeriodicCell cell = s.cell();
  for (std::size_t i = 0; i < moved.particles.size(); ++i)
    moved.particles.position[i] += i % 2 == 0 ? Vec3{s.tilt, 0, cell.period.z} : Vec3{-cell.period.x, 0, 0};
  moved.prepare();
  System still = s;
  still.prepare();
  double mean_force = 0.0;
  for (const Vec3& f : still.particles.force) mean_force += norm(f);
  ASSERT_GT(mean_force, 0.0);
  double scale = 0.0;
  for (std::size_t k = 0; k < still.neighbours.pair_count(); ++k)
    scale = std::max(scale, norm(still.neighbours.state()[k].shear_force));
  ASSERT_GT(scale, 0.0);
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    EXPECT_LT(norm(moved.particles.force[i] - still.particles.force[i]), 1e-9 * scale) << i;
  EXPECT_NEAR(moved.shear_stress(), still.shear_stress(), 1e-9 * 2e5);
}

// Spheres carried by the cell's tilt alone (held by infinite mass): each contact's tangential
// displacement over a step is the change of its branch the affine shear made, to second order
// in the step's shear strain (5e-6 here: 1e-6 of it bounds the difference).
TEST(SimpleShear, AffineShearShearsEachContactByItsBranchesChange) {
  System s = isotropic_periodic_sample();
  testing::hold_still(s);
  const std::vector<Vec3> before = s.particles.position;
  s.tilt = 0.3 * s.walls.box.length(0);  // the field's x-rate term matters once tilted
  s.walls.set_inward_speed(0, -0.02);
  s.tilt_velocity = 5e-6 * s.walls.box.length(2) / s.time_step;
  s.prepare();
  for (ContactState& state : s.neighbours.state()) state.shear_force = Vec3{};
  const PeriodicCell old_cell = s.cell();
  s.step();
  EXPECT_GT(testing::expect_slip_is_the_branch_change(s, before, old_cell, 1e-6), 300);
}

// Simple shear at 50 %/s under sigma_zz = 200 kPa: gamma = rate x time to round-off, sigma_zz
// held within 0.5 % past the first rows, x and y fixed, a shear stress that rises as the
// sample takes load, and the cell's shear stress the measured Love-Weber -sigma_xz to 1e-12 of
// the normal stress (the same sums in another order).
TEST(SimpleShear, ShearingAtARateUnderAHeldNormalStress) {
  System s = isotropic_periodic_sample();
  const double lx = s.walls.box.length(0), ly = s.walls.box.length(1);
  const testing::Recorded r = shear_at_rate(s, 0.5, 0.02);
  ASSERT_GT(r.rows.size(), 20u);
  for (std::size_t n = 5; n < r.rows.size(); ++n) {
    const Measurement& m = r.rows[n];
    EXPECT_NEAR(m.wall_stress.z, 2e5, 0.005 * 2e5) << n;
    EXPECT_EQ(m.box_length.x, lx);
    EXPECT_EQ(m.box_length.y, ly);
  }
  const Measurement& end = r.outcome.last;
  // gamma = sum of rate Lz dt over the steps / Lz_0: Lz changes by < 1e-3 while shearing.
  EXPECT_NEAR(end.shear_strain, 0.5 * r.outcome.duration, 2e-3 * end.shear_strain);
  EXPECT_GT(end.shear_stress, 3e4);                  // mobilised, tau / sigma_n > 0.15
  EXPECT_LT(end.shear_stress, 0.5 * 2e5 + 2e4);      // below mu sigma_n, mu = 0.5, and a margin
  const Measurement full = measure(s, StrainReference::of(s.walls.box));
  EXPECT_NEAR(full.shear_stress, -full.contact_stress[5], 1e-12 * 2e5);
}

// Sheared past gamma = Lx / (2 Lz) (0.25 here), the cell's tilt is held reduced, the other way:
// the images are the same lattice, so every touching pair, as a search over that lattice finds
// them, is still among the listed pairs, and the run goes on without a fault.
TEST(SimpleShear, ShearingPastHalfTheCellKeepsEveryContact) {
  System s = isotropic_periodic_sample();
  const testing::Recorded r = shear_at_rate(s, 20.0, 0.02);  // gamma = 0.4
  ASSERT_GT(s.tilt, 0.5 * s.walls.box.length(0));
  const PeriodicCell cell = s.cell();
  EXPECT_LT(cell.tilt, 0.0);  // reduced past the flip
  EXPECT_GE(cell.tilt, -0.5 * cell.period.x);
  EXPECT_GT(r.outcome.last.shear_strain, 0.39);
  const auto listed = testing::listed_pairs(s);
  const auto touching = testing::pairs_within(
      s.particles, 0.0, [&](const Vec3& branch) { return shortest_by_search(cell, s.tilt, branch); });
  for (const auto& [i, j] : touching) EXPECT_EQ(listed.count({i, j}), 1u) << i << " " << j;
  EXPECT_GT(touching.size(), 300u);
}

// stop_shear_stress ends the shearing at the first check (100 steps) where tau reaches it.
TEST(SimpleShear, ShearingStopsAtAShearStress) {
  System s = isotropic_periodic_sample();
  StageSettings stage;
  stage.name = "simple shear";
  stage.controls = {AxisControl{}, AxisControl{}, AxisControl{WallControl::stress, 2e5, 0, 0}};
  stage.shear = {ShearControl::rate, 0.5, 0.0, 0.0};
  stage.stop_shear_stress = 5e4;
  stage.max_duration = 0.05;
  const testing::Recorded r = testing::run(s, stage);
  EXPECT_EQ(r.outcome.end, StageEnd::target_reached);
  EXPECT_GE(r.outcome.last.shear_stress, 5e4);
  EXPECT_LT(r.outcome.last.shear_stress, 6e4);  // 100 steps at 50 %/s add gamma 2e-5: a few kPa
  EXPECT_LT(r.outcome.duration, 0.05);
}

// Creep under the shear stress reached (hold_shear_stress): the servo holds tau within 0.5 %
// at every row past the first, and sigma_zz with it.
TEST(SimpleShear, ServoHoldsTheShearStressInCreep) {
  System s = isotropic_periodic_sample();
  const testing::Recorded sheared = shear_at_rate(s, 0.5, 0.02);
  const double tau = sheared.outcome.last.shear_stress;
  ASSERT_GT(tau, 3e4);
  StageSettings creep;
  creep.name = "creep";
  creep.controls = {AxisControl{}, AxisControl{}, AxisControl{WallControl::stress, 2e5, 0, 0}};
  creep.shear.mode = ShearControl::stress;
  creep.hold_shear_stress = true;
  creep.max_duration = 0.01;
  const testing::Recorded held = testing::run(s, creep);
  ASSERT_GT(held.rows.size(), 10u);
  for (std::size_t n = 1; n < held.rows.size(); ++n) {
    EXPECT_NEAR(held.rows[n].shear_stress, tau, 0.005 * tau) << n;
    EXPECT_NEAR(held.rows[n].wall_stress.z, 2e5, 0.005 * 2e5) << n;
  }
}

// Creep under a held shear stress read from the shear strain (stage.creep_strain = "shear"):
// the shear strain's windows are the axial strain's (the same times), their rates add up to
// windows that follow each other up to the stage's end, and the stage's creep rates are those.
TEST(SimpleShear, CreepRatesFollowTheShearStrain) {
  System s = isotropic_periodic_sample();
  shear_at_rate(s, 0.5, 0.02);
  StageSettings creep;
  creep.name = "creep";
  creep.controls = {AxisControl{}, AxisControl{}, AxisControl{WallControl::stress, 2e5, 0, 0}};
  creep.shear.mode = ShearControl::stress;
  creep.hold_shear_stress = true;
  creep.creep_in_shear = true;
  creep.rate_first_window = 2e-4;
  creep.max_duration = 0.01;
  const testing::Recorded r = testing::run(s, creep);
  const StageOutcome& o = r.outcome;
  ASSERT_GT(o.rates.size(), 5u);
  ASSERT_EQ(o.shear_rates.size(), o.rates.size());
  EXPECT_EQ(&o.creep_rates(), &o.shear_rates);
  double gamma = o.first.shear_strain, start = 0.0;
  for (std::size_t w = 0; w < o.rates.size(); ++w) {
    const analysis::RateSample& a = o.rates[w];
    const analysis::RateSample& g = o.shear_rates[w];
    EXPECT_EQ(g.time, a.time);
    EXPECT_EQ(g.simulated_time, a.simulated_time);
    // The window's end: where its rate times its length, added to the last end, lands.
    const double end = start + (g.strain - gamma) / g.rate;
    EXPECT_GT(end, start);
    gamma = g.strain;
    start = end;
  }
  EXPECT_GT(o.last.shear_strain, o.first.shear_strain);  // it crept
  // The windows close in log time up to the stage's end (the last, unfinished one is not a row).
  EXPECT_LE(start, o.duration * (1.0 + 1e-9));
  EXPECT_GT(start, 0.5 * o.duration);
}

using test::scenario_error;

TEST(SimpleShear, WallsCannotTilt) {
  EXPECT_NE(scenario_error("[[stage]]\nshear_control = \"rate\"\nshear_rate = 1\n").find("needs sample.boundary = \"periodic\""),
            std::string::npos);
  EXPECT_NE(scenario_error("[sample]\nboundary = \"periodic\"\n[[stage]]\nhold_shear_stress = true\n")
                .find("'stage.hold_shear_stress' = true needs stage.shear_control = \"stress\""),
            std::string::npos);
  EXPECT_NE(scenario_error("[[stage]]\ncreep_strain = \"shear\"\n").find("needs sample.boundary = \"periodic\""),
            std::string::npos);
  EXPECT_EQ(scenario_error("[sample]\nboundary = \"periodic\"\n[[stage]]\nshear_control = \"stress\"\nshear_stress = 1e5\n"), "");
}

}  // namespace
}  // namespace creepdem
