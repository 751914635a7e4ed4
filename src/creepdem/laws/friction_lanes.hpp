#pragma once
// Contacts side by side for a friction law: one array per quantity ("lanes"), so that a law's
// step over many contacts is a loop of plain arithmetic the compiler vectorises. The pair loop
// fills the lanes with each contact's elastic trial, a law caps or relaxes it, the pair loop
// stores the result back. The one-contact laws (apply_friction on a ContactState) stay the
// reference: each law's lanes form does the same IEEE operations per contact, so the same bits.
#include <cstdint>

#include "creepdem/laws/contact_state.hpp"

namespace creepdem::laws {

// Contacts side by side: enough to fill the vector units several times over, few enough that the
// pair loop's lanes (~40 arrays of these) stay in the L1 cache.
inline constexpr int contact_lanes = 64;

struct FrictionLanes {
  int count = 0;
  double normal_force[contact_lanes];              // N, > 0
  double tangential_stiffness[contact_lanes];      // N/m, in: the contact's ks this step
  double shear_x[contact_lanes];                   // N: in, the elastic trial; out, after friction
  double shear_y[contact_lanes];
  double shear_z[contact_lanes];
  double accumulated_slip[contact_lanes];          // m, history
  double sliding_speed[contact_lanes];             // m/s, out: slip rate over this step
  double friction_memory[contact_lanes];           // history: the law's memory (ContactState::friction_memory)
  double current_tangential_speed[contact_lanes];  // m/s, in: this step's (read by paper mode only)

  // Loads contact `c` from a stored state (its shear force the elastic trial) and stores it back.
  void load(int c, const ContactState& state) {
    shear_x[c] = state.shear_force.x;
    shear_y[c] = state.shear_force.y;
    shear_z[c] = state.shear_force.z;
    accumulated_slip[c] = state.accumulated_slip;
    friction_memory[c] = state.friction_memory;
  }
  ContactState state(int c) const {
    return {{shear_x[c], shear_y[c], shear_z[c]}, accumulated_slip[c], sliding_speed[c], friction_memory[c]};
  }
};

}  // namespace creepdem::laws
