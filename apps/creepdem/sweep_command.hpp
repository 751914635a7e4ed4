#pragma once
// `creepdem sweep`: a sweep's runs shared between the processes mpirun starts (one process
// alone runs them all), the table of outcomes written by the first.
#include <string>

namespace creepdem::cli {

struct SweepCommand {
  std::string sweep_file;
  std::string output_directory;
  bool resume = false;
  bool list_only = false;  // print the runs and their settings, run nothing
};

// Returns the exit code: 0 all runs finished, 1 some failed, 2 a bad sweep or scenario.
int run_sweep_command(const SweepCommand& command, int* argc, char*** argv);

}  // namespace creepdem::cli
