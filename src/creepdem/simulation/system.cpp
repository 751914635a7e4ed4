#include "creepdem/simulation/system.hpp"

#include <algorithm>

#include "creepdem/integrate/integrator.hpp"

namespace creepdem {

void System::prepare() {
  neighbours.build(particles);
  // The initial forces are evaluated with zero tangential increment (the past is unknown).
  compute_contact_forces(particles, neighbours, walls, wall_states, model, 0.0, pair_scratch);
}

void System::step() {
  const double half_step = 0.5 * time_step;
  kick(particles, half_step, damping);
  drift(particles, time_step);
  walls.move(time_step);
  neighbours.update(particles);
  compute_contact_forces(particles, neighbours, walls, wall_states, model, time_step, pair_scratch);
  kick(particles, half_step, damping);
  time += time_step;
  ++step_count;
}

double System::max_stiffness() const {
  return std::max({model.normal.stiffness, model.tangential.stiffness, model.wall_normal.stiffness});
}

}  // namespace creepdem
