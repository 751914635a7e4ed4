#include "creepdem/contact/forces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>

#include "creepdem/simulation/parallel.hpp"
#include "creepdem/simulation/vector_clones.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace creepdem {
namespace {

// Velocity of the second body's contact point relative to the first's.
inline Vec3 relative_contact_velocity(const Vec3& v_first, const Vec3& w_first, double lever_first,
                                      const Vec3& v_second, const Vec3& w_second, double lever_second,
                                      const Vec3& unit_normal) {
  return v_second - v_first - cross(lever_first * w_first + lever_second * w_second, unit_normal);
}

// The elastic trial of one contact this step: history turned into the tangent plane, then the
// spring loaded by the tangential displacement. Returns the tangential relative velocity.
inline Vec3 elastic_trial(ContactState& state, const laws::LinearTangential& tangential, const Vec3& unit_normal,
                          const Vec3& relative_velocity, double time_step) {
  const Vec3 tangential_velocity = relative_velocity - dot(relative_velocity, unit_normal) * unit_normal;
  laws::rotate_into_tangent_plane(state.shear_force, unit_normal);
  laws::add_elastic_increment(tangential, state.shear_force, tangential_velocity * time_step);
  return tangential_velocity;
}

// Contacts between their kinematics and their forces, as arrays for the friction law.
template <int N>
struct ContactBatch {
  int count = 0;
  std::array<ContactState*, N> state;
  std::array<std::uint32_t, N> pair, first, second;
  std::array<Vec3, N> unit_normal;
  std::array<double, N> normal_force;      // N
  std::array<double, N> tangential_speed;  // m/s
  std::array<double, N> lever_first, lever_second;  // m
};

// Contacts are handled in batches: kinematics and elastic trial, then the friction law over
// the batch, then the pair's contributions. A law that costs an exponential runs over the
// batch in a loop of its own, which the compiler vectorises, instead of interleaved with the
// pair loop; cheap laws take batches of one, the plain fused loop. Batches never change a
// contact's result (each is solved on its own values), so neither do threads.
template <typename FrictionLaw>
inline constexpr int contact_batch = 1;
// Only the paper's mode reads the tangential speed; the others skip its square root.
template <typename FrictionLaw>
inline constexpr bool uses_tangential_speed = std::is_same_v<FrictionLaw, laws::RateProcessPaper>;
template <>
inline constexpr int contact_batch<laws::EyringSlider> = laws::slider_batch;
// Paper mode calls libm's asinh per sliding contact: batched, the calls happen in a loop of
// their own and do not force the pair loop's registers to the stack (same results).
template <>
inline constexpr int contact_batch<laws::RateProcessPaper> = 32;

// Where a pair's force goes. `per_pair`: into the pair's slots of PairContributions, rows
// shared among threads, summed per sphere afterwards (gather_pair_forces). `direct`: straight
// onto both spheres, one thread. Both sum each sphere's pairs in the same order (ascending
// pair index: as second sphere first, then as first), so they give the same bits.
enum class PairSink { per_pair, direct };

// The first sphere's sums over its row, kept in registers while the row lasts: the same
// additions in the same order as through memory, without a store and reload per pair. Its
// pairs' second spheres all have higher indices, so nothing else writes it meanwhile.
struct RowSum {
  static constexpr std::uint32_t none = ~std::uint32_t{0};
  std::uint32_t sphere = none;
  Vec3 force, torque;

