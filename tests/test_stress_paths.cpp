// The stress paths of soil testing on a small sample between servo walls (and some in a
// periodic cell, whose faces the same controls drive): anisotropic
// consolidation at K = sigma3/sigma1 (lateral walls at K times the axial stress), K0
// consolidation (lateral walls fixed), shearing at constant mean stress p, and creep held at
// the anisotropic state a K stage ends in. Each holds its path within 0.5 % at every
// measurement past the first few (the servo's lag is a fraction of its one-step error).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "creepdem/integrate/integrator.hpp"
#include "creepdem/measure/measurements.hpp"
#include "creepdem/protocol/sample_generation.hpp"
#include "creepdem/protocol/stage.hpp"
#include "helpers.hpp"
#include "stage_runs.hpp"

namespace creepdem {
namespace {

using testing::isotropic_sample;
using testing::Recorded;
using testing::run;

// Platens at a constant speed (12.5 %/s), lateral walls under `lateral`, for `duration` s.
StageSettings compression(const AxisControl& lateral, double duration) {
  StageSettings stage;
  stage.name = "path";
  stage.controls = {lateral, lateral, AxisControl{WallControl::velocity, 0, 1e-3, 0}};  // 12.5 %/s
  stage.max_duration = duration;
  stage.zero_strain = true;
  return stage;
}

// The lateral walls at K times the axial stress while the axial servo raises sigma1 from the
// isotropic state; the stage ends on its target, within its tolerance.
StageSettings k_consolidation(double k, double axial_stress) {
  StageSettings stage;
  stage.name = "K consolidation";
  const AxisControl lateral{WallControl::stress_ratio, 0, 0, 0, k};
  stage.controls = {lateral, lateral, AxisControl{WallControl::stress, axial_stress, 0, 0}};
  stage.max_duration = 0.2;
  stage.stop_at_target_stress = true;
  return stage;
}

// From a K state, the platens go on at a constant speed with the lateral walls at K times the
// axial stress (a loading path of constant stress ratio): it holds at every measurement.
TEST(StressPaths, AnisotropicConsolidationHoldsTheLateralStressAtKTimesTheAxial) {
  System s = isotropic_sample();
  const double k = 0.5;
  ASSERT_EQ(run(s, k_consolidation(k, 4e5)).outcome.end, StageEnd::target_reached);
  const Recorded r = run(s, compression({WallControl::stress_ratio, 0, 0, 0, k}, 0.04));
  ASSERT_GT(r.rows.size(), 20u);
  for (std::size_t n = 5; n < r.rows.size(); ++n) {
    const Measurement& m = r.rows[n];
    for (int lateral = 0; lateral < 2; ++lateral) EXPECT_NEAR(m.wall_stress[lateral] / m.wall_stress.z, k, 0.005 * k) << n;
  }
  EXPECT_GT(r.rows.back().wall_stress.z, 1.5 * 4e5);  // it loaded further along the path
}

TEST(StressPaths, AnisotropicConsolidationEndsOnTargetThenCreepHoldsTheState) {
  System s = isotropic_sample();
  const Recorded r = run(s, k_consolidation(0.5, 8e5));
  ASSERT_EQ(r.outcome.end, StageEnd::target_reached);
  const Measurement& m = r.outcome.last;
  EXPECT_NEAR(m.wall_stress.z, 8e5, 0.005 * 8e5);  // the stage's tolerance
  EXPECT_NEAR(m.wall_stress.x, 4e5, 0.005 * 8e5);
  EXPECT_NEAR(m.wall_stress.y, 4e5, 0.005 * 8e5);

  // Creep held at that anisotropic state: sigma1 and sigma3 stay where the stage left them.
  StageSettings creep;
  creep.name = "creep";
  creep.controls = {AxisControl{WallControl::stress, 0, 0, 0}, AxisControl{WallControl::stress, 0, 0, 0},
                    AxisControl{WallControl::stress, 0, 0, 0}};
  creep.hold_axial_stress = creep.hold_lateral_stress = true;
  creep.max_duration = 0.01;
  const Recorded held = run(s, creep);
  ASSERT_GT(held.rows.size(), 10u);
  for (std::size_t n = 1; n < held.rows.size(); ++n)
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_NEAR(held.rows[n].wall_stress[axis], m.wall_stress[axis], 0.005 * m.wall_stress[axis]) << n;
}

TEST(StressPaths, K0ConsolidationKeepsTheLateralStrainZero) {
  System s = isotropic_sample();
  const Recorded r = run(s, compression({WallControl::fixed, 0, 0, 0}, 0.04));
  const Measurement& m = r.rows.back();
  EXPECT_EQ(m.strain.x, 0.0);
  EXPECT_EQ(m.strain.y, 0.0);
  EXPECT_GT(m.strain.z, 1e-3);
  // K0 of a loading granular sample lies below 1: the lateral stress grows less than the axial.
  EXPECT_LT(m.wall_stress.x - 2e5, m.wall_stress.z - 2e5);
}

void expect_constant_mean_stress_holds(bool periodic) {
  System s = isotropic_sample(periodic);
  const double p = 2e5;
  const Recorded r = run(s, compression({WallControl::mean_stress, p, 0, 0}, 0.04));
  ASSERT_GT(r.rows.size(), 20u);
  for (std::size_t n = 5; n < r.rows.size(); ++n) EXPECT_NEAR(r.rows[n].mean_stress, p, 0.005 * p) << n;
  EXPECT_GT(r.rows.back().deviator_stress, 0.3 * p);  // sheared: q grew while p stayed
}

TEST(StressPaths, ShearingAtConstantMeanStressHoldsP) { expect_constant_mean_stress_holds(false); }
TEST(StressPaths, ShearingAtConstantMeanStressHoldsPInAPeriodicCell) { expect_constant_mean_stress_holds(true); }

// Undrained-like shearing of the dry sample: the lateral walls move out as the platens move in,
// so that the volume stays (to 1e-6: the walls' discrete steps leave 3 (v dt/L)^2 a step),
// and the sample's dilatancy shows in the lateral stress instead of in its volume.
TEST(StressPaths, ConstantVolumeShearingKeepsTheVolume) {
  System s = isotropic_sample();
  const double volume = s.walls.box.volume();
  const Recorded r = run(s, compression({WallControl::constant_volume, 0, 0, 0}, 0.04));
  ASSERT_GT(r.rows.size(), 20u);
  for (const Measurement& m : r.rows) EXPECT_NEAR(m.volume, volume, 1e-6 * volume);
  EXPECT_GT(r.rows.back().strain.z, 4e-3);
  EXPECT_LT(r.rows.back().strain.x, -2e-3);  // the lateral walls moved out
  EXPECT_GT(r.rows.back().deviator_stress, 0.2 * 2e5);
}

// Stress relaxation, the twin of creep: sheared, then every wall fixed, the Eyring slider's
// contacts go on slipping and the deviator stress falls, ever more slowly. The stage is
// accelerated 100 times (the walls are fixed: the sample is at rest but for creep).
void expect_relaxation_decelerates(bool periodic) {
  System s = isotropic_sample(periodic);
  s.model.friction = laws::friction_law_index<laws::EyringSlider>;
  run(s, compression({WallControl::stress, 2e5, 0, 0}, 0.03));
  StageSettings relax;
  relax.name = "relaxation";
  relax.controls = {AxisControl{WallControl::fixed}, AxisControl{WallControl::fixed}, AxisControl{WallControl::fixed}};
  relax.max_duration = 0.032;
  relax.rate_time_scale = 100.0;
  const Recorded r = run(s, relax);
  const double start = r.rows.front().time;
  // The deviator stress at t (s of simulated time since the stage began), linear between rows.
  const auto q_at = [&](double t) {
    for (std::size_t n = 1; n < r.rows.size(); ++n)
      if (r.rows[n].time - start >= t) {
        const Measurement &a = r.rows[n - 1], &b = r.rows[n];
        const double f = (t - (a.time - start)) / (b.time - a.time);
        return a.deviator_stress + f * (b.deviator_stress - a.deviator_stress);
      }
    return r.rows.back().deviator_stress;
  };
  // The mean rate of fall (Pa/s) early, past the platens' stop (the first 0.5 ms), and a decade
  // later: q falls in both, and the late rate is less than half the early one (on this sample
  // about a fifth; a 200-sphere sample also has rearrangement bursts of a few kPa, which
  // change the late rate by less than a tenth of the early one).
  const double early = (q_at(0.0005) - q_at(0.003)) / 0.0025, late = (q_at(0.01) - q_at(0.03)) / 0.02;
  EXPECT_GT(late, 0.0);
  EXPECT_LT(late, 0.5 * early);
  EXPECT_LT(r.rows.back().deviator_stress, 0.9 * r.rows.front().deviator_stress);  // it relaxed
}

TEST(StressPaths, RelaxationWithFixedWallsDecelerates) { expect_relaxation_decelerates(false); }

// The same sample in a periodic cell whose faces stop: the cell's stress relaxes as the walls' does.
TEST(StressPaths, RelaxationInAFixedPeriodicCellDecelerates) { expect_relaxation_decelerates(true); }

// A cyclic axial stress target (200 kPa +- 100 kPa, period 40 ms) with the lateral stress held:
// the platens' servo drives the stress through the whole cycle, to within 2 % of both
// extremes, and follows the target with a lag: its gain assumes the walls' contact stiffness
// while the sample behind them is softer, the more so as it unloads (the stress trails by up
// to 4.5 kPa there, 1.5 kPa while loading). A lag d behind a sinusoid of amplitude A leaves an
// RMS error of sqrt(2) A sin(pi d / T); the RMS error is held to 3 % of A, a lag under 0.7 %
// of the period.
TEST(StressPaths, CyclicAxialStressFollowsItsTarget) {
  System s = isotropic_sample();
  StageSettings cycle;
  cycle.name = "cycles";
  AxisControl axial{WallControl::stress, 2e5, 0, 0};
  axial.stress_amplitude = 1e5;
  axial.stress_period = 0.04;
  cycle.controls = {AxisControl{WallControl::stress, 2e5, 0, 0}, AxisControl{WallControl::stress, 2e5, 0, 0}, axial};
  cycle.max_duration = 0.04;
  const Recorded r = run(s, cycle);
  ASSERT_GT(r.rows.size(), 50u);
  const double start = r.rows.front().time;
  double highest = 0.0, lowest = 1e9, squares = 0.0;
  for (std::size_t n = 1; n < r.rows.size(); ++n) {
    const double error = r.rows[n].wall_stress.z - target_stress_of(axial, 0.0, r.rows[n].time - start);
    squares += error * error;
    highest = std::max(highest, r.rows[n].wall_stress.z);
    lowest = std::min(lowest, r.rows[n].wall_stress.z);
  }
  const double rms = std::sqrt(squares / static_cast<double>(r.rows.size() - 1));
  EXPECT_LT(rms, 0.03 * 1e5);
  EXPECT_GT(highest, 3e5 - 0.02 * 1e5);
  EXPECT_LT(lowest, 1e5 + 0.02 * 1e5);
}

// Stepped and ramped loading from a table (AxisControl::schedule): 200 kPa, a step to 300 kPa
// at 10 ms, held, then down to 150 kPa from 25 to 35 ms, held. The platens' servo reaches each
// held value within 1 % before the hold ends (the cyclic test above shows its lag while the
// target moves).
TEST(StressPaths, ScheduledAxialStressStepsRampsAndHolds) {
  System s = isotropic_sample();
  StageSettings stepped;
  stepped.name = "stepped";
  AxisControl axial{WallControl::stress, 0, 0, 0};
  axial.schedule = std::make_shared<const StressSchedule>(
      StressSchedule{{0.0, 0.01, 0.01, 0.025, 0.035}, {2e5, 2e5, 3e5, 3e5, 1.5e5}});
  stepped.controls = {AxisControl{WallControl::stress, 2e5, 0, 0}, AxisControl{WallControl::stress, 2e5, 0, 0}, axial};
  stepped.max_duration = 0.045;
  const Recorded r = run(s, stepped);
  const double start = r.rows.front().time;
  const auto axial_stress_at = [&](double t) {
    for (const Measurement& m : r.rows)
      if (m.time - start >= t) return m.wall_stress.z;
    return r.rows.back().wall_stress.z;
  };
  EXPECT_NEAR(axial_stress_at(0.009), 2e5, 0.01 * 2e5);
  EXPECT_NEAR(axial_stress_at(0.024), 3e5, 0.01 * 3e5);
  EXPECT_NEAR(axial_stress_at(0.044), 1.5e5, 0.01 * 1.5e5);
  EXPECT_NEAR(r.rows.back().wall_stress.x, 2e5, 0.01 * 2e5);  // the lateral stress held
}

}  // namespace
}  // namespace creepdem
