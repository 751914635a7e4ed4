#pragma once
// Per-contact state of the sphere-sphere contacts, for post-processing.
#include <filesystem>

#include "creepdem/simulation/system.hpp"

namespace creepdem::io {

// One row per contact: spheres, normal force, shear force, mobilised ratio |Fs|/Fn, slip rate,
// relative tangential speed and accumulated slip. Written atomically.
void write_contact_file(const std::filesystem::path& file, const System& system);

}  // namespace creepdem::io
