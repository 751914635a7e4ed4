#pragma once
// Running a sweep's runs, each into its own folder, and the table of their outcomes
// (sweep.csv). Processes side by side, on one machine or several (MPI) sharing a folder,
// split a sweep between them as they go.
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

// Runs the plan's runs into `output_directory`/run.folder, one after the other, printing a
// line each on `log`; returns the rows of sweep.csv of the runs it ran or found finished.
// Processes share the runs as they go: each claims a run's folder before running it
// (`.creepdem-sweep.claim`, with its process id) and passes over runs another live process has
// claimed, so that one that finishes early takes the next run; `first_run` only spreads where
// each process starts (its rank under MPI). Rows may repeat between processes:
// write_sweep_table keeps one a run. A run whose folder holds its finished outcome for the
// same scenario (sweep_row.csv beside config.toml, its tables present, no checkpoint) is not
// run again. A run that fails is reported in its row and on `log`; the others go on.
// The row's status: finished, failed, stopped (a checkpoint to resume) or pending (not begun).
std::vector<std::string> run_sweep_share(const io::SweepPlan& plan, const std::filesystem::path& output_directory,
                                         std::size_t first_run, const SweepOptions& options, std::ostream& log);

// The rows in run order, one a run (where processes reported a run twice, a finished row
// over any other).
std::vector<std::string> one_row_a_run(std::vector<std::string> rows);

// Writes sweep.csv in `output_directory`: the header and one_row_a_run(rows).
void write_sweep_table(const io::SweepPlan& plan, const std::filesystem::path& output_directory,
                       const std::vector<std::string>& rows);

}  // namespace creepdem
