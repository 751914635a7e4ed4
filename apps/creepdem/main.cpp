// creepdem command line: a thin layer over the library.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <omp.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "creepdem/io/parameters.hpp"
#include "creepdem/io/scenario.hpp"
#include "creepdem/protocol/run.hpp"
#include "sweep_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"creepdem: discrete element simulation of thermally activated creep in granular soils"};
  app.set_version_flag("--version", std::string("creepdem ") + CREEPDEM_VERSION + " (commit " + CREEPDEM_COMMIT + ")");
  bool help_keys = false;
  app.add_flag("--help-keys", help_keys, "List every scenario key with its type, unit, default, range and meaning");
  bool help_keys_markdown = false;
  app.add_flag("--help-keys-markdown", help_keys_markdown, "The same as Markdown tables (docs/keys.md)");
  app.require_subcommand(0, 1);

  auto* run = app.add_subcommand("run", "Run a scenario (the built-in default if no file is given)");
  std::string scenario_file;
  std::string output_directory = "runs/default";
  run->add_option("scenario", scenario_file, "Scenario file (TOML)")->check(CLI::ExistingFile);
  run->add_option("--out,-o", output_directory, "Output folder (created if missing)")->capture_default_str();
  int threads = 0;
  run->add_option("--threads,-j", threads,
                  "OpenMP threads (default: OMP_NUM_THREADS, else 1); results do not depend on it")
      ->check(CLI::Range(1, 1024));
  creepdem::RunOptions run_options;
  run->add_flag("--resume", run_options.resume,
                "Go on from the checkpoint in the output folder (same scenario): the outputs are those of a run "
                "that never stopped");
  run->add_option("--stop-after", run_options.stop_after_seconds,
                  "After this many seconds of wall time, write a checkpoint at the next stop check (every 100 "
                  "steps) and stop (exit code 75), to resume later")
      ->check(CLI::NonNegativeNumber);

  auto* show_default = app.add_subcommand("default-scenario", "Print the built-in default scenario");

  auto* sweep = app.add_subcommand(
      "sweep", "Run a sweep: a scenario with keys set to each combination of listed values, one folder a run, "
               "sweep.csv of their outcomes; under mpirun the processes share the runs");
  creepdem::cli::SweepCommand sweep_command;
  sweep->add_option("sweep", sweep_command.sweep_file, "Sweep file (TOML: scenario, combine, [values])")
      ->required()
      ->check(CLI::ExistingFile);
  sweep->add_option("--out,-o", sweep_command.output_directory, "Output folder (default: runs/ and the file's name)");
  sweep->add_option("--threads,-j", threads, "OpenMP threads of each run (default 1)")->check(CLI::Range(1, 1024));
  sweep->add_flag("--resume", sweep_command.resume, "Runs with a checkpoint go on from it");
  sweep->add_flag("--list", sweep_command.list_only, "Print the runs and their settings; run nothing");
  sweep->add_option("--stop-after", sweep_command.stop_after_seconds,
                    "After this many seconds of wall time, each process stops its run at a checkpoint and begins "
                    "no other (exit code 75); --resume goes on")
      ->check(CLI::NonNegativeNumber);

  CLI11_PARSE(app, argc, argv);

  if (help_keys_markdown) {
    std::cout << creepdem::io::describe_keys_markdown();
    return 0;
  }
  if (help_keys) {
    std::cout << creepdem::io::describe_keys();
    return 0;
  }
  if (show_default->parsed()) {
    std::cout << creepdem::io::default_scenario_text();
    return 0;
  }
  if (!run->parsed() && !sweep->parsed()) {
    std::cout << app.help();
    return 0;
  }
  // One thread unless asked: a sweep runs several scenarios at once, one a core, and threads of
  // runs side by side on shared cores slow each other (README, Performance); results do not
  // depend on the count.
  if (threads > 0)
    omp_set_num_threads(threads);
  else if (std::getenv("OMP_NUM_THREADS") == nullptr)
    omp_set_num_threads(1);
  if (sweep->parsed()) {
    if (sweep_command.output_directory.empty())
      sweep_command.output_directory = (std::filesystem::path("runs") / std::filesystem::path(sweep_command.sweep_file).stem()).string();
    return creepdem::cli::run_sweep_command(sweep_command, &argc, &argv);
  }
  try {
    const creepdem::io::Scenario scenario =
        scenario_file.empty()
            ? creepdem::io::parse_scenario(creepdem::io::default_scenario_text(), "built-in default", ".")
            : creepdem::io::load_scenario(scenario_file);
    if (!creepdem::run_scenario(scenario, output_directory, std::cout, run_options).finished)
      return 75;  // EX_TEMPFAIL: stopped on purpose, to be resumed
    fmt::print("results in {}\n", output_directory);
  } catch (const creepdem::io::ScenarioError& e) {
    fmt::print(stderr, "creepdem: invalid scenario: {}\n", e.what());
    return 2;
  } catch (const creepdem::PhysicsError& e) {
    fmt::print(stderr, "creepdem: the run failed: {}\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    fmt::print(stderr, "creepdem: {}\n", e.what());
    return 1;
  }
  return 0;
}
