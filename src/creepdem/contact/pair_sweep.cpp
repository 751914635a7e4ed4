#include "creepdem/contact/pair_sweep.hpp"

#include <algorithm>
#include <cmath>

#include "creepdem/contact/contact_point.hpp"
#include "creepdem/contact/pair_lanes.hpp"
#include "creepdem/contact/pair_notes.hpp"
#include "creepdem/platform/vector_clones.hpp"
#include "creepdem/platform/wall_clock.hpp"

namespace creepdem {
namespace {

// The contacts noted in `lanes`: kinematics (which reads the spheres' and the histories'
// data itself), friction and loads over the lanes. A function of its own, not a lambda, so
// that it is compiled as vector clones too.
template <typename Laws>
CREEPDEM_VECTOR_CLONES void solve_contact_lanes(PairLanes& lanes, const Vec3* first_velocity, const Vec3* first_spin,
                                                const Particles& particles, const ContactState* state,
                                                const Vec3* rolling_moment, const Laws& laws, double time_step,
                                                const PeriodicCell& cell) {
  copy_into_lanes(lanes, first_velocity, first_spin, particles.velocity.data(), particles.angular_velocity.data(),
                  state);
  if constexpr (decltype(laws.rolling)::active) copy_rolling_into_lanes(lanes, rolling_moment);
  // Laws that do not read the tangential speed skip its square root.
  contact_kinematics(lanes, state, laws, time_step, decltype(laws.friction)::needs_tangential_speed, laws.rolling,
                     cell);
  apply_friction_lanes(laws.friction, lanes.friction, time_step);
  contact_loads(lanes);
  if (cell.periodic()) cell_shares(lanes, laws);
}

// A large sample's spheres are out of cache, and a contact needs six of each partner's arrays:
// the pair loop asks for the partner's data of the pair this many listed pairs ahead (~260
// spheres), far enough to cover a trip to memory (BM_Growth/4, engineering notes).
constexpr std::uint32_t partner_prefetch_distance = 1024;
// The histories are read in list order, so they need less lead; fetched as far ahead as the
// partners (48 KB, the L1's size) they would leave it before use.
constexpr std::uint32_t history_prefetch_distance = 128;
// Below this many spheres their data and histories stay near the L2, and fetching ahead
// costs more than it saves (BM_Growth).
constexpr std::size_t prefetch_from_spheres = 16384;
// The cross pairs' histories are fetched this many cross pairs ahead, at any size: they lie among
// the other thread's rows, whose histories it has just written, and a line's trip from its
// core is what fetching ahead hides (BM_TwoThreadsOverOne). Their row
// spheres are read from the copies (PairContributions::ghost_*), in order.
constexpr std::uint32_t cross_prefetch_distance = 16;

// One thread's sweep over its blocks of rows: the arrays it reads and writes, its lanes of
// contacts and the separated pairs waiting to be cleared.
template <typename Laws>
struct PairSweep {
  // The lanes and the separated list are left unset (not zeroed at every step): their counts
  // say how much of them holds anything.
  PairSweep(Particles& particles_, ContactState* state_, Vec3* rolling_moment_, const Laws& laws_,
            double time_step_, const PeriodicCell& cell_, PairContributions& out_)
      : particles(particles_), state(state_), rolling_moment(rolling_moment_), laws(laws_), time_step(time_step_),
        cell(cell_), periodic(cell_.periodic()), out(out_) {
    clear_overflow(lanes);
  }

  static constexpr bool rolls = decltype(Laws::rolling)::active;

