#include "creepdem/protocol/health.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "creepdem/integrate/integrator.hpp"

namespace creepdem {
namespace {

bool finite_walls(const Measurement& m) {
  bool finite = std::isfinite(m.axial_strain) && std::isfinite(m.volumetric_strain) && std::isfinite(m.mean_stress) &&
                std::isfinite(m.deviator_stress);
  for (int axis = 0; axis < 3; ++axis)
    finite = finite && std::isfinite(m.wall_stress[axis]) && std::isfinite(m.box_length[axis]);
  return finite;
}

// What one pass over the spheres finds.
struct SphereScan {
  bool finite = true;
  double smallest_radius = INFINITY, largest_radius = 0.0;
  double fastest_travel = 0.0;  // m per step, translation plus the surface's rotation
  std::size_t fastest = 0;
  std::optional<std::size_t> escaped;  // a sphere whose centre is outside the box by more than its radius
};

SphereScan scan_spheres(const System& system) {
  const Particles& p = system.particles;
  const Box& box = system.walls.box;
  SphereScan scan;
  double sum = 0.0;  // a NaN or infinity anywhere stays in it
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    const Vec3& v = p.velocity[i];
    const double r = p.radius[i];
    sum += (x.x + x.y + x.z) + (v.x + v.y + v.z);
    scan.smallest_radius = std::min(scan.smallest_radius, r);
    scan.largest_radius = std::max(scan.largest_radius, r);
    const double travel = (norm(v) + norm(p.angular_velocity[i]) * r) * system.time_step;
    if (travel > scan.fastest_travel) {
      scan.fastest_travel = travel;
      scan.fastest = i;
    }
    if (system.walls.enabled && !scan.escaped)
      for (int a = 0; a < 3; ++a)
        if (x[a] < box.lower[a] - r || x[a] > box.upper[a] + r) scan.escaped = i;
  }
  scan.finite = std::isfinite(sum);
  return scan;
}

std::string time_step_advice(const System& system) {
  const double critical = critical_time_step(system.particles, system.max_stiffness());
  return fmt::format("the time step {:.4g} s is {:.3g} x sqrt(m_min/k_max) = {:.4g} s: lower "
                     "integration.time_step_safety (default 0.2) or integration.time_step",
                     system.time_step, system.time_step / critical, critical);
}

// Pairs a sphere can have within reach (2 r_max + skin) if spheres of the smallest radius
// filled that ball completely: a list above it holds spheres that went through one another.
double pairs_per_sphere_bound(const SphereScan& scan, double skin) {
  const double reach = 2.0 * scan.largest_radius + skin + scan.smallest_radius;
  return std::pow(reach / scan.smallest_radius, 3.0);
}

}  // namespace

std::optional<std::string> physics_fault(const System& system, const Measurement& m) {
  const SphereScan scan = scan_spheres(system);
  if (!finite_walls(m) || !scan.finite)
    return fmt::format("the sample's state is not finite (axial strain {}, p = {} Pa, box {} x {} x {} m): a "
                       "sphere's position, velocity or force became NaN or infinite",
                       m.axial_strain, m.mean_stress, m.box_length.x, m.box_length.y, m.box_length.z);
  if (scan.fastest_travel > max_step_travel * scan.smallest_radius)
    return fmt::format("the integration is unstable: sphere {} moves {:.3g} m in a step, {:.3g} of the smallest "
                       "radius (at most {} is integrated faithfully); {}",
                       scan.fastest, scan.fastest_travel, scan.fastest_travel / scan.smallest_radius, max_step_travel,
                       time_step_advice(system));
  if (system.walls.enabled || system.periodic) {
    for (int axis = 0; axis < 3; ++axis)
      if (!(m.box_length[axis] > 0.0))
        return fmt::format("the {} crossed: the box is {:.6g} m long along {}; lower servo.max_wall_speed or the "
                           "stage's wall velocities",
                           system.periodic ? "periodic cell's faces" : "walls", m.box_length[axis], "xyz"[axis]);
    const double porosity = 1.0 - system.particles.solid_volume() / system.walls.box.volume();
    if (!(porosity > 0.0 && porosity < 1.0))
      return fmt::format("the porosity is {:.6g}, outside (0, 1): the box ({:.6g} m^3) is no larger than the "
                         "spheres' own volume; the walls were driven through the sample",
                         porosity, system.walls.box.volume());
  }
  if (scan.escaped) {
    const Vec3& x = system.particles.position[*scan.escaped];
    return fmt::format("sphere {} at ({:.6g}, {:.6g}, {:.6g}) m has left the box [{:.6g}, {:.6g}] x [{:.6g}, {:.6g}] x "
                       "[{:.6g}, {:.6g}] m by more than its radius: it went through a wall; {}",
                       *scan.escaped, x.x, x.y, x.z, system.walls.box.lower.x, system.walls.box.upper.x,
                       system.walls.box.lower.y, system.walls.box.upper.y, system.walls.box.lower.z,
                       system.walls.box.upper.z, time_step_advice(system));
  }
  const double spheres = static_cast<double>(system.particles.size());
  const double bound = pairs_per_sphere_bound(scan, system.neighbours.skin());
  if (spheres > 0 && static_cast<double>(system.neighbours.pair_count()) > bound * spheres)
    return fmt::format("the neighbour list holds {} pairs, {:.3g} a sphere, more than the {:.3g} the spheres' sizes "
                       "allow: spheres went through one another; {}",
                       system.neighbours.pair_count(), static_cast<double>(system.neighbours.pair_count()) / spheres,
                       bound, time_step_advice(system));
  return std::nullopt;
}

}  // namespace creepdem