  void store(Vec3* forces, Vec3* torques) const {
    if (sphere == none) return;
    forces[sphere] = force;
    torques[sphere] = torque;
  }
  void load(std::uint32_t first, Vec3* forces, Vec3* torques) {
    if (first == sphere) return;
    store(forces, torques);
    sphere = first;
    force = forces[first];
    torque = torques[first];
  }
};

// Every listed pair's force and moment, sent to `Sink`.
template <PairSink Sink, typename FrictionLaw>
CREEPDEM_VECTOR_CLONES void pair_forces(Particles& particles, NeighbourList& neighbours, const laws::ContactModel& model,
                 const FrictionLaw& friction, double time_step, PairContributions& out) {
  const std::uint32_t* row_start = neighbours.row_start().data();
  const std::uint32_t* partner = neighbours.partner().data();
  ContactState* state = neighbours.state().data();
  const Vec3* position = particles.position.data();
  const Vec3* velocity = particles.velocity.data();
  const Vec3* spin = particles.angular_velocity.data();
  const double* radius = particles.radius.data();
  Vec3* force = particles.force.data();
  Vec3* torque = particles.torque.data();
  Vec3* force_on_second = out.force_on_second.data();
  Vec3* normal_cross_shear = out.normal_cross_shear.data();
  double* lever_first = out.lever_first.data();
  double* lever_second = out.lever_second.data();
  const auto n = static_cast<std::int64_t>(particles.size());

#pragma omp parallel if (Sink == PairSink::per_pair && n >= min_parallel_spheres)
  {
    constexpr int size = contact_batch<FrictionLaw>;
    ContactBatch<size> batch{};
    RowSum row_sum;
    const auto resolve_batch = [&] {
      apply_friction_batch(friction, batch.state.data(), batch.normal_force.data(), batch.tangential_speed.data(),
                           batch.count, model.tangential.stiffness, time_step);
      for (int c = 0; c < batch.count; ++c) {
        const Vec3 shear = batch.state[c]->shear_force;
        const Vec3 on_second = batch.normal_force[c] * batch.unit_normal[c] + shear;
        const Vec3 moment_per_lever = cross(batch.unit_normal[c], shear);  // n x Fs: moment = -lever * this
        if constexpr (Sink == PairSink::per_pair) {
          force_on_second[batch.pair[c]] = on_second;
          normal_cross_shear[batch.pair[c]] = moment_per_lever;
          lever_first[batch.pair[c]] = batch.lever_first[c];
          lever_second[batch.pair[c]] = batch.lever_second[c];
        } else {
          row_sum.load(batch.first[c], force, torque);
          row_sum.force -= on_second;
          row_sum.torque -= batch.lever_first[c] * moment_per_lever;
          force[batch.second[c]] += on_second;
          torque[batch.second[c]] -= batch.lever_second[c] * moment_per_lever;
        }
      }
      batch.count = 0;
    };
#pragma omp for schedule(static, 64)
    for (std::int64_t row = 0; row < n; ++row) {
      const auto i = static_cast<std::uint32_t>(row);
      const Vec3 xi = position[i];
      const double ri = radius[i];
      for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) {
        const std::uint32_t j = partner[k];
        const Vec3 branch = position[j] - xi;
        const double distance_squared = norm_squared(branch);
        const double touch = ri + radius[j];
        if (distance_squared >= touch * touch) {
          state[k] = ContactState{};  // separated: the contact and its history end
          if constexpr (Sink == PairSink::per_pair) force_on_second[k] = normal_cross_shear[k] = Vec3{};
          continue;
        }
        const double distance = std::sqrt(distance_squared);
        const Vec3 unit_normal = branch * (1.0 / distance);
        const double normal_overlap = touch - distance;
        const int c = batch.count++;
        // Both lever arms end at the same contact point, mid-way through the overlap.
        batch.lever_first[c] = ri - 0.5 * normal_overlap;
        batch.lever_second[c] = radius[j] - 0.5 * normal_overlap;
        const Vec3 relative_velocity = relative_contact_velocity(velocity[i], spin[i], batch.lever_first[c],
                                                                 velocity[j], spin[j], batch.lever_second[c],
                                                                 unit_normal);
        const Vec3 tangential_velocity =
            elastic_trial(state[k], model.tangential, unit_normal, relative_velocity, time_step);
        batch.state[c] = &state[k];
        if constexpr (Sink == PairSink::per_pair) {  // each sink stores only what it reads back
          batch.pair[c] = k;
        } else {
          batch.first[c] = i;
          batch.second[c] = j;
        }
        batch.unit_normal[c] = unit_normal;
        batch.normal_force[c] = laws::normal_force(model.normal, normal_overlap);
        batch.tangential_speed[c] = uses_tangential_speed<FrictionLaw> ? norm(tangential_velocity) : 0.0;
        if (batch.count == size) resolve_batch();
      }
    }
    resolve_batch();
    if constexpr (Sink == PairSink::direct) row_sum.store(force, torque);
  }
}

// Phase 2 of PairSink::per_pair: each sphere sums what its pairs give it, in ascending pair
// index (its column, then its row), as PairSink::direct does.
void gather_pair_forces(Particles& particles, const NeighbourList& neighbours, const PairContributions& in) {
  const std::uint32_t* row_start = neighbours.row_start().data();
  const std::uint32_t* column_start = neighbours.column_start().data();
  const std::uint32_t* column_pair = neighbours.column_pair().data();
  const auto n = static_cast<std::int64_t>(particles.size());
#pragma omp parallel for schedule(static, 256) if (n >= min_parallel_spheres)
  for (std::int64_t s = 0; s < n; ++s) {
    const auto i = static_cast<std::size_t>(s);
    Vec3 force{}, torque{};
    for (std::uint32_t c = column_start[i]; c < column_start[i + 1]; ++c) {  // pairs k below row i's
      const std::uint32_t k = column_pair[c];
      force += in.force_on_second[k];
      torque -= in.lever_second[k] * in.normal_cross_shear[k];
    }
    for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) {
      force -= in.force_on_second[k];
      torque -= in.lever_first[k] * in.normal_cross_shear[k];
    }
    particles.force[i] = force;
    particles.torque[i] = torque;
  }
}

// Wall loads are summed per block of this many spheres, then over blocks in order: a fixed
// grouping, kept from when this loop ran in parallel over blocks, so results stay as they were.
constexpr std::size_t wall_block = 512;

