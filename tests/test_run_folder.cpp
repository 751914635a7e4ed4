// A run folder holds one run at a time and that run's outputs only: a second run into a folder
// in use is refused naming the owner, a lock left by a dead process is taken over, the lock
// goes when the run ends (a failed run too), and a fresh run removes what an earlier one left.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "creepdem/io/folder_lock.hpp"
#include "creepdem/io/scenario.hpp"
#include "creepdem/protocol/run.hpp"
#include "files.hpp"

namespace fs = std::filesystem;
using namespace creepdem;

namespace {

// The small packing squeezed for 200 steps; `extra` goes into [output].
io::Scenario short_run(const std::string& extra = "") {
  return io::parse_scenario(std::string("[sample]\nsource = \"file\"\nfile = \"") + CREEPDEM_SOURCE_DIR +
                                "/examples/small_packing.csv\"\n[output]\nprogress = \"never\"\nevery_steps = 100\n" +
                                extra +
                                "[[stage]]\nname = \"squeeze\"\naxial_control = \"velocity\"\naxial_velocity = 0.002\n"
                                "max_duration = 8.6e-5\n",
                            "folder test", ".");
}

std::string run_error(const io::Scenario& scenario, const fs::path& dir) {
  std::ostringstream log;
  try {
    run_scenario(scenario, dir, log);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// The id of a process that has ended (and been reaped): no process has it for now.
long ended_process() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  return child;
}

std::string host() {
  char name[256] = {};
  gethostname(name, sizeof(name) - 1);
  return name;
}

}  // namespace

TEST(RunFolder, SecondRunIntoAFolderInUseIsRefused) {
  const fs::path dir = test::scratch("folder_in_use");
  fs::create_directories(dir);
  std::string note;
  {
    const io::FolderLock held(dir, note);  // this process holds it, as a run would
    const std::string error = run_error(short_run(), dir);
    EXPECT_NE(error.find("is in use by another creepdem run (process " + std::to_string(getpid())), std::string::npos)
        << error;
    EXPECT_FALSE(fs::exists(dir / "timeseries.csv"));
  }
  EXPECT_FALSE(fs::exists(io::FolderLock::file_in(dir)));  // released with its holder
  EXPECT_EQ(run_error(short_run(), dir), "");
  EXPECT_FALSE(fs::exists(io::FolderLock::file_in(dir)));  // and by the run at its end
  fs::remove_all(dir);
}

TEST(RunFolder, LockOfAProcessThatEndedIsTakenOver) {
  const fs::path dir = test::scratch("folder_stale");
  fs::create_directories(dir);
  const long dead = ended_process();
  std::ofstream(io::FolderLock::file_in(dir)) << dead << " " << host() << "\n";
  EXPECT_EQ(run_error(short_run(), dir), "");
  EXPECT_NE(test::read_bytes(dir / "run.log").find("took over the lock of process " + std::to_string(dead)),
            std::string::npos);
  EXPECT_FALSE(fs::exists(io::FolderLock::file_in(dir)));
  fs::remove_all(dir);
}

TEST(RunFolder, FailedRunReleasesTheLock) {
  const fs::path dir = test::scratch("folder_failed");
  const io::Scenario crushed = io::parse_scenario(
      std::string("[sample]\nsource = \"file\"\nfile = \"") + CREEPDEM_SOURCE_DIR +
          "/examples/small_packing.csv\"\n[output]\nprogress = \"never\"\n[[stage]]\nname = \"crush\"\n"
          "axial_control = \"velocity\"\naxial_velocity = 10.0\nmax_duration = 0.001\n",
      "folder test", ".");
  EXPECT_NE(run_error(crushed, dir).find("porosity"), std::string::npos);
  EXPECT_FALSE(fs::exists(io::FolderLock::file_in(dir)));
  fs::remove_all(dir);
}

TEST(RunFolder, FreshRunRemovesWhatAnEarlierRunLeft) {
  const fs::path dir = test::scratch("folder_fresh");
  ASSERT_EQ(run_error(short_run("snapshot_every_steps = 100\n"), dir), "");
  ASSERT_TRUE(fs::exists(dir / "final_state.csv"));
  ASSERT_TRUE(fs::exists(dir / "snapshots.pvd"));
  std::ofstream(dir / "checkpoint.bin") << "an unfinished run's checkpoint";
  std::ofstream(dir / "sweep_row.csv") << "0,run_000,finished\n";
  std::ofstream(dir / "notes.txt") << "the user's own file\n";
  ASSERT_EQ(run_error(short_run("final_state = false\nfinal_contacts = false\n"), dir), "");
  for (const char* gone : {"final_state.csv", "final_contacts.csv", "snapshots.pvd", "checkpoint.bin", "sweep_row.csv"})
    EXPECT_FALSE(fs::exists(dir / gone)) << gone;
  EXPECT_TRUE(fs::is_empty(dir / "paraview") || !fs::exists(dir / "paraview"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));  // not an output: left alone
  EXPECT_TRUE(fs::exists(dir / "timeseries.csv"));
  const std::string log = test::read_bytes(dir / "run.log");
  EXPECT_NE(log.find("note: removed what an earlier run left in"), std::string::npos) << log;
  EXPECT_NE(log.find("final_state.csv"), std::string::npos) << log;
  fs::remove_all(dir);
}
