// Checkpoints: a run stopped at its checkpoints and resumed again and again, on one thread or
// two, ends with the same files, bit for bit, as the run that never stopped; a checkpoint that
// does not fit the scenario, or is damaged, is refused with what is wrong.
#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "creepdem/io/scenario.hpp"
#include "creepdem/protocol/run.hpp"
#include "csv_table.hpp"
#include "files.hpp"

namespace fs = std::filesystem;
using namespace creepdem;

namespace {

using test::read_bytes;

// A small sample through the paper's three stages with the rate-process slider: isotropic
// compression, a short drained triaxial (a moving platen, servo lateral walls, zero_strain)
// and creep at the stress reached (held targets, the windowed rate and its failure check).
// Frictional walls, so that sphere-wall histories matter too. Checkpoints every 1000 steps of
// a stage: a dozen in all; ParaView snapshots every 700. The creep stage is accelerated 3 times.
std::string scenario_text(long seed, const std::string& creep = "rate_time_scale = 3\n",
                          const std::string& springs = "") {
  return "[sample]\nlength_x = 0.008\nlength_y = 0.008\nlength_z = 0.016\nseed = " + std::to_string(seed) +
         "\ngrowth_steps = 3000\nsettle_steps = 1000\n"
         "[contact]\nfriction_law = \"rate_process\"\nwall_friction_coefficient = 0.3\n" + springs +
         "[output]\nevery_steps = 300\ncheckpoint_every_steps = 1000\nsnapshot_every_steps = 700\nprogress = \"never\"\n"
         "[[stage]]\nname = \"isotropic\"\nstop_at_target_stress = true\nmax_duration = 0.1\n"
         "[[stage]]\nname = \"triaxial\"\naxial_control = \"velocity\"\naxial_velocity = 0.004\n"
         "velocity_ramp_time = 0.001\nzero_strain = true\nmax_duration = 0.0015\n"
         "[[stage]]\nname = \"creep\"\nhold_axial_stress = true\nmax_duration = 0.002\nstop_at_creep_failure = true\n"
         "temperature = 320\n" + creep;
}

io::Scenario scenario(long seed = 3) { return io::parse_scenario(scenario_text(seed), "checkpoint test", "."); }

// The same with an automatically accelerated creep stage, its guard loose enough for the scale
// to rise and fall within the stage's few thousand steps, from the first check.
io::Scenario automatic_scenario() {
  return io::parse_scenario(scenario_text(3, "auto_acceleration = true\nmax_inertial_number = 2e-5\n"
                                             "scale_growth_time = 1e-4\nscale_start_time = 0\n"
                                             "max_physical_duration = 0.02\n"),
                            "checkpoint test", ".");
}

const char* const result_files[] = {"config.toml",     "timeseries.csv",     "creep_rates.csv",
                                    "stages.csv",      "final_state.csv",    "final_contacts.csv"};

}  // namespace

namespace {

// Runs `started` once whole and once stopped at every stop check (no wall time allowed: every
// 100 steps, where a checkpoint is then written) and resumed on one thread and two in turn;
// expects the same files, bit for bit. Returns the stops and the whole run, whose folder stays.
std::pair<int, RunResult> expect_resumed_equals_uninterrupted(const io::Scenario& started, const fs::path& whole) {
  const fs::path pieces = test::scratch("pieces");
  std::ostringstream log;
  omp_set_num_threads(1);
  const RunResult uninterrupted = run_scenario(started, whole, log);
  EXPECT_TRUE(uninterrupted.finished);
  EXPECT_EQ(uninterrupted.stages.size(), 3u);
  EXPECT_FALSE(fs::exists(checkpoint_path(whole)));  // removed when the run ended

  RunOptions options;
  options.stop_after_seconds = 0.0;
  int stops = 0;
  for (RunResult part = run_scenario(started, pieces, log, options); !part.finished; ++stops) {
    EXPECT_TRUE(fs::exists(checkpoint_path(pieces)));
    EXPECT_FALSE(fs::exists(pieces / "timeseries.csv"));  // only its .part, for the resume
    // As a run killed after its checkpoint would have: rows the resume must cut away.
    std::ofstream(pieces / "timeseries.csv.part", std::ios::app) << "a row written after the checkpoint\n";
    options.resume = true;
    omp_set_num_threads(stops % 2 == 0 ? 2 : 1);
    part = run_scenario(started, pieces, log, options);
    if (stops > 1000) break;
  }
  omp_set_num_threads(1);
  for (const char* file : result_files) EXPECT_EQ(read_bytes(whole / file), read_bytes(pieces / file)) << file;
  // The snapshots too, numbered on across the stops.
  EXPECT_EQ(read_bytes(whole / "snapshots.pvd"), read_bytes(pieces / "snapshots.pvd"));
  long snapshot_files = 0;
  for (const auto& entry : fs::directory_iterator(whole / "paraview")) {
    EXPECT_EQ(read_bytes(entry.path()), read_bytes(pieces / "paraview" / entry.path().filename())) << entry.path();
    ++snapshot_files;
  }
  EXPECT_GE(snapshot_files, 3 * 5);
  EXPECT_EQ(std::distance(fs::directory_iterator(pieces / "paraview"), fs::directory_iterator{}), snapshot_files);
  EXPECT_NE(read_bytes(pieces / "run.log").find("resumed from"), std::string::npos);
  EXPECT_FALSE(fs::exists(checkpoint_path(pieces)));
  fs::remove_all(pieces);
  return {stops, uninterrupted};
}

}  // namespace

