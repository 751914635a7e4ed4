#include "creepdem/integrate/integrator.hpp"

#include "creepdem/simulation/vector_clones.hpp"

namespace creepdem {

// v += dt_half * F_damped / m for translations and rotations.
CREEPDEM_VECTOR_CLONES
void kick(Particles& particles, double half_step, double damping) {
  const auto n = static_cast<std::int64_t>(particles.size());
#pragma omp parallel for schedule(static) if (n >= min_parallel_spheres)
  for (std::int64_t i = 0; i < n; ++i) {
    const double a = half_step * particles.inverse_mass[i];
    const double b = half_step * particles.inverse_inertia[i];
    Vec3& v = particles.velocity[i];
    Vec3& w = particles.angular_velocity[i];
    const Vec3& f = particles.force[i];
    const Vec3& t = particles.torque[i];
    v.x += a * damped(f.x, v.x, damping);
    v.y += a * damped(f.y, v.y, damping);
    v.z += a * damped(f.z, v.z, damping);
    w.x += b * damped(t.x, w.x, damping);
    w.y += b * damped(t.y, w.y, damping);
    w.z += b * damped(t.z, w.z, damping);
  }
}

}  // namespace creepdem
