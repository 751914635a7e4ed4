#include "creepdem/contact/forces.hpp"

#include <algorithm>

#include "creepdem/contact/pair_sweep.hpp"
#include "creepdem/contact/row_partition.hpp"
#include "creepdem/contact/wall_forces.hpp"
#include "creepdem/platform/parallel.hpp"
#include "creepdem/platform/wall_clock.hpp"

namespace creepdem {
namespace {

// The groups of spheres in [first, last) (whole groups: the finishing's ranges are), each
// group's stress sums over its spheres in order.
void sum_cell_groups(PairContributions& out, std::uint32_t first, std::uint32_t last) {
  for (std::uint32_t begin = first; begin < last; begin += wall_group) {
    const std::uint32_t end = std::min<std::uint32_t>(begin + wall_group, last);
    CellContactSums group;
    for (std::uint32_t i = begin; i < end; ++i) group += out.sphere_cell_sums[i];
    out.group_cell_sums[begin / wall_group] = group;
  }
}

}  // namespace

void copy_ghosts(const Particles& particles, PairContributions& out, std::uint32_t first, std::uint32_t last) {
  const std::vector<std::uint32_t>& spheres = out.spheres_with_cross_pairs;
  const auto begin = std::lower_bound(spheres.begin(), spheres.end(), first);
  for (auto it = begin; it != spheres.end() && *it < last; ++it) {
    const auto g = static_cast<std::size_t>(it - spheres.begin());
    const std::uint32_t i = *it;
    out.ghost_position[g] = particles.position[i];
    out.ghost_velocity[g] = particles.velocity[i];
    out.ghost_spin[g] = particles.angular_velocity[i];
    out.ghost_radius[g] = particles.radius[i];
  }
}

void begin_contact_forces(const Particles& particles, const NeighbourList& neighbours, Walls& walls, int blocks,
                          PairContributions& scratch) {
  const std::size_t spheres = particles.size();
  if (rebalance_blocks(neighbours, scratch) || scratch.partitioned_list != neighbours.build_count() ||
      scratch.partitioned_spheres != spheres || scratch.partitioned_pairs != neighbours.pair_count() ||
      scratch.block_start.size() != static_cast<std::size_t>(blocks) + 1) {
    partition_rows(neighbours, spheres, blocks, scratch);
    copy_ghosts(particles, scratch, 0, static_cast<std::uint32_t>(spheres));
  }
  walls.loads.clear();
  if (neighbours.cell().periodic()) {
    scratch.sphere_cell_sums.resize(spheres);
    scratch.cross_cell_sums.resize(scratch.cross_pair.size());
    scratch.group_cell_sums.resize((spheres + wall_group - 1) / wall_group);
  } else {
    std::vector<CellContactSums>().swap(scratch.sphere_cell_sums);
    std::vector<CellContactSums>().swap(scratch.cross_cell_sums);
    std::vector<CellContactSums>().swap(scratch.group_cell_sums);
  }
  if (walls.enabled) {
    const std::size_t groups = wall_count * ((spheres + wall_group - 1) / wall_group);
    scratch.wall_group_loads.resize(groups);
  }
}

void contact_forces_in_team(Particles& particles, NeighbourList& neighbours, Walls& walls,
                            WallNeighbours& near_walls, const laws::ContactModel& model, double rate_time_scale,
                            double time_step, PairContributions& scratch, const StepClosing* closing,
                            bool forces_cleared) {
  all_pair_forces(particles, neighbours, model, rate_time_scale, time_step, forces_cleared, scratch);  // ends in a barrier
  // Then each thread finishes its spheres, with no barrier between: the cross pairs' shares,
  // then every sphere's walls (a sphere takes its walls after its pairs), then the closing.
  const auto blocks = static_cast<std::int64_t>(scratch.finish_start.size()) - 1;
  bool moved_too_far = false;
#pragma omp for schedule(static, 1) nowait
  for (std::int64_t block = 0; block < blocks; ++block) {
    const double block_began = wall_seconds();
    const std::uint32_t first = scratch.finish_start[static_cast<std::size_t>(block)];
    const std::uint32_t last = scratch.finish_start[static_cast<std::size_t>(block) + 1];
    add_cross_shares(particles, neighbours, scratch, first, last);
    if (!scratch.group_cell_sums.empty()) sum_cell_groups(scratch, first, last);
    if (walls.enabled)
      sphere_wall_forces(particles, walls, near_walls, model, rate_time_scale, time_step, first, last, scratch);
    if (closing != nullptr)
      for (std::uint32_t begin = first; begin < last; begin += closing_chunk) {
        const std::uint32_t end = std::min(begin + closing_chunk, last);
        moved_too_far = close_step(particles, begin, end, *closing) || moved_too_far;
        // The next step opened: the cross pairs' copies of the spheres just moved, in cache.
        if (closing->next_reference != nullptr) copy_ghosts(particles, scratch, begin, end);
      }
    const double block_seconds = wall_seconds() - block_began;
    scratch.phase_seconds[static_cast<std::size_t>(block)].finishing += block_seconds;
    if (blocks > 1) scratch.finish_seconds[static_cast<std::size_t>(block)] += block_seconds;
  }
  if (moved_too_far) {
#pragma omp atomic write
    *closing->next_moved_too_far = 1;
  }
}

std::vector<BlockPhaseSeconds> phase_seconds_since(const std::vector<BlockPhaseSeconds>& before,
                                                   const std::vector<BlockPhaseSeconds>& now) {
  if (before.size() != now.size()) return {};
  std::vector<BlockPhaseSeconds> spent(now.size());
  for (std::size_t b = 0; b < now.size(); ++b)
    spent[b] = {now[b].pair_loop - before[b].pair_loop, now[b].cross_pairs - before[b].cross_pairs,
                now[b].finishing - before[b].finishing};
  return spent;
}

void finish_wall_loads(Walls& walls, PairContributions& scratch) {
  if (walls.enabled) sum_wall_groups(scratch, walls.loads);
  if (!scratch.group_cell_sums.empty()) {
    CellContactSums sums;
    for (const CellContactSums& group : scratch.group_cell_sums) sums += group;
    set_cell_loads(walls, sums);
    scratch.cell_totals = sums;
  }
}

void keep_histories_for(const laws::ContactModel& model, NeighbourList& neighbours, WallNeighbours& near_walls) {
  const bool rolls = laws::rolls(model);
  neighbours.keep_rolling_moments(rolls);
  near_walls.keep_rolling_moments(rolls);
}

void compute_contact_forces(Particles& particles, NeighbourList& neighbours, Walls& walls,
                            WallNeighbours& near_walls, const laws::ContactModel& model, double rate_time_scale,
                            double time_step, PairContributions& scratch) {
  keep_histories_for(model, neighbours, near_walls);
  const int team = thread_team_size(static_cast<std::int64_t>(particles.size()));
  begin_contact_forces(particles, neighbours, walls, team, scratch);
  // Called between steps, after whatever the caller changed: the copies afresh, rows shared anew or not.
  copy_ghosts(particles, scratch, 0, static_cast<std::uint32_t>(particles.size()));
#pragma omp parallel num_threads(team) if (team > 1)
  contact_forces_in_team(particles, neighbours, walls, near_walls, model, rate_time_scale, time_step, scratch, nullptr,
                         false);
  finish_wall_loads(walls, scratch);
}

}  // namespace creepdem
