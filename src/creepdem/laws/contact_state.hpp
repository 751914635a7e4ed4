#pragma once
// What a contact remembers from one step to the next.
#include "creepdem/geometry/vec3.hpp"

namespace creepdem {

struct ContactState {
  Vec3 shear_force;             // N, tangential force on the second body, in the current tangent plane
  double accumulated_slip = 0;  // m, total frictional slip since the contact formed
  double sliding_speed = 0;     // m/s, frictional slip rate over the last step
  // The friction law's own memory of the contact (its `memory_column` in final_contacts.csv):
  // paper mode's tangential speed of the contact point last step (m/s), rate-and-state's state
  // variable theta (s); 0 in a new contact.
  double friction_memory = 0;

  bool operator==(const ContactState&) const = default;
};

}  // namespace creepdem
