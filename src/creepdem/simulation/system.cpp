#include "creepdem/simulation/system.hpp"

#include <algorithm>

#include "creepdem/integrate/integrator.hpp"
#include "creepdem/simulation/memory.hpp"

namespace creepdem {

void System::prepare() {
  neighbours.build(particles);
  near_walls.build(particles, walls.box, neighbours.skin());
  // The initial forces are evaluated with zero tangential increment (the past is unknown).
  compute_contact_forces(particles, neighbours, walls, near_walls, wall_states, model, 0.0, pair_scratch);
}

void System::update_neighbours() {
  // Both lists rest on the same rule (nothing moved more than half the skin since they were
  // built), so they are rebuilt together: when a sphere moved or, rarely, a wall did.
  const bool walls_moved = near_walls.walls_moved(walls.box);
  if (walls_moved) neighbours.build(particles);
  if (walls_moved || neighbours.update(particles)) near_walls.build(particles, walls.box, neighbours.skin());
}

void System::step() {
  const double half_step = 0.5 * time_step;
  kick(particles, half_step, damping);
  drift(particles, time_step);
  walls.move(time_step);
  update_neighbours();
  compute_contact_forces(particles, neighbours, walls, near_walls, wall_states, model, time_step, pair_scratch);
  kick(particles, half_step, damping);
  time += time_step;
  ++step_count;
}

std::size_t System::memory_bytes() const {
  const Particles& p = particles;
  const PairContributions& c = pair_scratch;
  return capacity_bytes(p.position) + capacity_bytes(p.velocity) + capacity_bytes(p.angular_velocity) +
         capacity_bytes(p.force) + capacity_bytes(p.torque) + capacity_bytes(p.radius) + capacity_bytes(p.mass) +
         capacity_bytes(p.inverse_mass) + capacity_bytes(p.inverse_inertia) + capacity_bytes(wall_states) +
         capacity_bytes(c.force_on_second) + capacity_bytes(c.normal_cross_shear) + capacity_bytes(c.lever_first) +
         capacity_bytes(c.lever_second) + neighbours.memory_bytes() + near_walls.memory_bytes();
}

double System::max_stiffness() const {
  return std::max({model.normal.stiffness, model.tangential.stiffness, model.wall_normal.stiffness});
}

}  // namespace creepdem
