#pragma once
// Running a sweep's runs, each into its own folder, and the table of their outcomes
// (sweep.csv). A share of the runs (every ranks-th from rank) runs in one process, so that
// processes side by side, on one machine or several (MPI), split a sweep between them.
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "creepdem/io/sweep_file.hpp"

namespace creepdem {

struct SweepOptions {
  bool resume = false;  // runs with a checkpoint go on from it (runs already finished are always kept)
  // Wall seconds, from the share's start, after which the running run stops at a checkpoint
  // (row status "stopped") and the runs not yet begun are left (status "pending"); the first
  // run the share begins always begins.
  std::optional<double> stop_after_seconds;
};

// The header of sweep.csv: run, folder, each swept key, then the outcome's columns.
std::string sweep_table_header(const io::SweepPlan& plan);

// Runs the plan's runs whose index % ranks == rank into `output_directory`/run.folder, one
// after the other, printing a line each on `log`; returns their rows of sweep.csv. A run whose
// folder holds its finished outcome for the same scenario (sweep_row.csv beside config.toml)
// is not run again. A run that fails is reported in its row and on `log`; the others go on.
// The row's status: finished, failed, stopped (a checkpoint to resume) or pending (not begun).
std::vector<std::string> run_sweep_share(const io::SweepPlan& plan, const std::filesystem::path& output_directory,
                                         int rank, int ranks, const SweepOptions& options, std::ostream& log);

// Writes sweep.csv in `output_directory`: the header and the rows, in run order.
void write_sweep_table(const io::SweepPlan& plan, const std::filesystem::path& output_directory,
                       std::vector<std::string> rows);

}  // namespace creepdem
