#pragma once
// Verlet neighbour list (half list, i < j) built from a cell grid, with the per-pair
// contact history stored contiguously beside it. History survives rebuilds. In a periodic
// cell a pair is its two spheres' nearest images (the cell at least twice the reach long).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "creepdem/geometry/periodic_cell.hpp"
#include "creepdem/laws/contact_state.hpp"
#include "creepdem/particles/list_reference.hpp"
#include "creepdem/particles/particles.hpp"

namespace creepdem {

class NeighbourList {
 public:
  explicit NeighbourList(double skin = 0.0) : skin_(skin) {}

  double skin() const { return skin_; }
  void set_skin(double skin) { skin_ = skin; reference_position_.clear(); }

  // True once some sphere has moved, or grown, by more than half the skin since the last
  // build: only then can a pair outside the list have come into contact.
  bool needs_rebuild(const Particles& particles) const;

  // The positions and radii of the last build, for `sphere_count` spheres: false before the
  // first build and after a change of skin or of the number of spheres.
  bool has_reference(std::size_t sphere_count) const { return reference_position_.size() == sphere_count; }
  // The rule: a pair across the cell's faces also closes by the change of the cell's lengths
  // since the build, which the spheres' half skins give up.
  ListReference reference() const {
    return {reference_position_.data(), reference_radius_.data(), 0.5 * (skin_ - period_change())};
  }

  // The periodic cell the branches are taken in (PeriodicCell{} for walls): set before each
  // force evaluation, as the cell deforms.
  void set_cell(const PeriodicCell& cell) { cell_ = cell; }
  const PeriodicCell& cell() const { return cell_; }
  // |L - L_built| + |tilt - tilt_built| (m): how far the cell's edges have moved since the build.
  double period_change() const {
    return norm(cell_.period - built_period_) +
           std::abs(nearest_image(cell_.tilt - built_tilt_, cell_.period.x, cell_.inverse_period.x));
  }
  // 2 r_max + skin of the last build (m): a periodic cell must stay more than twice as long.
  double reach() const { return reach_; }
  // True once the cell has changed by half the skin: the spheres' rule would then leave them
  // less than a quarter of it.
  bool cell_moved() const { return period_change() > 0.5 * skin_; }

  // Rebuilds the list from a cell grid in O(N) and carries each surviving pair's history over.
  void build(const Particles& particles);


  std::size_t pair_count() const { return partner_.size(); }
  std::size_t memory_bytes() const;
  long build_count() const { return build_count_; }

  // Row i holds the partners j > i of sphere i, sorted, at [row_start[i], row_start[i+1]).
  const std::vector<std::uint32_t>& row_start() const { return row_start_; }
  const std::vector<std::uint32_t>& partner() const { return partner_; }
  // Pair k's first sphere, the row it is in: the pair loop runs over pairs without nesting a
  // loop over each row's few pairs, whose ends the branch predictor cannot foresee.
  const std::vector<std::uint32_t>& first() const { return first_; }
  std::vector<ContactState>& state() { return state_; }
  const std::vector<ContactState>& state() const { return state_; }
  // Per pair, the rolling law's moment on the first sphere (N m), carried over rebuilds as the
  // histories are; empty unless keep_rolling_moments(true).
  std::vector<Vec3>& rolling_moment() { return rolling_; }
  const std::vector<Vec3>& rolling_moment() const { return rolling_; }
  // Starts (zero for every listed pair) or drops the rolling moments; nothing if already so.
  void keep_rolling_moments(bool keep);

 private:
  void build_first(std::size_t sphere_count);

  double skin_;
  long build_count_ = 0;
  std::vector<std::uint32_t> row_start_;
  std::vector<std::uint32_t> partner_;
  std::vector<std::uint32_t> first_;
  std::vector<ContactState> state_;
  std::vector<Vec3> rolling_;
  bool keep_rolling_ = false;
  std::vector<Vec3> reference_position_;
  std::vector<double> reference_radius_;
  PeriodicCell cell_;
  Vec3 built_period_;
  double built_tilt_ = 0.0;
  double reach_ = 0.0;
  // Scratch reused between builds.
  std::vector<std::uint32_t> cell_start_, cell_members_, cell_of_;
  std::vector<std::uint32_t> new_row_start_, new_partner_;
  std::vector<ContactState> new_state_;
};

}  // namespace creepdem
