#pragma once
// Contact force evaluation: sphere-sphere pairs from the neighbour list and sphere-wall
// contacts, accumulated into particle forces/torques and wall loads.
#include <vector>

#include "creepdem/contact/force_workspace.hpp"
#include "creepdem/contact/neighbour_list.hpp"
#include "creepdem/contact/wall_neighbours.hpp"
#include "creepdem/integrate/integrator.hpp"
#include "creepdem/laws/registry.hpp"
#include "creepdem/particles/particles.hpp"
#include "creepdem/walls/walls.hpp"

namespace creepdem {

// Sizes the histories the model's laws keep beyond ContactState (the rolling moments), kept
// through list rebuilds: called on one thread before the forces (compute_contact_forces does).
void keep_histories_for(const laws::ContactModel& model, NeighbourList& neighbours, WallNeighbours& near_walls);

// Refills particles.force, particles.torque and walls.loads for the current positions (sphere-
// wall contacts only for the spheres `near_walls` lists);
// tangential increments use the current (mid-step) velocities over `time_step`; the rate-process
// laws accelerated `rate_time_scale` times (laws/registry.hpp). Runs on the
// OpenMP threads available; results do not depend on their number.
void compute_contact_forces(Particles& particles, NeighbourList& neighbours, Walls& walls,
                            WallNeighbours& near_walls, const laws::ContactModel& model, double rate_time_scale,
                            double time_step, PairContributions& scratch);

// compute_contact_forces in two parts, for a step that runs in one parallel region. First, on
// one thread: the rows shared in `blocks` (when the list has changed) and the loads cleared.
void begin_contact_forces(const Particles& particles, const NeighbourList& neighbours, Walls& walls, int blocks,
                          PairContributions& scratch);

// The copies (PairContributions::ghost_*) of the spheres in [first, last) that have cross
// pairs, from their present data: by the thread that has just moved them.
void copy_ghosts(const Particles& particles, PairContributions& out, std::uint32_t first, std::uint32_t last);

// Then the forces, called by every thread of the team (or by one thread outside a parallel
// region), and the step's closing (integrate/integrator.hpp) if one is given: each thread
// closes the spheres it has just finished. `forces_cleared`: the last step's closing left every
// sphere's force and torque at zero (it opened this step). No barrier at the end: the team must
// meet (the region's end) before anyone reads the forces.
void contact_forces_in_team(Particles& particles, NeighbourList& neighbours, Walls& walls,
                            WallNeighbours& near_walls, const laws::ContactModel& model, double rate_time_scale,
                            double time_step, PairContributions& scratch, const StepClosing* closing,
                            bool forces_cleared);

// Each block's phase times between two copies of PairContributions::phase_seconds, the earlier
// first; empty where the number of blocks changed between them.
std::vector<BlockPhaseSeconds> phase_seconds_since(const std::vector<BlockPhaseSeconds>& before,
                                                   const std::vector<BlockPhaseSeconds>& now);

// Last, after the team has met: the walls' loads from their groups' sums (in a periodic cell,
// the cell's, and scratch.cell_totals).
void finish_wall_loads(Walls& walls, PairContributions& scratch);

}  // namespace creepdem
