#include "creepdem/integrate/integrator.hpp"

#include <algorithm>
#include <cmath>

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
  // Component by component over the arrays as doubles: a Vec3 assigned whole is a store the
  // vectoriser does not take. The same operations as position += dt v and broken_by.
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  double* __restrict x = reinterpret_cast<double*>(particles.position.data());
  const double* __restrict v = reinterpret_cast<const double*>(particles.velocity.data());
  const double* __restrict radius = particles.radius.data();
  const double* __restrict x_built = reinterpret_cast<const double*>(reference.position);
  const double* __restrict radius_built = reference.radius;
#pragma omp for schedule(static, 1) nowait
  for (std::int64_t b = 0; b < blocks.count; ++b)
    for (std::uint32_t i = blocks.start[b]; i < blocks.start[b + 1]; ++i) {
      const std::size_t c = 3 * static_cast<std::size_t>(i);
      const double px = x[c] + v[c] * time_step, py = x[c + 1] + v[c + 1] * time_step,
                   pz = x[c + 2] + v[c + 2] * time_step;
      x[c] = px;
      x[c + 1] = py;
      x[c + 2] = pz;
      const double dx = px - x_built[c], dy = py - x_built[c + 1], dz = pz - x_built[c + 2];
      const double moved = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double grown = radius[i] - radius_built[i];
      exceeded |= moved + std::max(grown, 0.0) > reference.half_skin ? 1 : 0;
    }
  if (exceeded != 0) {
#pragma omp atomic write
    moved_too_far = 1;
  }
}

}  // namespace creepdem