  Particles& particles;
  ContactState* state;
  Vec3* rolling_moment;  // per pair, where the rolling law keeps one
  const Laws& laws;  // laws::ContactLaws: the springs, the friction law and the rolling law
  double time_step;
  PeriodicCell cell;  // the branches' images and the affine field (none with walls)
  bool periodic;      // then the contacts' sums for the cell's stress are kept
  // The row whose stress sums add_cell_shares is adding up, and their sum so far.
  std::uint32_t share_row = ~std::uint32_t{0};
  CellContactSums share_running;
  PairContributions& out;  // its slots: one pair, one thread
  PairLanes lanes;         // lanes.friction.count starts at 0
  std::uint32_t separated[PairLanes::size + PairLanes::overflow];
  int separated_count = 0;
  // The vector contact test the CPU has (note_pairs_by_eight_avx512, note_pairs_by_four_avx2),
  // or none.
  VectorPairTest vector = vector_pair_test();
};

// The lanes' shares of the periodic cell's stress sums, onto their row spheres' sums: each
// row's running sum kept in registers and stored whole at every contact (the row's last store
// holds it all), the sum carried from one set of lanes to the next while the row goes on, so
// that no contact waits on the last one's store. A cross pair's share goes to its slot.
template <bool cross, typename Laws>
[[gnu::noinline]] void add_cell_shares(PairSweep<Laws>& sweep) {
  const PairLanes& lanes = sweep.lanes;
  PairContributions& out = sweep.out;
  const int count = lanes.friction.count;
  if constexpr (cross) {
    for (int c = 0; c < count; ++c) {
      CellContactSums& slot = out.cross_cell_sums[out.cross_slot[lanes.pair[c]]];
      for (int a = 0; a < 3; ++a) {
        slot.force_moment[a] = lanes.cell_share[a][c];
        slot.stiffness_moment[a] = lanes.cell_share[3 + a][c];
      }
      slot.shear_force_moment = lanes.cell_share[6][c];
      slot.shear_stiffness_moment = lanes.cell_share[7][c];
    }
  } else {
    CellContactSums* sums = out.sphere_cell_sums.data();
    std::uint32_t row = sweep.share_row;
    CellContactSums running = sweep.share_running;
    for (int c = 0; c < count; ++c) {
      const std::uint32_t i = lanes.first[c];
      const bool same = i == row;
      for (int a = 0; a < 3; ++a) {
        running.force_moment[a] = (same ? running.force_moment[a] : 0.0) + lanes.cell_share[a][c];
        running.stiffness_moment[a] = (same ? running.stiffness_moment[a] : 0.0) + lanes.cell_share[3 + a][c];
      }
      running.shear_force_moment = (same ? running.shear_force_moment : 0.0) + lanes.cell_share[6][c];
      running.shear_stiffness_moment = (same ? running.shear_stiffness_moment : 0.0) + lanes.cell_share[7][c];
      sums[i] = running;
      row = i;
    }
    sweep.share_row = row;
    sweep.share_running = running;
  }
}

// The noted contacts solved, then scattered in pair order: the history stored, the loads added
// onto both spheres; for cross pairs (another block's rows, `cross`) onto the second sphere
// only, the first's share left in the pair's slot. Out of line, so that the contact test around
// its calls keeps its variables in registers.
template <bool cross, typename Laws>
CREEPDEM_VECTOR_CLONES [[gnu::noinline]] void resolve_lanes(PairSweep<Laws>& sweep) {
  PairLanes& lanes = sweep.lanes;
  const laws::FrictionLanes& f = lanes.friction;
  PairContributions& out = sweep.out;
  // A cross pair's first sphere is noted by its place in the copies (ghost_*).
  const Vec3* first_velocity = cross ? out.ghost_velocity.data() : sweep.particles.velocity.data();
  const Vec3* first_spin = cross ? out.ghost_spin.data() : sweep.particles.angular_velocity.data();
  solve_contact_lanes(lanes, first_velocity, first_spin, sweep.particles, sweep.state, sweep.rolling_moment,
                      sweep.laws, sweep.time_step, sweep.cell);
  Vec3* force = sweep.particles.force.data();
  Vec3* torque = sweep.particles.torque.data();
  ContactState* state = sweep.state;
  for (int c = 0; c < f.count; ++c) {
    const std::uint32_t k = lanes.pair[c], i = lanes.first[c], j = lanes.second[c];
    state[k] = f.state(c);
    const Vec3 on_second{lanes.force_x[c], lanes.force_y[c], lanes.force_z[c]};
    const Vec3 moment_per_lever{lanes.moment_x[c], lanes.moment_y[c], lanes.moment_z[c]};
    // What the first sphere's torque loses and the second's: the shear force's moments, and the
    // rolling moment (on the first, its opposite on the second), one vector each, so that a
    // cross pair's slot holds what the sphere's own row would subtract.
    Vec3 off_first = lanes.lever_first[c] * moment_per_lever;
    Vec3 off_second = lanes.lever_second[c] * moment_per_lever;
    if constexpr (PairSweep<Laws>::rolls) {
      const Vec3 rolling = lanes.rolling.at(c);
      sweep.rolling_moment[k] = rolling;
      off_first -= rolling;
      off_second += rolling;
    }
    // Both spheres through memory, the first too: its sums kept in registers over its row
    // needed a branch where each row ends, which the predictor could not foresee (BM_Coulomb,
    // BM_RateProcessSlider). Its row's pairs are consecutive.
    if constexpr (cross) {
      const std::uint32_t slot = out.cross_slot[k];
      out.cross_force_on_second[slot] = on_second;
      out.cross_lever_moment[slot] = off_first;
    } else {
      force[i] -= on_second;
      torque[i] -= off_first;
    }
    force[j] += on_second;
    torque[j] -= off_second;
  }
  if (sweep.periodic) add_cell_shares<cross>(sweep);
  lanes.friction.count = 0;
}

// The separated pairs' histories end, and a cross one leaves nothing in its slot (+0, which
// changes no sum: a sum that starts at +0 is never -0).
template <bool cross, typename Laws>
[[gnu::noinline]] void end_separated(PairSweep<Laws>& sweep) {
  PairContributions& out = sweep.out;
  for (int s = 0; s < sweep.separated_count; ++s) {
    const std::uint32_t k = sweep.separated[s];
    sweep.state[k] = ContactState{};
    if constexpr (PairSweep<Laws>::rolls) sweep.rolling_moment[k] = Vec3{};
    if constexpr (cross) {
      const std::uint32_t slot = out.cross_slot[k];
      out.cross_force_on_second[slot] = out.cross_lever_moment[slot] = Vec3{};
      if (sweep.periodic) out.cross_cell_sums[slot] = CellContactSums{};
    }
  }
  sweep.separated_count = 0;
}

// Listed pairs from `k` tested by the vector test, until fewer than its width remain before `end`; those
// with partners from `partner_end` on (cross pairs) are left to their partners' block. Each full
// set of lanes is resolved as it fills, the pairs noted past it carried over to the next (lanes
// solved in whole sets of 64 keep the vector loops free of remainders); a full separated list is
// cleared. Returns the first pair not tested.
template <typename Laws>
std::uint32_t note_contacts_by_vectors(PairSweep<Laws>& sweep, const NeighbourList& neighbours,
                                     std::uint32_t k, std::uint32_t end, std::uint32_t partner_end,
                                     const FetchAhead* ahead) {
  constexpr int full = PairLanes::size;
  PairLanes& lanes = sweep.lanes;
  const Particles& particles = sweep.particles;
  PairNotes notes{lanes, lanes.friction.count, sweep.separated, sweep.separated_count};
  while (k + sweep.vector.width <= end) {
    k = sweep.vector.test(particles.position.data(), particles.radius.data(), neighbours.first().data(),
                          neighbours.partner().data(), k, end, partner_end, full, notes, ahead, sweep.cell);
    sweep.separated_count = notes.separations;
    if (notes.contacts >= full) {
      lanes.friction.count = full;
      resolve_lanes<false>(sweep);
      notes.contacts -= full;
      carry_over(lanes);
    }
    lanes.friction.count = notes.contacts;
    if (notes.separations >= full) {
      end_separated<false>(sweep);
      notes.separations = 0;
    }
  }
  return k;
}

// Pair k tested as one pair, from the two spheres' positions and radii (first, second): noted in
// the next lane if in contact, in the separated list if not, each without a branch on the test
// (the pair is written to both; the count that advances keeps it); in neither if not `counted`.
// `first_noted` is how the lanes find the first sphere's velocity and spin again. The branch
// is to the nearest image (itself with walls).
[[gnu::always_inline]] inline void note_tested_pair(PairLanes& lanes, std::uint32_t* separated, int& contacts,
                                                    int& separations, std::uint32_t k, std::uint32_t first_noted,
                                                    std::uint32_t j, const Vec3& first_position,
                                                    const Vec3& second_position, double radius_first,
                                                    double radius_second, bool counted, const PeriodicCell& cell) {
  const Vec3 branch = cell.nearest(second_position - first_position);
  const bool in_contact = spheres_touch(norm_squared(branch), radius_first + radius_second);
  lanes.pair[contacts] = k;
  lanes.first[contacts] = first_noted;
  lanes.second[contacts] = j;
  lanes.branch_x[contacts] = branch.x;
  lanes.branch_y[contacts] = branch.y;
  lanes.branch_z[contacts] = branch.z;
  lanes.radius_first[contacts] = radius_first;
  lanes.radius_second[contacts] = radius_second;
  contacts += in_contact & counted;
  separated[separations] = k;
  separations += !in_contact & counted;
}

// Listed pair k (spheres i < j) of the block's rows: noted unless not `own` (a cross pair,
// another block's), when the row's sphere is read in the partner's place (sphere_read_for).
[[gnu::always_inline]] inline void note_one_pair(PairLanes& lanes, std::uint32_t* separated, int& contacts,
                                                 int& separations, std::uint32_t k, std::uint32_t i,
                                                 std::uint32_t j, const Vec3* __restrict position,
                                                 const double* __restrict radius, bool own,
                                                 const PeriodicCell& cell) {
  const std::uint32_t read_at = sphere_read_for(own, i, j);
  note_tested_pair(lanes, separated, contacts, separations, k, i, j, position[i], position[read_at], radius[i],
                   radius[read_at], own, cell);
}

// Cross pair k into this block: its row's sphere read from the copies (PairContributions::
// ghost_*, at `ghost`) and noted by its place there.
[[gnu::always_inline]] inline void note_cross_pair(PairLanes& lanes, std::uint32_t* separated, int& contacts,
                                                   int& separations, std::uint32_t k, std::uint32_t ghost,
                                                   std::uint32_t j, const Vec3* __restrict position,
                                                   const double* __restrict radius,
                                                   const Vec3* __restrict ghost_position,
                                                   const double* __restrict ghost_radius, const PeriodicCell& cell) {
  note_tested_pair(lanes, separated, contacts, separations, k, ghost, j, ghost_position[ghost], position[j],
                   ghost_radius[ghost], radius[j], true, cell);
}

// Full lanes resolved, a full separated list cleared, by the one-pair tests' loops (their
// counts in registers: set in the sweep only when used).
template <bool cross, typename Laws>
[[gnu::always_inline]] inline void empty_full_lists(PairSweep<Laws>& sweep, int& contacts, int& separations) {
  if (contacts == PairLanes::size) {
    sweep.lanes.friction.count = contacts;
    resolve_lanes<cross>(sweep);
    contacts = 0;
  }
  if (separations == PairLanes::size) {
    sweep.separated_count = separations;
    end_separated<cross>(sweep);
    separations = 0;
  }
}

// The pairs of rows [first_row, end_row) tested for contact, but for the cross pairs (partners
// from end_row on), which their partners' block takes: each noted (note_one_pair), full lanes
// resolved, a full separated list cleared. Locals only in the loop, so that they stay in
// registers. One flat loop over the pairs, each pair's row from the list's `first`: a loop over
// each row's ~4 pairs ended at lengths the branch predictor could not foresee (BM_Coulomb,
// BM_RateProcessSlider). With AVX-512 or AVX2 the pairs go eight or four at a time
// (note_contacts_by_vectors), and this loop takes the last few of the block; it writes the same notes.
template <bool fetch_ahead, typename Laws>
inline void note_contacts_of_rows(PairSweep<Laws>& sweep, const NeighbourList& neighbours,
                                  std::uint32_t first_row, std::uint32_t end_row) {
  const std::uint32_t* __restrict row_start = neighbours.row_start().data();
  const std::uint32_t* __restrict partner = neighbours.partner().data();
  const std::uint32_t* __restrict pair_first = neighbours.first().data();
  const Particles& particles = sweep.particles;
  const Vec3* __restrict position = particles.position.data();
  const double* __restrict radius = particles.radius.data();
  // The lanes and the separated list are written here and read by resolve_lanes and
  // end_separated (no __restrict), through the sweep's one address: as four pointers of their
  // own, three went to the stack and were reloaded at every listed pair.
  PairLanes& lanes = sweep.lanes;
  const std::uint32_t end_pair = row_start[end_row];
  // Nothing is fetched past the block's last pair: the next block's are another thread's.
  const std::uint32_t last_pair = end_pair > 0 ? end_pair - 1 : 0;
  const FetchAhead ahead{position,
                         radius,
                         particles.velocity.data(),
                         particles.angular_velocity.data(),
                         particles.force.data(),
                         particles.torque.data(),
                         sweep.state,
                         partner_prefetch_distance,
                         history_prefetch_distance,
                         last_pair,
                         pair_first,
                         end_row};
  std::uint32_t k = row_start[first_row];
  if (sweep.vector.test != nullptr)
    k = note_contacts_by_vectors(sweep, neighbours, k, end_pair, end_row, fetch_ahead ? &ahead : nullptr);
  int contacts = lanes.friction.count, separations = sweep.separated_count;
  const PeriodicCell cell = sweep.cell;
  for (; k < end_pair; ++k) {
    const std::uint32_t j = partner[k];
    if constexpr (fetch_ahead) fetch_pair_ahead(ahead, partner, k);  // a later pair's data, meanwhile
    note_one_pair(lanes, sweep.separated, contacts, separations, k, pair_first[k], j, position, radius, j < end_row,
                  cell);
    empty_full_lists<false>(sweep, contacts, separations);
  }
  lanes.friction.count = contacts;
  sweep.separated_count = separations;
}

// The cross pairs into a block (`count` of them from `cross_pair`, ascending), tested and
// solved before the block's rows: each adds onto its second sphere, of this block, the first
// share of its sum, and leaves its first sphere's share in its slot. The lanes are empty before
// and after.
template <typename Laws>
void sweep_cross_pairs(PairSweep<Laws>& sweep, const NeighbourList& neighbours,
                       const std::uint32_t* cross_pair, const std::uint32_t* cross_ghost, std::uint32_t count) {
  const std::uint32_t* __restrict partner = neighbours.partner().data();
  const Particles& particles = sweep.particles;
  const Vec3* __restrict position = particles.position.data();
  const double* __restrict radius = particles.radius.data();
  const Vec3* __restrict ghost_position = sweep.out.ghost_position.data();
  const double* __restrict ghost_radius = sweep.out.ghost_radius.data();
  PairLanes& lanes = sweep.lanes;
  int contacts = 0, separations = 0;
  const PeriodicCell cell = sweep.cell;
  for (std::uint32_t c = 0; c < count; ++c) {
    const std::uint32_t k = cross_pair[c];
    const std::uint32_t ahead = c + cross_prefetch_distance;  // a later cross pair's history
    __builtin_prefetch(sweep.state + cross_pair[ahead < count ? ahead : count - 1], 1);
    note_cross_pair(lanes, sweep.separated, contacts, separations, k, cross_ghost[c], partner[k], position, radius,
                    ghost_position, ghost_radius, cell);
    empty_full_lists<true>(sweep, contacts, separations);
  }
  lanes.friction.count = contacts;
  sweep.separated_count = separations;
  resolve_lanes<true>(sweep);
  end_separated<true>(sweep);
}

// A block: the cross pairs into it, then its rows swept, then its last lanes resolved and
// separated pairs cleared: its sums are complete (but for its rows' cross pairs' shares) before
// its thread moves on.
template <bool fetch_ahead, typename Laws>
void sweep_block(PairSweep<Laws>& sweep, const NeighbourList& neighbours, std::size_t block) {
  PairContributions& out = sweep.out;
  if (!out.cross_pair.empty()) {
    const double began = wall_seconds();
    sweep_cross_pairs(sweep, neighbours, out.cross_pair.data() + out.cross_start[block],
                      out.cross_ghost.data() + out.cross_start[block],
                      out.cross_start[block + 1] - out.cross_start[block]);
    out.phase_seconds[block].cross_pairs += wall_seconds() - began;
  }
  note_contacts_of_rows<fetch_ahead>(sweep, neighbours, out.block_start[block], out.block_start[block + 1]);
  resolve_lanes<false>(sweep);
  end_separated<false>(sweep);
}

// Every listed pair's force and moment, added onto its spheres. Listed pairs are taken in
// order and those in contact noted in lanes (note_contacts_of_rows). A full set of lanes is
// solved in vectorised loops (kinematics, friction, loads), then scattered in pair order.
//
// Threads share the rows in blocks (`partition_rows`), one block per `omp for` iteration: every
// thread of the team calls this. A block's thread takes the cross pairs into its spheres first,
// then its rows' other pairs, in ascending index: each sphere's sum as on one thread, but for
// its rows' cross pairs, which come last and are added afterwards (add_cross_shares). Hence
// the same bits for any number of threads.
template <typename Laws>
CREEPDEM_VECTOR_CLONES void pair_forces(Particles& particles, NeighbourList& neighbours, const Laws& laws,
                                        double time_step, bool forces_cleared, PairContributions& out) {
  const std::uint32_t* block_start = out.block_start.data();
  const auto blocks = static_cast<std::int64_t>(out.block_start.size()) - 1;
  const bool fetch_ahead = particles.size() >= prefetch_from_spheres;
  Vec3* force = particles.force.data();
  Vec3* torque = particles.torque.data();
  // Called by each thread of the team: a sweep of its own.
  PairSweep<Laws> sweep(particles, neighbours.state().data(), neighbours.rolling_moment().data(), laws, time_step,
                        neighbours.cell(), out);
#pragma omp for schedule(static, 1)
  for (std::int64_t block = 0; block < blocks; ++block) {
    const double block_began = wall_seconds();
    const std::uint32_t first = block_start[block], end = block_start[block + 1];
    // Only this block's thread adds onto its spheres: it clears them, in cache for the sums
    // (unless the last step's opening did, when it had them in cache).
    if (!forces_cleared) {
      std::fill(force + first, force + end, Vec3{});
      std::fill(torque + first, torque + end, Vec3{});
    }
    if (sweep.periodic) {
      std::fill(out.sphere_cell_sums.begin() + first, out.sphere_cell_sums.begin() + end, CellContactSums{});
      sweep.share_row = ~std::uint32_t{0};  // a row of an earlier block is never this block's
    }
    const auto b = static_cast<std::size_t>(block);
    fetch_ahead ? sweep_block<true>(sweep, neighbours, b) : sweep_block<false>(sweep, neighbours, b);
    const double block_seconds = wall_seconds() - block_began;
    out.phase_seconds[b].pair_loop += block_seconds;
    if (blocks > 1) out.block_seconds[b] += block_seconds;
  }
}

}  // namespace

void all_pair_forces(Particles& particles, NeighbourList& neighbours, const laws::ContactModel& model,
                     double rate_time_scale, double time_step, bool forces_cleared, PairContributions& scratch) {
  laws::with_contact_laws(model, rate_time_scale, [&](const auto& laws) {
    pair_forces(particles, neighbours, laws, time_step, forces_cleared, scratch);
  });
}

void add_cross_shares(Particles& particles, const NeighbourList& neighbours, PairContributions& in,
                      std::uint32_t first, std::uint32_t last) {
  const std::uint32_t* row_start = neighbours.row_start().data();
  CellContactSums* cell_sums = in.sphere_cell_sums.empty() ? nullptr : in.sphere_cell_sums.data();
  const auto begin = std::lower_bound(in.spheres_with_cross_pairs.begin(), in.spheres_with_cross_pairs.end(), first);
  for (auto it = begin; it != in.spheres_with_cross_pairs.end() && *it < last; ++it) {
    const std::uint32_t i = *it;
    Vec3 force = particles.force[i], torque = particles.torque[i];
    for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) {
      const std::uint32_t slot = in.cross_slot[k];
      if (slot == no_cross_slot) continue;
      force -= in.cross_force_on_second[slot];
      torque -= in.cross_lever_moment[slot];
      if (cell_sums != nullptr) cell_sums[i] += in.cross_cell_sums[slot];
    }
    particles.force[i] = force;
    particles.torque[i] = torque;
  }
}

}  // namespace creepdem
