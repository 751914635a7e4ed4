#include "creepdem/protocol/sample_generation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

#include "creepdem/geometry/sphere_pair.hpp"
#include "creepdem/particles/spatial_order.hpp"
#include "creepdem/protocol/random.hpp"

namespace creepdem {
namespace {

// E[d^3] for d uniform in [a, b].
double mean_diameter_cubed(double a, double b) {
  if (b - a < 1e-15 * b) return a * a * a;
  return (b * b * b * b - a * a * a * a) / (4.0 * (b - a));
}

}  // namespace

double expected_sphere_count(const GenerationSettings& s) {
  const double mean_volume = std::numbers::pi / 6.0 * mean_diameter_cubed(s.diameter_min, s.diameter_max);
  return (1.0 - s.porosity) * s.box.volume() / mean_volume;
}

std::size_t sphere_count_for_porosity(const GenerationSettings& s) {
  return static_cast<std::size_t>(std::llround(expected_sphere_count(s)));
}

std::vector<double> place_spheres(System& system, const GenerationSettings& s) {
  Random random(s.seed);
  const std::size_t count = sphere_count_for_porosity(s);
  Particles& particles = system.particles;
  particles = Particles{};
  const double max_reduced = 0.5 * s.diameter_max * s.initial_radius_ratio;
  // A hash grid of placed spheres with cells of the largest reduced diameter.
  const double cell = 2.0 * max_reduced;
  // In a periodic cell the grid's rows close on themselves: whole cells along each length,
  // their coordinates taken modulo the count, and each branch to the nearest image.
  const PeriodicCell periodic = s.periodic ? PeriodicCell::of(s.box, {}, {}) : PeriodicCell{};
  int cells[3] = {0, 0, 0};
  double cell_size[3] = {cell, cell, cell};
  for (int a = 0; a < 3 && s.periodic; ++a) {
    cells[a] = std::max(1, static_cast<int>(std::floor(s.box.length(a) / cell)));
    cell_size[a] = s.box.length(a) / cells[a];
  }
  const auto coordinate = [&](double x, int a) {
    const int c = static_cast<int>(std::floor((s.periodic ? x - s.box.lower[a] : x) / cell_size[a]));
    return s.periodic ? std::clamp(c, 0, cells[a] - 1) : c;
  };
  auto key = [&](int x, int y, int z) {
    if (s.periodic) {
      x = (x % cells[0] + cells[0]) % cells[0];
      y = (y % cells[1] + cells[1]) % cells[1];
      z = (z % cells[2] + cells[2]) % cells[2];
    }
    return (static_cast<long long>(x) * 73856093LL) ^ (static_cast<long long>(y) * 19349663LL) ^
           (static_cast<long long>(z) * 83492791LL);
  };
  std::unordered_map<long long, std::vector<std::uint32_t>> grid;
  const long max_attempts = 100000;
  std::vector<double> full_radii;
  for (std::size_t n = 0; n < count; ++n) {
    const double radius = 0.5 * random.uniform(s.diameter_min, s.diameter_max);
    const double reduced = radius * s.initial_radius_ratio;
    bool placed = false;
    for (long attempt = 0; attempt < max_attempts && !placed; ++attempt) {
      Vec3 centre;
      const double margin = s.periodic ? 0.0 : reduced;
      for (int a = 0; a < 3; ++a) centre[a] = random.uniform(s.box.lower[a] + margin, s.box.upper[a] - margin);
      const int cx = coordinate(centre.x, 0), cy = coordinate(centre.y, 1), cz = coordinate(centre.z, 2);
      bool overlaps = false;
      for (int dz = -1; dz <= 1 && !overlaps; ++dz)
        for (int dy = -1; dy <= 1 && !overlaps; ++dy)
          for (int dx = -1; dx <= 1 && !overlaps; ++dx) {
            auto it = grid.find(key(cx + dx, cy + dy, cz + dz));
            if (it == grid.end()) continue;
            for (std::uint32_t j : it->second) {
              const double reach = reduced + particles.radius[j];
              if (within_reach(norm_squared(periodic.nearest(particles.position[j] - centre)), reach)) {
                overlaps = true;
                break;
              }
            }
          }
      if (overlaps) continue;
      grid[key(cx, cy, cz)].push_back(static_cast<std::uint32_t>(particles.size()));
      particles.add_sphere(centre, radius, s.density);
      particles.radius.back() = reduced;
      full_radii.push_back(radius);
      placed = true;
    }
    if (!placed)
      throw std::runtime_error(fmt::format(
          "sample generation: could not place sphere {} of {} without overlap; lower sample.initial_radius_ratio "
          "(now {}) or sample.porosity is too low for this box",
          n + 1, count, s.initial_radius_ratio));
  }
  // Numbered along a Morton curve of cells one largest diameter wide, so that each sphere's
  // neighbours lie near it in memory (placement order is random in space).
  const std::vector<std::uint32_t> order = morton_order(particles, s.box, s.diameter_max);
  renumber(particles, order);
  system.walls.box = s.box;
  system.walls.velocity = {};
  return permuted(full_radii, order);
}

void grow_to_full_size(System& system, const GenerationSettings& s, const std::vector<double>& full_radii) {
  Particles& particles = system.particles;
  if (full_radii.size() != particles.size()) throw std::logic_error("grow_to_full_size: one full radius per sphere");
  // Growth is a packing method, not the test: Coulomb friction at the growth coefficient, the
  // spheres free to roll.
  const laws::ContactModel test_model = system.model;
  system.model.friction = laws::friction_law_index<laws::Coulomb>;
  system.model.rolling = laws::RollingLaws::index_of<laws::NoRolling>();
  system.model.friction_values.set("contact.friction_coefficient", s.growth_friction_coefficient);
  system.walls.velocity = {};
  system.prepare();
  for (long step = 1; step <= s.growth_steps; ++step) {
    const double fraction = s.initial_radius_ratio + (1.0 - s.initial_radius_ratio) * static_cast<double>(step) /
                                                         static_cast<double>(s.growth_steps);
    for (std::size_t i = 0; i < particles.size(); ++i) particles.radius[i] = full_radii[i] * fraction;
    system.step();
  }
  particles.radius = full_radii;
  // Radii change between the growth's steps (the list's rule reads them), not the settling's.
  for (long step = 0; step < s.settle_steps; ++step)
    step + 1 < s.settle_steps ? system.step_opening_next() : system.step();
  system.model = test_model;
  keep_histories_for(system.model, system.neighbours, system.near_walls);
  // Generation is not part of the test: the clock starts with the first stage.
  system.time = 0.0;
  system.step_count = 0;
}

System tiled_sample(const System& one, int tiles, double density, double cell) {
  System s;
  s.model = one.model;
  s.damping = one.damping;
  s.time_step = one.time_step;
  s.neighbours.set_skin(one.neighbours.skin());
  const Box& box = one.walls.box;
  for (int a = 0; a < tiles; ++a)
    for (int b = 0; b < tiles; ++b)
      for (int c = 0; c < tiles; ++c) {
        const Vec3 shift{a * box.length(0), b * box.length(1), c * box.length(2)};
        for (std::size_t i = 0; i < one.particles.size(); ++i)
          s.particles.add_sphere(one.particles.position[i] + shift, one.particles.radius[i], density);
      }
  s.walls.box = {box.lower, box.lower + Vec3{tiles * box.length(0), tiles * box.length(1), tiles * box.length(2)}};
  renumber(s.particles, morton_order(s.particles, s.walls.box, cell));
  s.prepare();
  return s;
}

}  // namespace creepdem
