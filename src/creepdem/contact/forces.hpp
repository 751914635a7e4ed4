#pragma once
// Contact force evaluation: sphere-sphere pairs from the neighbour list and sphere-wall
// contacts, accumulated into particle forces/torques and wall loads.
#include <vector>

#include "creepdem/contact/neighbour_list.hpp"
#include "creepdem/laws/registry.hpp"
#include "creepdem/particles/particles.hpp"
#include "creepdem/walls/walls.hpp"

namespace creepdem {

// Per sphere, one state per wall (index 6*i + w): the shear history of sphere-wall contacts.
using WallContactStates = std::vector<ContactState>;

// Zeroes and refills particles.force, particles.torque and walls.loads for the current
// positions; tangential increments use the current (mid-step) velocities over `time_step`.
void compute_contact_forces(Particles& particles, NeighbourList& neighbours, Walls& walls,
                            WallContactStates& wall_states, const laws::ContactModel& model, double time_step);

}  // namespace creepdem
