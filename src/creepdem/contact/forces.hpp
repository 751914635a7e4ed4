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

// PairContributions::deferred_slot of a pair that leaves no share (it touches no deferred sphere).
inline constexpr std::uint32_t no_deferred_slot = ~std::uint32_t{0};

// How the pair loop's rows are shared among threads, and what crosses between them. Each
// thread takes a contiguous block of rows; a sphere reached by a pair of an earlier block is
// "deferred": the pairs touching it leave their shares here, one slot per such pair, and it sums them
// afterwards in the fixed order of the one-thread loop, so the result is the same, bit for
// bit, whatever the number of threads. Rebuilt with the neighbour list, and when the blocks'
// shares change.
struct PairContributions {
  std::vector<std::uint32_t> block_start;   // rows of block b: [block_start[b], block_start[b+1])
  // The spheres block b's thread finishes (deferred sums, walls, closing kick), in whole groups
  // of the wall loads' sums: [finish_start[b], finish_start[b+1]).
  std::vector<std::uint32_t> finish_start;
  std::vector<std::uint8_t> deferred;       // per sphere: 1 if reached from an earlier block
  std::vector<std::uint32_t> deferred_spheres;  // ascending
  // Per pair: 1 if it touches a deferred sphere (the same as deferred_slot[k] != no_deferred_slot,
  // but one byte, and there on one thread too: the pair loop tests it at every contact).
  std::vector<std::uint8_t> pair_deferred;
  long partitioned_list = -1;               // the neighbour list build it was made for
  // Load balance: each block's share of the pairs, and its time in the pair loop (s) over the
  // last `steps_timed` steps; the shares follow the times (the results do not depend on them).
  std::vector<double> pair_share, block_seconds;
  // The same for the finishing: each block's share of the spheres, and its time (s).
  std::vector<double> finish_share, finish_seconds;
  int steps_timed = 0;
  std::size_t partitioned_spheres = 0, partitioned_pairs = 0;
  // Per pair, when some sphere is deferred: the slot of a deferred pair, in which it leaves
  // what it gives its spheres (no_deferred_slot for the others).
  std::vector<std::uint32_t> deferred_slot;
  // Per slot: what the deferred pair gives its spheres.
  std::vector<Vec3> force_on_second;     // N; the first sphere feels the opposite
  std::vector<Vec3> normal_cross_shear;  // N, n x Fs; moment on a sphere = -lever * this
  std::vector<double> lever_first, lever_second;  // m
  // Per wall and group of spheres (index wall * groups + group): the group's share of the
  // wall's load, summed by the thread whose block holds the group.
  std::vector<double> wall_group_force, wall_group_stiffness;  // N, N/m
  std::vector<int> wall_group_contacts;
};

// Refills particles.force, particles.torque and walls.loads for the current positions (sphere-
// wall contacts only for the spheres `near_walls` lists);
// tangential increments use the current (mid-step) velocities over `time_step`. Runs on the
// OpenMP threads available; results do not depend on their number.
void compute_contact_forces(Particles& particles, NeighbourList& neighbours, Walls& walls,
                            const WallNeighbours& near_walls, WallContactStates& wall_states,
                            const laws::ContactModel& model, double time_step, PairContributions& scratch);

// compute_contact_forces in two parts, for a step that runs in one parallel region. First, on
// one thread: the rows shared in `blocks` (when the list has changed) and the loads cleared.
void begin_contact_forces(const Particles& particles, const NeighbourList& neighbours, Walls& walls,
                          WallContactStates& wall_states, int blocks, PairContributions& scratch);

// The step's closing half kick, done by each thread on the spheres it has just finished.
struct ClosingKick {
  double half_step, damping;
};

// Then the forces, called by every thread of the team (or by one thread outside a parallel
// region), and the closing kick if one is given. Each thread finishes its own spheres with no
// barrier at the end: the team must meet (the region's end) before anyone reads the forces.
void contact_forces_in_team(Particles& particles, NeighbourList& neighbours, Walls& walls,
                            const WallNeighbours& near_walls, WallContactStates& wall_states,
                            const laws::ContactModel& model, double time_step, PairContributions& scratch,
                            const ClosingKick* closing_kick);

// Last, after the team has met: the walls' loads from their groups' sums.
void finish_wall_loads(Walls& walls, const PairContributions& scratch);

}  // namespace creepdem
