#pragma once
// The time-series CSV: one row per measurement, units in the column names.
#include <string>
#include <utility>
#include <vector>

#include "creepdem/measure/measurements.hpp"

namespace creepdem::io {

// Context of a row that the instantaneous measurement does not hold.
struct RowContext {
  int stage_index = 0;
  double stage_start_time = 0.0;    // s
  double reference_pressure = 1e6;  // p0 for q/p0, Pa
  double axial_strain_rate = 0.0;   // 1/s, since the previous row of the stage
  double rate_time_scale = 1.0;     // the creep acceleration over the steps before the row
  double physical_stage_start_time = 0.0;  // s, physical time when the stage began
  double physical_time_in_stage = 0.0;     // s
  double inertial_number = 0.0;            // the acceleration's guard (protocol/acceleration.hpp)
  bool periodic = false;                   // a periodic cell: its shear columns follow, last
};

// `periodic`: with the periodic cell's columns (shear strain and stress), last.
std::string timeseries_header(bool periodic = false);
std::string timeseries_row(const Measurement& m, const RowContext& context);

// The time series' columns that read the measurement alone, by name, in the same order, the
// periodic cell's among them (the Python module's measurement).
std::vector<std::pair<std::string, double>> measurement_values(const Measurement& m);

}  // namespace creepdem::io
