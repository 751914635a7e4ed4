#include "creepdem/measure/measurements.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "creepdem/contact/contact_point.hpp"
#include "creepdem/geometry/sphere_pair.hpp"

namespace creepdem {
namespace {

using Tensor = std::array<std::array<double, 3>, 3>;

void add_outer(Tensor& t, const Vec3& a, const Vec3& b) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) t[r][c] += a[r] * b[c];
}

struct ContactSums {
  Tensor fabric_stress{};  // sum of branch (x) force, N m
  long sphere_contacts = 0, wall_contacts = 0, sliding = 0;
  double force_magnitude = 0, elastic_energy = 0, mobilised_friction = 0;
  std::vector<double> sliding_speeds;
};

void sum_sphere_contacts(const System& s, double sliding_threshold, ContactSums& sums) {
  const auto& row_start = s.neighbours.row_start();
  const auto& partner = s.neighbours.partner();
  const auto& state = s.neighbours.state();
  const auto& rolling_moment = s.neighbours.rolling_moment();
  const Particles& p = s.particles;
  const PeriodicCell cell = s.cell();
  laws::with_springs(s.model, [&](const auto& springs) {
    laws::with_rolling(s.model, [&]<typename Rolling>(const laws::RollingResistance<Rolling>& rolling) {
      for (std::size_t i = 0; i < p.size(); ++i) {
        for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) {
          const std::uint32_t j = partner[k];
          const SpherePair pair = sphere_pair_in(cell, p.position[i], p.radius[i], p.position[j], p.radius[j]);
          const double normal_overlap = pair.overlap;
          if (normal_overlap <= 0.0) continue;
          const Vec3& branch = pair.branch;
          const double reduced_radius = reduced_radius_of(p.radius[i], p.radius[j]);
          const double normal_force = laws::normal_force(springs.normal, normal_overlap, reduced_radius);
          const Vec3 force_on_j = contact_force(pair.unit_normal, normal_force, state[k].shear_force);
          add_outer(sums.fabric_stress, branch, force_on_j);
          ++sums.sphere_contacts;
          if (state[k].sliding_speed > sliding_threshold) ++sums.sliding;
          sums.sliding_speeds.push_back(state[k].sliding_speed);
          sums.mobilised_friction += norm(state[k].shear_force) / normal_force;
          sums.force_magnitude += norm(force_on_j);
          sums.elastic_energy +=
              laws::normal_energy(springs.normal, normal_overlap, reduced_radius) +
              laws::tangential_energy(state[k].shear_force,
                                      laws::tangential_stiffness(springs.tangential, normal_overlap, reduced_radius));
          if constexpr (Rolling::active) {
            // None kept yet where the law was switched on after the last step.
            const Vec3 moment = k < rolling_moment.size() ? rolling_moment[k] : Vec3{};
            sums.elastic_energy += laws::rolling_energy(
                rolling.pairs, moment, pair.unit_normal,
                {normal_force, laws::normal_stiffness(springs.normal, normal_overlap, reduced_radius),
                 laws::tangential_stiffness(springs.tangential, normal_overlap, reduced_radius), normal_overlap,
                 reduced_radius, 0.0});
          }
        }
      }
    });
  });
}

void sum_wall_contacts(const System& s, ContactSums& sums) {
  if (!s.walls.enabled) return;
  const Particles& p = s.particles;
  const Box& box = s.walls.box;
  laws::with_springs(s.model, [&](const auto& springs) {
    laws::with_rolling(s.model, [&]<typename Rolling>(const laws::RollingResistance<Rolling>& rolling) {
      for (std::size_t i = 0; i < p.size(); ++i) {
        for (int axis = 0; axis < 3; ++axis) {
          for (int side = 0; side < 2; ++side) {
            const WallContact contact = wall_contact(box, p.position[i], p.radius[i], axis, side);
            if (contact.normal_overlap <= 0.0) continue;
            const double gap = contact.gap, normal_overlap = contact.normal_overlap;
            const Vec3& unit_normal = contact.unit_normal;
            // Touching implies listed near the wall; unlisted (lists never built), it has no history.
            const ContactState* history = s.near_walls.state_of(wall_index(axis, side), static_cast<std::uint32_t>(i));
            const Vec3 shear = history != nullptr ? history->shear_force : Vec3{};
            const double radius = p.radius[i];  // a wall contact's R*
            const double normal_force = laws::normal_force(springs.wall_normal, normal_overlap, radius);
            // The wall is the "second body": branch from the centre to the contact point on the wall plane.
            const Vec3 force_on_wall = contact_force(unit_normal, normal_force, shear);
            add_outer(sums.fabric_stress, gap * unit_normal, force_on_wall);
            ++sums.wall_contacts;
            sums.force_magnitude += norm(force_on_wall);
            sums.elastic_energy +=
                laws::normal_energy(springs.wall_normal, normal_overlap, radius) +
                laws::tangential_energy(
                    shear, laws::tangential_stiffness(springs.wall_tangential, normal_overlap, radius));
            if constexpr (Rolling::active)
              sums.elastic_energy += laws::rolling_energy(
                  rolling.walls, s.near_walls.rolling_moment_of(wall_index(axis, side), static_cast<std::uint32_t>(i)),
                  unit_normal,
                  {normal_force, laws::normal_stiffness(springs.wall_normal, normal_overlap, radius),
                   laws::tangential_stiffness(springs.wall_tangential, normal_overlap, radius), normal_overlap, radius,
                   0.0});
          }
        }
      }
    });
  });
}

}  // namespace

