#pragma once
// Sphere-wall contacts: the normal spring against each wall's plane and, on frictional walls,
// the walls' friction law (contact.wall_friction_law); their loads summed per group of spheres, then over groups in order, so that
// the walls' loads do not depend on the number of threads.
#include <cstdint>

#include "creepdem/contact/force_workspace.hpp"
#include "creepdem/contact/wall_neighbours.hpp"
#include "creepdem/laws/registry.hpp"
#include "creepdem/particles/particles.hpp"
#include "creepdem/walls/walls.hpp"

namespace creepdem {

// Sphere-wall contacts of the spheres in [first, last) near each wall, wall by wall: each sphere
// takes its walls in ascending order, after its pairs. Each group's loads go to its slots.
void sphere_wall_forces(Particles& particles, const Walls& walls, WallNeighbours& near_walls,
                        const laws::ContactModel& model, double rate_time_scale, double time_step,
                        std::uint32_t first, std::uint32_t last, PairContributions& groups);

// The walls' loads: their groups' sums in order (an empty group adds +0, which changes no sum).
void sum_wall_groups(const PairContributions& groups, WallLoads& loads);

}  // namespace creepdem
