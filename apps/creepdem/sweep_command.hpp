#pragma once
// `creepdem sweep`: a sweep's runs shared between the processes mpirun starts (one process
// alone runs them all), the table of outcomes written by the first.
#include <optional>
#include <string>

namespace creepdem::cli {

struct SweepCommand {
  std::string sweep_file;
  std::string output_directory;
  bool resume = false;
  bool list_only = false;  // print the runs and their settings, run nothing
  std::optional<double> stop_after_seconds;  // each process's wall-time budget
};

// Returns the exit code: 0 all runs finished, 1 some failed, 2 a bad sweep or scenario,
// 75 none failed but some stopped at a checkpoint or were not begun (--stop-after).
int run_sweep_command(const SweepCommand& command, int* argc, char*** argv);

}  // namespace creepdem::cli
