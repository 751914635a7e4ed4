#pragma once
// Sample creation by radius expansion (the paper's "Sample creation"): spheres placed at
// random, without overlap, at reduced radii inside the walls (or anywhere in a periodic cell),
// then grown to full size.
#include <cstdint>
#include <vector>

#include "creepdem/geometry/box.hpp"
#include "creepdem/simulation/system.hpp"

namespace creepdem {

struct GenerationSettings {
  Box box;
  double diameter_min = 1.5e-3, diameter_max = 2.0e-3;  // m, uniform distribution
  double density = 2650.0;                              // kg/m^3
  double porosity = 0.4;                                // target, sets the sphere count
  std::uint64_t seed = 1;
  double initial_radius_ratio = 0.5;
  long growth_steps = 20000;
  long settle_steps = 10000;
  double growth_friction_coefficient = 0.0;
  bool periodic = false;  // the box a periodic cell: spheres anywhere in it, apart from every image
};

// Number of spheres whose expected solid volume fills the box to the target porosity, as a
// real number (it may be beyond any integer for a mistaken box), and rounded.
double expected_sphere_count(const GenerationSettings& settings);
std::size_t sphere_count_for_porosity(const GenerationSettings& settings);

// Places the spheres at reduced radii (masses are those of the full spheres) and returns
// their full radii. Throws if the box is too crowded to place them.
std::vector<double> place_spheres(System& system, const GenerationSettings& settings);

// Grows radii linearly to full size over growth_steps with the walls fixed, then lets the
// sample rest for settle_steps. Friction is growth_friction_coefficient meanwhile.
void grow_to_full_size(System& system, const GenerationSettings& settings, const std::vector<double>& full_radii);

// A larger sample from one: `tiles`^3 copies of `one`'s spheres at rest (solids of `density`),
// copy (a, b, c) shifted by a, b and c of its box's lengths along x, y and z, inside walls
// around them all, numbered along a Morton curve of cells `cell` (m) and prepared. The contact
// model, damping, time step and skin are `one`'s. The tiles' seams are not in equilibrium.
System tiled_sample(const System& one, int tiles, double density, double cell);

}  // namespace creepdem
