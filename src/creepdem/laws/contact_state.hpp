#pragma once
// What a contact remembers from one step to the next.
#include "creepdem/geometry/vec3.hpp"

namespace creepdem {

struct ContactState {
  Vec3 shear_force;             // N, tangential force on the second body, in the current tangent plane
  double accumulated_slip = 0;  // m, total frictional slip since the contact formed
  double sliding_speed = 0;     // m/s, frictional slip rate over the last step
  double tangential_speed = 0;  // m/s, relative tangential speed of the contact point last step

  bool operator==(const ContactState&) const = default;
};

}  // namespace creepdem
