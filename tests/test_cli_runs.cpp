// Whole runs through the command line: a run folder with every file, the same seed giving the
// same output bit for bit, a final state that a later run loads, and a log that says where
// each stage's time went.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "files.hpp"

namespace fs = std::filesystem;

namespace {

using creepdem::test::scratch;

std::string read(const fs::path& file) { return creepdem::test::read_bytes(file); }

int run_cli(const std::string& arguments) {
  return std::system((std::string(CREEPDEM_CLI) + " " + arguments + " > /dev/null").c_str());
}

const std::string small_example = std::string(CREEPDEM_SOURCE_DIR) + "/examples/small_generate.toml";

TEST(CliRuns, SameSeedSameOutputBitForBit) {
  const fs::path a = scratch("run_a"), b = scratch("run_b");
  ASSERT_EQ(run_cli("run " + small_example + " --out " + a.string()), 0);
  ASSERT_EQ(run_cli("run " + small_example + " --out " + b.string()), 0);
  // run.log holds wall-clock times, so it is the one file left out.
  for (const char* file : {"config.toml", "timeseries.csv", "stages.csv", "final_state.csv", "final_contacts.csv",
                           "creep_rates.csv"}) {
    ASSERT_TRUE(fs::exists(a / file)) << file;
    EXPECT_FALSE(fs::exists(a / (std::string(file) + ".part"))) << file;
    EXPECT_EQ(read(a / file), read(b / file)) << file;
  }
  EXPECT_NE(read(a / "timeseries.csv").find("time_s,time_in_stage_s,step,axial_strain"), std::string::npos);
  fs::remove_all(a);
  fs::remove_all(b);
}

// --stop-after ends a run at a checkpoint with exit code 75 (EX_TEMPFAIL: try again), and
// --resume goes on from it: the same files as one run that never stopped.
TEST(CliRuns, StopAfterAndResumeGiveTheUninterruptedFiles) {
  const fs::path dir = scratch("run_resume");
  fs::create_directories(dir);
  std::string scenario = read(small_example);
  const std::string every = "every_steps = 200";
  ASSERT_NE(scenario.find(every), std::string::npos);
  scenario.replace(scenario.find(every), every.size(), every + "\ncheckpoint_every_steps = 2000");
  std::ofstream(dir / "scenario.toml") << scenario;
  const std::string file = (dir / "scenario.toml").string();
  ASSERT_EQ(run_cli("run " + file + " --out " + (dir / "whole").string()), 0);
  const std::string pieces = (dir / "pieces").string();
  int status = run_cli("run " + file + " --out " + pieces + " --stop-after 0");
  int stops = 0;
  for (; WIFEXITED(status) && WEXITSTATUS(status) == 75 && stops < 200; ++stops)
    status = run_cli("run " + file + " --out " + pieces + " --resume --stop-after 0");
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_GE(stops, 50);  // its 7400 steps: a stop at nearly every check (100 steps)
  for (const char* name : {"timeseries.csv", "stages.csv", "final_state.csv", "final_contacts.csv", "creep_rates.csv"})
    EXPECT_EQ(read(dir / "whole" / name), read(fs::path(pieces) / name)) << name;
  EXPECT_NE(run_cli("run " + file + " --out " + pieces + " --resume 2> /dev/null"), 0);  // finished: nothing to resume
  fs::remove_all(dir);
}

// A sweep shared by two processes under mpirun writes what one process alone writes: each
// run's files and the table of outcomes, bit for bit.
TEST(CliRuns, SweepUnderMpirunEqualsOneProcess) {
  const fs::path dir = scratch("sweep");
  fs::create_directories(dir);
  std::ofstream(dir / "seeds.toml") << "scenario = \"" << small_example << "\"\n[values]\n\"sample.seed\" = [7, 8, 9]\n";
  const std::string sweep = "sweep " + (dir / "seeds.toml").string() + " --out ";
  ASSERT_EQ(run_cli(sweep + (dir / "one").string()), 0);
  // As root (CI containers), Open MPI asks for both variables; --oversubscribe: a 1-core machine.
  const std::string mpirun = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -n 2 ";
  ASSERT_EQ(std::system((mpirun + CREEPDEM_CLI + " " + sweep + (dir / "two").string() + " > /dev/null").c_str()), 0);
  const std::string table = read(dir / "one" / "sweep.csv");
  EXPECT_EQ(table, read(dir / "two" / "sweep.csv"));
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 4) << table;  // the header and three runs
  EXPECT_NE(table.find("\n2,run_002,9,finished,1,isotropic,target_reached,"), std::string::npos) << table;
  for (const char* run : {"run_000", "run_001", "run_002"})
    for (const char* file : {"config.toml", "timeseries.csv", "final_state.csv", "final_contacts.csv"})
      EXPECT_EQ(read(dir / "one" / run / file), read(dir / "two" / run / file)) << run << "/" << file;
  // Each its own seed: different samples.
  EXPECT_NE(read(dir / "one" / "run_000" / "final_state.csv"), read(dir / "one" / "run_001" / "final_state.csv"));
  EXPECT_EQ(run_cli(sweep + (dir / "bad").string() + " --list"), 0);
  std::ofstream(dir / "bad.toml") << "scenario = \"" << small_example << "\"\n[values]\n\"sample.sed\" = [7]\n";
  EXPECT_EQ(WEXITSTATUS(run_cli("sweep " + (dir / "bad.toml").string() + " 2> /dev/null")), 2);
  fs::remove_all(dir);
}

