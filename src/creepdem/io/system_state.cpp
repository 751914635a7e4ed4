#include "creepdem/io/system_state.hpp"

#include <algorithm>
#include <optional>
#include <span>
#include <stdexcept>

namespace creepdem {
namespace {

static_assert(io::BinaryRecord<Walls> && io::BinaryRecord<laws::RateProcessInputs> && io::BinaryRecord<ContactState>);

// A history worth keeping: a contact that has touched since it was last apart.
bool has_history(const ContactState& s) { return !(s == ContactState{}); }

void write_particles(io::BinaryWriter& out, const Particles& p) {
  out.vector(p.position);
  out.vector(p.velocity);
  out.vector(p.angular_velocity);
  out.vector(p.force);
  out.vector(p.torque);
  out.vector(p.radius);
  out.vector(p.mass);
  out.vector(p.inverse_mass);
  out.vector(p.inverse_inertia);
}

Particles read_particles(io::BinaryReader& in) {
  Particles p;
  p.position = in.vector<Vec3>("sphere positions");
  p.velocity = in.vector<Vec3>("sphere velocities");
  p.angular_velocity = in.vector<Vec3>("sphere spins");
  p.force = in.vector<Vec3>("sphere forces");
  p.torque = in.vector<Vec3>("sphere torques");
  p.radius = in.vector<double>("sphere radii");
  p.mass = in.vector<double>("sphere masses");
  p.inverse_mass = in.vector<double>("sphere inverse masses");
  p.inverse_inertia = in.vector<double>("sphere inverse inertias");
  const std::size_t n = p.position.size();
  for (std::size_t size : {p.velocity.size(), p.angular_velocity.size(), p.force.size(), p.torque.size(),
                           p.radius.size(), p.mass.size(), p.inverse_mass.size(), p.inverse_inertia.size()})
    if (size != n)
      throw std::runtime_error(fmt::format("checkpoint '{}': sphere arrays of {} and {} entries", in.source(), n, size));
  return p;
}

// Where `key` lies in a sorted list (a row's partners, a wall's spheres), if it is there.
std::optional<std::size_t> slot_in(std::span<const std::uint32_t> sorted, std::uint32_t key) {
  const auto found = std::lower_bound(sorted.begin(), sorted.end(), key);
  if (found == sorted.end() || *found != key) return std::nullopt;
  return static_cast<std::size_t>(found - sorted.begin());
}

// Where pair (i, j) lies in the neighbour list, if it is listed.
std::optional<std::size_t> pair_slot(const NeighbourList& list, std::uint32_t i, std::uint32_t j) {
  const auto& row_start = list.row_start();
  if (i + 1 >= row_start.size()) return std::nullopt;
  const std::size_t begin = row_start[i];
  const auto slot = slot_in(std::span(list.partner()).subspan(begin, row_start[i + 1] - begin), j);
  return slot ? std::optional<std::size_t>(begin + *slot) : std::nullopt;
}

// Pair histories by their spheres (first, partner): the list they lay in is not saved.
void write_pair_histories(io::BinaryWriter& out, const NeighbourList& list) {
  std::vector<std::uint32_t> first, partner;
  std::vector<ContactState> state;
  for (std::size_t k = 0; k < list.pair_count(); ++k) {
    if (!has_history(list.state()[k])) continue;
    first.push_back(list.first()[k]);
    partner.push_back(list.partner()[k]);
    state.push_back(list.state()[k]);
  }
  out.vector(first);
  out.vector(partner);
  out.vector(state);
}

void read_pair_histories(io::BinaryReader& in, NeighbourList& list) {
  const auto first = in.vector<std::uint32_t>("pair histories' first spheres");
  const auto partner = in.vector<std::uint32_t>("pair histories' partners");
  const auto state = in.vector<ContactState>("pair histories");
  if (first.size() != partner.size() || first.size() != state.size())
    throw std::runtime_error(fmt::format("checkpoint '{}': pair histories of unequal lengths", in.source()));
  for (std::size_t n = 0; n < first.size(); ++n) {
    // A contact with a history touched at its last step, so it is within the list's reach.
    const auto k = pair_slot(list, first[n], partner[n]);
    if (!k)
      throw std::runtime_error(fmt::format("checkpoint '{}': spheres {} and {} have a contact history but are not "
                                           "neighbours", in.source(), first[n], partner[n]));
    list.state()[*k] = state[n];
  }
}

void write_wall_histories(io::BinaryWriter& out, const WallNeighbours& near_walls) {
  for (int wall = 0; wall < wall_count; ++wall) {
    std::vector<std::uint32_t> sphere;
    std::vector<ContactState> state;
    for (std::size_t n = 0; n < near_walls.spheres_near(wall).size(); ++n) {
      if (!has_history(near_walls.states_near(wall)[n])) continue;
      sphere.push_back(near_walls.spheres_near(wall)[n]);
      state.push_back(near_walls.states_near(wall)[n]);
    }
    out.vector(sphere);
    out.vector(state);
  }
}

void read_wall_histories(io::BinaryReader& in, WallNeighbours& near_walls) {
  for (int wall = 0; wall < wall_count; ++wall) {
    const auto sphere = in.vector<std::uint32_t>("wall histories' spheres");
    const auto state = in.vector<ContactState>("wall histories");
    if (sphere.size() != state.size())
      throw std::runtime_error(fmt::format("checkpoint '{}': wall histories of unequal lengths", in.source()));
    for (std::size_t n = 0; n < sphere.size(); ++n) {
      const auto slot = slot_in(near_walls.spheres_near(wall), sphere[n]);
      if (!slot)
        throw std::runtime_error(fmt::format("checkpoint '{}': sphere {} has a history with wall {} but is not near it",
                                             in.source(), sphere[n], wall));
      near_walls.states_near(wall)[*slot] = state[n];
    }
  }
}

// The rolling moments that are not zero, by their spheres (pairs) and by sphere (each wall).
void write_rolling_moments(io::BinaryWriter& out, const System& system) {
  const NeighbourList& list = system.neighbours;
  std::vector<std::uint32_t> first, partner;
  std::vector<Vec3> moment;
  for (std::size_t k = 0; k < list.rolling_moment().size(); ++k) {
    if (list.rolling_moment()[k] == Vec3{}) continue;
    first.push_back(list.first()[k]);
    partner.push_back(list.partner()[k]);
    moment.push_back(list.rolling_moment()[k]);
  }
  out.vector(first);
  out.vector(partner);
  out.vector(moment);
  for (int wall = 0; wall < wall_count; ++wall) {
    std::vector<std::uint32_t> sphere;
    std::vector<Vec3> on_sphere;
    const std::vector<Vec3>& moments = system.near_walls.rolling_near(wall);
    for (std::size_t n = 0; n < moments.size(); ++n) {
      if (moments[n] == Vec3{}) continue;
      sphere.push_back(system.near_walls.spheres_near(wall)[n]);
      on_sphere.push_back(moments[n]);
    }
    out.vector(sphere);
    out.vector(on_sphere);
  }
}

void read_rolling_moments(io::BinaryReader& in, System& system) {
  const auto first = in.vector<std::uint32_t>("rolling moments' first spheres");
  const auto partner = in.vector<std::uint32_t>("rolling moments' partners");
  const auto moment = in.vector<Vec3>("rolling moments");
  if (first.size() != partner.size() || first.size() != moment.size())
    throw std::runtime_error(fmt::format("checkpoint '{}': rolling moments of unequal lengths", in.source()));
  NeighbourList& list = system.neighbours;
  if (!first.empty() && list.rolling_moment().size() != list.pair_count())
    throw std::runtime_error(fmt::format("checkpoint '{}' holds rolling moments, but the scenario has no rolling law "
                                         "(contact.rolling_law): resume with the scenario the run began with",
                                         in.source()));
  for (std::size_t n = 0; n < first.size(); ++n) {
    const auto k = pair_slot(list, first[n], partner[n]);
    if (!k)
      throw std::runtime_error(fmt::format("checkpoint '{}': spheres {} and {} have a rolling moment but are not "
                                           "neighbours", in.source(), first[n], partner[n]));
    list.rolling_moment()[*k] = moment[n];
  }
  for (int wall = 0; wall < wall_count; ++wall) {
    const auto sphere = in.vector<std::uint32_t>("wall rolling moments' spheres");
    const auto on_sphere = in.vector<Vec3>("wall rolling moments");
    if (sphere.size() != on_sphere.size())
      throw std::runtime_error(fmt::format("checkpoint '{}': wall rolling moments of unequal lengths", in.source()));
    std::vector<Vec3>& moments = system.near_walls.rolling_near(wall);
    const auto& near = system.near_walls.spheres_near(wall);
    if (!sphere.empty() && moments.size() != near.size())
      throw std::runtime_error(fmt::format("checkpoint '{}' holds rolling moments at walls, but the scenario has no "
                                           "rolling law (contact.rolling_law)", in.source()));
    for (std::size_t n = 0; n < sphere.size(); ++n) {
      const auto slot = slot_in(near, sphere[n]);
      if (!slot)
        throw std::runtime_error(fmt::format("checkpoint '{}': sphere {} has a rolling moment with wall {} but is not "
                                             "near it", in.source(), sphere[n], wall));
      moments[*slot] = on_sphere[n];
    }
  }
}

}  // namespace

void write_system_state(io::BinaryWriter& out, const System& system) {
  if (system.spheres_ahead()) throw std::logic_error("write_system_state: the spheres are half a step ahead");
  out.value(system.time);
  out.value(system.step_count);
  out.value(system.time_step);
  out.value(system.damping);
  out.value(system.neighbours.skin());
  out.value(laws::rate_inputs_of(system.model.friction_values));
  write_particles(out, system.particles);
  out.value(system.walls);
  out.value(system.tilt);
  out.value(system.tilt_velocity);
  out.value(system.pair_scratch.cell_totals);  // the shear servo's input, as walls.loads is the walls'
  write_pair_histories(out, system.neighbours);
  write_wall_histories(out, system.near_walls);
  write_rolling_moments(out, system);
}

void read_system_state(io::BinaryReader& in, System& system, SavedParts holds) {
  system.time = in.value<double>("time");
  system.step_count = in.value<long>("step count");
  system.time_step = in.value<double>("time step");
  system.damping = in.value<double>("damping");
  system.neighbours.set_skin(in.value<double>("neighbour skin"));
  laws::set_rate_inputs(system.model.friction_values, in.value<laws::RateProcessInputs>("rate-process inputs"));
  system.particles = read_particles(in);
  system.walls = in.value<Walls>("walls");
  system.tilt = holds.tilt ? in.value<double>("cell tilt") : 0.0;
  system.tilt_velocity = holds.tilt ? in.value<double>("cell tilt velocity") : 0.0;
  system.pair_scratch.cell_totals = holds.tilt ? in.value<CellContactSums>("cell contact sums") : CellContactSums{};
  system.near_walls.clear();
  system.build_lists();
  read_pair_histories(in, system.neighbours);
  read_wall_histories(in, system.near_walls);
  if (holds.rolling) read_rolling_moments(in, system);
}

}  // namespace creepdem
