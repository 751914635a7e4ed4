#include "creepdem/integrate/integrator.hpp"

#include "creepdem/simulation/vector_clones.hpp"

namespace creepdem {

CREEPDEM_VECTOR_CLONES
void kick(Particles& particles, double half_step, double damping) {
  const auto n = static_cast<std::int64_t>(particles.size());
#pragma omp for schedule(static) nowait  // each thread's spheres are its own in the next loop too
  for (std::int64_t i = 0; i < n; ++i) kick_sphere(particles, static_cast<std::size_t>(i), half_step, damping);
}

CREEPDEM_VECTOR_CLONES
void kick_and_drift(Particles& particles, double half_step, double damping, double time_step,
                    const ListReference& reference, int& moved_too_far) {
  // Two loops: the kick's stores are long retired when the drift reads the velocities back (a
  // fused loop stalled on store forwarding and ran three times slower).
  kick(particles, half_step, damping);
  const auto n = static_cast<std::int64_t>(particles.size());
  int exceeded = 0;  // a logical OR: the same answer in any order
#pragma omp for schedule(static) nowait
  for (std::int64_t s = 0; s < n; ++s) {
    const auto i = static_cast<std::size_t>(s);
    const Vec3 position = particles.position[i] + time_step * particles.velocity[i];
    particles.position[i] = position;
    exceeded |= reference.broken_by(i, position, particles.radius[i]) ? 1 : 0;
  }
  if (exceeded != 0) {
#pragma omp atomic write
    moved_too_far = 1;
  }
}

}  // namespace creepdem
