#include "creepdem/io/timeseries.hpp"

#include <fmt/format.h>

#include <array>
#include <functional>

namespace creepdem::io {
namespace {

struct Column {
  const char* name;
  std::function<double(const Measurement&, const RowContext&)> value;
  bool of_measurement = false;  // reads the measurement alone (measurement_values)
};

// Most columns read the measurement alone.
template <typename Read>
Column column(const char* name, Read read) {
  return {name, [read](const Measurement& m, const RowContext&) { return read(m); }, true};
}

// One list of columns, so the header and the rows cannot drift apart.
const std::vector<Column>& columns() {
  static const std::vector<Column> list = {
      column("time_s", [](const Measurement& m) { return m.time; }),
      {"time_in_stage_s", [](const Measurement& m, const RowContext& c) { return m.time - c.stage_start_time; }},
      column("step", [](const Measurement& m) { return static_cast<double>(m.step); }),
      column("axial_strain", [](const Measurement& m) { return m.axial_strain; }),
      column("volumetric_strain", [](const Measurement& m) { return m.volumetric_strain; }),
      column("strain_xx", [](const Measurement& m) { return m.strain.x; }),
      column("strain_yy", [](const Measurement& m) { return m.strain.y; }),
      column("p_Pa", [](const Measurement& m) { return m.mean_stress; }),
      column("q_Pa", [](const Measurement& m) { return m.deviator_stress; }),
      {"q_over_p0", [](const Measurement& m, const RowContext& c) { return m.deviator_stress / c.reference_pressure; }},
      {"axial_strain_rate_per_s", [](const Measurement&, const RowContext& c) { return c.axial_strain_rate; }},
      column("wall_stress_xx_Pa", [](const Measurement& m) { return m.wall_stress.x; }),
      column("wall_stress_yy_Pa", [](const Measurement& m) { return m.wall_stress.y; }),
      column("wall_stress_zz_Pa", [](const Measurement& m) { return m.wall_stress.z; }),
      column("contact_stress_xx_Pa", [](const Measurement& m) { return m.contact_stress[0]; }),
      column("contact_stress_yy_Pa", [](const Measurement& m) { return m.contact_stress[1]; }),
      column("contact_stress_zz_Pa", [](const Measurement& m) { return m.contact_stress[2]; }),
      column("contact_stress_xy_Pa", [](const Measurement& m) { return m.contact_stress[3]; }),
      column("contact_stress_yz_Pa", [](const Measurement& m) { return m.contact_stress[4]; }),
      column("contact_stress_zx_Pa", [](const Measurement& m) { return m.contact_stress[5]; }),
      column("length_x_m", [](const Measurement& m) { return m.box_length.x; }),
      column("length_y_m", [](const Measurement& m) { return m.box_length.y; }),
      column("length_z_m", [](const Measurement& m) { return m.box_length.z; }),
      column("volume_m3", [](const Measurement& m) { return m.volume; }),
      column("porosity", [](const Measurement& m) { return m.porosity; }),
      column("sphere_contacts", [](const Measurement& m) { return static_cast<double>(m.sphere_contacts); }),
      column("wall_contacts", [](const Measurement& m) { return static_cast<double>(m.wall_contacts); }),
      column("coordination_number", [](const Measurement& m) { return m.coordination_number; }),
      column("sliding_fraction", [](const Measurement& m) { return m.sliding_fraction; }),
      column("mean_sliding_speed_m_per_s", [](const Measurement& m) { return m.mean_sliding_speed; }),
      column("sliding_speed_p50_m_per_s", [](const Measurement& m) { return m.sliding_speed_p50; }),
      column("sliding_speed_p90_m_per_s", [](const Measurement& m) { return m.sliding_speed_p90; }),
      column("sliding_speed_p99_m_per_s", [](const Measurement& m) { return m.sliding_speed_p99; }),
      column("mean_mobilised_friction", [](const Measurement& m) { return m.mean_mobilised_friction; }),
      column("kinetic_energy_J", [](const Measurement& m) { return m.kinetic_energy; }),
      column("elastic_energy_J", [](const Measurement& m) { return m.elastic_energy; }),
      column("unbalanced_force_ratio", [](const Measurement& m) { return m.unbalanced_force_ratio; }),
      // The time the sample would take: simulated time, times rate_time_scale in accelerated stages.
      {"physical_time_s",
       [](const Measurement&, const RowContext& c) { return c.physical_stage_start_time + c.physical_time_in_stage; }},
      {"rate_time_scale", [](const Measurement&, const RowContext& c) { return c.rate_time_scale; }},
      {"inertial_number", [](const Measurement&, const RowContext& c) { return c.inertial_number; }},
  };
  return list;
}

// A periodic cell's, after the rest: a walled run's file keeps the columns it always had.
const std::vector<Column>& cell_columns() {
  static const std::vector<Column> list = {
      column("shear_strain", [](const Measurement& m) { return m.shear_strain; }),
      column("shear_stress_Pa", [](const Measurement& m) { return m.shear_stress; }),
  };
  return list;
}

}  // namespace

std::string timeseries_header(bool periodic) {
  std::string header = "stage";
  for (const Column& c : columns()) header += fmt::format(",{}", c.name);
  if (periodic)
    for (const Column& c : cell_columns()) header += fmt::format(",{}", c.name);
  return header + "\n";
}

std::vector<std::pair<std::string, double>> measurement_values(const Measurement& m) {
  std::vector<std::pair<std::string, double>> values;
  for (const auto* list : {&columns(), &cell_columns()})
    for (const Column& c : *list)
      if (c.of_measurement) values.emplace_back(c.name, c.value(m, RowContext{}));
  return values;
}

std::string timeseries_row(const Measurement& m, const RowContext& context) {
  // fmt's default prints the shortest text that reads back to the same double: exact and reproducible.
  std::string row = fmt::format("{}", context.stage_index);
  for (const Column& c : columns()) row += fmt::format(",{}", c.value(m, context));
  if (context.periodic)
    for (const Column& c : cell_columns()) row += fmt::format(",{}", c.value(m, context));
  return row + "\n";
}

}  // namespace creepdem::io
