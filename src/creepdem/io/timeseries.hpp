#pragma once
// The time-series CSV: one row per measurement, units in the column names.
#include <string>

#include "creepdem/measure/measurements.hpp"

namespace creepdem::io {

std::string timeseries_header();
std::string timeseries_row(const Measurement& m, int stage_index);

}  // namespace creepdem::io
