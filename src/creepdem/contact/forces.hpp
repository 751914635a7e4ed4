#pragma once
// Contact force evaluation: sphere-sphere pairs from the neighbour list and sphere-wall
// contacts, accumulated into particle forces/torques and wall loads.
#include <vector>

#include "creepdem/contact/neighbour_list.hpp"
#include "creepdem/contact/wall_neighbours.hpp"
#include "creepdem/laws/registry.hpp"
#include "creepdem/particles/particles.hpp"
#include "creepdem/walls/walls.hpp"

namespace creepdem {

// Per sphere, one state per wall (index 6*i + w): the shear history of sphere-wall contacts.
using WallContactStates = std::vector<ContactState>;

// What each listed pair contributes this step (zero when apart), kept per pair so that each
// sphere can sum its own contributions in a fixed order: the result is the same, bit for
// bit, whatever the number of threads.
struct PairContributions {
  std::vector<Vec3> force_on_second;     // N; the first sphere feels the opposite
  std::vector<Vec3> normal_cross_shear;  // N, n x Fs; moment on a sphere = -lever * this
  std::vector<double> lever_first, lever_second;  // m
};

// Refills particles.force, particles.torque and walls.loads for the current positions (sphere-
// wall contacts only for the spheres `near_walls` lists);
// tangential increments use the current (mid-step) velocities over `time_step`. Runs on the
// OpenMP threads available; results do not depend on their number.
void compute_contact_forces(Particles& particles, NeighbourList& neighbours, Walls& walls,
                            const WallNeighbours& near_walls, WallContactStates& wall_states,
                            const laws::ContactModel& model, double time_step, PairContributions& scratch);

}  // namespace creepdem
