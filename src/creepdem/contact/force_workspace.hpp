#pragma once
// The force loop's workspace, kept from step to step: how the rows are shared among threads,
// what crosses between them, the walls' partial sums and where the time went.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "creepdem/geometry/vec3.hpp"
#include "creepdem/walls/periodic_loads.hpp"

namespace creepdem {

// Wall loads are summed per group of this many spheres, then over groups in order: a fixed
// grouping, so that threads can sum groups of their own and the result is the same for any
// number of them.
inline constexpr std::size_t wall_group = 512;

// PairContributions::cross_slot of a pair within one block.
inline constexpr std::uint32_t no_cross_slot = ~std::uint32_t{0};

// A group of spheres' share of a wall's load, on a cache line of its own: neighbouring groups
// are often summed by different threads, and a line written from two cores travels between
// them at every write.
struct alignas(64) WallGroupLoad {
  double normal_force = 0.0;  // N
  double stiffness = 0.0;     // N/m
  int contacts = 0;
};

// Where one block's thread spent its steps (s, summed over every step since the number of
// blocks last changed; the balancing does not reset it): its pair loop, the cross pairs within
// it, and the finishing. On a cache line of its own, as each is written by its block's thread.
struct alignas(64) BlockPhaseSeconds {
  double pair_loop = 0.0;    // the block's cross pairs and rows, to the end of its last lanes
  double cross_pairs = 0.0;  // the cross pairs into the block (part of pair_loop)
  double finishing = 0.0;    // cross shares, walls, closing kick (and the next step's opening)
};

// How the pair loop's rows are shared among threads, and what crosses between them. Each
// thread takes a contiguous block of rows. A "cross" pair joins a row of an earlier block to a
// sphere of a later one: the later block's thread solves it, before its own rows, and adds it
// onto that sphere (first in its sum, as on one thread); what the row's sphere receives waits in
// the pair's slot, and is added after the sphere's other pairs (last in its sum, as on one
// thread: rows are sorted by partner, so cross pairs end their rows). Each sphere thus sums its
// pairs in the one-thread order, bit for bit, whatever the number of threads. Rebuilt with the
// neighbour list, and when the blocks' shares change.
struct PairContributions {
  std::vector<std::uint32_t> block_start;   // rows of block b: [block_start[b], block_start[b+1])
  // The spheres block b's thread finishes (cross pairs' shares, walls, closing kick), in whole
  // groups of the wall loads' sums: [finish_start[b], finish_start[b+1]).
  std::vector<std::uint32_t> finish_start;
  // The cross pairs into block b's spheres: cross_pair[cross_start[b] .. cross_start[b+1]),
  // ascending; a pair's place in this list is its slot.
  std::vector<std::uint32_t> cross_start, cross_pair;
  // Per pair, when there is more than one block: its slot, or no_cross_slot.
  std::vector<std::uint32_t> cross_slot;
  std::vector<std::uint32_t> spheres_with_cross_pairs;  // ascending: rows that end in cross pairs
  long partitioned_list = -1;               // the neighbour list build it was made for
  // Load balance: each block's share of the pairs, and its time in the pair loop (s) over the
  // last `steps_timed` steps; the shares follow the times (the results do not depend on them).
  std::vector<double> pair_share, block_seconds;
  // The same for the finishing: each block's share of the spheres, and its time (s).
  std::vector<double> finish_share, finish_seconds;
  int steps_timed = 0;
  std::size_t partitioned_spheres = 0, partitioned_pairs = 0;
  // Per sphere of spheres_with_cross_pairs: a copy of its position, radius, velocity and spin
  // (copy_ghosts), written by the thread that has just moved it, which the cross pairs' thread
  // reads in place of the sphere's own arrays: a few contiguous lines from the other core instead
  // of three scattered ones a sphere, each a line's trip between the cores.
  std::vector<Vec3> ghost_position, ghost_velocity, ghost_spin;
  std::vector<double> ghost_radius;
  std::vector<std::uint32_t> cross_ghost;  // per slot: its row sphere's place in the copies
  // Per slot: what the cross pair gives its row's sphere, to be subtracted from its sums.
  std::vector<Vec3> cross_force_on_second;  // N; the row's sphere feels the opposite
  // N m: lever_first * (n x Fs) less the rolling moment on the row's sphere; that sphere's
  // torque loses this.
  std::vector<Vec3> cross_lever_moment;
  // Per wall and group of spheres (index wall * groups + group): the group's share of the
  // wall's load, summed by the thread whose block holds the group.
  std::vector<WallGroupLoad> wall_group_loads;
  // In a periodic cell, the contacts' sums for its stress (walls/periodic_loads.hpp): per
  // sphere, those of the pairs of its row (cross pairs last, from their slots, as the forces),
  // then per group of wall_group spheres, summed over groups in order: the same bits on any
  // number of threads. Empty with walls.
  std::vector<CellContactSums> sphere_cell_sums, cross_cell_sums, group_cell_sums;
  CellContactSums cell_totals;  // their sum over the groups, after the step
  // Per block: where its thread's time went (run.log's stage lines, BM_TwoThreadsOverOne).
  std::vector<BlockPhaseSeconds> phase_seconds;
};

}  // namespace creepdem
