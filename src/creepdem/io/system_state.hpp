#pragma once
// A system's whole dynamic state, written and read back exactly, for checkpoints: a run
// resumed from it takes the same steps, bit for bit, as one never stopped.
#include "creepdem/io/binary_stream.hpp"
#include "creepdem/simulation/system.hpp"

namespace creepdem {

// The spheres, walls, clock, time step, skin, rate-process inputs and every contact history and
// rolling moment (by its spheres, or sphere and wall). Only between steps (not while the
// spheres are ahead: std::logic_error).
void write_system_state(io::BinaryWriter& out, const System& system);

// Restores what write_system_state wrote into `system`, whose contact model (but for the
// rate-process inputs, which a stage may have set) comes from its scenario. The lists are
// built afresh and the histories set by their keys; the forces and wall loads are the saved
// ones, not recomputed (a force evaluation would move the histories on). Results do not depend
// on when the lists were built (NeighbourSkin tests). `holds`: what the file has beside the
// rest (files written before the rolling moments or the tilt existed have neither).
struct SavedParts {
  bool rolling = true;  // the rolling moments
  bool tilt = true;     // a periodic cell's tilt and its velocity
};
void read_system_state(io::BinaryReader& in, System& system, SavedParts holds = {});

}  // namespace creepdem
