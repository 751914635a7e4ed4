#include "creepdem/contact/neighbour_list.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <utility>

#include "creepdem/contact/history_carry.hpp"
#include "creepdem/geometry/sphere_pair.hpp"
#include "creepdem/platform/memory.hpp"
#include "creepdem/platform/parallel.hpp"

namespace creepdem {

std::size_t NeighbourList::memory_bytes() const {
  return capacity_bytes(row_start_) + capacity_bytes(partner_) + capacity_bytes(first_) + capacity_bytes(state_) +
         capacity_bytes(rolling_) + capacity_bytes(reference_position_) +
         capacity_bytes(reference_radius_) + capacity_bytes(cell_start_) + capacity_bytes(cell_members_) +
         capacity_bytes(cell_of_) + capacity_bytes(new_row_start_) + capacity_bytes(new_partner_) +
         capacity_bytes(new_state_);
}

bool NeighbourList::needs_rebuild(const Particles& particles) const {
  const std::size_t n = particles.size();
  if (!has_reference(n) || cell_moved()) return true;
  const ListReference rule = reference();
  int exceeded = 0;  // a logical OR: the same answer in any order
#pragma omp parallel for schedule(static) reduction(| : exceeded) if (n >= min_parallel_spheres)
  for (std::int64_t s = 0; s < static_cast<std::int64_t>(n); ++s) {
    const auto i = static_cast<std::size_t>(s);
    exceeded |= rule.broken_by(i, particles.position[i], particles.radius[i]) ? 1 : 0;
  }
  return exceeded != 0;
}

void NeighbourList::keep_rolling_moments(bool keep) {
  if (keep == keep_rolling_ && (!keep || rolling_.size() == state_.size())) return;
  keep_rolling_ = keep;
  if (keep)
    rolling_.assign(state_.size(), Vec3{});
  else
    std::vector<Vec3>().swap(rolling_);
}

void NeighbourList::build_first(std::size_t n) {
  first_.resize(partner_.size());
  for (std::uint32_t i = 0; i < n; ++i) std::fill(first_.begin() + row_start_[i], first_.begin() + row_start_[i + 1], i);
}

namespace {

struct Grid {
  Vec3 origin;
  Vec3 cell_size;  // no smaller than the cut-off on every axis
  int cells[3];
  bool wraps[3];   // periodic along this axis: the cells' rows close on themselves

  int cell_coordinate(double value, int axis) const {
    const int c = static_cast<int>(std::floor((value - origin[axis]) / cell_size[axis]));
    return std::clamp(c, 0, cells[axis] - 1);
  }

