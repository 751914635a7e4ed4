#pragma once
// stages.csv (a row per stage) and creep_rates.csv (a row per log-time rate window), each from
// one list of columns, so that a header and its rows cannot drift apart.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "creepdem/analysis/creep_rate.hpp"
#include "creepdem/io/scenario.hpp"
#include "creepdem/protocol/checkpoint.hpp"

namespace creepdem {

// Physical time at the start of the stage after the first `count` of `finished` (s).
double physical_time_before(const std::vector<StageReport>& finished, std::size_t count);

// stages.csv: a row per finished stage, and a last row marked failed for the stage the physics
// stopped (`failed`: its name), if any: the columns known at its start filled, the others empty.
void write_stage_table(const std::filesystem::path& path, const io::Scenario& scenario,
                       const std::vector<StageReport>& reports, const std::optional<std::string>& failed);

// One rate window on both clocks. A stage under automatic acceleration measures its windows on
// physical time; the others on simulated time, physical time being scale x simulated there.
struct RateWindow {
  double simulated_time, simulated_rate;  // s since the stage's start, 1/s
  double physical_time, physical_rate;
  double strain;

  static RateWindow of(const analysis::RateSample& r, bool automatic, double rate_time_scale);
};

// `periodic`: with a periodic cell's columns (the shear strain's rate in the same windows), last.
std::string creep_rates_header(bool periodic = false);
// `stage_start_time`: the run's simulated time at the stage's start (s); `shear`: the shear
// strain's window, in a periodic cell.
std::string creep_rates_row(std::size_t stage, double stage_start_time, const RateWindow& window,
                            const RateWindow* shear = nullptr);

}  // namespace creepdem
