#pragma once
// Stress schedules from plain-text tables: "time stress" per line, in s and Pa (commas or
// blanks; '#' comments; a first line of column names is skipped), times non-decreasing (a
// time given twice is a step), stresses positive (compression).
#include <filesystem>
#include <string>

#include "creepdem/walls/stress_schedule.hpp"

namespace creepdem::io {

// Throws std::runtime_error naming the file and line of what is wrong.
StressSchedule read_stress_schedule(const std::filesystem::path& file);
StressSchedule parse_stress_schedule(const std::string& text, const std::string& source);

}  // namespace creepdem::io
