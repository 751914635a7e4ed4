#pragma once
// Reads a numeric CSV with a header line, for tests that check a run's outputs.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace creepdem::testing {

class CsvTable {
 public:
  explicit CsvTable(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    std::istringstream header(line);
    for (std::string name; std::getline(header, name, ',');) column_[name] = names_.size(), names_.push_back(name);
    while (std::getline(in, line)) {
      std::vector<double> row;
      std::istringstream fields(line);
      for (std::string field; std::getline(fields, field, ',');) row.push_back(std::stod(field));
      rows_.push_back(std::move(row));
    }
  }
  std::size_t size() const { return rows_.size(); }
  double at(std::size_t row, const std::string& column) const { return rows_.at(row).at(column_.at(column)); }
  // Rows whose "stage" column equals `stage`.
  std::vector<std::size_t> stage_rows(int stage) const {
    std::vector<std::size_t> rows;
    for (std::size_t r = 0; r < rows_.size(); ++r)
      if (at(r, "stage") == stage) rows.push_back(r);
    return rows;
  }
  // Axial strain gained since the first of `rows` (timeseries rows in order) at physical time
  // `after` s past that row, linear between rows; NaN beyond the last.
  double strain_gained(const std::vector<std::size_t>& rows, double after) const {
    const double t0 = at(rows.front(), "physical_time_s"), e0 = at(rows.front(), "axial_strain");
    for (std::size_t k = 1; k < rows.size(); ++k) {
      const double tb = at(rows[k], "physical_time_s") - t0;
      if (tb < after) continue;
      const double ta = at(rows[k - 1], "physical_time_s") - t0;
      const double ea = at(rows[k - 1], "axial_strain"), eb = at(rows[k], "axial_strain");
      return ea + (eb - ea) * (after - ta) / (tb - ta) - e0;
    }
    return NAN;
  }

 private:
  std::vector<std::string> names_;
  std::map<std::string, std::size_t> column_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace creepdem::testing