// Sphere-wall contacts of the spheres near each wall, wall by wall: each sphere still takes its
// walls in ascending order, after its pairs. A few hundred contacts: one thread does them.
void sphere_wall_forces(Particles& particles, Walls& walls, const WallNeighbours& near_walls,
                        WallContactStates& wall_states, const laws::ContactModel& model, double time_step) {
  const bool frictional = model.wall_friction.friction_coefficient > 0.0;
  const Box box = walls.box;
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const int w = wall_index(axis, side);
      const auto wall = static_cast<std::size_t>(w);
      double block_force = 0.0, block_stiffness = 0.0;
      std::size_t block = 0;
      const auto close_block = [&] {
        walls.loads.normal_force[wall] += block_force;
        walls.loads.stiffness[wall] += block_stiffness;
        block_force = block_stiffness = 0.0;
      };
      for (const std::uint32_t i : near_walls.spheres_near(w)) {
        ContactState& state = wall_states[6 * i + wall];
        const WallContact contact = wall_contact(box, particles.position[i], particles.radius[i], axis, side);
        if (contact.normal_overlap <= 0.0) {
          state = ContactState{};  // apart: the history ends
          continue;
        }
        if (i / wall_block != block) {
          close_block();
          block = i / wall_block;
        }
        const double normal_overlap = contact.normal_overlap;
        const Vec3& unit_normal = contact.unit_normal;  // the wall pushes back along -normal
        const double normal_force = laws::normal_force(model.wall_normal, normal_overlap);
        Vec3 force_on_sphere = -normal_force * unit_normal;
        if (frictional) {
          // Lever to the contact point on the wall plane; the wall moves only along its normal.
          const double lever = particles.radius[i] - normal_overlap;
          Vec3 wall_velocity{};
          wall_velocity[axis] = walls.velocity[wall];
          const Vec3 relative_velocity = relative_contact_velocity(
              particles.velocity[i], particles.angular_velocity[i], lever, wall_velocity, {}, 0.0, unit_normal);
          const Vec3 tangential_velocity =
              elastic_trial(state, model.tangential, unit_normal, relative_velocity, time_step);
          apply_friction(model.wall_friction, state,
                         {normal_force, model.tangential.stiffness, time_step, norm(tangential_velocity)});
          // state.shear_force acts on the wall; the sphere feels the opposite.
          force_on_sphere -= state.shear_force;
          particles.torque[i] -= lever * cross(unit_normal, state.shear_force);
        }
        particles.force[i] += force_on_sphere;
        block_force += normal_force;
        block_stiffness += model.wall_normal.stiffness;
        ++walls.loads.contact_count[wall];
      }
      close_block();
    }
  }
}

// One thread, or too few spheres to share: the direct sink, which skips the per-pair arrays.
bool forces_go_direct(std::int64_t spheres) {
#ifdef _OPENMP
  return omp_get_max_threads() == 1 || spheres < min_parallel_spheres;
#else
  (void)spheres;
  return true;
#endif
}

template <PairSink Sink>
void all_pair_forces(Particles& particles, NeighbourList& neighbours, const laws::ContactModel& model,
                     double time_step, PairContributions& scratch) {
  switch (model.friction) {
    case laws::FrictionLawKind::coulomb:
      pair_forces<Sink>(particles, neighbours, model, model.coulomb, time_step, scratch);
      break;
    case laws::FrictionLawKind::rate_process:
      pair_forces<Sink>(particles, neighbours, model, laws::EyringSlider{model.rate_process()}, time_step, scratch);
      break;
    case laws::FrictionLawKind::rate_process_paper:
      pair_forces<Sink>(particles, neighbours, model,
                        laws::RateProcessPaper{model.rate_process(), model.initial_friction_coefficient}, time_step,
                        scratch);
      break;
  }
}

}  // namespace

void compute_contact_forces(Particles& particles, NeighbourList& neighbours, Walls& walls,
                            const WallNeighbours& near_walls, WallContactStates& wall_states,
                            const laws::ContactModel& model, double time_step, PairContributions& scratch) {
  if (forces_go_direct(static_cast<std::int64_t>(particles.size()))) {
    std::fill(particles.force.begin(), particles.force.end(), Vec3{});
    std::fill(particles.torque.begin(), particles.torque.end(), Vec3{});
    all_pair_forces<PairSink::direct>(particles, neighbours, model, time_step, scratch);
  } else {
    const std::size_t pairs = neighbours.pair_count();
    scratch.force_on_second.resize(pairs);
    scratch.normal_cross_shear.resize(pairs);
    scratch.lever_first.resize(pairs);
    scratch.lever_second.resize(pairs);
    all_pair_forces<PairSink::per_pair>(particles, neighbours, model, time_step, scratch);
    gather_pair_forces(particles, neighbours, scratch);
  }
  walls.loads.clear();
  if (walls.enabled) {
    wall_states.resize(6 * particles.size());
    sphere_wall_forces(particles, walls, near_walls, wall_states, model, time_step);
  }
}

}  // namespace creepdem
