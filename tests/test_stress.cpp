// A confined static assembly: the stress the walls feel equals the volume-averaged contact
// (Love-Weber) stress, and a servo-controlled isotropic stage ends on target.
#include <gtest/gtest.h>

#include "creepdem/measure/measurements.hpp"
#include "creepdem/protocol/sample_generation.hpp"
#include "creepdem/protocol/stage.hpp"
#include "creepdem/integrate/integrator.hpp"

namespace creepdem {
namespace {

System small_sample(double friction) {
  System s;
  GenerationSettings g;
  g.box = {{0, 0, 0}, {0.008, 0.008, 0.016}};
  g.seed = 3;
  g.growth_steps = 5000;
  g.settle_steps = 2000;
  s.model.coulomb.friction_coefficient = friction;
  const auto radii = place_spheres(s, g);
  s.time_step = 0.2 * critical_time_step(s.particles, s.max_stiffness());
  s.neighbours.set_skin(1.5e-4);
  grow_to_full_size(s, g, radii);
  return s;
}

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
    // far less than the 1% the issue allows.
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

}  // namespace
}  // namespace creepdem
