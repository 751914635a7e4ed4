#pragma once
// Snapshots for ParaView: the spheres, the contact network and the walls as VTK XML PolyData
// (.vtp, raw binary data appended after the XML), with a collection file (.pvd) that lists
// them by simulated time, so ParaView opens a whole run as one animation.
#include <filesystem>
#include <vector>

#include "creepdem/simulation/system.hpp"

namespace creepdem::io {

// Writes `folder`/spheres_NNNNNN.vtp (centres; radius, diameter, velocity, angular velocity,
// contacts per sphere), contacts_NNNNNN.vtp (a line from centre to centre for every touching
// pair; normal and shear force, mobilised friction, sliding speed) and walls_NNNNNN.vtp (the
// six faces of the box; each wall's normal stress), NNNNNN being `index`. Each file is written
// whole or not at all. The spheres must not be half a step ahead (System::step_opening_next).
void write_snapshot(const std::filesystem::path& folder, long index, const System& system);

// Removes from `folder` the snapshot files write_snapshot names (a fresh run's folder must not
// keep an earlier run's later snapshots); returns how many. Other files are left alone.
int remove_snapshots(const std::filesystem::path& folder);

// Writes the collection `file` (.pvd) listing snapshot k of `folder_name` (relative to the
// collection's folder) at simulated time `times[k]` seconds, as three parts a time.
void write_snapshot_collection(const std::filesystem::path& file, const std::string& folder_name,
                               const std::vector<double>& times);

}  // namespace creepdem::io
