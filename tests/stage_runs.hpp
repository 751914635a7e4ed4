#pragma once
// Stages run on the tests' small sample, every 200th step's measurement kept.
#include <gtest/gtest.h>

#include <vector>

#include "creepdem/measure/measurements.hpp"
#include "creepdem/protocol/stage.hpp"
#include "helpers.hpp"

namespace creepdem::testing {

// The tests' small sample (between walls or in a periodic cell), Coulomb mu = 0.5, isotropic
// at 200 kPa.
inline System isotropic_sample(bool periodic = false) {
  System s = small_sample(0.5, periodic);
  StageSettings iso;
  for (auto& c : iso.controls) c = {WallControl::stress, 2e5, 0.0, 0.0};
  iso.max_duration = 0.2;
  iso.stop_at_target_stress = true;
  StrainReference reference = StrainReference::of(s.walls.box);
  io::Progress quiet("never");
  EXPECT_EQ(run_stage(s, iso, ServoSettings{}, reference, Recorder{}, quiet).end, StageEnd::target_reached);
  return s;
}

struct Recorded {
  StageOutcome outcome;
  std::vector<Measurement> rows;
};

inline Recorded run(System& s, const StageSettings& stage) {
  Recorded r;
  StrainReference reference = StrainReference::of(s.walls.box);
  io::Progress quiet("never");
  const Recorder every{200, {}, [&](const Measurement& m, const StageClock&) { r.rows.push_back(m); }};
  r.outcome = run_stage(s, stage, ServoSettings{}, reference, every, quiet);
  return r;
}

}  // namespace creepdem::testing
