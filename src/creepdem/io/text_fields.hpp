#pragma once
// The fields of one line of a plain-text table (sphere packings, stress schedules) and their
// numbers.
#include <optional>
#include <string>
#include <vector>

namespace creepdem::io {

// Fields separated by commas or semicolons (an empty one is an error naming its column, not a
// shifted column), or else by blanks. `where` (file and line) begins the error's message.
std::vector<std::string> split_fields(const std::string& line, const std::string& where);

// The field as a finite number, or none.
std::optional<double> to_number(const std::string& field);

}  // namespace creepdem::io