TEST(Checkpoint, RunResumedAtEveryStopCheckEqualsOneNeverStopped) {
  const fs::path whole = test::scratch("whole");
  // ~12,000 steps in all: each stage was cut and resumed many times.
  EXPECT_GE(expect_resumed_equals_uninterrupted(scenario(), whole).first, 60);
  fs::remove_all(whole);
}

// Hertz-Mindlin springs, whose stiffness each contact takes from its overlap, on pairs and
// (frictional) walls: the same.
TEST(Checkpoint, HertzMindlinRunResumedEqualsOneNeverStopped) {
  const fs::path whole = test::scratch("whole_hertz");
  const io::Scenario hertz = io::parse_scenario(
      scenario_text(3, "rate_time_scale = 3\n", "normal_law = \"hertz\"\ntangential_law = \"mindlin\"\n"),
      "checkpoint test", ".");
  EXPECT_GE(expect_resumed_equals_uninterrupted(hertz, whole).first, 60);
  fs::remove_all(whole);
}

// A periodic cell: its faces' positions and velocities are the walls', its lists are rebuilt
// from the resumed state, and its stress (the walls' loads) restored: the same files.
TEST(Checkpoint, PeriodicCellRunResumedEqualsOneNeverStopped) {
  const fs::path whole = test::scratch("whole_periodic");
  std::string text = scenario_text(3);
  text.replace(text.find("[sample]\n"), 9, "[sample]\nboundary = \"periodic\"\n");
  EXPECT_GE(expect_resumed_equals_uninterrupted(io::parse_scenario(text, "checkpoint test", "."), whole).first, 40);
  EXPECT_NE(read_bytes(whole / "run.log").find("periodic cell"), std::string::npos);
  fs::remove_all(whole);
}

// Simple shear of a periodic cell (its tilt at a rate under a held sigma_zz), then creep under
// the shear stress reached, read from the shear strain: the tilt, the servo's sums and the
// shear strain's rate windows are saved and restored, and the files agree bit for bit.
TEST(Checkpoint, TiltingCellRunResumedEqualsOneNeverStopped) {
  const fs::path whole = test::scratch("whole_tilting");
  std::string text = scenario_text(
      3, "rate_time_scale = 3\nshear_control = \"stress\"\nhold_shear_stress = true\ncreep_strain = \"shear\"\n");
  text.replace(text.find("[sample]\n"), 9, "[sample]\nboundary = \"periodic\"\n");
  const std::string triaxial = "axial_control = \"velocity\"\naxial_velocity = 0.004\n";
  text.replace(text.find(triaxial), triaxial.size(),
               "axial_control = \"stress\"\nlateral_control = \"fixed\"\nshear_control = \"rate\"\nshear_rate = 2\n");
  EXPECT_GE(expect_resumed_equals_uninterrupted(io::parse_scenario(text, "checkpoint test", "."), whole).first, 40);
  const creepdem::testing::CsvTable rows(whole / "timeseries.csv");
  EXPECT_GT(rows.at(rows.size() - 1, "shear_strain"), 1e-3);
  EXPECT_GT(rows.at(rows.size() - 1, "shear_stress_Pa"), 0.0);
  const creepdem::testing::CsvTable rates(whole / "creep_rates.csv");
  ASSERT_GT(rates.size(), 3u);
  EXPECT_GT(rates.at(rates.size() - 1, "shear_strain"), 1e-3);
  fs::remove_all(whole);
}

