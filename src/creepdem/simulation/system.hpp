#pragma once
// The DEM system: spheres, walls or a periodic cell, contacts and the clock, advanced one step
// at a time.
#include "creepdem/contact/forces.hpp"
#include "creepdem/contact/neighbour_list.hpp"
#include "creepdem/contact/wall_neighbours.hpp"
#include "creepdem/geometry/periodic_cell.hpp"
#include "creepdem/laws/registry.hpp"
#include "creepdem/particles/particles.hpp"
#include "creepdem/walls/walls.hpp"

namespace creepdem {

struct System {
  Particles particles;
  Walls walls;
  // The boundary: six walls, or (periodic) a triply periodic cell that is walls.box, its faces
  // moving as the walls' controls move them, the spheres' velocities relative to its affine
  // field, its stress the contacts' Love-Weber stress set as the walls' loads
  // (walls/periodic_loads.hpp); walls.enabled is false then (no sphere meets a wall).
  bool periodic = false;
  // Simple shear of a periodic cell: the x offset of its image across the z faces (m, the
  // edge (tilt, 0, Lz), counted from the untilted cell, unreduced) and its rate, set per step
  // by the stage's shear control as the walls' velocities are.
  double tilt = 0.0;
  double tilt_velocity = 0.0;  // m/s
  laws::ContactModel model;  // the contact laws and their parameters: the material, never accelerated
  // The running stage's creep acceleration of the rate-process contacts (stage.rate_time_scale,
  // laws/registry.hpp); 1 outside accelerated stages.
  double rate_time_scale = 1.0;
  NeighbourList neighbours;
  WallNeighbours near_walls;  // per wall, the spheres within a skin of it, and their histories
  PairContributions pair_scratch;  // per-pair force workspace, reused every step
  double time_step = 0.0;  // s
  double damping = 0.7;    // local damping coefficient alpha
  double time = 0.0;       // s, simulated
  long step_count = 0;

  // Builds the neighbour list and evaluates the forces of the initial state; call once
  // after setting up particles and walls, and again after changing them by hand.
  void prepare();

  // Advances one time step. Wall velocities must already be set for this step.
  void step();

  // Advances one time step and opens the next: each sphere's closing half kick, then the next
  // step's half kick and drift, in one pass while its data are in cache (at large sizes, the
  // opening otherwise streams every sphere from memory once more), and its force cleared for
  // the next sums. The same operations in the same order as step() then step(): the same
  // bits. Until step() or step_opening_next() follows, the spheres are half a step ahead of
  // `time`: set the walls' velocities, nothing else, and read no sphere (measure() refuses).
  // The time step must stay the same (the next step throws std::logic_error otherwise).
  void step_opening_next();

  // True between step_opening_next() and the step that follows it.
  bool spheres_ahead() const { return next_step_opened_; }

  // Rebuilds the neighbour list and the spheres near walls when motion since their last
  // build requires it.
  void update_neighbours();

  // Rebuilds both lists if `spheres_moved_too_far` or a wall has moved past their rule.
  void rebuild_lists(bool spheres_moved_too_far);
  // Builds both lists now (they rest on the same rule, so they are built together).
  void build_lists();

  // The periodic cell as it stands, its faces at the walls' velocities, its tilt changing at
  // tilt_velocity; PeriodicCell{} (no images, no affine field) with walls.
  PeriodicCell cell() const;

  // The periodic cell's shear stress tau = -sigma_xz (Pa; sigma compression positive: tau
  // resists a growing tilt) and the affine estimate of d tau / d gamma (Pa), from the contacts'
  // sums of the last force evaluation; 0 with walls.
  double shear_stress() const;
  double shear_stiffness() const;

  // The largest stiffness any contact can have (N/m), which limits the time step.
  double max_stiffness() const;

  // Bytes held by the per-sphere and per-pair arrays (capacities), for memory per sphere.
  std::size_t memory_bytes() const;

 private:
  void advance(bool open_next);
  // The walls have moved past the lists' rule, or the periodic cell has changed past it.
  bool boundary_moved() const;
  // Throws std::runtime_error if the periodic cell has become too short for its images.
  void check_cell_length() const;

  bool next_step_opened_ = false;  // the last step kicked and drifted the spheres into this one
  int next_moved_too_far_ = 0;     // ... and some sphere broke the list's rule doing so
  double opened_time_step_ = 0.0;  // s, the time step it drifted them over
};

}  // namespace creepdem
