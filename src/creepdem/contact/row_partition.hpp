#pragma once
// The rows of the pair loop shared among threads in contiguous blocks, with the cross pairs
// between blocks, and the blocks' shares following their measured times. The split changes
// how fast a step runs, never its results.
#include <cstddef>

#include "creepdem/contact/force_workspace.hpp"
#include "creepdem/contact/neighbour_list.hpp"

namespace creepdem {

// Rows in `blocks` contiguous blocks, each with its share of the pairs (`pair_share`: equal at
// first, then following the blocks' times), and the cross pairs between blocks listed by the
// block of their partners, with a slot each; the finishing's ranges of spheres likewise.
void partition_rows(const NeighbourList& neighbours, std::size_t spheres, int blocks, PairContributions& out);

// Every so many steps on several threads, the blocks' shares moved towards equal times; true
// when they were (the rows must then be shared anew).
bool rebalance_blocks(const NeighbourList& neighbours, PairContributions& scratch);

}  // namespace creepdem
