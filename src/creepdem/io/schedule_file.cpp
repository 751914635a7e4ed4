#include "creepdem/io/schedule_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "creepdem/io/text_fields.hpp"

namespace creepdem::io {

StressSchedule parse_stress_schedule(const std::string& text, const std::string& source) {
  StressSchedule schedule;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  bool first_line = true;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string where = fmt::format("{}:{}", source, line_number);
    const auto comment = line.find('#');
    if (comment != std::string::npos) line.erase(comment);
    const std::vector<std::string> fields = split_fields(line, where);
    if (fields.empty()) continue;
    const bool header = first_line && !to_number(fields[0]);
    first_line = false;
    if (header) continue;  // column names
    if (fields.size() != 2)
      throw std::runtime_error(fmt::format("{}: expected two columns, time (s) and stress (Pa), got {} in '{}'",
                                           where, fields.size(), line));
    const auto time = to_number(fields[0]), stress = to_number(fields[1]);
    if (!time || !stress)
      throw std::runtime_error(fmt::format("{}: '{}' is not two finite numbers (time in s, stress in Pa)", where, line));
    if (*time < 0.0)
      throw std::runtime_error(fmt::format("{}: time {} s is before the stage's start: times count from 0", where, *time));
    if (!schedule.time.empty() && *time < schedule.time.back())
      throw std::runtime_error(fmt::format("{}: time {} s comes after {} s: times must not decrease (a time given "
                                           "twice is a step)",
                                           where, *time, schedule.time.back()));
    if (!(*stress > 0.0))
      throw std::runtime_error(fmt::format("{}: stress {} Pa is not allowed: a target stress is a compression, > 0",
                                           where, *stress));
    schedule.time.push_back(*time);
    schedule.stress.push_back(*stress);
  }
  if (schedule.time.empty())
    throw std::runtime_error(fmt::format("{}: no rows: a stress schedule needs at least one 'time stress' row", source));
  return schedule;
}

StressSchedule read_stress_schedule(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("cannot read the stress schedule '{}'", file.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_stress_schedule(text.str(), file.string());
}

}  // namespace creepdem::io
