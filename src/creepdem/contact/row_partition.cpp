#include "creepdem/contact/row_partition.hpp"

#include <algorithm>
#include <cmath>

namespace creepdem {
namespace {

// Block boundaries {0, ..., end} from the blocks' shares of `total` work: block b ends at
// `place(its shares so far x total)`, never before the block ahead of it ends.
template <typename Place>
void boundaries_from_shares(const std::vector<double>& share, double total, std::uint32_t end, Place place,
                            std::vector<std::uint32_t>& boundaries) {
  boundaries.assign(1, 0);
  double share_so_far = 0.0;
  for (std::size_t b = 1; b < share.size(); ++b) {
    share_so_far += share[b - 1];
    boundaries.push_back(std::max(boundaries.back(), place(std::min(share_so_far, 1.0) * total)));
  }
  boundaries.push_back(end);
}

// The spheres that each thread finishes after the pair loop (cross pairs' shares, walls,
// closing kick): contiguous ranges of whole wall groups (every group's sum is one thread's),
// sized by `finish_share` (at first, each block's rows' spheres), apart from the rows' blocks:
// their work per sphere differs from the pair loop's, and so do the times that balance them.
void set_finishing_blocks(PairContributions& partition, std::size_t spheres) {
  const std::size_t blocks = partition.block_start.size() - 1;
  if (partition.finish_share.size() != blocks) {
    partition.finish_share.resize(blocks);
    for (std::size_t b = 0; b < blocks; ++b)
      partition.finish_share[b] = static_cast<double>(partition.block_start[b + 1] - partition.block_start[b]) /
                                  static_cast<double>(std::max<std::size_t>(spheres, 1));
  }
  const auto nearest_group_boundary = [&](double target_spheres) {
    const auto groups = static_cast<std::size_t>(std::round(target_spheres / wall_group));
    return static_cast<std::uint32_t>(std::min(groups * wall_group, spheres));
  };
  boundaries_from_shares(partition.finish_share, static_cast<double>(spheres), static_cast<std::uint32_t>(spheres),
                         nearest_group_boundary, partition.finish_start);
}

// Every this many steps on several threads, the blocks' shares of the pairs move towards
// equal times (half way each time: the VM's cores change speed from moment to moment).
constexpr int steps_between_balancing = 200;

// New shares, half way from the old towards equal times: a block's time per unit of work (a
// pair; a sphere finished) predicts its cost. Leaves the shares if some block took no time.
void move_shares_towards_equal_times(const std::vector<double>& work, std::vector<double>& seconds,
                                     std::vector<double>& share) {
  std::vector<double> speed(work.size());  // work per second
  double total_speed = 0.0;
  bool all_timed = true;
  for (std::size_t b = 0; b < work.size(); ++b) {
    all_timed = all_timed && seconds[b] > 0.0 && work[b] > 0.0;
    speed[b] = seconds[b] > 0.0 ? work[b] / seconds[b] : 0.0;
    total_speed += speed[b];
  }
  seconds.assign(seconds.size(), 0.0);
  if (!all_timed || !(total_speed > 0.0)) return;
  for (std::size_t b = 0; b < work.size(); ++b) share[b] = 0.5 * share[b] + 0.5 * speed[b] / total_speed;
}

}  // namespace

// Rows in `blocks` contiguous blocks, each with its share of the pairs (`pair_share`: equal at
// first, then following the blocks' times), and the cross pairs between blocks listed by the
// block of their partners, with a slot each. Spheres numbered in space (generated samples are)
// keep the cross pairs to the blocks' boundaries: a few percent.
void partition_rows(const NeighbourList& neighbours, std::size_t spheres, int blocks, PairContributions& out) {
  const std::vector<std::uint32_t>& row_start = neighbours.row_start();
  const std::uint32_t* partner = neighbours.partner().data();
  const std::size_t pairs = neighbours.pair_count();
  if (out.pair_share.size() != static_cast<std::size_t>(blocks))
    out.pair_share.assign(static_cast<std::size_t>(blocks), 1.0 / blocks);
  const auto row_reaching = [&](double target_pairs) {  // the first row starting at or past it
    const auto target = static_cast<std::uint32_t>(target_pairs);
    const auto row = std::lower_bound(row_start.begin(), row_start.begin() + static_cast<std::ptrdiff_t>(spheres), target);
    return static_cast<std::uint32_t>(row - row_start.begin());
  };
  boundaries_from_shares(out.pair_share, static_cast<double>(pairs), static_cast<std::uint32_t>(spheres), row_reaching,
                         out.block_start);
  const std::size_t block_count = out.block_start.size() - 1;
  std::vector<std::uint32_t> block_of(spheres);
  for (std::size_t b = 0; b < block_count; ++b)
    std::fill(block_of.begin() + out.block_start[b], block_of.begin() + out.block_start[b + 1],
              static_cast<std::uint32_t>(b));
  // Cross pairs counted by their partners' block, then listed in ascending pair order.
  out.cross_start.assign(block_count + 1, 0);
  const auto crosses = [&](std::uint32_t i, std::uint32_t k) { return block_of[partner[k]] != block_of[i]; };
  for (std::uint32_t i = 0; i < spheres; ++i)
    for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k)
      if (crosses(i, k)) ++out.cross_start[block_of[partner[k]] + 1];
  for (std::size_t b = 0; b < block_count; ++b) out.cross_start[b + 1] += out.cross_start[b];
  const std::uint32_t slots = out.cross_start.back();
  out.cross_pair.resize(slots);
  out.cross_ghost.resize(slots);
  out.cross_slot.assign(slots == 0 ? 0 : pairs, no_cross_slot);
  out.spheres_with_cross_pairs.clear();
  std::vector<std::uint32_t> fill(out.cross_start.begin(), out.cross_start.end() - 1);
  for (std::uint32_t i = 0; i < spheres; ++i) {
    const std::size_t listed_before = out.spheres_with_cross_pairs.size();
    for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k)
      if (crosses(i, k)) {
        const std::uint32_t slot = fill[block_of[partner[k]]]++;
        out.cross_pair[slot] = k;
        out.cross_slot[k] = slot;
        if (out.spheres_with_cross_pairs.size() == listed_before) out.spheres_with_cross_pairs.push_back(i);
        out.cross_ghost[slot] = static_cast<std::uint32_t>(out.spheres_with_cross_pairs.size() - 1);
      }
  }
  const std::size_t ghosts = out.spheres_with_cross_pairs.size();
  out.ghost_position.resize(ghosts);
  out.ghost_velocity.resize(ghosts);
  out.ghost_spin.resize(ghosts);
  out.ghost_radius.resize(ghosts);
  out.cross_force_on_second.assign(slots, Vec3{});
  out.cross_lever_moment.assign(slots, Vec3{});
  set_finishing_blocks(out, spheres);
  out.block_seconds.assign(static_cast<std::size_t>(blocks) > 1 ? static_cast<std::size_t>(blocks) : 0, 0.0);
  if (out.phase_seconds.size() != block_count) out.phase_seconds.assign(block_count, BlockPhaseSeconds{});
  out.finish_seconds.assign(out.block_seconds.size(), 0.0);
  out.steps_timed = 0;
  out.partitioned_list = neighbours.build_count();
  out.partitioned_spheres = spheres;
  out.partitioned_pairs = pairs;
}

// The pair loop's and the finishing's shares, each from its own measured times, every
// steps_between_balancing steps (the two are separated by a barrier, so each must be even).
bool rebalance_blocks(const NeighbourList& neighbours, PairContributions& scratch) {
  const std::size_t blocks = scratch.block_seconds.size();
  if (blocks < 2 || ++scratch.steps_timed < steps_between_balancing) return false;
  const std::uint32_t* row_start = neighbours.row_start().data();
  std::vector<double> pairs(blocks), spheres(blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    pairs[b] = row_start[scratch.block_start[b + 1]] - row_start[scratch.block_start[b]];
    spheres[b] = scratch.finish_start[b + 1] - scratch.finish_start[b];
  }
  move_shares_towards_equal_times(pairs, scratch.block_seconds, scratch.pair_share);
  move_shares_towards_equal_times(spheres, scratch.finish_seconds, scratch.finish_share);
  scratch.steps_timed = 0;
  return true;
}

}  // namespace creepdem
