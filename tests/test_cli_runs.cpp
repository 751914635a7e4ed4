// Whole runs through the command line: a run folder with every file, the same seed giving the
// same output bit for bit, and a final state that a later run loads.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int run_cli(const std::string& arguments) {
  return std::system((std::string(CREEPDEM_CLI) + " " + arguments + " > /dev/null").c_str());
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

const std::string small_example = std::string(CREEPDEM_SOURCE_DIR) + "/examples/small_generate.toml";

TEST(CliRuns, SameSeedSameOutputBitForBit) {
  const fs::path a = scratch("creepdem_run_a"), b = scratch("creepdem_run_b");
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

TEST(CliRuns, FinalStateLoadsIntoALaterRun) {
  const fs::path first = scratch("creepdem_run_first"), second = scratch("creepdem_run_second");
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

}  // namespace