// Rolling resistance at pairs and walls: the rolling moments are saved and restored with the
// histories, and final_contacts.csv reports them.
TEST(Checkpoint, RollingResistanceRunResumedEqualsOneNeverStopped) {
  const fs::path whole = test::scratch("whole_rolling");
  const io::Scenario rolling = io::parse_scenario(
      scenario_text(3, "rate_time_scale = 3\n",
                    "rolling_law = \"elastic_plastic\"\nrolling_friction_coefficient = 0.1\n"
                    "wall_rolling_friction_coefficient = 0.05\n"),
      "checkpoint test", ".");
  EXPECT_GE(expect_resumed_equals_uninterrupted(rolling, whole).first, 60);
  const creepdem::testing::CsvTable contacts(whole / "final_contacts.csv");
  double largest = 0.0;
  for (std::size_t r = 0; r < contacts.size(); ++r) largest = std::max(largest, contacts.at(r, "rolling_moment_N_m"));
  EXPECT_GT(largest, 0.0);
  fs::remove_all(whole);
}

TEST(Checkpoint, AutomaticAccelerationResumedAnywhereEqualsOneNeverStopped) {
  const fs::path whole = test::scratch("whole_automatic");
  const auto [stops, run] = expect_resumed_equals_uninterrupted(automatic_scenario(), whole);
  EXPECT_GE(stops, 40);
  // The scale moved within the creep stage (else the test would not cover its state), and the
  // stage ended on its physical duration.
  const creepdem::testing::CsvTable series(whole / "timeseries.csv");
  double largest = 0.0;
  for (std::size_t r : series.stage_rows(2)) largest = std::max(largest, series.at(r, "rate_time_scale"));
  EXPECT_GT(largest, 2.0);
  ASSERT_EQ(run.stages.size(), 3u);
  EXPECT_NEAR(run.stages[2].outcome.physical_duration, 0.02, 1e-12);
  EXPECT_LT(run.stages[2].outcome.duration, 0.01);
  fs::remove_all(whole);
}

