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

namespace {
template <typename T>
std::size_t bytes(const std::vector<T>& v) { return v.capacity() * sizeof(T); }
}  // namespace

std::size_t System::memory_bytes() const {
  const Particles& p = particles;
  const PairContributions& c = pair_scratch;
  return bytes(p.position) + bytes(p.velocity) + bytes(p.angular_velocity) + bytes(p.force) + bytes(p.torque) +
         bytes(p.radius) + bytes(p.mass) + bytes(p.inverse_mass) + bytes(p.inverse_inertia) + bytes(wall_states) +
         bytes(c.force_on_second) + bytes(c.normal_cross_shear) + bytes(c.lever_first) + bytes(c.lever_second) +
         bytes(c.wall_chunk_loads) + neighbours.memory_bytes();
}

double System::max_stiffness() const {
  return std::max({model.normal.stiffness, model.tangential.stiffness, model.wall_normal.stiffness});
}

}  // namespace creepdem