double largest_overlap_ratio(const System& s) {
  const Particles& p = s.particles;
  const PeriodicCell cell = s.cell();
  double largest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::uint32_t k = s.neighbours.row_start()[i]; k < s.neighbours.row_start()[i + 1]; ++k) {
      const std::uint32_t j = s.neighbours.partner()[k];
      const double overlap = sphere_pair_in(cell, p.position[i], p.radius[i], p.position[j], p.radius[j]).overlap;
      largest = std::max(largest, overlap / reduced_radius_of(p.radius[i], p.radius[j]));
    }
    if (!s.walls.enabled) continue;
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side)
        largest = std::max(largest,
                           wall_contact(s.walls.box, p.position[i], p.radius[i], axis, side).normal_overlap / p.radius[i]);
  }
  return largest;
}

// The q-quantile of `values` (nearest rank), reordering them.
double quantile(std::vector<double>& values, double q) {
  if (values.empty()) return 0.0;
  const auto rank = static_cast<std::ptrdiff_t>(std::ceil(q * static_cast<double>(values.size()))) - 1;
  auto nth = values.begin() + std::clamp<std::ptrdiff_t>(rank, 0, static_cast<std::ptrdiff_t>(values.size()) - 1);
  std::nth_element(values.begin(), nth, values.end());
  return *nth;
}

Measurement measure_walls(const System& s, const StrainReference& reference) {
  if (s.spheres_ahead())
    throw std::logic_error("measure: the spheres are half a step ahead (System::step_opening_next); end with step()");
  Measurement m;
  m.time = s.time;
  m.step = s.step_count;
  const Box& box = s.walls.box;
  for (int a = 0; a < 3; ++a) {
    m.wall_stress[a] = s.walls.stress(a);
    m.box_length[a] = box.length(a);
    m.strain[a] = (reference.length[a] - m.box_length[a]) / reference.length[a];
  }
  m.volume = box.volume();
  m.axial_strain = m.strain.z;
  m.volumetric_strain = (reference.volume - m.volume) / reference.volume;
  const double sigma1 = m.wall_stress.z, sigma3 = 0.5 * (m.wall_stress.x + m.wall_stress.y);
  m.mean_stress = (sigma1 + 2.0 * sigma3) / 3.0;
  m.deviator_stress = sigma1 - sigma3;
  if (s.periodic) {
    m.shear_strain = (s.tilt - reference.tilt) / reference.length.z;
    m.shear_stress = s.shear_stress();
  }
  return m;
}

Measurement measure(const System& s, const StrainReference& reference, const MeasureSettings& settings) {
  Measurement m = measure_walls(s, reference);
  m.porosity = 1.0 - s.particles.solid_volume() / m.volume;

  ContactSums sums;
  sum_sphere_contacts(s, settings.sliding_speed_threshold, sums);
  sum_wall_contacts(s, sums);
  // Repulsive forces give positive (compressive) stress: sigma = (1/V) sum branch (x) f.
  const Tensor& t = sums.fabric_stress;
  m.contact_stress = {t[0][0] / m.volume, t[1][1] / m.volume, t[2][2] / m.volume,
                      0.5 * (t[0][1] + t[1][0]) / m.volume, 0.5 * (t[1][2] + t[2][1]) / m.volume,
                      0.5 * (t[2][0] + t[0][2]) / m.volume};
  m.sphere_contacts = sums.sphere_contacts;
  m.wall_contacts = sums.wall_contacts;
  const double n = static_cast<double>(s.particles.size());
  m.coordination_number = n > 0 ? 2.0 * static_cast<double>(sums.sphere_contacts) / n : 0.0;
  m.sliding_fraction = sums.sphere_contacts > 0 ? static_cast<double>(sums.sliding) / static_cast<double>(sums.sphere_contacts) : 0.0;
  m.elastic_energy = sums.elastic_energy;
  if (sums.sphere_contacts > 0) {
    const double contacts = static_cast<double>(sums.sphere_contacts);
    double total_speed = 0.0;
    for (double v : sums.sliding_speeds) total_speed += v;
    m.mean_sliding_speed = total_speed / contacts;
    m.mean_mobilised_friction = sums.mobilised_friction / contacts;
    m.sliding_speed_p50 = quantile(sums.sliding_speeds, 0.5);
    m.sliding_speed_p90 = quantile(sums.sliding_speeds, 0.9);
    m.sliding_speed_p99 = quantile(sums.sliding_speeds, 0.99);
  }

  double net_force = 0.0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const Particles& p = s.particles;
    m.kinetic_energy += 0.5 * p.mass[i] * norm_squared(p.velocity[i]) +
                        0.5 * norm_squared(p.angular_velocity[i]) / p.inverse_inertia[i];
    net_force += norm(p.force[i]);
  }
  const long contacts = sums.sphere_contacts + sums.wall_contacts;
  m.unbalanced_force_ratio =
      contacts > 0 && sums.force_magnitude > 0 ? (net_force / n) / (sums.force_magnitude / static_cast<double>(contacts)) : 0.0;
  return m;
}

}  // namespace creepdem
