#include "creepdem/protocol/stage_tables.hpp"

#include <fmt/format.h>

#include <functional>

#include "creepdem/io/atomic_file.hpp"

namespace creepdem {
namespace {

// A stage's row: its report, or none for the stage the physics stopped.
struct StageRow {
  std::size_t index;
  std::string name;
  const StageOutcome* outcome;  // null: failed
  double start_time, physical_start_time;
  double rate_time_scale;  // its own, or where automatic, the mean
};

struct StageColumn {
  const char* name;
  std::function<std::string(const StageRow&)> value;
};

// fmt's default prints the shortest text that reads back to the same double.
template <typename Read>
StageColumn of_outcome(const char* name, Read read) {
  return {name, [read](const StageRow& r) { return r.outcome ? fmt::format("{}", read(*r.outcome)) : std::string(); }};
}

const std::vector<StageColumn>& stage_columns() {
  static const std::vector<StageColumn> list = {
      {"stage", [](const StageRow& r) { return fmt::format("{}", r.index); }},
      {"name", [](const StageRow& r) { return r.name; }},
      {"end", [](const StageRow& r) { return r.outcome ? std::string(to_string(r.outcome->end)) : "failed"; }},
      {"start_time_s", [](const StageRow& r) { return fmt::format("{}", r.start_time); }},
      of_outcome("duration_s", [](const StageOutcome& o) { return o.duration; }),
      of_outcome("steps", [](const StageOutcome& o) { return o.steps; }),
      of_outcome("p_Pa", [](const StageOutcome& o) { return o.last.mean_stress; }),
      of_outcome("q_Pa", [](const StageOutcome& o) { return o.last.deviator_stress; }),
      of_outcome("axial_strain", [](const StageOutcome& o) { return o.last.axial_strain; }),
      of_outcome("volumetric_strain", [](const StageOutcome& o) { return o.last.volumetric_strain; }),
      of_outcome("porosity", [](const StageOutcome& o) { return o.last.porosity; }),
      {"rate_time_scale", [](const StageRow& r) { return r.outcome ? fmt::format("{}", r.rate_time_scale) : ""; }},
      {"physical_start_time_s", [](const StageRow& r) { return fmt::format("{}", r.physical_start_time); }},
      of_outcome("physical_duration_s", [](const StageOutcome& o) { return o.physical_duration; }),
  };
  return list;
}

// A stage's scale in stages.csv: its own, or where automatic, the mean (physical over simulated time).
double mean_rate_time_scale(const io::Scenario& scenario, std::size_t k, const StageOutcome& outcome) {
  if (!scenario.stages[k].boolean("stage.auto_acceleration")) return scenario.stages[k].real("stage.rate_time_scale");
  return outcome.duration > 0.0 ? outcome.physical_duration / outcome.duration : outcome.final_rate_time_scale;
}

std::string stage_line(const StageRow& row) {
  std::string line;
  for (std::size_t c = 0; c < stage_columns().size(); ++c) {
    if (c > 0) line += ',';
    line += stage_columns()[c].value(row);
  }
  return line + "\n";
}

// A rate window's row: its stage, the run's simulated time at the stage's start (s), the window.
struct RateRow {
  std::size_t stage;
  double stage_start_time;
  const RateWindow& window;
};

struct RateColumn {
  const char* name;
  std::function<std::string(const RateRow&)> value;
};

template <typename Read>
RateColumn of_window(const char* name, Read read) {
  return {name, [read](const RateRow& r) { return fmt::format("{}", read(r)); }};
}

const std::vector<RateColumn>& rate_columns() {
  static const std::vector<RateColumn> list = {
      of_window("stage", [](const RateRow& r) { return r.stage; }),
      of_window("time_in_stage_s", [](const RateRow& r) { return r.window.simulated_time; }),
      of_window("time_s", [](const RateRow& r) { return r.stage_start_time + r.window.simulated_time; }),
      of_window("axial_strain", [](const RateRow& r) { return r.window.strain; }),
      of_window("axial_strain_rate_per_s", [](const RateRow& r) { return r.window.simulated_rate; }),
      of_window("physical_time_in_stage_s", [](const RateRow& r) { return r.window.physical_time; }),
      of_window("physical_axial_strain_rate_per_s", [](const RateRow& r) { return r.window.physical_rate; }),
  };
  return list;
}

template <typename Columns>
std::string header_of(const Columns& columns) {
  std::string header;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c > 0) header += ',';
    header += columns[c].name;
  }
  return header + "\n";
}

}  // namespace

double physical_time_before(const std::vector<StageReport>& finished, std::size_t count) {
  double time = 0.0;
  for (std::size_t k = 0; k < count; ++k) time += finished[k].outcome.physical_duration;
  return time;
}

void write_stage_table(const std::filesystem::path& path, const io::Scenario& scenario,
                       const std::vector<StageReport>& reports, const std::optional<std::string>& failed) {
  io::AtomicFile stages(path);
  stages.write(header_of(stage_columns()));
  double start = 0.0;
  for (std::size_t k = 0; k < reports.size(); ++k) {
    const StageOutcome& o = reports[k].outcome;
    stages.write(stage_line({k, reports[k].name, &o, start, physical_time_before(reports, k),
                             mean_rate_time_scale(scenario, k, o)}));
    start += o.duration;
  }
  if (failed)
    stages.write(stage_line({reports.size(), *failed, nullptr, start, physical_time_before(reports, reports.size()), 0.0}));
  stages.commit();
}

RateWindow RateWindow::of(const analysis::RateSample& r, bool automatic, double rate_time_scale) {
  if (automatic) return {r.simulated_time, r.simulated_rate, r.time, r.rate, r.strain};
  return {r.time, r.rate, rate_time_scale * r.time, r.rate / rate_time_scale, r.strain};
}

// A periodic cell's, after the rest, read from the shear strain's window.
const std::vector<RateColumn>& shear_rate_columns() {
  static const std::vector<RateColumn> list = {
      of_window("shear_strain", [](const RateRow& r) { return r.window.strain; }),
      of_window("shear_strain_rate_per_s", [](const RateRow& r) { return r.window.simulated_rate; }),
      of_window("physical_shear_strain_rate_per_s", [](const RateRow& r) { return r.window.physical_rate; }),
  };
  return list;
}

std::string creep_rates_header(bool periodic) {
  std::string header = header_of(rate_columns());
  if (!periodic) return header;
  header.pop_back();  // the line's end
  return header + "," + header_of(shear_rate_columns());
}

std::string creep_rates_row(std::size_t stage, double stage_start_time, const RateWindow& window,
                            const RateWindow* shear) {
  const RateRow row{stage, stage_start_time, window};
  std::string line;
  for (std::size_t c = 0; c < rate_columns().size(); ++c) {
    if (c > 0) line += ',';
    line += rate_columns()[c].value(row);
  }
  if (shear != nullptr) {
    const RateRow sheared{stage, stage_start_time, *shear};
    for (const RateColumn& c : shear_rate_columns()) line += ',' + c.value(sheared);
  }
  return line + "\n";
}

}  // namespace creepdem
