#include "creepdem/integrate/integrator.hpp"

#include <algorithm>

#include "creepdem/platform/vector_clones.hpp"

namespace creepdem {

CREEPDEM_VECTOR_CLONES
void kick_spheres(Particles& particles, std::uint32_t first, std::uint32_t last, double half_step, double damping) {
  for (std::uint32_t i = first; i < last; ++i) kick_sphere(particles, i, half_step, damping);
}

CREEPDEM_VECTOR_CLONES
void kick_spheres_twice(Particles& particles, std::uint32_t first, std::uint32_t last, double half_step,
                        double damping) {
  for (std::uint32_t i = first; i < last; ++i) kick_sphere_repeatedly<2>(particles, i, half_step, damping);
}

void kick(Particles& particles, double half_step, double damping, const SphereBlocks& blocks) {
#pragma omp for schedule(static, 1) nowait  // each thread's blocks are its own in the next loop too
  for (std::int64_t b = 0; b < blocks.count; ++b)
    kick_spheres(particles, blocks.start[b], blocks.start[b + 1], half_step, damping);
}

CREEPDEM_VECTOR_CLONES
bool drift_spheres(Particles& particles, std::uint32_t first, std::uint32_t last, double time_step,
                   const ListReference& reference) {
  int exceeded = 0;  // a logical OR: the same answer in any order
  for (std::uint32_t i = first; i < last; ++i) {
    const Vec3 position = particles.position[i] + time_step * particles.velocity[i];
    // Stored component by component: a Vec3 assigned whole is a store g++ does not vectorise.
    particles.position[i].x = position.x;
    particles.position[i].y = position.y;
    particles.position[i].z = position.z;
    exceeded |= reference.broken_by(i, position, particles.radius[i]) ? 1 : 0;
  }
  return exceeded != 0;
}

void kick_and_drift(Particles& particles, double half_step, double damping, double time_step,
                    const ListReference& reference, const SphereBlocks& blocks, int& moved_too_far) {
  // Two loops: the kick's stores are long retired when the drift reads the velocities back (a
  // fused loop stalled on store forwarding and ran three times slower).
  kick(particles, half_step, damping, blocks);
  bool exceeded = false;
#pragma omp for schedule(static, 1) nowait
  for (std::int64_t b = 0; b < blocks.count; ++b)
    exceeded = drift_spheres(particles, blocks.start[b], blocks.start[b + 1], time_step, reference) || exceeded;
  if (exceeded) {
#pragma omp atomic write
    moved_too_far = 1;
  }
}

namespace {

bool drift_spheres_affinely(Particles& particles, std::uint32_t first, std::uint32_t last, const PeriodicCell& cell,
                            double time_step, const ListReference& reference) {
  int exceeded = 0;
  for (std::uint32_t i = first; i < last; ++i) {
    const Vec3 position = particles.position[i] + time_step * cell.affine_velocity_at(particles.position[i]);
    particles.position[i] = position;
    exceeded |= reference.broken_by(i, position, particles.radius[i]) ? 1 : 0;
  }
  return exceeded != 0;
}

}  // namespace

void drift_affinely(Particles& particles, const PeriodicCell& cell, double time_step, const ListReference& reference,
                    const SphereBlocks& blocks, int& moved_too_far) {
  bool exceeded = false;
#pragma omp for schedule(static, 1) nowait
  for (std::int64_t b = 0; b < blocks.count; ++b)
    exceeded = drift_spheres_affinely(particles, blocks.start[b], blocks.start[b + 1], cell, time_step, reference) ||
               exceeded;
  if (exceeded) {
#pragma omp atomic write
    moved_too_far = 1;
  }
}

bool close_step(Particles& particles, std::uint32_t first, std::uint32_t last, const StepClosing& closing) {
  const double half_step = 0.5 * closing.time_step;
  if (closing.next_reference == nullptr) {
    kick_spheres(particles, first, last, half_step, closing.damping);
    return false;
  }
  bool exceeded = false;
  for (std::uint32_t begin = first; begin < last; begin += closing_chunk) {
    const std::uint32_t end = std::min(begin + closing_chunk, last);
    // This step's close and the next one's open in one pass. The drift and the clearing stay
    // loops of their own: fused into it, the pass ran slower (BM_Coulomb).
    kick_spheres_twice(particles, begin, end, half_step, closing.damping);
    exceeded = drift_spheres(particles, begin, end, closing.time_step, *closing.next_reference) || exceeded;
    // Nothing reads these forces again: cleared now for the next step's sums, while in cache.
    std::fill(particles.force.begin() + begin, particles.force.begin() + end, Vec3{});
    std::fill(particles.torque.begin() + begin, particles.torque.begin() + end, Vec3{});
  }
  return exceeded;
}

}  // namespace creepdem
