#include "creepdem/simulation/system.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "creepdem/integrate/integrator.hpp"
#include "creepdem/platform/memory.hpp"
#include "creepdem/platform/parallel.hpp"

namespace creepdem {
namespace {

// The force loop's blocks of spheres, for the opening kick and drift (the closing kick goes
// with the finishing ranges, in contact_forces_in_team).
SphereBlocks force_blocks(const PairContributions& partition) {
  return {partition.block_start.data(), static_cast<std::int64_t>(partition.block_start.size()) - 1};
}

}  // namespace

PeriodicCell System::cell() const {
  if (!periodic) return {};
  const auto& v = walls.velocity;
  return PeriodicCell::of(walls.box, {v[wall_index(0, 0)], v[wall_index(1, 0)], v[wall_index(2, 0)]},
                          {v[wall_index(0, 1)], v[wall_index(1, 1)], v[wall_index(2, 1)]}, tilt, tilt_velocity);
}

double System::shear_stress() const {
  return periodic ? -pair_scratch.cell_totals.shear_force_moment / walls.box.volume() : 0.0;
}

double System::shear_stiffness() const {
  return periodic ? pair_scratch.cell_totals.shear_stiffness_moment / walls.box.volume() : 0.0;
}

void System::prepare() {
  build_lists();
  // The initial forces are evaluated with zero tangential increment (the past is unknown).
  compute_contact_forces(particles, neighbours, walls, near_walls, model, rate_time_scale, 0.0, pair_scratch);
}

void System::update_neighbours() {
  // Both lists rest on the same rule (nothing moved more than half the skin since they were
  // built), so they are rebuilt together: when a sphere moved or, rarely, a wall did.
  rebuild_lists(neighbours.needs_rebuild(particles));
}

void System::rebuild_lists(bool spheres_moved_too_far) {
  neighbours.set_cell(cell());
  if (spheres_moved_too_far || boundary_moved()) build_lists();
}

void System::check_cell_length() const {
  const Vec3 widths = cell().widths();
  for (int a = 0; a < 3; ++a)
    if (!(widths[a] > 2.0 * neighbours.reach()))
      throw std::runtime_error(fmt::format(
          "the periodic cell has narrowed to {:.4g} m across its faces normal to {}, no more than twice the "
          "neighbour reach 2 r_max + skin = {:.4g} m: a sphere would touch two images of another; stop the "
          "compression earlier or start from a larger cell",
          widths[a], "xyz"[a], neighbours.reach()));
}

bool System::boundary_moved() const {
  return periodic ? neighbours.cell_moved() : near_walls.walls_moved(walls.box);
}

void System::build_lists() {
  keep_histories_for(model, neighbours, near_walls);
  neighbours.set_cell(cell());
  neighbours.build(particles);
  if (periodic)
    near_walls.clear();
  else
    near_walls.build(particles, walls.box, neighbours.skin());
}

void System::step() { advance(false); }

void System::step_opening_next() { advance(true); }

// One parallel region a step (waking threads costs microseconds each time, barriers less).
// Before it, the walls move and the rows are shared among the threads (the drift reads
// neither). The team kicks and drifts, unless the last step did (step_opening_next), meets,
// rebuilds the lists on one thread if a sphere or a wall moved too far (rarely), computes the
// forces and closes the step, opening the next one if asked to.
void System::advance(bool open_next) {
  const double half_step = 0.5 * time_step;
  const std::size_t n = particles.size();
  const bool opened = next_step_opened_;
  if (opened && time_step != opened_time_step_)
    throw std::logic_error("System: the time step changed while the spheres were half a step ahead");
  keep_histories_for(model, neighbours, near_walls);  // the model may have changed since the last step
  const bool no_reference = !neighbours.has_reference(n);  // never built, or the skin changed
  if (no_reference && !opened) update_neighbours();
  const int team = thread_team_size(static_cast<std::int64_t>(n));
  // A deforming periodic cell carries the spheres with its affine field, over the step, from
  // where it was.
  const PeriodicCell moving = cell();
  const bool affine = moving.deforming() || moving.origin_velocity != Vec3{};
  walls.move(time_step);
  if (periodic) tilt += tilt_velocity * time_step;
  neighbours.set_cell(cell());
  if (periodic) check_cell_length();  // before the team, which cannot pass an exception on
  const bool walls_moved = boundary_moved();
  begin_contact_forces(particles, neighbours, walls, team, pair_scratch);
  // The force loop's blocks: each thread drifts the spheres whose pairs it then computes.
  const SphereBlocks blocks = force_blocks(pair_scratch);
  // Opened, the last step's drift has given the rule's verdict; a list that lost its
  // reference since is rebuilt where the spheres are now.
  int moved_too_far = 0;
  if (opened) moved_too_far = no_reference ? 1 : next_moved_too_far_;
  int next_moved_too_far = 0;
#pragma omp parallel num_threads(team) if (team > 1)
  {
    if (!opened)
      kick_and_drift(particles, half_step, damping, time_step, neighbours.reference(), blocks, moved_too_far);
    if (affine) drift_affinely(particles, moving, time_step, neighbours.reference(), blocks, moved_too_far);
    if (!opened || affine) {
      // The cross pairs' copies of the spheres just drifted, by their drifting thread (the same
      // schedule over the same blocks).
#pragma omp for schedule(static, 1) nowait
      for (std::int64_t b = 0; b < blocks.count; ++b)
        copy_ghosts(particles, pair_scratch, blocks.start[b], blocks.start[b + 1]);
#pragma omp barrier
    }
    if (walls_moved || moved_too_far != 0) {  // known before the region or read after the barrier
#pragma omp single
      {
        build_lists();
        begin_contact_forces(particles, neighbours, walls, team, pair_scratch);
      }
    }
    // The rule of the list as it stands now, rebuilt or not, for the next step's drift.
    const ListReference next_reference = neighbours.reference();
    const StepClosing closing{time_step, damping, open_next ? &next_reference : nullptr, &next_moved_too_far};
    contact_forces_in_team(particles, neighbours, walls, near_walls, model, rate_time_scale, time_step, pair_scratch,
                           &closing, opened);
  }
  finish_wall_loads(walls, pair_scratch);
  next_step_opened_ = open_next;
  next_moved_too_far_ = next_moved_too_far;
  opened_time_step_ = time_step;
  time += time_step;
  ++step_count;
}

std::size_t System::memory_bytes() const {
  const Particles& p = particles;
  const PairContributions& c = pair_scratch;
  return capacity_bytes(p.position) + capacity_bytes(p.velocity) + capacity_bytes(p.angular_velocity) +
         capacity_bytes(p.force) + capacity_bytes(p.torque) + capacity_bytes(p.radius) + capacity_bytes(p.mass) +
         capacity_bytes(p.inverse_mass) + capacity_bytes(p.inverse_inertia) +
         capacity_bytes(c.cross_pair) + capacity_bytes(c.cross_slot) + capacity_bytes(c.spheres_with_cross_pairs) +
         capacity_bytes(c.cross_force_on_second) + capacity_bytes(c.cross_lever_moment) +
         capacity_bytes(c.cross_ghost) + capacity_bytes(c.ghost_position) + capacity_bytes(c.ghost_velocity) +
         capacity_bytes(c.ghost_spin) + capacity_bytes(c.ghost_radius) +
         neighbours.memory_bytes() + near_walls.memory_bytes();
}

double System::max_stiffness() const {
  const auto& r = particles.radius;
  return laws::largest_stiffness(model, r.empty() ? 0.0 : *std::max_element(r.begin(), r.end()));
}

}  // namespace creepdem
