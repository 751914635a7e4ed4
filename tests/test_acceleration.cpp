// Automatic creep acceleration (protocol/acceleration.hpp): the scale follows the guard's bound
// on a steady rate, rises no faster than its growth time, falls at once on a burst, stays put
// where the stage is not automatic, does not rise before its start time; on a small sample it
// follows brute force, and it gives way (S back to 1) as the sample runs into creep failure.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "creepdem/io/scenario.hpp"
#include "creepdem/protocol/acceleration.hpp"
#include "creepdem/protocol/run.hpp"
#include "csv_table.hpp"

namespace creepdem {
namespace {

namespace fs = std::filesystem;

constexpr double check = 4.33e-5;            // s: 100 steps of the Table 1 time step
constexpr double length = 1.75e-3 * 51.478;  // d_mean sqrt(rho), rho = 2650 kg/m3
constexpr double pressure = 1e6;             // Pa

// Feeds `checks` checks of a sample creeping at `physical_rate` (1/s) in physical time.
double feed(AutoAcceleration& a, double& strain, double physical_rate, int checks) {
  for (int k = 0; k < checks; ++k) {
    strain += physical_rate * a.scale() * check;
    a.check(check, strain, pressure, 0.0);
  }
  return a.scale();
}

TEST(AutoAcceleration, SteadyCreepSettlesOnTheGuardsBound) {
  AccelerationSettings settings{true, 2e-7, 1e-3, 1e15, 0.0};
  AutoAcceleration a(settings, length, 1.0);
  double strain = 0.0;
  a.check(0.0, strain, pressure, 0.0);
  // I = S rate d sqrt(rho/p): the scale that puts I on its bound.
  const double rate = 1e-5, bound = 2e-7 / (rate * length / std::sqrt(pressure));
  feed(a, strain, rate, 5000);
  // The smoothing has long forgotten its start (5000 checks = 217 growth times): exact to round-off.
  EXPECT_NEAR(a.scale() / bound, 1.0, 1e-9);
  EXPECT_NEAR(a.inertial_number() / 2e-7, 1.0, 1e-9);
}

TEST(AutoAcceleration, RisesNoFasterThanItsGrowthTime) {
  AccelerationSettings settings{true, 2e-7, 1e-3, 1e15, 0.0};
  AutoAcceleration a(settings, length, 1.0);
  double strain = 0.0;
  a.check(0.0, strain, pressure, 0.0);
  // A rate this low allows S ~ 2e5 at once; 23 checks (1 ms) may raise S e-fold, no more.
  const double after = feed(a, strain, 1e-9, 23);
  EXPECT_LE(after, std::exp(23 * check / 1e-3) * (1 + 1e-12));
  EXPECT_GT(after, 0.999 * std::exp(22 * check / 1e-3));
}

TEST(AutoAcceleration, HoldsItsScaleUntilTheStartTimeThenRises) {
  AccelerationSettings settings{true, 2e-7, 1e-3, 1e15, 5e-3};
  AutoAcceleration a(settings, length, 1.0);
  double strain = 0.0, physical_time = 0.0;
  a.check(0.0, strain, pressure, physical_time);
  const auto step = [&](double rate) {
    strain += rate * a.scale() * check;
    physical_time += a.scale() * check;
    a.check(check, strain, pressure, physical_time);
  };
  // A rate that allows S ~ 2e5: held at 1 while less than 5 ms of physical time has passed.
  while (physical_time + check < 5e-3) {
    step(1e-9);
    ASSERT_EQ(a.scale(), 1.0) << "at " << physical_time << " s";
  }
  step(1e-9);  // the check that reaches 5 ms
  for (int k = 0; k < 23; ++k) step(1e-9);
  // Past the start time, at the growth time's pace: e-fold per 23 checks.
  EXPECT_GT(a.scale(), 2.5);
  EXPECT_LE(a.scale(), std::exp(24 * check / 1e-3) * (1 + 1e-12));
}

TEST(AutoAcceleration, FallsDuringTheStartTimeOnABurst) {
  AccelerationSettings settings{true, 2e-7, 1e-3, 1e15, 1.0};
  AutoAcceleration a(settings, length, 50.0);  // a stage started at a scale of its own
  double strain = 0.0;
  a.check(0.0, strain, pressure, 0.0);
  a.check(check, strain, pressure, 50.0 * check);  // the first check with a span: the rate's start
  strain += 1e-2 * 50.0 * check;
  a.check(check, strain, pressure, 100.0 * check);
  EXPECT_EQ(a.scale(), 1.0);
}

TEST(AutoAcceleration, FallsAtOnceWhenTheSampleSpeedsUp) {
  AccelerationSettings settings{true, 2e-7, 1e-3, 1e15, 0.0};
  AutoAcceleration a(settings, length, 1.0);
  double strain = 0.0;
  a.check(0.0, strain, pressure, 0.0);
  const double settled = feed(a, strain, 1e-5, 5000);
  ASSERT_GT(settled, 100.0);  // 222: the bound at this rate
  // The rate 1000 times higher in one check: a burst, and the next steps run at S = 1.
  EXPECT_EQ(feed(a, strain, 1e-2, 1), 1.0);
  EXPECT_GT(a.inertial_number(), 4 * 2e-7);
}

TEST(AutoAcceleration, NotAutomaticKeepsItsScaleAndStillReportsTheGuard) {
  AccelerationSettings settings{false, 2e-7, 1e-3, 1e15, 0.0};
  AutoAcceleration a(settings, length, 3.0);
  double strain = 0.0;
  a.check(0.0, strain, pressure, 0.0);
  EXPECT_EQ(feed(a, strain, 1e-5, 3000), 3.0);
  EXPECT_NEAR(a.inertial_number() / (3.0 * 1e-5 * length / std::sqrt(pressure)), 1.0, 1e-9);
}

TEST(AutoAcceleration, CapLandsOnThePhysicalDurationNeverBelowOne) {
  AccelerationSettings settings{true, 2e-7, 1e-3, 1e15, 0.0};
  AutoAcceleration a(settings, length, 1000.0);
  a.cap_for(0.5 * check * 1000.0, check);
  EXPECT_DOUBLE_EQ(a.scale(), 500.0);
  a.cap_for(1e-3 * check, check);
  EXPECT_EQ(a.scale(), 1.0);
}

struct SmallRun {
  testing::CsvTable series;
  std::vector<StageReport> stages;
  fs::path folder;
};

SmallRun run(io::Scenario scenario, const std::string& tag) {
  const fs::path out = fs::temp_directory_path() / ("creepdem_acceleration_" + tag + "_" + std::to_string(getpid()));
  std::ostringstream log;
  auto stages = run_scenario(scenario, out, log).stages;
  return {testing::CsvTable(out / "timeseries.csv"), std::move(stages), out};
}

io::Scenario small(const std::string& name) {
  return io::load_scenario(fs::path(CREEPDEM_SOURCE_DIR) / "examples/kwok2010/small" / (name + ".toml"));
}

// Creep strain of stage `stage` at physical time t in it.
double creep_strain_at(const SmallRun& r, int stage, double t) {
  const double strain = r.series.strain_gained(r.series.stage_rows(stage), t);
  EXPECT_TRUE(std::isfinite(strain)) << "no row at " << t;
  return strain;
}

TEST(AutoAcceleration, FollowsBruteForceOnTheSmallSample) {
  // creep_low_rate_process's 20 ms of creep (724 spheres, q = 0.3 MPa), brute force against the
  // same stage accelerated automatically to 20 ms of physical time. The guard is 10 times the
  // default (2e-6) so that the scale rises within so short a stage.
  const SmallRun brute = run(small("creep_low_rate_process"), "brute");
  io::Scenario automatic = small("creep_low_rate_process");
  automatic.stages[2].set("stage.auto_acceleration", true);
  automatic.stages[2].set("stage.max_inertial_number", 2e-6);
  automatic.stages[2].set("stage.max_physical_duration", 0.02);
  const SmallRun fast = run(automatic, "auto");
  ASSERT_EQ(fast.stages.size(), 3u);
  EXPECT_NEAR(fast.stages[2].outcome.physical_duration, 0.02, 1e-12);
  const double steps_saved = static_cast<double>(brute.stages[2].outcome.steps) / static_cast<double>(fast.stages[2].outcome.steps);
  EXPECT_GT(steps_saved, 2.0);
  for (double t : {0.002, 0.005, 0.01, 0.015, 0.0199}) {
    // Measured: 0.99-1.00 of brute force; 3 %, as for the hand-made schedule's test, separates
    // it from a scale raised before the sample's dynamic response has died out (0.85-0.92).
    const double ratio = creep_strain_at(fast, 2, t) / creep_strain_at(brute, 2, t);
    EXPECT_GT(ratio, 0.97) << t;
    EXPECT_LT(ratio, 1.03) << t;
  }
  fs::remove_all(brute.folder);
  fs::remove_all(fast.folder);
}

TEST(AutoAcceleration, GivesWayAsTheSampleRunsIntoCreepFailure) {
  // creep_high_rate_process (seed 10, ~200 spheres, sheared past its peak) fails in creep. Run
  // automatically, the scale rises while creep slows, then the guard brings it back to 1 as
  // the sample accelerates: the failure runs as it is. This sample creeps too fast for the
  // default guard to raise the scale at all (S stays 1; at 1e-5 it reaches 1.4); at 1e-4 it rises.
  io::Scenario automatic = small("creep_high_rate_process");
  automatic.stages[2].set("stage.auto_acceleration", true);
  automatic.stages[2].set("stage.max_inertial_number", 1e-4);
  const SmallRun r = run(automatic, "failure");
  ASSERT_EQ(r.stages.size(), 3u);
  EXPECT_EQ(r.stages[2].outcome.end, StageEnd::creep_failure);
  double largest = 0.0;
  for (std::size_t row : r.series.stage_rows(2)) largest = std::max(largest, r.series.at(row, "rate_time_scale"));
  EXPECT_GT(largest, 2.0);
  EXPECT_EQ(r.stages[2].outcome.final_rate_time_scale, 1.0);
  fs::remove_all(r.folder);
}

}  // namespace
}  // namespace creepdem
