// The paper's laboratory protocol on the small variants of examples/kwok2010/small: isotropic
// compression, drained triaxial compression at a set strain rate, drained creep, each checked
// against its control targets, and the trends the paper reports.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>
#include <unistd.h>

#include "creepdem/io/scenario.hpp"
#include "creepdem/protocol/run.hpp"
#include "csv_table.hpp"

namespace creepdem {
namespace {

namespace fs = std::filesystem;
constexpr double p0 = 1e6;

struct SmallRun {
  std::vector<StageReport> stages;
  testing::CsvTable series;
  fs::path folder;
};

// The scenario as written, or with another sample seed.
SmallRun run_small(const std::string& name, std::optional<long> seed = std::nullopt) {
  const fs::path file = fs::path(CREEPDEM_SOURCE_DIR) / "examples/kwok2010/small" / (name + ".toml");
  io::Scenario scenario = io::load_scenario(file);
  if (seed) scenario.global.set("sample.seed", *seed);
  const std::string tag = name + (seed ? "_seed" + std::to_string(*seed) : "") + "_" + std::to_string(getpid());
  const fs::path out = fs::temp_directory_path() / ("creepdem_" + tag);
  std::ostringstream log;
  auto stages = run_scenario(scenario, out, log).stages;
  return {std::move(stages), testing::CsvTable(out / "timeseries.csv"), out};
}

double relative(double value, double target) { return std::abs(value - target) / std::abs(target); }

// Its sample fails in creep for 2 seeds in 10 (see the scenario's comments): a change in the
// order of a sum (a new numbering, a new loop) may leave seed 10 creeping to the stage's end
// instead, and this test's step 3 then fails for want of a failure, not of a bug.
TEST(Protocols, WorkflowToCreepFailureHoldsEveryTarget) {
  const SmallRun run = run_small("creep_high_rate_process");
  ASSERT_EQ(run.stages.size(), 3u);

  // 1. Isotropic compression ends isotropic at p0 (stage tolerance 0.5%), and at rest the wall
  // and contact (Love-Weber) stresses agree: the unbalanced force tolerance 1e-3 leaves < 1%.
  const Measurement& iso = run.stages[0].outcome.last;
  EXPECT_EQ(run.stages[0].outcome.end, StageEnd::target_reached);
  for (int a = 0; a < 3; ++a) {
    EXPECT_LT(relative(iso.wall_stress[a], p0), 0.005) << a;
    EXPECT_LT(relative(iso.contact_stress[a], iso.wall_stress[a]), 0.01) << a;
  }

  // 2. Triaxial compression: lateral stress within 1% of p0 throughout, and after the ramp the
  // axial strain rate is the set one, 2 v / H0 (walls move exactly v dt a step).
  const auto triaxial = run.series.stage_rows(1);
  ASSERT_GT(triaxial.size(), 100u);
  const double h0 = run.series.at(triaxial.front(), "length_z_m");
  const double set_rate = 2 * 0.004 / h0, ramp = 0.008;
  int checked = 0;
  for (std::size_t r : triaxial) {
    EXPECT_LT(relative(run.series.at(r, "wall_stress_xx_Pa"), p0), 0.01);
    EXPECT_LT(relative(run.series.at(r, "wall_stress_yy_Pa"), p0), 0.01);
    // The rate is a difference over 200 steps since the previous row: one full row past the ramp.
    if (run.series.at(r, "time_in_stage_s") > ramp + 1e-4 && r != triaxial.back()) {
      EXPECT_NEAR(run.series.at(r, "axial_strain_rate_per_s") / set_rate, 1.0, 1e-6);
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
  EXPECT_EQ(run.stages[1].outcome.end, StageEnd::strain_reached);

  // 3. Creep: the stresses held within 0.5% of their targets (sigma_zz as reached) while the
  // sample creeps slower than 1/s. The proportional servo lags by about 0.1% per 1/s of axial
  // strain rate (measured here); in the collapse of creep failure (bursts of 5-20/s, walls at
  // their speed cap) it cannot hold, and the stage ends there.
  const auto creep = run.series.stage_rows(2);
  const double axial_target = run.stages[2].outcome.first.wall_stress.z;
  int slow_rows = 0;
  for (std::size_t r : creep) {
    if (std::abs(run.series.at(r, "axial_strain_rate_per_s")) >= 1.0) continue;
    ++slow_rows;
    EXPECT_LT(relative(run.series.at(r, "wall_stress_xx_Pa"), p0), 0.005);
    EXPECT_LT(relative(run.series.at(r, "wall_stress_yy_Pa"), p0), 0.005);
    EXPECT_LT(relative(run.series.at(r, "wall_stress_zz_Pa"), axial_target), 0.005);
  }
  // Past the peak the sample may fail at once (its creep never decelerates), so only the rows
  // before the collapse count; the low-stress test below holds the bound over a whole stage.
  EXPECT_GE(slow_rows, 1);
  const auto& rates = run.stages[2].outcome.rates;
  double lowest = INFINITY;
  for (const auto& w : rates) lowest = w.rate > 0 ? std::min(lowest, w.rate) : lowest;
  EXPECT_EQ(run.stages[2].outcome.end, StageEnd::creep_failure);
  EXPECT_GT(rates.back().rate, 10 * lowest);  // the rate rose again: tertiary creep
  fs::remove_all(run.folder);
}

TEST(Protocols, CreepAtLowStressRatioDecelerates) {
  const SmallRun run = run_small("creep_low_rate_process");
  ASSERT_EQ(run.stages.size(), 3u);
  EXPECT_EQ(run.stages[1].outcome.end, StageEnd::deviator_reached);
  EXPECT_EQ(run.stages[2].outcome.end, StageEnd::duration_elapsed);
  const auto& rates = run.stages[2].outcome.rates;
  ASSERT_GT(rates.size(), 10u);
  // Primary creep: the windowed rate falls by over a decade across two decades of time
  // (the paper's slope m of -0.8 to -1 predicts two decades). Seeds 1-10 of this 724-sphere
  // sample read last / first 0.011-0.056, before and after a change of the slider's round-off;
  // at 215 spheres a burst in the last window could read 0.86.
  EXPECT_LT(rates.back().rate, 0.1 * rates.front().rate);
  EXPECT_GT(rates.back().rate, 0.0);
  EXPECT_GT(rates.back().time / rates.front().time, 50.0);
  // The stresses are held within 0.5% throughout.
  const auto creep = run.series.stage_rows(2);
  const double axial_target = run.stages[2].outcome.first.wall_stress.z;
  for (std::size_t r : creep) {
    EXPECT_LT(relative(run.series.at(r, "wall_stress_xx_Pa"), p0), 0.005);
    EXPECT_LT(relative(run.series.at(r, "wall_stress_yy_Pa"), p0), 0.005);
    EXPECT_LT(relative(run.series.at(r, "wall_stress_zz_Pa"), axial_target), 0.005);
  }
  // Creep strain accumulates: axial strain grows through the stage.
  EXPECT_GT(run.stages[2].outcome.last.axial_strain, run.stages[2].outcome.first.axial_strain);
  fs::remove_all(run.folder);
}

TEST(Protocols, HigherActivationEnergyCreepsLess) {
  // Fig. 12: the same sample and test with dF raised from 105 to 140 kJ/mol. Each contact then
  // needs B * 35000/(R T) = 0.41 more friction for the same slip rate, so at the same q fewer
  // contacts are near sliding and the assembly creeps less. Over seeds 1-10 these 1717-sphere
  // variants gave creep-strain ratios 0.35-0.50 (mean 0.41, standard deviation 0.04; seed 7,
  // the one run here, 0.43): the bounds 0.25 and 0.6 lie four deviations out, so neither
  // round-off nor the packing crosses them, while a dF that did not act (ratio near 1) would;
  // dF = 175 kJ/mol reads 0.26. The 215-sphere variants used before read 0.01-4 over seeds
  // 1-30: with 2-4 contacts sliding, the packing set even the sign.
  const SmallRun low = run_small("fig12_creep_dF105");
  const SmallRun high = run_small("fig12_creep_dF140");
  const auto creep_strain = [](const SmallRun& run) {
    EXPECT_EQ(run.stages[2].outcome.end, StageEnd::duration_elapsed);
    return run.stages[2].outcome.last.axial_strain - run.stages[2].outcome.first.axial_strain;
  };
  ASSERT_GT(creep_strain(low), 0.0);
  const double ratio = creep_strain(high) / creep_strain(low);
  EXPECT_GT(ratio, 0.25);
  EXPECT_LT(ratio, 0.6);
  // Both decelerate: primary creep, whatever the activation energy.
  for (const SmallRun* run : {&low, &high}) {
    const auto& rates = run->stages[2].outcome.rates;
    ASSERT_GT(rates.size(), 10u);
    EXPECT_LT(rates.back().rate, 0.2 * rates.front().rate);
    fs::remove_all(run->folder);
  }
}

TEST(Protocols, AcceleratedCreepFollowsBruteForceInPhysicalTime) {
  // creep_low_accelerated runs the creep of creep_low_rate_process for 5 ms as it is, then 15 ms
  // of physical time 10 times faster (stage.rate_time_scale = 10). Both start bit for bit alike
  // (same scenario up to the accelerated stage), so the creep strains compare directly.
  const SmallRun brute = run_small("creep_low_rate_process");
  const SmallRun fast = run_small("creep_low_accelerated");
  ASSERT_EQ(fast.stages.size(), 4u);
  const auto creep_strain_at = [](const SmallRun& run, double physical_time_in_creep) {
    std::vector<std::size_t> creep = run.series.stage_rows(2);
    for (std::size_t r : run.series.stage_rows(3)) creep.push_back(r);
    const double strain = run.series.strain_gained(creep, physical_time_in_creep);
    EXPECT_TRUE(std::isfinite(strain)) << "no row at " << physical_time_in_creep;
    return strain;
  };
  // Physical time: the simulated time of the accelerated stage times 10, added to the rest.
  const Measurement& end = fast.stages[3].outcome.last;
  const double simulated = fast.stages[3].outcome.duration;
  EXPECT_NEAR(simulated, 0.0015, 1e-6);
  const auto last = fast.series.stage_rows(3).back();
  EXPECT_DOUBLE_EQ(fast.series.at(last, "physical_time_s"), end.time + 9.0 * simulated);
  // Measured: 0.986-0.995 of brute force from 7.5 to 20 ms; 100 times faster from 5 ms reads
  // 0.85-0.92, 10 times faster from the start 0.84 at 2 ms: 3 % separates a valid acceleration
  // from those.
  for (double t : {0.0075, 0.01, 0.015, 0.0195}) {
    const double ratio = creep_strain_at(fast, t) / creep_strain_at(brute, t);
    EXPECT_GT(ratio, 0.97) << t;
    EXPECT_LT(ratio, 1.03) << t;
  }
  EXPECT_GT(creep_strain_at(brute, 0.0195), 1.3 * creep_strain_at(brute, 0.005));  // it crept on after 5 ms
  fs::remove_all(brute.folder);
  fs::remove_all(fast.folder);
}

// The peak deviator of a triaxial run (Pa); frictional samples must also contract first, then
// dilate past their starting volume (all 40 runs of the seed study below did).
double triaxial_peak(const std::string& name, std::optional<long> seed, bool frictional) {
  const SmallRun run = run_small(name, seed);
  const auto rows = run.series.stage_rows(1);
  double peak = 0.0, ev_max = -INFINITY;
  for (std::size_t r : rows) {
    peak = std::max(peak, run.series.at(r, "q_Pa"));
    ev_max = std::max(ev_max, run.series.at(r, "volumetric_strain"));
  }
  const double ev_end = run.series.at(rows.back(), "volumetric_strain");
  if (frictional) {
    EXPECT_GT(ev_max, 0.0) << name << " seed " << seed.value_or(-1);
    EXPECT_LT(ev_end, 0.0) << name << " seed " << seed.value_or(-1);
  }
  fs::remove_all(run.folder);
  return peak;
}

TEST(Protocols, RateIndependentStrengthRisesWithFrictionAndDenseSamplesDilate) {
  const double peak_mu0 = triaxial_peak("triaxial_coulomb_mu0", std::nullopt, false);
  // mu 0.9 over mu 0.5 on the same sample, for three seeds. On ~215 spheres the packing moves
  // the peak by +-20%, as much as the friction does: over seeds 1-10, twice (with spheres
  // numbered along the Morton curve, and along a Hilbert curve as a change of round-off), the
  // peaks read 0.96-1.67 MPa (mu 0.5) and 0.98-1.81 MPa (mu 0.9), and the ratio 0.94-1.59
  // (mean 1.215, standard deviation 0.144; below 1 for 2 of 20). The mean of three seeds has a
  // standard error of 0.083, so it falls below 1 for about 1 packing in 200 (the 16 triples
  // of consecutive seeds read 1.10-1.34), while a friction coefficient that did not act reads 1.
  double ratio_sum = 0.0, peak_mu05 = 0.0;
  for (long seed : {7L, 8L, 9L}) {
    const double low = triaxial_peak("triaxial_coulomb_mu05", seed, true);
    ratio_sum += triaxial_peak("triaxial_coulomb_mu09", seed, true) / low;
    if (seed == 7) peak_mu05 = low;
  }
  EXPECT_LT(peak_mu0, 0.5 * peak_mu05);  // mu = 0: a much lower peak, on the same sample (seed 7)
  EXPECT_GT(ratio_sum / 3.0, 1.0);
}

}  // namespace
}  // namespace creepdem

namespace creepdem {
namespace {

// A small sample grown, settled and compressed to 200 kPa with the given time-step fraction and
// preparation keys; the stage's outcome.
StageOutcome prepared(double time_step_safety, const std::string& preparation) {
  const std::string text = "[sample]\nlength_x = 0.008\nlength_y = 0.008\nlength_z = 0.016\nseed = 7\n" + preparation +
                           "\n[integration]\ntime_step_safety = " + std::to_string(time_step_safety) +
                           "\n[output]\nprogress = \"never\"\nfinal_state = false\nfinal_contacts = false\n"
                           "[[stage]]\nname = \"isotropic\"\naxial_stress = 2e5\nlateral_stress = 2e5\n"
                           "stop_at_target_stress = true\nmax_duration = 0.2\n";
  const auto out = std::filesystem::temp_directory_path() /
                   ("creepdem_preparation_" + std::to_string(getpid()) + "_" + std::to_string(time_step_safety));
  std::ostringstream log;
  const RunResult run = run_scenario(io::parse_scenario(text, "preparation", "."), out, log);
  std::filesystem::remove_all(out);
  return run.stages.at(0).outcome;
}

}  // namespace

// Preparation in simulated time (growth, settling, the servo's time constant) gives the same
// sample at half the time step, to the scatter of a chaotic packing: measured 0.4548 and 0.4539
// porosity at 200 kPa, 5.2 and 5.5 ms to get there; in steps the growth takes half as long at
// half the step and the porosities differ by 0.0046.
TEST(SamplePreparation, InSimulatedTimeTheSampleDoesNotDependOnTheTimeStep) {
  const std::string in_time = "growth_time = 2.2e-3\nsettle_time = 8.8e-4\n[servo]\ntime_constant = 8.67e-7";
  const StageOutcome coarse = prepared(0.2, in_time), fine = prepared(0.1, in_time);
  EXPECT_EQ(coarse.end, StageEnd::target_reached);
  EXPECT_EQ(fine.end, StageEnd::target_reached);
  EXPECT_NEAR(coarse.last.porosity, fine.last.porosity, 0.002);
  EXPECT_NEAR(fine.duration / coarse.duration, 1.0, 0.25);
  EXPECT_NEAR(static_cast<double>(fine.steps) / static_cast<double>(coarse.steps), 2.0, 0.5);
}

}  // namespace creepdem
