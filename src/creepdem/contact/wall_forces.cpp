#include "creepdem/contact/wall_forces.hpp"

#include <algorithm>

#include "creepdem/contact/contact_point.hpp"

namespace creepdem {
namespace {

// The elastic trial of one contact this step: history turned into the tangent plane, then the
// spring of stiffness ks loaded by the tangential displacement. Returns the tangential relative
// velocity.
inline Vec3 elastic_trial(ContactState& state, double tangential_stiffness, const Vec3& unit_normal,
                          const Vec3& relative_velocity, double time_step) {
  const Vec3 tangential_velocity = tangential_part(relative_velocity, unit_normal);
  state.shear_force = laws::elastic_trial_force(laws::rotated_into_tangent_plane(state.shear_force, unit_normal),
                                                tangential_velocity, time_step, tangential_stiffness);
  return tangential_velocity;
}

// A wall is a flat: a sphere's contact with it has R* = r.
template <typename Normal, typename Tangential, typename Friction, typename Rolling>
void sphere_wall_forces_of(const laws::SpringLaws<Normal, Tangential>& springs, const Friction& wall_friction,
                           bool frictional, const Rolling& wall_rolling, Particles& particles, const Walls& walls,
                           WallNeighbours& near_walls, double time_step, std::uint32_t first, std::uint32_t last,
                           PairContributions& groups) {
  bool rolls = false;  // a rolling law with a limit at walls
  if constexpr (Rolling::active) rolls = wall_rolling.resists();
  const Box box = walls.box;
  const std::size_t group_count = groups.wall_group_loads.size() / wall_count;
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const int w = wall_index(axis, side);
      const auto wall = static_cast<std::size_t>(w);
      WallGroupLoad* group_loads = groups.wall_group_loads.data() + wall * group_count;
      for (std::size_t g = first / wall_group; g < (last + wall_group - 1) / wall_group; ++g)
        group_loads[g] = WallGroupLoad{};
      // A group's sums in registers, stored when it ends.
      std::size_t group = first / wall_group;
      double sum_force = 0.0, sum_stiffness = 0.0;
      int contacts = 0;
      const auto close_group = [&] {
        group_loads[group] = {sum_force, sum_stiffness, contacts};
        sum_force = sum_stiffness = 0.0;
        contacts = 0;
      };
      const std::vector<std::uint32_t>& near = near_walls.spheres_near(w);
      ContactState* const states = near_walls.states_near(w).data();
      Vec3* const rolling_moments = near_walls.rolling_near(w).data();
      const auto begin = static_cast<std::size_t>(std::lower_bound(near.begin(), near.end(), first) - near.begin());
      for (std::size_t n = begin; n < near.size() && near[n] < last; ++n) {
        const std::uint32_t i = near[n];
        ContactState& state = states[n];
        const WallContact contact = wall_contact(box, particles.position[i], particles.radius[i], axis, side);
        if (contact.normal_overlap <= 0.0) {
          state = ContactState{};  // apart: the history ends
          if (rolls) rolling_moments[n] = Vec3{};
          continue;
        }
        const double normal_overlap = contact.normal_overlap;
        const Vec3& unit_normal = contact.unit_normal;  // the wall pushes back along -normal
        const double radius = particles.radius[i];
        const double normal_force = laws::normal_force(springs.wall_normal, normal_overlap, radius);
        const double normal_stiffness = laws::normal_stiffness(springs.wall_normal, normal_overlap, radius);
        Vec3 force_on_sphere = -normal_force * unit_normal;
        if (frictional) {
          // Lever to the contact point on the wall plane; the wall moves only along its normal.
          const double lever = radius - normal_overlap;
          Vec3 wall_velocity{};
          wall_velocity[axis] = walls.velocity[wall];
          const Vec3 relative_velocity = relative_contact_velocity(
              particles.velocity[i], particles.angular_velocity[i], lever, wall_velocity, {}, 0.0, unit_normal);
          const double stiffness = laws::tangential_stiffness(springs.wall_tangential, normal_overlap, radius);
          const Vec3 tangential_velocity = elastic_trial(state, stiffness, unit_normal, relative_velocity, time_step);
          apply_friction(wall_friction, state, {normal_force, stiffness, time_step, norm(tangential_velocity)});
          // state.shear_force acts on the wall; the sphere feels the opposite.
          force_on_sphere -= state.shear_force;
          particles.torque[i] -= lever * cross(unit_normal, state.shear_force);
        }
        if constexpr (Rolling::active) {
          if (rolls) {  // the moment on the sphere, the wall's spin 0
            Vec3& moment = rolling_moments[n];
            const double tangential_stiffness =
                laws::tangential_stiffness(springs.wall_tangential, normal_overlap, radius);
            moment = laws::rolling_moment(wall_rolling, moment, unit_normal, particles.angular_velocity[i],
                                          {normal_force, normal_stiffness, tangential_stiffness, normal_overlap,
                                           radius, time_step});
            particles.torque[i] += moment;
          }
        }
        particles.force[i] += force_on_sphere;
        if (i / wall_group != group) {
          close_group();
          group = i / wall_group;
        }
        sum_force += normal_force;
        sum_stiffness += normal_stiffness;
        ++contacts;
      }
      if (first < last) close_group();
    }
  }
}

}  // namespace

void sphere_wall_forces(Particles& particles, const Walls& walls, WallNeighbours& near_walls,
                        const laws::ContactModel& model, double rate_time_scale, double time_step,
                        std::uint32_t first, std::uint32_t last, PairContributions& groups) {
  const bool frictional = laws::frictional_walls(model);
  laws::with_springs(model, [&](const auto& springs) {
    laws::with_wall_friction_law(model, rate_time_scale, [&](const auto& friction) {
      laws::with_rolling(model, [&](const auto& rolling) {
        sphere_wall_forces_of(springs, friction, frictional, rolling.walls, particles, walls, near_walls, time_step,
                              first, last, groups);
      });
    });
  });
}

void sum_wall_groups(const PairContributions& groups, WallLoads& loads) {
  const std::size_t group_count = groups.wall_group_loads.size() / wall_count;
  for (std::size_t wall = 0; wall < wall_count; ++wall)
    for (std::size_t g = 0; g < group_count; ++g) {
      const WallGroupLoad& group = groups.wall_group_loads[wall * group_count + g];
      loads.normal_force[wall] += group.normal_force;
      loads.stiffness[wall] += group.stiffness;
      loads.contact_count[wall] += group.contacts;
    }
}

}  // namespace creepdem
