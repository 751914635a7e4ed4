#include "creepdem/io/text_fields.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace creepdem::io {

std::vector<std::string> split_fields(const std::string& line, const std::string& where) {
  const bool delimited = line.find_first_of(",;") != std::string::npos;
  std::vector<std::string> fields;
  std::string current;
  std::size_t empty_column = 0;  // 1-based; 0: none
  const auto close_field = [&] {
    if (!current.empty())
      fields.push_back(std::move(current));
    else if (delimited && empty_column == 0)
      empty_column = fields.size() + 1;
    current.clear();
  };
  for (char c : line) {
    if (c == ',' || c == ';')
      close_field();
    else if (c == ' ' || c == '\t' || c == '\r') {
      if (!delimited) close_field();
    } else
      current += c;
  }
  if (!current.empty()) fields.push_back(std::move(current));
  if (empty_column > 0)
    throw std::runtime_error(fmt::format("{}: column {} is empty in '{}': every column needs a number", where,
                                         empty_column, line));
  return fields;
}

std::optional<double> to_number(const std::string& field) {
  double value = 0.0;
  const char* end = field.data() + field.size();
  auto [ptr, ec] = std::from_chars(field.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}


}  // namespace creepdem::io
