#pragma once
// Plain-text sphere packings: "x y z radius" per line in metres (commas or spaces; further
// columns ignored), '#' comments, and an optional "# box x_min x_max y_min y_max z_min z_max"
// giving the wall positions. Packings from other codes load the same way.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "creepdem/geometry/box.hpp"
#include "creepdem/particles/particles.hpp"

namespace creepdem::io {

struct SpherePacking {
  std::vector<Vec3> centre;
  std::vector<double> radius;
  std::optional<Box> box;  // from the "# box" line, if present

  // The box the walls form: the file's, else the tight bounding box of the spheres.
  Box walls() const;
};

// Throws std::runtime_error naming the file and line of any malformed entry.
SpherePacking read_sphere_file(const std::filesystem::path& file);
SpherePacking parse_sphere_text(const std::string& text, const std::string& source);

// Writes x, y, z, radius, velocity and spin columns with the "# box" line, atomically.
void write_sphere_file(const std::filesystem::path& file, const Particles& particles, const Box& box);

}  // namespace creepdem::io
