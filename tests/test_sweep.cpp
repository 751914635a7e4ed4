// Sweeps: a sweep file expands into one checked scenario a combination (every combination, the
// first key slowest, or the k-th value of each), its errors name the key and what is wrong, the
// runs shared between processes add up to the whole, finished runs are kept, not rerun, and
// damaged ones are run again.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "creepdem/analysis/creep_rate.hpp"
#include "creepdem/io/folder_lock.hpp"
#include "creepdem/io/sweep_file.hpp"
#include "creepdem/protocol/sweep.hpp"
#include "files.hpp"

namespace fs = std::filesystem;
using namespace creepdem;

namespace {

using test::read_bytes;

// A short two-stage scenario on the small packing, in `dir`/base.toml.
fs::path base_scenario(const fs::path& dir) {
  fs::create_directories(dir);
  std::ofstream(dir / "base.toml") << "[sample]\nsource = \"file\"\nfile = \"" << CREEPDEM_SOURCE_DIR
                                   << "/examples/small_packing.csv\"\n[output]\nevery_steps = 100\n"
                                      "[[stage]]\nname = \"squeeze\"\naxial_control = \"velocity\"\naxial_velocity = 0.002\n"
                                      "max_duration = 0.0001\n"
                                      "[[stage]]\nname = \"creep\"\nhold_axial_stress = true\nmax_duration = 0.0001\n";
  return dir;
}

io::SweepPlan plan_of(const fs::path& dir, const std::string& body) {
  return io::parse_sweep("scenario = \"base.toml\"\n" + body, "test sweep", dir);
}

std::string sweep_error(const fs::path& dir, const std::string& body) {
  try {
    plan_of(dir, body);
  } catch (const io::ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Sweep, ProductSetsEveryCombinationFirstKeySlowest) {
  const fs::path dir = base_scenario(test::scratch("sweep_product"));
  const io::SweepPlan plan = plan_of(dir,
                                     "[values]\n\"contact.friction_coefficient\" = [0.3, 0.5]\n"
                                     "\"stage.creep.temperature\" = [293, 313, 333]\n"
                                     "\"stage.0.max_duration\" = [2e-4]\n");
  ASSERT_EQ(plan.runs.size(), 6u);
  EXPECT_EQ(plan.keys, (std::vector<std::string>{"contact.friction_coefficient", "stage.creep.temperature", "stage.0.max_duration"}));
  for (std::size_t k = 0; k < 6; ++k) {
    const io::SweepRun& run = plan.runs[k];
    EXPECT_EQ(run.index, k);
    EXPECT_EQ(run.folder, "run_00" + std::to_string(k));
    EXPECT_EQ(run.scenario.global.real("contact.friction_coefficient"), k < 3 ? 0.3 : 0.5);
    EXPECT_EQ(run.scenario.stages[1].real("stage.temperature"), 293.0 + 20.0 * static_cast<double>(k % 3));
    EXPECT_FALSE(run.scenario.stages[0].has("stage.temperature"));  // the named stage alone
    EXPECT_EQ(run.scenario.stages[0].real("stage.max_duration"), 2e-4);
    EXPECT_EQ(run.scenario.stages[1].real("stage.max_duration"), 1e-4);
    EXPECT_EQ(run.settings[1].value, std::to_string(293 + 20 * static_cast<int>(k % 3)));
  }
  fs::remove_all(dir);
}

TEST(Sweep, ZipPairsTheKthValues) {
  const fs::path dir = base_scenario(test::scratch("sweep_zip"));
  const io::SweepPlan plan = plan_of(dir,
                                     "combine = \"zip\"\n[values]\n\"contact.friction_law\" = [\"coulomb\", \"rate_process\"]\n"
                                     "\"sample.seed\" = [4, 9]\n");
  ASSERT_EQ(plan.runs.size(), 2u);
  EXPECT_EQ(plan.runs[1].scenario.global.text("contact.friction_law"), "rate_process");
  EXPECT_EQ(plan.runs[1].scenario.global.integer("sample.seed"), 9);
  EXPECT_EQ(plan.runs[1].settings[0].value, "rate_process");  // no quotes in outputs
  EXPECT_NE(sweep_error(dir, "combine = \"zip\"\n[values]\n\"sample.seed\" = [1, 2]\n\"contact.temperature\" = [300]\n")
                .find("'sample.seed' has 2 values, 'contact.temperature' 1"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(Sweep, ErrorsNameTheKeyAndWhatIsAllowed) {
  const fs::path dir = base_scenario(test::scratch("sweep_errors"));
  EXPECT_NE(sweep_error(dir, "[values]\n\"contact.activation_enrgy\" = [1e5]\n").find("unknown key 'contact.activation_enrgy'"),
            std::string::npos);
  EXPECT_NE(sweep_error(dir, "[values]\n\"stage.cerep.temperature\" = [300]\n").find("its stages are: 0 'squeeze', 1 'creep'"),
            std::string::npos);
  EXPECT_NE(sweep_error(dir, "[values]\n\"stage.2.temperature\" = [300]\n").find("names no stage"), std::string::npos);
  const std::string range = sweep_error(dir, "[values]\n\"contact.friction_coefficient\" = [0.5,\n -1]\n");
  EXPECT_NE(range.find("test sweep:4: key 'contact.friction_coefficient' = -1 is not allowed"), std::string::npos) << range;
  EXPECT_NE(sweep_error(dir, "[values]\n\"sample.seed\" = []\n").find("must list the values"), std::string::npos);
  EXPECT_NE(sweep_error(dir, "runs = 3\n[values]\n\"sample.seed\" = [1]\n").find("unknown key 'runs'"), std::string::npos);
  EXPECT_NE(sweep_error(dir, "combine = \"all\"\n[values]\n\"sample.seed\" = [1]\n").find("expected one of: product, zip"),
            std::string::npos);
  EXPECT_NE(sweep_error(dir, "").find("needs a [values] table"), std::string::npos);
  try {
    io::parse_sweep("[values]\n\"sample.seed\" = [1]\n", "no scenario", dir);
    ADD_FAILURE();
  } catch (const io::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("needs scenario = "), std::string::npos);
  }
  fs::remove_all(dir);
}

TEST(Sweep, ProcessesShareTheRunsAsTheyGoAndFinishedRunsAreKept) {
  const fs::path dir = base_scenario(test::scratch("sweep_shares"));
  const io::SweepPlan plan = plan_of(dir, "[values]\n\"contact.friction_coefficient\" = [0.2, 0.4, 0.6]\n");
  std::ostringstream log;
  const std::vector<std::string> whole = run_sweep_share(plan, dir / "whole", 0, {}, log);
  ASSERT_EQ(whole.size(), 3u);
  // Another process is running run_001 (its claim is held): this one, starting there, passes
  // over it and runs the other two; once the claim is gone, a second pass runs run_001 alone.
  std::vector<std::string> split;
  {
    fs::create_directories(dir / "split" / "run_001");
    std::string note;
    const io::FolderLock claim(dir / "split" / "run_001", note, ".creepdem-sweep.claim");
    std::ostringstream passing;
    split = run_sweep_share(plan, dir / "split", 1, {}, passing);
    EXPECT_NE(passing.str().find("run_001: passed over"), std::string::npos) << passing.str();
  }
  ASSERT_EQ(split.size(), 2u);
  const std::vector<std::string> second = run_sweep_share(plan, dir / "split", 0, {}, log);
  EXPECT_EQ(second.size(), 3u);  // two kept, one run: rows repeat between processes
  split.insert(split.end(), second.begin(), second.end());
  write_sweep_table(plan, dir / "whole", whole);
  write_sweep_table(plan, dir / "split", split);
  EXPECT_EQ(read_bytes(dir / "whole" / "sweep.csv"), read_bytes(dir / "split" / "sweep.csv"));
  for (const io::SweepRun& run : plan.runs) {
    EXPECT_EQ(read_bytes(dir / "whole" / run.folder / "timeseries.csv"), read_bytes(dir / "split" / run.folder / "timeseries.csv"));
    EXPECT_FALSE(fs::exists(dir / "split" / run.folder / ".creepdem-sweep.claim"));
  }
  const std::string table = read_bytes(dir / "whole" / "sweep.csv");
  EXPECT_EQ(table.substr(0, table.find('\n')),
            "run,folder,contact.friction_coefficient,status,stages,last_stage,end,time_s,p_Pa,q_Pa,axial_strain,"
            "volumetric_strain,porosity,creep_slope_m,physical_time_s");
  EXPECT_NE(table.find("\n2,run_002,0.6,finished,2,creep,duration_elapsed,"), std::string::npos) << table;

  // Again: every run is found finished, with the same row, and not run (its files untouched).
  const auto written = fs::last_write_time(dir / "whole" / "run_001" / "timeseries.csv");
  std::ostringstream again_log;
  EXPECT_EQ(run_sweep_share(plan, dir / "whole", 0, {}, again_log), whole);
  EXPECT_EQ(fs::last_write_time(dir / "whole" / "run_001" / "timeseries.csv"), written);
  EXPECT_NE(again_log.str().find("run_001: finished before, kept"), std::string::npos);
  // A finished run whose folder lost a table is run again, to the same bytes.
  const std::string stages = read_bytes(dir / "whole" / "run_002" / "stages.csv");
  fs::remove(dir / "whole" / "run_002" / "stages.csv");
  std::ostringstream damaged_log;
  EXPECT_EQ(run_sweep_share(plan, dir / "whole", 0, {}, damaged_log), whole);
  EXPECT_EQ(damaged_log.str().find("run_002: finished before"), std::string::npos) << damaged_log.str();
  EXPECT_EQ(read_bytes(dir / "whole" / "run_002" / "stages.csv"), stages);
  fs::remove_all(dir);
}

TEST(Sweep, StopAfterLeavesRunsToResumeToTheSameOutcome) {
  const fs::path dir = base_scenario(test::scratch("sweep_stop_after"));
  const io::SweepPlan plan = plan_of(dir, "[values]\n\"contact.friction_coefficient\" = [0.2, 0.4]\n");
  std::ostringstream log;
  const std::vector<std::string> whole = run_sweep_share(plan, dir / "whole", 0, {}, log);

  // No wall time at all: the first run begins and stops at its first stop check, the second is
  // not begun.
  const std::vector<std::string> stopped =
      run_sweep_share(plan, dir / "parts", 0, {.resume = false, .stop_after_seconds = 0.0}, log);
  ASSERT_EQ(stopped.size(), 2u);
  EXPECT_EQ(stopped[0], "0,run_000,0.2,stopped,,,,,,,,,,,\n");
  EXPECT_EQ(stopped[1], "1,run_001,0.4,pending,,,,,,,,,,,\n");
  EXPECT_TRUE(fs::exists(dir / "parts" / "run_000" / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(dir / "parts" / "run_000" / "sweep_row.csv"));

  const std::vector<std::string> resumed = run_sweep_share(plan, dir / "parts", 0, {.resume = true, .stop_after_seconds = {}}, log);
  EXPECT_EQ(resumed, whole);
  for (const io::SweepRun& run : plan.runs)
    EXPECT_EQ(read_bytes(dir / "whole" / run.folder / "timeseries.csv"), read_bytes(dir / "parts" / run.folder / "timeseries.csv"));
  fs::remove_all(dir);
}

TEST(CreepSlope, PowerLawReadsItsExponent) {
  std::vector<analysis::RateSample> samples;
  for (double t = 1e-4; t < 1.0; t *= 1.5) samples.push_back({t, 0.0, 3e-3 * std::pow(t, -0.8), t, 3e-3 * std::pow(t, -0.8)});
  samples.push_back({0.5, 0.0, 0.0, 0.5, 0.0});  // a window without creep: left out, as log(0) has no place
  // Exact power law: only round-off of the logs and sums separates the fit from -0.8.
  EXPECT_NEAR(analysis::log_log_slope(samples), -0.8, 1e-12);
  EXPECT_TRUE(std::isnan(analysis::log_log_slope({samples.front()})));
}
