#pragma once
// What a contact law declares about itself: the scenario keys it reads (unit, default, range,
// one-line doc), from which validation, `--help-keys`, the docs and the Python module's key list
// come; and the values of those keys for one run, from which the law is built.
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace creepdem::laws {

// One real-valued key a law reads, e.g. "contact.friction_coefficient".
struct LawKey {
  std::string_view key;
  std::string_view unit;  // SI, "-" for dimensionless
  double default_value;
  double min = -std::numeric_limits<double>::max();
  double max = std::numeric_limits<double>::max();
  bool min_exclusive = false;  // (min, max] instead of [min, max]
  std::string_view doc;
};

inline constexpr double key_unbounded = std::numeric_limits<double>::max();

// The walls' material where it differs from the grains' (contact.wall_*): each unset value is
// the grains'.
struct WallMaterial {
  std::optional<double> normal_stiffness;  // N/m, kn of the linear law at walls
  std::optional<double> shear_modulus;     // Pa, G of Hertz-Mindlin walls
  std::optional<double> poisson_ratio;     // -, nu of Hertz-Mindlin walls
};

// The values of the laws' keys for one run: every declared key, at its default until set.
class LawValues {
 public:
  LawValues() = default;
  explicit LawValues(const std::vector<LawKey>& keys) {
    for (const LawKey& k : keys) values_.emplace_back(k.key, k.default_value);
  }

  double real(std::string_view key) const { return values_[index(key)].second; }
  void set(std::string_view key, double value) { values_[index(key)].second = value; }
  bool has(std::string_view key) const {
    for (const auto& [name, value] : values_)
      if (name == key) return true;
    return false;
  }
  const std::vector<std::pair<std::string_view, double>>& entries() const { return values_; }

 private:
  std::size_t index(std::string_view key) const {
    for (std::size_t i = 0; i < values_.size(); ++i)
      if (values_[i].first == key) return i;
    throw std::logic_error("no contact law declares the key '" + std::string(key) + "'");
  }
  // Keys point into the laws' static key tables.
  std::vector<std::pair<std::string_view, double>> values_;
};

}  // namespace creepdem::laws
