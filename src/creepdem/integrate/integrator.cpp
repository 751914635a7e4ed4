#include "creepdem/integrate/integrator.hpp"

#include "creepdem/simulation/vector_clones.hpp"

namespace creepdem {

CREEPDEM_VECTOR_CLONES
void kick_spheres(Particles& particles, std::uint32_t first, std::uint32_t last, double half_step, double damping) {
  for (std::uint32_t i = first; i < last; ++i) kick_sphere(particles, i, half_step, damping);
}

void kick(Particles& particles, double half_step, double damping, const SphereBlocks& blocks) {
#pragma omp for schedule(static, 1) nowait  // each thread's blocks are its own in the next loop too
  for (std::int64_t b = 0; b < blocks.count; ++b)
    kick_spheres(particles, blocks.start[b], blocks.start[b + 1], half_step, damping);
}

CREEPDEM_VECTOR_CLONES
void kick_and_drift(Particles& particles, double half_step, double damping, double time_step,
                    const ListReference& reference, const SphereBlocks& blocks, int& moved_too_far) {
  // Two loops: the kick's stores are long retired when the drift reads the velocities back (a
  // fused loop stalled on store forwarding and ran three times slower).
  kick(particles, half_step, damping, blocks);
  int exceeded = 0;  // a logical OR: the same answer in any order
#pragma omp for schedule(static, 1) nowait
  for (std::int64_t b = 0; b < blocks.count; ++b)
    for (std::uint32_t i = blocks.start[b]; i < blocks.start[b + 1]; ++i) {
      const Vec3 position = particles.position[i] + time_step * particles.velocity[i];
      // Stored component by component: a Vec3 assigned whole is a store g++ does not vectorise.
      particles.position[i].x = position.x;
      particles.position[i].y = position.y;
      particles.position[i].z = position.z;
      exceeded |= reference.broken_by(i, position, particles.radius[i]) ? 1 : 0;
    }
  if (exceeded != 0) {
#pragma omp atomic write
    moved_too_far = 1;
  }
}

}  // namespace creepdem
