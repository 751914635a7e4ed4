#include "creepdem/io/timeseries.hpp"

#include <fmt/format.h>

#include <array>
#include <functional>

namespace creepdem::io {
namespace {

struct Column {
  const char* name;
  std::function<double(const Measurement&)> value;
};

// One list of columns, so the header and the rows cannot drift apart.
const std::vector<Column>& columns() {
  static const std::vector<Column> list = {
      {"time_s", [](const Measurement& m) { return m.time; }},
      {"step", [](const Measurement& m) { return static_cast<double>(m.step); }},
      {"axial_strain", [](const Measurement& m) { return m.axial_strain; }},
      {"volumetric_strain", [](const Measurement& m) { return m.volumetric_strain; }},
      {"strain_xx", [](const Measurement& m) { return m.strain.x; }},
      {"strain_yy", [](const Measurement& m) { return m.strain.y; }},
      {"p_Pa", [](const Measurement& m) { return m.mean_stress; }},
      {"q_Pa", [](const Measurement& m) { return m.deviator_stress; }},
      {"wall_stress_xx_Pa", [](const Measurement& m) { return m.wall_stress.x; }},
      {"wall_stress_yy_Pa", [](const Measurement& m) { return m.wall_stress.y; }},
      {"wall_stress_zz_Pa", [](const Measurement& m) { return m.wall_stress.z; }},
      {"contact_stress_xx_Pa", [](const Measurement& m) { return m.contact_stress[0]; }},
      {"contact_stress_yy_Pa", [](const Measurement& m) { return m.contact_stress[1]; }},
      {"contact_stress_zz_Pa", [](const Measurement& m) { return m.contact_stress[2]; }},
      {"contact_stress_xy_Pa", [](const Measurement& m) { return m.contact_stress[3]; }},
      {"contact_stress_yz_Pa", [](const Measurement& m) { return m.contact_stress[4]; }},
      {"contact_stress_zx_Pa", [](const Measurement& m) { return m.contact_stress[5]; }},
      {"length_x_m", [](const Measurement& m) { return m.box_length.x; }},
      {"length_y_m", [](const Measurement& m) { return m.box_length.y; }},
      {"length_z_m", [](const Measurement& m) { return m.box_length.z; }},
      {"volume_m3", [](const Measurement& m) { return m.volume; }},
      {"porosity", [](const Measurement& m) { return m.porosity; }},
      {"sphere_contacts", [](const Measurement& m) { return static_cast<double>(m.sphere_contacts); }},
      {"wall_contacts", [](const Measurement& m) { return static_cast<double>(m.wall_contacts); }},
      {"coordination_number", [](const Measurement& m) { return m.coordination_number; }},
      {"sliding_fraction", [](const Measurement& m) { return m.sliding_fraction; }},
      {"mean_sliding_speed_m_per_s", [](const Measurement& m) { return m.mean_sliding_speed; }},
      {"sliding_speed_p50_m_per_s", [](const Measurement& m) { return m.sliding_speed_p50; }},
      {"sliding_speed_p90_m_per_s", [](const Measurement& m) { return m.sliding_speed_p90; }},
      {"sliding_speed_p99_m_per_s", [](const Measurement& m) { return m.sliding_speed_p99; }},
      {"mean_mobilised_friction", [](const Measurement& m) { return m.mean_mobilised_friction; }},
      {"kinetic_energy_J", [](const Measurement& m) { return m.kinetic_energy; }},
      {"elastic_energy_J", [](const Measurement& m) { return m.elastic_energy; }},
      {"unbalanced_force_ratio", [](const Measurement& m) { return m.unbalanced_force_ratio; }},
  };
  return list;
}

}  // namespace

std::string timeseries_header() {
  std::string header = "stage";
  for (const Column& c : columns()) header += fmt::format(",{}", c.name);
  return header + "\n";
}

std::string timeseries_row(const Measurement& m, int stage_index) {
  // fmt's default prints the shortest text that reads back to the same double: exact and reproducible.
  std::string row = fmt::format("{}", stage_index);
  for (const Column& c : columns()) row += fmt::format(",{}", c.value(m));
  return row + "\n";
}

}  // namespace creepdem::io