namespace {

// A run of `started` in a fresh folder, stopped at its first stop check (with a checkpoint).
fs::path stopped_at_first_checkpoint(const std::string& name, const io::Scenario& started) {
  const fs::path dir = test::scratch(name);
  std::ostringstream log;
  RunOptions stop_at_first;
  stop_at_first.stop_after_seconds = 0.0;
  EXPECT_FALSE(run_scenario(started, dir, log, stop_at_first).finished);
  return dir;
}

// The message of the error that resuming in `dir` with `scenario` throws ("" if none).
std::string resume_error(const fs::path& dir, const io::Scenario& resumed) {
  std::ostringstream log;
  RunOptions resume;
  resume.resume = true;
  try {
    run_scenario(resumed, dir, log, resume);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Checkpoint, RefusesAnotherScenarioNamingTheDifference) {
  const fs::path dir = stopped_at_first_checkpoint("another", scenario(3));
  EXPECT_NE(resume_error(dir, scenario(4)).find("'seed = 3' against 'seed = 4'"), std::string::npos);
  fs::remove_all(dir);
}

// A checkpoint written by an earlier version lacks the keys added since; read at their
// defaults (which keep the earlier behaviour), they make no difference and the run goes on.
// A key set away from its default is a difference.
TEST(Checkpoint, EarlierVersionsScenarioWithoutNewerKeysResumes) {
  const fs::path dir = stopped_at_first_checkpoint("older", scenario());
  RunProgress saved;
  System system;
  read_checkpoint(checkpoint_path(dir), saved, system);
  const std::string key = "reset_friction_state = false\n";
  std::string older = saved.scenario_toml;
  for (std::size_t at = older.find(key); at != std::string::npos; at = older.find(key)) older.erase(at, key.size());
  ASSERT_NE(older, saved.scenario_toml);
  saved.scenario_toml = older;
  write_checkpoint(checkpoint_path(dir), saved, system);
  EXPECT_EQ(resume_error(dir, scenario()), "");
  fs::remove_all(dir);

  const fs::path changed = stopped_at_first_checkpoint("older_changed", scenario());
  io::Scenario other = scenario();
  other.stages[2].set("stage.reset_friction_state", true);
  EXPECT_NE(resume_error(changed, other).find("another scenario"), std::string::npos);
  fs::remove_all(changed);
}

// An automatic stage saved before stage.scale_start_time existed ran without a start time:
// it resumes where the scenario says 0, and is refused at the key's default, which would
// change what the rest of the run does.
TEST(Checkpoint, EarlierAutomaticStageResumesOnlyWithoutAStartTime) {
  const fs::path dir = stopped_at_first_checkpoint("older_automatic", automatic_scenario());
  RunProgress saved;
  System system;
  read_checkpoint(checkpoint_path(dir), saved, system);
  std::string older = saved.scenario_toml;  // every stage's line of the key gone, as before it existed
  for (std::size_t at = older.find("scale_start_time = "); at != std::string::npos;
       at = older.find("scale_start_time = "))
    older.erase(at, older.find('\n', at) + 1 - at);
  ASSERT_NE(older, saved.scenario_toml);
  saved.scenario_toml = older;
  write_checkpoint(checkpoint_path(dir), saved, system);
  io::Scenario at_default = automatic_scenario();
  at_default.stages[2].set("stage.scale_start_time", 5e-3);
  EXPECT_NE(resume_error(dir, at_default).find("'scale_start_time = 0.0' against"), std::string::npos);
  EXPECT_EQ(resume_error(dir, automatic_scenario()), "");  // resumed to the end
  fs::remove_all(dir);
}

TEST(Checkpoint, DamagedOrMissingFileIsRefusedSayingWhere) {
  const fs::path dir = stopped_at_first_checkpoint("damaged", scenario());
  const std::string bytes = read_bytes(checkpoint_path(dir));
  std::ofstream(checkpoint_path(dir), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_NE(resume_error(dir, scenario()).find("damaged at byte"), std::string::npos);
  fs::remove(checkpoint_path(dir));
  EXPECT_NE(resume_error(dir, scenario()).find("no checkpoint"), std::string::npos);
  fs::remove_all(dir);
}

// A CRC-32 covers the whole checkpoint: one flipped bit anywhere, at 64 places spread over the
// file, is refused (without it most flips in the body were read as a valid, different state).
TEST(Checkpoint, EveryFlippedBitIsRefused) {
  const fs::path dir = stopped_at_first_checkpoint("flipped", scenario());
  const std::string bytes = read_bytes(checkpoint_path(dir));
  for (int k = 0; k < 64; ++k) {
    const std::size_t at = (bytes.size() - 1) * static_cast<std::size_t>(k) / 63;
    std::string flipped = bytes;
    flipped[at] = static_cast<char>(flipped[at] ^ (1 << (k % 8)));
    std::ofstream(checkpoint_path(dir), std::ios::binary) << flipped;
    const std::string error = resume_error(dir, scenario());
    EXPECT_NE(error.find("checkpoint"), std::string::npos) << "a flip at byte " << at << ": " << error;
    ASSERT_TRUE(fs::exists(checkpoint_path(dir))) << "a flip at byte " << at << " of " << bytes.size() << " was resumed";
  }
  std::ofstream(checkpoint_path(dir), std::ios::binary) << bytes;
  EXPECT_EQ(resume_error(dir, scenario()), "");
  fs::remove_all(dir);
}

// The partial files' counted bytes carry a checksum too: a row changed in place, the length
// kept, is refused.
TEST(Checkpoint, PartialFileChangedWithinItsCountedBytesIsRefused) {
  const fs::path dir = stopped_at_first_checkpoint("changed_rows", scenario());
  const fs::path partial = dir / "timeseries.csv.part";
  std::string rows = read_bytes(partial);
  const std::size_t digit = rows.find_first_of("123456789", rows.find('\n') + 1);
  rows[digit] = rows[digit] == '9' ? '8' : static_cast<char>(rows[digit] + 1);
  std::ofstream(partial, std::ios::binary) << rows;
  EXPECT_NE(resume_error(dir, scenario()).find("are not those the checkpoint counted"), std::string::npos)
      << resume_error(dir, scenario());
  fs::remove_all(dir);
}

// A checkpoint that cannot be written (here its .part name is taken by a folder, as a full
// disk would refuse it) fails the run but leaves the previous checkpoint and the rows it counts;
// once the cause is gone, --resume ends with the files of a run that never stopped. So does a
// run that ended between renaming an output into place and removing its checkpoint.
TEST(Checkpoint, FailedCheckpointWriteAndInterruptedEndStillResume) {
  const fs::path whole = test::scratch("resume_whole");
  std::ostringstream log;
  ASSERT_TRUE(run_scenario(scenario(), whole, log).finished);

  const fs::path dir = stopped_at_first_checkpoint("failed_write", scenario());
  fs::create_directories(dir / "checkpoint.bin.part");
  RunOptions again;
  again.resume = true;
  again.stop_after_seconds = 0.0;  // the next check writes a checkpoint, which fails
  EXPECT_THROW(run_scenario(scenario(), dir, log, again), std::runtime_error);
  EXPECT_TRUE(fs::exists(dir / "timeseries.csv.part"));
  EXPECT_TRUE(fs::exists(checkpoint_path(dir)));
  fs::remove(dir / "checkpoint.bin.part");
  EXPECT_FALSE(run_scenario(scenario(), dir, log, again).finished);  // and again, to its next checkpoint

  fs::rename(dir / "timeseries.csv.part", dir / "timeseries.csv");  // as if the run ended here
  EXPECT_EQ(resume_error(dir, scenario()), "");
  for (const char* file : result_files) EXPECT_EQ(read_bytes(whole / file), read_bytes(dir / file)) << file;
  fs::remove_all(dir);
  fs::remove_all(whole);
}

// The rows written before a checkpoint stay in the run's partial files; a resume cuts them
// back to the checkpoint's count (a killed run may have written more) and refuses files that
// hold less.
TEST(Checkpoint, ResumeNeedsThePartialFilesTheStoppedRunLeft) {
  const fs::path dir = stopped_at_first_checkpoint("partial", scenario());
  const fs::path partial = dir / "timeseries.csv.part";
  ASSERT_TRUE(fs::exists(partial));
  const std::string rows = read_bytes(partial);
  std::ofstream(partial, std::ios::binary) << rows.substr(0, rows.size() - 1);
  EXPECT_NE(resume_error(dir, scenario()).find("cannot go on with"), std::string::npos);
  fs::remove(partial);
  EXPECT_NE(resume_error(dir, scenario()).find("cannot go on with"), std::string::npos);
  fs::remove_all(dir);
}

// The rule: a checkpoint at the first stop check (every 100 steps) on or after each multiple
// of output.checkpoint_every_steps, or at every check the wall-clock rule finds due; none at a
// stage's last step (the stage ends there).
TEST(Checkpoint, SavedAtTheFirstCheckOnOrAfterEachMultipleOfTheSteps) {
  const io::Scenario small = scenario();
  std::ostringstream log;
  System system = make_system(small, log);
  StageSettings stage = StageSettings::from(small.stages.front());
  stage.stop_at_target_stress = false;
  stage.max_duration = 1000.5 * system.time_step;  // 1001 steps: the last check at 1000
  const auto saved_at = [&](long every_steps, bool always_due_by_time) {
    std::vector<long> steps;
    CheckpointHook hook;
    hook.every_steps = every_steps;
    if (always_due_by_time) hook.due_by_time = [] { return true; };
    hook.save = [&](const StageProgress& p) {
      steps.push_back(p.step);
      return true;
    };
    System copy = system;
    StrainReference reference = StrainReference::of(copy.walls.box);
    io::Progress quiet("never");
    EXPECT_TRUE(run_stage(copy, stage, ServoSettings{}, reference, Recorder{}, quiet, hook).has_value());
    return steps;
  };
  EXPECT_EQ(saved_at(250, false), (std::vector<long>{300, 500, 800, 1000}));
  EXPECT_EQ(saved_at(1000, false), (std::vector<long>{1000}));
  EXPECT_EQ(saved_at(0, false), (std::vector<long>{}));
  EXPECT_EQ(saved_at(0, true), (std::vector<long>{100, 200, 300, 400, 500, 600, 700, 800, 900, 1000}));
}
