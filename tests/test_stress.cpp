// A confined static assembly: the stress the walls feel equals the volume-averaged contact
// (Love-Weber) stress, a servo-controlled isotropic stage ends on target, and stop checks
// that read the walls alone agree with full measurements.
#include <gtest/gtest.h>

#include <vector>

#include "creepdem/measure/measurements.hpp"
#include "creepdem/protocol/sample_generation.hpp"
#include "creepdem/protocol/stage.hpp"
#include "creepdem/integrate/integrator.hpp"
#include "helpers.hpp"

namespace creepdem {
namespace {

using testing::small_sample;

StageSettings isotropic(double pressure) {
  StageSettings stage;
  stage.name = "isotropic";
  for (auto& c : stage.controls) c = {WallControl::stress, pressure, 0.0, 0.0};
  stage.max_duration = 0.2;
  stage.stop_at_target_stress = true;
  stage.stress_tolerance = 0.005;
  stage.unbalanced_force_tolerance = 1e-4;
  return stage;
}

TEST(Stress, WallAndContactStressAgreeInStaticIsotropicState) {
  System s = small_sample(0.5);
  ASSERT_GT(s.particles.size(), 150u);
  StrainReference reference = StrainReference::of(s.walls.box);
  io::Progress quiet("never");
  const StageOutcome outcome =
      run_stage(s, isotropic(1e6), ServoSettings{}, reference, Recorder{}, quiet);
  ASSERT_EQ(outcome.end, StageEnd::target_reached);
  const Measurement& m = outcome.last;
  for (int a = 0; a < 3; ++a) {
    // Stage tolerance is 0.5% on each wall stress.
    EXPECT_NEAR(m.wall_stress[a], 1e6, 0.005 * 1e6) << "axis " << a;
    // In equilibrium the boundary and volume averages coincide; unbalanced force 1e-4 leaves
    // far less than the 1% allowed.
    EXPECT_NEAR(m.contact_stress[a] / m.wall_stress[a], 1.0, 0.01) << "axis " << a;
  }
}

TEST(Stress, ServoFollowsTargetUpAndDown) {
  System s = small_sample(0.3);
  StrainReference reference = StrainReference::of(s.walls.box);
  io::Progress quiet("never");
  for (double target : {2e5, 5e5}) {
    const StageOutcome outcome =
        run_stage(s, isotropic(target), ServoSettings{}, reference, Recorder{}, quiet);
    EXPECT_EQ(outcome.end, StageEnd::target_reached) << target;
    EXPECT_NEAR(outcome.last.mean_stress, target, 0.005 * target);
  }
}

// Stop checks between outputs read the walls alone (measure_walls): the same bits as a full
// measurement's wall fields, and a stop they find is then measured in full for its row.
TEST(Stress, StopChecksBetweenOutputsReadTheWallsAlone) {
  System s = small_sample(0.5);
  StrainReference reference = StrainReference::of(s.walls.box);
  io::Progress quiet("never");
  ASSERT_EQ(run_stage(s, isotropic(5e5), ServoSettings{}, reference, Recorder{}, quiet).end, StageEnd::target_reached);
  StageSettings shear;
  shear.name = "shear";
  shear.controls = {AxisControl{WallControl::stress, 5e5, 0, 0}, AxisControl{WallControl::stress, 5e5, 0, 0},
                    AxisControl{WallControl::velocity, 0, 0.001, 0}};
  shear.max_duration = 0.1;
  shear.zero_strain = true;  // strains from the stage's start
  shear.stop_axial_strain = 2e-3;
  std::vector<Measurement> rows;
  Recorder rare{1'000'000'000, {}, [&](const Measurement& m, const StageClock&) { rows.push_back(m); }};  // no output step in the stage
  const StageOutcome outcome = run_stage(s, shear, ServoSettings{}, reference, rare, quiet);
  ASSERT_EQ(outcome.end, StageEnd::strain_reached);
  ASSERT_EQ(rows.size(), 2u);  // the stage's first state and its stop
  const Measurement full = measure(s, reference), walls = measure_walls(s, reference);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(walls.wall_stress[a], full.wall_stress[a]);
    EXPECT_EQ(walls.strain[a], full.strain[a]);
    EXPECT_EQ(walls.box_length[a], full.box_length[a]);
  }
  EXPECT_EQ(walls.time, full.time);
  EXPECT_EQ(walls.step, full.step);
  EXPECT_EQ(walls.mean_stress, full.mean_stress);
  EXPECT_EQ(walls.deviator_stress, full.deviator_stress);
  EXPECT_EQ(walls.volume, full.volume);
  EXPECT_EQ(walls.volumetric_strain, full.volumetric_strain);
  EXPECT_EQ(walls.coordination_number, 0.0);  // left unmeasured
  // The stop's row and the outcome are full measurements of the state the stage ended in.
  for (const Measurement* stop : {static_cast<const Measurement*>(&rows.back()), &outcome.last}) {
    EXPECT_EQ(stop->step, full.step);
    EXPECT_GT(stop->coordination_number, 3.0);
    EXPECT_EQ(stop->coordination_number, full.coordination_number);
    EXPECT_EQ(stop->contact_stress, full.contact_stress);
    EXPECT_EQ(stop->porosity, full.porosity);
    EXPECT_EQ(stop->unbalanced_force_ratio, full.unbalanced_force_ratio);
  }
}

}  // namespace
}  // namespace creepdem