TEST(CliRuns, FinalStateLoadsIntoALaterRun) {
  const fs::path first = scratch("run_first"), second = scratch("run_second");
  ASSERT_EQ(run_cli("run " + small_example + " --out " + first.string()), 0);
  fs::create_directories(second);
  std::ofstream(second / "continue.toml") << "[sample]\nsource = \"file\"\nfile = \"" << (first / "final_state.csv").string()
                                          << "\"\n[[stage]]\naxial_stress = 2e5\nlateral_stress = 2e5\n"
                                             "stop_at_target_stress = true\nmax_duration = 0.05\n";
  ASSERT_EQ(run_cli("run " + (second / "continue.toml").string() + " --out " + (second / "out").string()), 0);
  // The reloaded sample starts in the state the first run ended in: at 200 kPa already.
  const std::string stages = read(second / "out" / "stages.csv");
  EXPECT_NE(stages.find("target_reached"), std::string::npos) << stages;
  fs::remove_all(first);
  fs::remove_all(second);
}

TEST(CliRuns, LogSaysWhereEachStagesTimeWent) {
  const fs::path out = scratch("run_log");
  ASSERT_EQ(run_cli("run " + small_example + " --out " + out.string() + " -j 1"), 0);
  const std::string log = read(out / "run.log");
  const std::regex breakdown(
      R"(stage 0 'isotropic' time: pair loop (\d+)% \(cross pairs (\d+)%\), finishing (\d+)%; outside them (\d+)% of [0-9.]+ s)");
  std::smatch shares;
  ASSERT_TRUE(std::regex_search(log, shares, breakdown)) << log;
  const int pair_loop = std::stoi(shares[1]), cross_pairs = std::stoi(shares[2]), finishing = std::stoi(shares[3]),
            outside = std::stoi(shares[4]);
  EXPECT_GT(pair_loop, 0);   // the steps' main work was timed
  EXPECT_EQ(cross_pairs, 0);  // one thread: one block, no pair crosses between blocks
  EXPECT_GT(finishing, 0);
  // The three shares are of one wall time and add up to it; each is rounded to a whole percent.
  EXPECT_GE(pair_loop + finishing + outside, 99);
  EXPECT_LE(pair_loop + finishing + outside, 101);
  fs::remove_all(out);
}

}  // namespace
