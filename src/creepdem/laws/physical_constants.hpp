#pragma once
// The physical constants of rate process theory.
namespace creepdem::constants {

struct PhysicalConstants {
  double boltzmann;     // k, J/K
  double planck;        // h, J s
  double gas_constant;  // R, J/(mol K)
};

// CODATA 2018 exact values (SI 2019 definitions); R = k N_A. What the engine uses.
inline constexpr PhysicalConstants codata{1.380649e-23, 6.62607015e-34, 1.380649e-23 * 6.02214076e23};

// The three-digit values the paper lists (k 1.38e-23, h 6.62e-34, R 8.31), for comparing
// with its eq. (3) exactly as it was derived.
inline constexpr PhysicalConstants paper_rounded{1.38e-23, 6.62e-34, 8.31};

inline constexpr double boltzmann = codata.boltzmann;
inline constexpr double planck = codata.planck;
inline constexpr double gas_constant = codata.gas_constant;

}  // namespace creepdem::constants