  // The cells next to c along `axis` (c itself among them), each once: `out` holds up to 3.
  int neighbours_of(int c, int axis, int* out) const {
    int count = 0;
    const int n = cells[axis];
    for (int d = -1; d <= 1; ++d) {
      int k = c + d;
      if (wraps[axis]) k = (k + n) % n;
      else if (k < 0 || k >= n) continue;
      bool seen = false;
      for (int m = 0; m < count; ++m) seen = seen || out[m] == k;
      if (!seen) out[count++] = k;
    }
    return count;
  }
};

// Cells no smaller than the cut-off, at most 64 a sphere (or 65,536): spheres scattered by a
// blow-up then share larger cells instead of exhausting memory. A periodic axis is cut into
// whole cells of its period, the positions taken in the cell.
Grid make_grid(const Particles& particles, const PeriodicCell& periodic, double cut_off) {
  Vec3 lo = particles.position[0], hi = particles.position[0];
  for (const Vec3& p : particles.position)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  // A periodic axis spans the cell; binned in its own frame, a tilted cell's x cells are as wide
  // as the cut-off across its sheared faces.
  const Vec3 widths = periodic.widths();
  for (int a = 0; a < 3; ++a)
    if (periodic.period[a] > 0.0) {
      lo[a] = periodic.origin[a];
      hi[a] = periodic.origin[a] + periodic.period[a];
    }
  const double budget = std::max(64.0 * static_cast<double>(particles.size()), 65536.0);
  Grid grid{lo, {cut_off, cut_off, cut_off}, {1, 1, 1}, {false, false, false}};
  double per_axis[3];
  for (int a = 0; a < 3; ++a) {
    const double span = hi[a] - lo[a];  // NaN or infinite after a blow-up: one cell
    const double width = periodic.period[a] > 0.0 ? widths[a] : span;
    per_axis[a] = width >= cut_off && std::isfinite(width) ? std::min(std::floor(width / cut_off), budget) : 1.0;
  }
  const double shrink = std::cbrt(std::max(per_axis[0] * per_axis[1] * per_axis[2] / budget, 1.0));
  for (int a = 0; a < 3; ++a) {
    const double cells = std::max(std::floor(per_axis[a] / shrink), 1.0);
    grid.cells[a] = static_cast<int>(cells);
    grid.wraps[a] = periodic.period[a] > 0.0;
    if (cells < per_axis[a] || grid.wraps[a]) grid.cell_size[a] = (hi[a] - lo[a]) / cells;
  }
  return grid;
}

}  // namespace

void NeighbourList::build(const Particles& particles) {
  const std::size_t n = particles.size();
  new_row_start_.assign(n + 1, 0);
  new_partner_.clear();
  if (n > 0) {
    const double max_radius = *std::max_element(particles.radius.begin(), particles.radius.end());
    const double cut_off = 2.0 * max_radius + skin_;
    reach_ = cut_off;
    const Vec3 widths = cell_.widths();
    for (int a = 0; a < 3; ++a)
      if (cell_.period[a] > 0.0 && !(widths[a] > 2.0 * cut_off))
        throw std::runtime_error(fmt::format(
            "the periodic cell is {:.4g} m wide across its faces normal to {}, not more than twice the neighbour "
            "reach 2 r_max + skin = {:.4g} m: a sphere would touch two images of another; use a larger cell (more "
            "spheres) or a smaller integration.neighbour_skin",
            widths[a], "xyz"[a], cut_off));
    const Grid grid = make_grid(particles, cell_, cut_off);
    const int cell_count = grid.cells[0] * grid.cells[1] * grid.cells[2];
    auto cell_index = [&](int cx, int cy, int cz) { return (cz * grid.cells[1] + cy) * grid.cells[0] + cx; };

    // Counting sort of spheres into cells.
    cell_of_.resize(n);
    cell_start_.assign(static_cast<std::size_t>(cell_count) + 1, 0);
    // In a periodic cell each sphere is binned where its image in the cell lies.
    const auto binned = [&](std::size_t i) { return cell_.unsheared(cell_.wrapped(particles.position[i])); };
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 p = binned(i);
      cell_of_[i] = static_cast<std::uint32_t>(
          cell_index(grid.cell_coordinate(p.x, 0), grid.cell_coordinate(p.y, 1), grid.cell_coordinate(p.z, 2)));
      ++cell_start_[cell_of_[i] + 1];
    }
    for (int c = 0; c < cell_count; ++c) cell_start_[c + 1] += cell_start_[c];
    cell_members_.resize(n);
    {
      std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
      for (std::size_t i = 0; i < n; ++i) cell_members_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    }

    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& pi = particles.position[i];
      const Vec3 binned_i = binned(i);
      const double ri = particles.radius[i];
      int near[3][3], near_count[3];
      for (int a = 0; a < 3; ++a) near_count[a] = grid.neighbours_of(grid.cell_coordinate(binned_i[a], a), a, near[a]);
      const std::size_t row_begin = new_partner_.size();
      for (int nz = 0; nz < near_count[2]; ++nz)
        for (int ny = 0; ny < near_count[1]; ++ny)
          for (int nx = 0; nx < near_count[0]; ++nx) {
            const int c = cell_index(near[0][nx], near[1][ny], near[2][nz]);
            for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
              const std::uint32_t j = cell_members_[k];
              if (j <= i) continue;
              const double reach = ri + particles.radius[j] + skin_;
              if (within_reach(norm_squared(cell_.nearest(particles.position[j] - pi)), reach))
                new_partner_.push_back(j);
            }
          }
      // Sorted rows make the list independent of cell order and let history merge in one pass.
      std::sort(new_partner_.begin() + static_cast<std::ptrdiff_t>(row_begin), new_partner_.end());
      new_row_start_[i + 1] = static_cast<std::uint32_t>(new_partner_.size());
    }
  }

  // Carry history over, row by row: both old and new rows are sorted.
  new_state_.assign(new_partner_.size(), ContactState{});
  std::vector<Vec3> new_rolling(keep_rolling_ ? new_partner_.size() : 0);
  const bool carry_rolling = keep_rolling_ && rolling_.size() == state_.size();
  if (row_start_.size() == n + 1) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t old_begin = row_start_[i], old_count = row_start_[i + 1] - row_start_[i];
      const std::size_t begin = new_row_start_[i], count = new_row_start_[i + 1] - new_row_start_[i];
      const auto old_keys = std::span(std::as_const(partner_)).subspan(old_begin, old_count);
      const auto keys = std::span(std::as_const(new_partner_)).subspan(begin, count);
      carry_histories(old_keys, std::span(std::as_const(state_)).subspan(old_begin, old_count), keys,
                      std::span(new_state_).subspan(begin, count));
      if (carry_rolling)
        carry_histories(old_keys, std::span(std::as_const(rolling_)).subspan(old_begin, old_count), keys,
                        std::span(new_rolling).subspan(begin, count));
    }
  }
  row_start_.swap(new_row_start_);
  partner_.swap(new_partner_);
  state_.swap(new_state_);
  rolling_.swap(new_rolling);
  // The old history (48 bytes a pair) is not kept between builds: it would be a fifth of the
  // memory per sphere. Allocating it at the next build costs little beside the build.
  std::vector<ContactState>().swap(new_state_);
  build_first(n);
  reference_position_ = particles.position;
  reference_radius_ = particles.radius;
  built_period_ = cell_.period;
  built_tilt_ = cell_.tilt;
  ++build_count_;
}

}  // namespace creepdem
