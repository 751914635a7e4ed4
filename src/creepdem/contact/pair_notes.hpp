#pragma once
// The contact test of listed pairs, eight at a time with AVX-512, four with AVX2: a pair is in contact unless
// |x_j - x_i|^2 >= (r_i + r_j)^2, the one-pair test's operations, so the same decisions. The
// pairs in contact are noted (pair, spheres, the branch x_j - x_i and the radii, which the
// kinematics need) after those already noted, the separated ones in a list of their own, both
// in pair order.
#include <cstdint>

#include "creepdem/contact/pair_lanes.hpp"
#include "creepdem/geometry/periodic_cell.hpp"
#include "creepdem/geometry/vec3.hpp"

namespace creepdem {

// Where the test writes, and how much each list holds: the pairs in contact in the lanes
// (pair, spheres, branch and radii), the separated pairs in their list.
struct PairNotes {
  PairLanes& lanes;
  int contacts;
  std::uint32_t* separated;
  int separations;
};

// The data fetched ahead for the pairs `distance` pairs on (large samples): their partners'
// and their histories.
struct FetchAhead {
  const Vec3* position;
  const double* radius;
  const Vec3* velocity;
  const Vec3* spin;
  const Vec3* force;
  const Vec3* torque;
  const ContactState* state;  // by pair
  std::uint32_t distance;          // listed pairs ahead, for the partner's data
  std::uint32_t history_distance;  // listed pairs ahead, for the pair's history
  std::uint32_t last_pair;
  const std::uint32_t* first;  // by pair, its row's sphere
  std::uint32_t partner_end;   // partners from here on are another thread's (cross pairs)
};

// The sphere whose data a row's thread reads for its pair (i, j): the partner j, unless the
// pair is a cross pair (not `own`: j is another thread's, which writes it this step), when the
// row's own sphere i stands in, so that the other thread's lines stay in its cache. The pair
// itself is then noted nowhere. The test by eight does the same with a blend of its indices.
[[gnu::always_inline]] inline std::uint32_t sphere_read_for(bool own, std::uint32_t i, std::uint32_t j) {
  return own ? j : i;
}

// Pair p + distance's partner and pair p + history_distance's history, fetched into the cache
// (both forms of the test call it). Always inlined: as a function of its own g++ deemed it
// free of side effects (a prefetch has none it counts) and dropped its calls (BM_Growth/4).
[[gnu::always_inline]] inline void fetch_pair_ahead(const FetchAhead& ahead, const std::uint32_t* partner,
                                                    std::uint32_t p) {
  const std::uint32_t later_pair = p + ahead.distance < ahead.last_pair ? p + ahead.distance : ahead.last_pair;
  const std::uint32_t later_partner = partner[later_pair];
  const std::uint32_t sphere =
      sphere_read_for(later_partner < ahead.partner_end, ahead.first[later_pair], later_partner);
  __builtin_prefetch(ahead.position + sphere);
  __builtin_prefetch(ahead.radius + sphere);
  __builtin_prefetch(ahead.velocity + sphere);
  __builtin_prefetch(ahead.spin + sphere);
  __builtin_prefetch(ahead.force + sphere, 1);
  __builtin_prefetch(ahead.torque + sphere, 1);
  const std::uint32_t history_pair =
      p + ahead.history_distance < ahead.last_pair ? p + ahead.history_distance : ahead.last_pair;
  __builtin_prefetch(ahead.state + history_pair, 1);
}

// Tests pairs k = begin, begin + 8, ... while eight remain before `end` and both lists hold
// fewer than `full` (their arrays have room for full + 7, PairLanes::overflow); returns the
// first pair not tested. `first` and `partner` give each listed pair's spheres; a pair whose
// partner is `partner_end` or past it is left out of both lists (a cross pair, another
// block's), and its partner's data are not read; `ahead` (or nullptr) what to fetch meanwhile;
// the branches are to the nearest images in `cell` (none with walls).
std::uint32_t note_pairs_by_eight_avx512(const Vec3* position, const double* radius, const std::uint32_t* first,
                                         const std::uint32_t* partner, std::uint32_t begin, std::uint32_t end,
                                         std::uint32_t partner_end, int full, PairNotes& notes,
                                         const FetchAhead* ahead, const PeriodicCell& cell);
// The vector tests' common form.
using PairTest = std::uint32_t (*)(const Vec3*, const double*, const std::uint32_t*, const std::uint32_t*,
                                   std::uint32_t, std::uint32_t, std::uint32_t, int, PairNotes&, const FetchAhead*,
                                   const PeriodicCell&);
// The same, four pairs at a time (k = begin, begin + 4, ... while four remain), with AVX2.
std::uint32_t note_pairs_by_four_avx2(const Vec3* position, const double* radius, const std::uint32_t* first,
                                      const std::uint32_t* partner, std::uint32_t begin, std::uint32_t end,
                                      std::uint32_t partner_end, int full, PairNotes& notes,
                                      const FetchAhead* ahead, const PeriodicCell& cell);

// The widest vector test the CPU has and the pairs it takes at a time: eight with AVX-512,
// four with AVX2; none (nullptr) on others.
struct VectorPairTest {
  PairTest test;
  std::uint32_t width;
};
VectorPairTest vector_pair_test();

}  // namespace creepdem
