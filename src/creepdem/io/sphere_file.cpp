#include "creepdem/io/sphere_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "creepdem/io/atomic_file.hpp"
#include "creepdem/io/text_fields.hpp"

namespace creepdem::io {
namespace {

// A comment's words, blanks apart ("# box x_min x_max ...").
std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> found;
  std::istringstream in(text);
  for (std::string word; in >> word;) found.push_back(word);
  return found;
}

}  // namespace

Box SpherePacking::walls() const {
  if (box) return *box;
  Box b{centre.empty() ? Vec3{} : centre[0], centre.empty() ? Vec3{} : centre[0]};
  for (std::size_t i = 0; i < centre.size(); ++i)
    for (int a = 0; a < 3; ++a) {
      b.lower[a] = std::min(b.lower[a], centre[i][a] - radius[i]);
      b.upper[a] = std::max(b.upper[a], centre[i][a] + radius[i]);
    }
  return b;
}

SpherePacking parse_sphere_text(const std::string& text, const std::string& source) {
  SpherePacking packing;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  bool seen_data = false;
  while (std::getline(in, line)) {
    ++line_number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    if (line[first] == '#') {
      const auto fields = words(line.substr(first + 1));
      if (!fields.empty() && fields[0] == "box") {
        if (fields.size() != 7)
          throw std::runtime_error(fmt::format("{}:{}: '# box' needs 6 numbers: x_min x_max y_min y_max z_min z_max",
                                               source, line_number));
        Box box;
        for (int a = 0; a < 3; ++a) {
          auto lo = to_number(fields[1 + 2 * a]), hi = to_number(fields[2 + 2 * a]);
          if (!lo || !hi || *hi <= *lo)
            throw std::runtime_error(fmt::format("{}:{}: '# box' needs x_min < x_max, y_min < y_max, z_min < z_max (m)",
                                                 source, line_number));
          box.lower[a] = *lo;
          box.upper[a] = *hi;
        }
        packing.box = box;
      }
      continue;
    }
    const auto fields = split_fields(line, fmt::format("{}:{}", source, line_number));
    std::optional<double> values[4];
    for (std::size_t f = 0; f < 4 && f < fields.size(); ++f) values[f] = to_number(fields[f]);
    if (!seen_data && !values[0]) {  // a CSV header line such as "x,y,z,radius"
      seen_data = true;
      continue;
    }
    seen_data = true;
    if (fields.size() < 4 || !values[0] || !values[1] || !values[2] || !values[3])
      throw std::runtime_error(
          fmt::format("{}:{}: expected 'x y z radius' as four numbers in metres, got '{}'", source, line_number, line));
    if (*values[3] <= 0.0)
      throw std::runtime_error(
          fmt::format("{}:{}: radius = {} is not allowed: expected a number > 0 (m)", source, line_number, *values[3]));
    packing.centre.push_back({*values[0], *values[1], *values[2]});
    packing.radius.push_back(*values[3]);
  }
  if (packing.centre.empty()) throw std::runtime_error(fmt::format("{}: no spheres found", source));
  return packing;
}

SpherePacking read_sphere_file(const std::filesystem::path& file) {
  const std::optional<std::string> text = read_whole_file(file);
  if (!text) throw std::runtime_error(fmt::format("cannot read sphere file '{}'", file.string()));
  return parse_sphere_text(*text, file.string());
}

void write_sphere_file(const std::filesystem::path& file, const Particles& particles, const Box& box) {
  AtomicFile out(file);
  out.write(fmt::format("# creepdem sphere file: {} spheres, SI units\n", particles.size()));
  out.write(fmt::format("# box {} {} {} {} {} {}\n", box.lower.x, box.upper.x, box.lower.y, box.upper.y, box.lower.z,
                        box.upper.z));
  out.write("x_m,y_m,z_m,radius_m,vx_m_per_s,vy_m_per_s,vz_m_per_s,wx_rad_per_s,wy_rad_per_s,wz_rad_per_s\n");
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Vec3 &x = particles.position[i], &v = particles.velocity[i], &w = particles.angular_velocity[i];
    out.write(fmt::format("{},{},{},{},{},{},{},{},{},{}\n", x.x, x.y, x.z, particles.radius[i], v.x, v.y, v.z, w.x,
                          w.y, w.z));
  }
  out.commit();
}

}  // namespace creepdem::io
