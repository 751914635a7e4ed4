#include "creepdem/particles/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace creepdem {
namespace {

// The bits of a cell coordinate (< 2^21) spread to every third bit.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

std::vector<std::uint32_t> morton_order(const Particles& particles, const Box& box, double cell) {
  const std::size_t n = particles.size();
  std::vector<std::uint64_t> code(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t c[3];
    for (int a = 0; a < 3; ++a) {
      const double cells = std::floor((particles.position[i][a] - box.lower[a]) / cell);
      c[a] = static_cast<std::uint64_t>(std::clamp(cells, 0.0, 2097151.0));  // outside the box: its edge cells
    }
    code[i] = spread_bits(c[0]) | spread_bits(c[1]) << 1 | spread_bits(c[2]) << 2;
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return code[a] < code[b]; });
  return order;
}

void renumber(Particles& particles, const std::vector<std::uint32_t>& order) {
  particles.position = permuted(particles.position, order);
  particles.velocity = permuted(particles.velocity, order);
  particles.angular_velocity = permuted(particles.angular_velocity, order);
  particles.force = permuted(particles.force, order);
  particles.torque = permuted(particles.torque, order);
  particles.radius = permuted(particles.radius, order);
  particles.mass = permuted(particles.mass, order);
  particles.inverse_mass = permuted(particles.inverse_mass, order);
  particles.inverse_inertia = permuted(particles.inverse_inertia, order);
}

}  // namespace creepdem
