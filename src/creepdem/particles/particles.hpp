#pragma once
// Sphere state as a structure of arrays: one contiguous array per quantity.
#include <cstddef>
#include <numbers>
#include <vector>

#include "creepdem/geometry/vec3.hpp"

namespace creepdem {

struct Particles {
  std::vector<Vec3> position;          // m
  std::vector<Vec3> velocity;          // m/s
  std::vector<Vec3> angular_velocity;  // rad/s
  std::vector<Vec3> force;             // N, sum of contact forces this step
  std::vector<Vec3> torque;            // N m, sum of contact moments this step
  std::vector<double> radius;          // m, contact radius
  std::vector<double> mass;            // kg
  std::vector<double> inverse_mass;    // 1/kg
  std::vector<double> inverse_inertia; // 1/(kg m^2), solid sphere I = 2/5 m r^2

  std::size_t size() const { return position.size(); }

  // Appends a solid sphere of the given density at rest.
  void add_sphere(const Vec3& centre, double sphere_radius, double density) {
    const double sphere_mass = density * 4.0 / 3.0 * std::numbers::pi * sphere_radius * sphere_radius * sphere_radius;
    position.push_back(centre);
    velocity.push_back({});
    angular_velocity.push_back({});
    force.push_back({});
    torque.push_back({});
    radius.push_back(sphere_radius);
    mass.push_back(sphere_mass);
    inverse_mass.push_back(1.0 / sphere_mass);
    inverse_inertia.push_back(1.0 / (0.4 * sphere_mass * sphere_radius * sphere_radius));
  }

  double solid_volume() const {
    double v = 0.0;
    for (double r : radius) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    return v;
  }
};

}  // namespace creepdem
