#pragma once
// Reads a numeric CSV with a header line, for tests that check a run's outputs.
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

 private:
  std::vector<std::string> names_;
  std::map<std::string, std::size_t> column_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace creepdem::testing
