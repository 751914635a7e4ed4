#pragma once
// The pair loop: every listed pair tested for contact, the contacts solved in lanes by the
// run's friction law, their loads added onto both spheres in pair order; then the cross pairs'
// shares, which end each sphere's sum as on one thread (docs/engine.md: the pair loop's words).
#include <cstdint>

#include "creepdem/contact/force_workspace.hpp"
#include "creepdem/contact/neighbour_list.hpp"
#include "creepdem/laws/registry.hpp"
#include "creepdem/particles/particles.hpp"

namespace creepdem {

// Every listed pair's force and moment, added onto its spheres, by every thread of the team
// (an `omp for` over the blocks, ending in its barrier). `forces_cleared`: the last step's
// closing left every sphere's force and torque at zero.
void all_pair_forces(Particles& particles, NeighbourList& neighbours, const laws::ContactModel& model,
                     double rate_time_scale, double time_step, bool forces_cleared, PairContributions& scratch);

// The cross pairs' shares of the spheres in [first, last) whose rows end in cross pairs, added
// after their other pairs in ascending index: the end of the one-thread sum (of the forces,
// and in a periodic cell of the stress sums).
void add_cross_shares(Particles& particles, const NeighbourList& neighbours, PairContributions& in,
                      std::uint32_t first, std::uint32_t last);

}  // namespace creepdem
