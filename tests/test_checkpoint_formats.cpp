// Checkpoints of earlier formats: files written by earlier builds (tests/data/checkpoint_format7,
// a run stopped in an automatically accelerated creep stage, with closed rate windows and
// finished stages) resume to the files of a run of this build that never stopped.
#include <gtest/gtest.h>
#include <omp.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "creepdem/io/scenario.hpp"
#include "creepdem/protocol/run.hpp"
#include "files.hpp"

namespace fs = std::filesystem;
using namespace creepdem;

namespace {

const fs::path fixtures = fs::path(CREEPDEM_SOURCE_DIR) / "tests" / "data" / "checkpoint_format7";

const char* const result_files[] = {"timeseries.csv", "creep_rates.csv", "stages.csv", "final_state.csv",
                                    "final_contacts.csv"};

io::Scenario fixture_scenario() { return io::load_scenario(fixtures / "scenario.toml"); }

// The fixture's stopped run copied into a scratch folder of its own.
fs::path copied(const std::string& fixture) {
  const fs::path dir = test::scratch("format7_" + fixture);
  fs::copy(fixtures / fixture, dir, fs::copy_options::recursive);
  return dir;
}

// The resumed run's result files against those of a run that never stopped.
void expect_resumes_to_uninterrupted(const std::string& fixture) {
  omp_set_num_threads(1);
  std::ostringstream log;
  const fs::path whole = test::scratch("format7_whole_" + fixture);
  ASSERT_TRUE(run_scenario(fixture_scenario(), whole, log).finished);
  const fs::path resumed = copied(fixture);
  RunOptions resume;
  resume.resume = true;
  ASSERT_TRUE(run_scenario(fixture_scenario(), resumed, log, resume).finished);
  for (const char* file : result_files)
    EXPECT_EQ(test::read_bytes(whole / file), test::read_bytes(resumed / file)) << fixture << ": " << file;
  EXPECT_FALSE(fs::exists(checkpoint_path(resumed)));
  fs::remove_all(whole);
  fs::remove_all(resumed);
}

}  // namespace

// Format 7 as first written: a periodic cell's tilt, no shear-strain rate windows.
TEST(CheckpointFormats, SevenWithoutShearWindowsResumesToTheUninterruptedRun) {
  expect_resumes_to_uninterrupted("without_shear_windows");
}

// Format 7 as written once the shear-strain rate windows were saved, before format 8 named them.
TEST(CheckpointFormats, SevenWithShearWindowsResumesToTheUninterruptedRun) {
  expect_resumes_to_uninterrupted("with_shear_windows");
}

// Trying both layouts of format 7 does not let a damaged file through: flips spread over the
// file are refused (the CRC-32 covers the content in either layout).
TEST(CheckpointFormats, SevenDamagedIsRefusedInEitherLayout) {
  for (const std::string fixture : {"without_shear_windows", "with_shear_windows"}) {
    const fs::path dir = copied(fixture);
    const std::string bytes = test::read_bytes(checkpoint_path(dir));
    for (int k = 1; k < 16; ++k) {
      std::string flipped = bytes;
      const std::size_t at = (bytes.size() - 1) * static_cast<std::size_t>(k) / 16;
      flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
      std::ofstream(checkpoint_path(dir), std::ios::binary) << flipped;
      RunProgress run;
      System system;
      EXPECT_THROW(read_checkpoint(checkpoint_path(dir), run, system), std::runtime_error)
          << fixture << ": a flip at byte " << at;
    }
    fs::remove_all(dir);
  }
}
