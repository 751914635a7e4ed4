#include "creepdem/io/contact_file.hpp"

#include <fmt/format.h>
#include <stdexcept>

#include "creepdem/measure/touching_pairs.hpp"
#include "creepdem/io/atomic_file.hpp"

namespace creepdem::io {

void write_contact_file(const std::filesystem::path& file, const System& s) {
  if (s.spheres_ahead())
    throw std::logic_error("write_contact_file: the spheres are half a step ahead (System::step_opening_next)");
  AtomicFile out(file);
  // The rolling moment's column only where a rolling law runs: the files of runs without one
  // keep their columns.
  const bool rolls = laws::rolls(s.model);
  out.write(fmt::format("sphere_i,sphere_j,normal_force_N,shear_force_N,mobilised_friction,sliding_speed_m_per_s,{},"
                        "accumulated_slip_m{}\n",
                        laws::friction_memory_column(s.model), rolls ? ",rolling_moment_N_m" : ""));
  for_each_touching_pair(s, [&](const TouchingPair& c) {
    out.write(fmt::format("{},{},{},{},{},{},{},{}", c.i, c.j, c.normal_force, c.shear_force,
                          c.shear_force / c.normal_force, c.state.sliding_speed, c.state.friction_memory,
                          c.state.accumulated_slip));
    out.write(rolls ? fmt::format(",{}\n", c.rolling_moment) : std::string("\n"));
  });
  out.commit();
}

}  // namespace creepdem::io
