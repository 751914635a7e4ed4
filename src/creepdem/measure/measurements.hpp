#pragma once
// What a run reports about the sample: stresses (walls and contacts), strains, packing,
// contact statistics and energies. Compression positive throughout.
#include <array>

#include "creepdem/simulation/system.hpp"

namespace creepdem {

// Sample dimensions that strains are measured from.
struct StrainReference {
  Vec3 length;    // m
  double volume;  // m^3
  double tilt = 0.0;  // m, a periodic cell's (System::tilt); appended last: older checkpoints hold the rest

  static StrainReference of(const Box& box, double tilt = 0.0) {
    return {{box.length(0), box.length(1), box.length(2)}, box.volume(), tilt};
  }
};

struct Measurement {
  double time = 0;                   // s
  long step = 0;
  Vec3 wall_stress;                  // Pa, sigma_xx, sigma_yy, sigma_zz on the walls
  std::array<double, 6> contact_stress{};  // Pa, Love-Weber xx, yy, zz, xy, yz, zx (symmetric part)
  double mean_stress = 0;            // p = (s1 + 2 s3)/3, Pa, walls
  double deviator_stress = 0;        // q = s1 - s3, Pa, walls (s1 = zz, s3 = mean of xx, yy)
  Vec3 box_length;                   // m
  double volume = 0;                 // m^3
  double porosity = 0;
  Vec3 strain;                       // e_xx, e_yy, e_zz = -(L - L0)/L0
  double axial_strain = 0;           // e1 = e_zz
  double volumetric_strain = 0;      // ev = -(V - V0)/V0
  long sphere_contacts = 0;
  long wall_contacts = 0;
  double coordination_number = 0;    // 2 * sphere contacts / spheres
  double sliding_fraction = 0;       // share of sphere contacts slipping faster than the threshold
  double mean_sliding_speed = 0;     // m/s, over sphere contacts
  double sliding_speed_p50 = 0;      // m/s, median over sphere contacts
  double sliding_speed_p90 = 0;      // m/s
  double sliding_speed_p99 = 0;      // m/s
  double mean_mobilised_friction = 0; // mean |Fs|/Fn over sphere contacts
  double kinetic_energy = 0;         // J, translation + rotation
  double elastic_energy = 0;         // J, stored in normal and tangential springs
  double unbalanced_force_ratio = 0; // mean |net force on a sphere| / mean |contact force|
  // A periodic cell's simple shear (0 with walls); appended last: older checkpoints hold the rest.
  double shear_strain = 0;           // gamma = (tilt - tilt_0) / Lz_0
  double shear_stress = 0;           // tau = -sigma_xz, Pa, from the cell's sums (System::shear_stress)
};

struct MeasureSettings {
  double sliding_speed_threshold = 0.0;  // m/s, a contact slipping faster counts as sliding
};

Measurement measure(const System& system, const StrainReference& reference, const MeasureSettings& settings = {});

// The largest overlap of any touching pair or sphere-wall contact, as a fraction of its R*
// (r1 r2 / (r1 + r2) for a pair, r at a wall): what the time step of springs that stiffen with
// the overlap must allow for.
double largest_overlap_ratio(const System& system);

// The walls' share of a measurement alone: time, step, wall stresses, p and q, the box's
// lengths, strains and volume; every other field left at zero. No sweep over spheres or
// contacts, so a stage's stop checks cost nothing beside its steps. The same values, bit for
// bit, as measure() gives those fields.
Measurement measure_walls(const System& system, const StrainReference& reference);

}  // namespace creepdem
