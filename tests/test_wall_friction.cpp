// Sphere-wall contacts under the walls' own friction law (contact.wall_friction_law): a sphere
// pressed into a wall and dragged along it at constant speed reaches each law's steady sliding
// force, with or without a stage's creep acceleration; the default stays frictionless walls.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "creepdem/contact/forces.hpp"
#include "creepdem/io/scenario.hpp"
#include "creepdem/protocol/run.hpp"
#include "helpers.hpp"

namespace creepdem {
namespace {

constexpr double side = 0.01, radius = 1e-3, overlap = 1e-5, dt = 1e-6;

// One sphere pressed `overlap` into the upper x wall, its tangential force after `steps` steps
// of sliding along y at `speed` (positions moved by hand: the test sees the contact law alone).
struct Drag {
  double normal_force;
  double shear_force;
  ContactState state;
};

Drag drag_along_wall(System& s, double speed, int steps, double rate_time_scale) {
  s.damping = 0.0;
  s.walls.box = {{0, 0, 0}, {side, side, side}};
  s.neighbours.set_skin(1e-4);
  s.particles.add_sphere({side - radius + overlap, 0.002, 0.005}, radius, testing::density);
  s.particles.velocity[0] = {0, speed, 0};
  s.build_lists();
  for (int step = 0; step < steps; ++step) {
    s.particles.position[0].y += speed * dt;
    compute_contact_forces(s.particles, s.neighbours, s.walls, s.near_walls, s.model, rate_time_scale, dt,
                           s.pair_scratch);
  }
  const ContactState* state = s.near_walls.state_of(wall_index(0, 1), 0);
  return {-s.particles.force[0].x, std::abs(s.particles.force[0].y), state ? *state : ContactState{}};
}

System walls_with(std::string_view law) {
  System s;
  s.model.wall_friction = *laws::FrictionLaws::find(law);
  return s;
}

TEST(WallFriction, WallsAreFrictionlessByDefault) {
  System s;
  const Drag d = drag_along_wall(s, 1e-3, 200, 1.0);
  EXPECT_GT(d.normal_force, 0.0);
  EXPECT_EQ(d.shear_force, 0.0);
}

// The slider's spring holds ks v dt more each step while its slip rate is below v; once the
// slip rate has risen to v the force stays at B Fn asinh(v / (S A)). The implicit step solves
// the slip to Newton's tolerance (5e-15 in asinh's argument), so the steady force is exact
// but for round-off; 1e-9 leaves room for the spring's last transient (decaying by a factor
// with a time constant B Fn / (ks v), a few hundred steps here, gone long before the end: the
// spring loads in under 10,000 steps).
TEST(WallFriction, SliderWallsSlideAtEquationOnesForce) {
  const double speed = 1e-2;
  for (const double scale : {1.0, 1e3}) {
    System s = walls_with("rate_process");
    const Drag d = drag_along_wall(s, speed, 15000, scale);
    const laws::RateProcess rate = laws::rate_process_of(s.model.friction_values, scale);
    const double expected = d.normal_force * laws::mobilised_friction(rate, speed);
    EXPECT_NEAR(d.shear_force, expected, 1e-9 * expected) << "rate_time_scale " << scale;
    EXPECT_NEAR(d.state.sliding_speed, speed, 1e-6 * speed) << "rate_time_scale " << scale;
  }
}

// Rate-and-state walls in steady sliding: theta = Dc / v, mu = mu0 + (a - b) ln(v / v0). The
// state's implicit update reaches its fixed point; the spring loads over the first few
// thousand steps, then more than 100 Dc of slip leave the transient, decaying as
// exp(-slip / Dc), below 1e-40.
TEST(WallFriction, RateAndStateWallsReachSteadySliding) {
  System s = walls_with("rate_and_state");
  const laws::LawValues& v = s.model.friction_values;
  const double dc = v.real("contact.rs_critical_slip");
  const double speed = 1e-2;  // 0.01 Dc a step
  const Drag d = drag_along_wall(s, speed, 20000, 1.0);
  const double mu = v.real("contact.rs_reference_friction") +
                    (v.real("contact.rs_direct_effect") - v.real("contact.rs_evolution_effect")) *
                        std::log(speed / v.real("contact.rs_reference_speed"));
  // Round-off of the logarithms and the state's exponent: 1e-9 of mu.
  EXPECT_NEAR(d.shear_force / d.normal_force, mu, 1e-9 * mu);
  EXPECT_NEAR(d.state.friction_memory, dc / speed, 1e-6 * dc / speed);
}

// Coulomb walls of their own coefficient, whatever the grains' law.
TEST(WallFriction, CoulombWallsCapAtTheirCoefficient) {
  System s = walls_with("coulomb");
  s.model.friction = laws::friction_law_index<laws::EyringSlider>;
  s.model.wall_friction_coefficient = 0.2;
  const Drag d = drag_along_wall(s, 1e-2, 4000, 1.0);  // 40 um of drag: far past the stick
  EXPECT_NEAR(d.shear_force, 0.2 * d.normal_force, 1e-12 * d.normal_force);
}

std::string scenario_with_walls(std::string_view wall_law, std::string_view stage) {
  return "[sample]\nlength_x = 0.008\nlength_y = 0.008\nlength_z = 0.016\nseed = 3\ngrowth_steps = 2000\n"
         "settle_steps = 500\n[contact]\nfriction_law = \"rate_process\"\nwall_friction_law = \"" +
         std::string(wall_law) +
         "\"\n[output]\nprogress = \"never\"\nfinal_state = false\nfinal_contacts = false\n[[stage]]\nname = "
         "\"isotropic\"\nmax_duration = 2e-4\n" +
         std::string(stage);
}

TEST(WallFriction, AScenarioNamesTheWallsLawInItsLog) {
  const io::Scenario scenario = io::parse_scenario(scenario_with_walls("rate_process", ""), "walls test", ".");
  const auto out = std::filesystem::temp_directory_path() / "creepdem_wall_friction_law";
  std::ostringstream log;
  run_scenario(scenario, out, log);
  std::filesystem::remove_all(out);
  EXPECT_NE(log.str().find("walls: friction law \"rate_process\" with the grains' keys"), std::string::npos)
      << log.str();
}

TEST(WallFriction, AnAcceleratedStageRefusesWallsOfAnotherPace) {
  try {
    io::parse_scenario(scenario_with_walls("rate_and_state", "rate_time_scale = 10\n"), "walls test", ".");
    FAIL() << "accepted";
  } catch (const io::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("contact.wall_friction_law"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(io::parse_scenario(scenario_with_walls("rate_process", "rate_time_scale = 10\n"), "t", "."));
  EXPECT_NO_THROW(io::parse_scenario(scenario_with_walls("coulomb", "rate_time_scale = 10\n"), "t", "."));
}

}  // namespace
}  // namespace creepdem
