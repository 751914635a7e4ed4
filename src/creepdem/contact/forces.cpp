#include "creepdem/contact/forces.hpp"

#include <array>
#include <cmath>

namespace creepdem {
namespace {

// Velocity of the second body's contact point relative to the first's.
inline Vec3 relative_contact_velocity(const Vec3& v_first, const Vec3& w_first, double lever_first,
                                      const Vec3& v_second, const Vec3& w_second, double lever_second,
                                      const Vec3& unit_normal) {
  return v_second - v_first - cross(lever_first * w_first + lever_second * w_second, unit_normal);
}

// The shear force of one contact this step: history rotated, elastic increment, friction cap.
template <typename FrictionLaw>
inline void update_shear(ContactState& state, const laws::LinearTangential& tangential, const FrictionLaw& friction,
                         const Vec3& unit_normal, const Vec3& relative_velocity, double normal_force,
                         double time_step) {
  const Vec3 tangential_velocity = relative_velocity - dot(relative_velocity, unit_normal) * unit_normal;
  laws::rotate_into_tangent_plane(state.shear_force, unit_normal);
  laws::add_elastic_increment(tangential, state.shear_force, tangential_velocity * time_step);
  apply_friction(friction, state, {normal_force, tangential.stiffness, time_step, norm(tangential_velocity)});
}

// Contacts between their kinematics and their forces, as arrays for the friction law.
template <int N>
struct ContactBatch {
  int count = 0;
  std::array<ContactState*, N> state;
  std::array<Vec3, N> unit_normal;
  std::array<double, N> lever_first, lever_second;  // m
  std::array<double, N> normal_force;               // N
  std::array<double, N> tangential_speed;           // m/s
  std::array<std::uint32_t, N> first, second;
};

// Contacts are handled in batches: kinematics and elastic trial, then the friction law over
// the batch, then forces. A law that costs an exponential runs over the batch in a loop of
// its own, which the compiler can vectorise, instead of interleaved with the pair loop;
// cheap laws take batches of one, which is the plain fused loop.
template <typename FrictionLaw>
inline constexpr int contact_batch = 1;
template <>
inline constexpr int contact_batch<laws::EyringSlider> = laws::slider_batch;

template <typename FrictionLaw>
void sphere_sphere_forces(Particles& particles, NeighbourList& neighbours, const laws::ContactModel& model,
                          const FrictionLaw& friction, double time_step) {
  const auto& row_start = neighbours.row_start();
  const auto& partner = neighbours.partner();
  ContactState* state = neighbours.state().data();
  const Vec3* position = particles.position.data();
  const Vec3* velocity = particles.velocity.data();
  const Vec3* spin = particles.angular_velocity.data();
  const double* radius = particles.radius.data();
  Vec3* force = particles.force.data();
  Vec3* torque = particles.torque.data();
  const auto n = static_cast<std::uint32_t>(particles.size());

  ContactBatch<contact_batch<FrictionLaw>> batch{};
  const auto resolve_batch = [&] {
    apply_friction_batch(friction, batch.state.data(), batch.normal_force.data(), batch.tangential_speed.data(),
                         batch.count, model.tangential.stiffness, time_step);
    for (int c = 0; c < batch.count; ++c) {
      const Vec3 shear = batch.state[c]->shear_force;
      const Vec3 force_on_second = batch.normal_force[c] * batch.unit_normal[c] + shear;
      const Vec3 normal_cross_shear = cross(batch.unit_normal[c], shear);
      force[batch.second[c]] += force_on_second;
      torque[batch.second[c]] -= batch.lever_second[c] * normal_cross_shear;
      force[batch.first[c]] -= force_on_second;
      torque[batch.first[c]] -= batch.lever_first[c] * normal_cross_shear;
    }
    batch.count = 0;
  };

  for (std::uint32_t i = 0; i < n; ++i) {
    const Vec3 xi = position[i];
    const double ri = radius[i];
    for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) {
      const std::uint32_t j = partner[k];
      const Vec3 branch = position[j] - xi;
      const double distance_squared = norm_squared(branch);
      const double touch = ri + radius[j];
      if (distance_squared >= touch * touch) {
        state[k] = ContactState{};  // separated: the contact and its history end
        continue;
      }
      const double distance = std::sqrt(distance_squared);
      const Vec3 unit_normal = branch * (1.0 / distance);
      const double normal_overlap = touch - distance;
      // Both lever arms end at the same contact point, mid-way through the overlap.
      const double lever_i = ri - 0.5 * normal_overlap;
      const double lever_j = radius[j] - 0.5 * normal_overlap;
      const Vec3 relative_velocity =
          relative_contact_velocity(velocity[i], spin[i], lever_i, velocity[j], spin[j], lever_j, unit_normal);
      const Vec3 tangential_velocity = relative_velocity - dot(relative_velocity, unit_normal) * unit_normal;
      laws::rotate_into_tangent_plane(state[k].shear_force, unit_normal);
      laws::add_elastic_increment(model.tangential, state[k].shear_force, tangential_velocity * time_step);
      const int c = batch.count++;
      batch.state[c] = &state[k];
      batch.unit_normal[c] = unit_normal;
      batch.lever_first[c] = lever_i;
      batch.lever_second[c] = lever_j;
      batch.normal_force[c] = laws::normal_force(model.normal, normal_overlap);
      batch.tangential_speed[c] = norm(tangential_velocity);
      batch.first[c] = i;
      batch.second[c] = j;
      if (batch.count == contact_batch<FrictionLaw>) resolve_batch();
    }
  }
  resolve_batch();
}

void sphere_wall_forces(Particles& particles, Walls& walls, WallContactStates& wall_states,
                        const laws::ContactModel& model, double time_step) {
  const bool frictional = model.wall_friction.friction_coefficient > 0.0;
  const std::size_t n = particles.size();
  const Box& box = walls.box;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = particles.position[i];
    const double r = particles.radius[i];
    for (int axis = 0; axis < 3; ++axis) {
      for (int side = 0; side < 2; ++side) {
        const int w = wall_index(axis, side);
        const double gap = side == 0 ? x[axis] - box.lower[axis] : box.upper[axis] - x[axis];
        ContactState& state = wall_states[6 * i + static_cast<std::size_t>(w)];
        const double normal_overlap = r - gap;
        if (normal_overlap <= 0.0) {
          state = ContactState{};
          continue;
        }
        // Unit normal from the sphere towards the wall; the wall pushes back along -normal.
        Vec3 unit_normal{};
        unit_normal[axis] = side == 0 ? -1.0 : 1.0;
        const double normal_force = laws::normal_force(model.wall_normal, normal_overlap);
        Vec3 force_on_sphere = -normal_force * unit_normal;
        if (frictional) {
          // Lever to the contact point on the wall plane; the wall moves only along its normal.
          const double lever = r - normal_overlap;
          Vec3 wall_velocity{};
          wall_velocity[axis] = walls.velocity[w];
          const Vec3 relative_velocity = relative_contact_velocity(particles.velocity[i], particles.angular_velocity[i],
                                                                   lever, wall_velocity, {}, 0.0, unit_normal);
          update_shear(state, model.tangential, model.wall_friction, unit_normal, relative_velocity, normal_force,
                       time_step);
          // state.shear_force acts on the wall; the sphere feels the opposite.
          force_on_sphere -= state.shear_force;
          particles.torque[i] -= lever * cross(unit_normal, state.shear_force);
        }
        particles.force[i] += force_on_sphere;
        walls.loads.normal_force[w] += normal_force;
        walls.loads.stiffness[w] += model.wall_normal.stiffness;
        ++walls.loads.contact_count[w];
      }
    }
  }
}

}  // namespace

void compute_contact_forces(Particles& particles, NeighbourList& neighbours, Walls& walls,
                            WallContactStates& wall_states, const laws::ContactModel& model, double time_step) {
  std::fill(particles.force.begin(), particles.force.end(), Vec3{});
  std::fill(particles.torque.begin(), particles.torque.end(), Vec3{});
  walls.loads.clear();
  switch (model.friction) {
    case laws::FrictionLawKind::coulomb:
      sphere_sphere_forces(particles, neighbours, model, model.coulomb, time_step);
      break;
    case laws::FrictionLawKind::rate_process:
      sphere_sphere_forces(particles, neighbours, model, laws::EyringSlider{model.rate_process()}, time_step);
      break;
    case laws::FrictionLawKind::rate_process_paper:
      sphere_sphere_forces(particles, neighbours, model,
                           laws::RateProcessPaper{model.rate_process(), model.initial_friction_coefficient}, time_step);
      break;
  }
  if (walls.enabled) {
    wall_states.resize(6 * particles.size());
    sphere_wall_forces(particles, walls, wall_states, model, time_step);
  }
}

}  // namespace creepdem
