#include "sweep_command.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <algorithm>
#include <iostream>
#include <numeric>
#include <sstream>
#include <vector>

#include "creepdem/io/sweep_file.hpp"
#include "creepdem/protocol/sweep.hpp"

namespace creepdem::cli {
namespace {

// Every rank's rows, at rank 0 (elsewhere: empty).
std::vector<std::string> gather_rows(const std::vector<std::string>& mine, int rank, int ranks) {
  const std::string sent = std::accumulate(mine.begin(), mine.end(), std::string());
  const int length = static_cast<int>(sent.size());
  std::vector<int> lengths(static_cast<std::size_t>(ranks)), offsets(static_cast<std::size_t>(ranks));
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::exclusive_scan(lengths.begin(), lengths.end(), offsets.begin(), 0);
  std::string received(rank == 0 ? static_cast<std::size_t>(offsets.back() + lengths.back()) : 0, '\0');
  MPI_Gatherv(sent.data(), length, MPI_CHAR, received.data(), lengths.data(), offsets.data(), MPI_CHAR, 0,
              MPI_COMM_WORLD);
  std::vector<std::string> rows;
  std::istringstream lines(received);
  for (std::string line; std::getline(lines, line);) rows.push_back(line + "\n");
  return rows;
}

void list_runs(const io::SweepPlan& plan) {
  for (const io::SweepRun& run : plan.runs) {
    std::string settings;
    for (const io::SweepSetting& s : run.settings) settings += fmt::format("  {} = {}", s.key, s.value);
    fmt::print("{}{}\n", run.folder, settings);
  }
}

}  // namespace

int run_sweep_command(const SweepCommand& command, int* argc, char*** argv) {
  MPI_Init(argc, argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  int status = 0;
  try {
    const io::SweepPlan plan = io::load_sweep(command.sweep_file);  // every rank alike
    if (command.list_only) {
      if (rank == 0) list_runs(plan);
    } else {
      if (rank == 0)
        fmt::print("sweep {}: {} runs over {} process{} into {}\n", command.sweep_file, plan.runs.size(), ranks,
                   ranks == 1 ? "" : "es", command.output_directory);
      const std::vector<std::string> mine =
          run_sweep_share(plan, command.output_directory, static_cast<std::size_t>(rank),
                          {.resume = command.resume, .stop_after_seconds = command.stop_after_seconds}, std::cout);
      const std::vector<std::string> rows = one_row_a_run(gather_rows(mine, rank, ranks));
      if (rank == 0) {
        write_sweep_table(plan, command.output_directory, rows);
        const auto with_status = [&rows](const char* wanted) {
          return static_cast<std::size_t>(std::count_if(rows.begin(), rows.end(), [wanted](const std::string& r) {
            return r.find(fmt::format(",{},", wanted)) != std::string::npos;
          }));
        };
        const std::size_t failed = with_status("failed"), unfinished = with_status("stopped") + with_status("pending");
        fmt::print("{} of {} runs finished; outcomes in {}/sweep.csv\n", rows.size() - failed - unfinished,
                   rows.size(), command.output_directory);
        if (unfinished > 0)
          fmt::print("{} runs stopped or not begun (--stop-after): go on with --resume\n", unfinished);
        status = failed > 0 ? 1 : unfinished > 0 ? 75 : 0;
      }
    }
  } catch (const io::ScenarioError& e) {
    if (rank == 0) fmt::print(stderr, "creepdem: invalid sweep: {}\n", e.what());
    status = 2;
  } catch (const std::exception& e) {
    if (rank == 0) fmt::print(stderr, "creepdem: {}\n", e.what());
    status = 1;
  }
  MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Finalize();
  return status;
}

}  // namespace creepdem::cli
