// Hertz's normal contact and Mindlin's tangential stiffness against their closed forms: the
// force-overlap law, the duration and restitution of an undamped impact (sphere on sphere and
// on a wall), the no-slip tangential stiffness 8 G* a and the start of the Cattaneo-Mindlin
// loading curve, and the time step chosen from the stiffness at the design overlap.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "creepdem/contact/forces.hpp"
#include "creepdem/io/scenario.hpp"
#include "creepdem/protocol/run.hpp"
#include "files.hpp"
#include "helpers.hpp"

namespace creepdem {
namespace {

constexpr double shear_modulus = 29e9, poisson_ratio = 0.15;
// E* = G / (1 - nu) and G* = G / (2 (2 - nu)) for one material (E = 2 G (1 + nu)).
constexpr double hertz_modulus = shear_modulus / (1.0 - poisson_ratio);
constexpr double mindlin_modulus = shear_modulus / (2.0 * (2.0 - poisson_ratio));

System hertz_system(double friction_coefficient = 0.0) {
  System s = testing::free_system(friction_coefficient);
  s.model.normal = laws::NormalLaws::index_of<laws::HertzNormal>();
  s.model.tangential = laws::TangentialLaws::index_of<laws::MindlinTangential>();
  s.model.spring_values.set("contact.shear_modulus", shear_modulus);
  s.model.spring_values.set("contact.poisson_ratio", poisson_ratio);
  return s;
}

// Duration of an undamped Hertz impact at approach speed v: 2 (d_max / v) I with
// d_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) the largest overlap and
// I = integral_0^1 dx / sqrt(1 - x^2.5) = Gamma(2/5) Gamma(1/2) / (2.5 Gamma(9/10)),
// i.e. 2.868 (m*^2 / (R* E*^2 v))^(1/5), the "2.87" of the textbooks.
double hertz_contact_time(double reduced_mass, double reduced_radius, double speed, double modulus = hertz_modulus) {
  const double largest_overlap =
      std::pow(15.0 * reduced_mass * speed * speed / (16.0 * modulus * std::sqrt(reduced_radius)), 0.4);
  const double integral = std::tgamma(0.4) * std::tgamma(0.5) / (2.5 * std::tgamma(0.9));
  return 2.0 * largest_overlap / speed * integral;
}

using testing::collide;

TEST(HertzMindlin, ForceIsHertzsOfTheOverlapAndTangentialStiffnessMindlins) {
  System s = hertz_system(0.5);
  const double r1 = 1e-3, r2 = 0.8e-3, overlap = 4e-6;
  s.particles.add_sphere({0, 0, 0}, r1, testing::density);
  s.particles.add_sphere({r1 + r2 - overlap, 0, 0}, r2, testing::density);
  s.neighbours.build(s.particles);
  const double reduced_radius = r1 * r2 / (r1 + r2);
  const double contact_radius = std::sqrt(reduced_radius * overlap);
  // Shear the second sphere along y by du a step, well inside the friction limit: Fs = kt u.
  const double du = 1e-10;
  s.particles.velocity[1] = {0, du / 1e-6, 0};
  for (int step = 1; step <= 20; ++step) {
    s.particles.position[1].y += du;
    compute_contact_forces(s.particles, s.neighbours, s.walls, s.near_walls, s.model, 1.0, 1e-6, s.pair_scratch);
  }
  // The force's parts along the current normal and across it (the path tilts the normal by 1e-6).
  const auto [normal_force, shear] = testing::force_parts(s, 0, 1);
  // Fn = (4/3) E* sqrt(R*) overlap^1.5; the sphere's 2e-9 m of travel off the axis changes the
  // overlap by u^2 / (2 d) ~ 1e-15 m, a relative 3e-10: the bound 1e-9 is that, not round-off.
  const double expected_normal = 4.0 / 3.0 * hertz_modulus * std::sqrt(reduced_radius) * std::pow(overlap, 1.5);
  EXPECT_NEAR(normal_force, expected_normal, 1e-9 * expected_normal);
  // kt = 8 G* a over 20 increments of du; the normal's tilt shortens them by 1e-12.
  const double expected_shear = 8.0 * mindlin_modulus * contact_radius * 20 * du;
  EXPECT_NEAR(shear, expected_shear, 1e-9 * expected_shear);
}

TEST(HertzMindlin, TwoSpheresHeadOnLastTheHertzContactTimeAndRebound) {
  System s = hertz_system();
  const double r1 = 1e-3, r2 = 0.8e-3, speed = 0.1;
  s.particles.add_sphere({0, 0, 0}, r1, testing::density);
  s.particles.add_sphere({r1 + r2 + 1e-7, 0, 0}, r2, testing::density);
  s.particles.velocity[0] = {0.5 * speed, 0, 0};
  s.particles.velocity[1] = {-0.5 * speed, 0, 0};
  const double m1 = s.particles.mass[0], m2 = s.particles.mass[1];
  const double reduced_mass = m1 * m2 / (m1 + m2), reduced_radius = r1 * r2 / (r1 + r2);
  const double expected = hertz_contact_time(reduced_mass, reduced_radius, speed);
  s.time_step = expected / 4000.0;
  const auto result = collide(
      s, [&] { return norm(s.particles.position[1] - s.particles.position[0]) - r1 - r2; },
      [&] { return s.particles.velocity[1].x - s.particles.velocity[0].x; });
  // The closed form assumes a perfectly elastic impact; the integration resolves its start and
  // end to a step (1/4000 of it, 0.03 %): the 1 % asked for is far above that.
  EXPECT_NEAR(result.duration / expected, 1.0, 0.01);
  // Hertz's spring stores and returns the impact's energy: restitution 1 up to the
  // integrator's O(dt^2) error, 0.5 % as for the linear spring.
  EXPECT_NEAR(result.restitution, 1.0, 0.005);
  // The textbook constant 2.87 is the same closed form rounded.
  const double textbook =
      2.87 * std::pow(reduced_mass * reduced_mass / (reduced_radius * hertz_modulus * hertz_modulus * speed), 0.2);
  EXPECT_NEAR(textbook / expected, 1.0, 0.001);
}

// A sphere dropped on the bottom wall: duration and restitution of the impact against the
// closed form with the pair's E* (a flat: R* = r; the wall does not move, so m* = m).
void expect_wall_impact_is_hertzs(System s, double modulus) {
  s.walls.enabled = true;
  s.walls.box = {{-0.01, -0.01, 0.0}, {0.01, 0.01, 0.02}};
  const double r = 0.9e-3, speed = 0.1;
  s.particles.add_sphere({0, 0, r + 1e-7}, r, testing::density);
  s.particles.velocity[0] = {0, 0, -speed};
  const double expected = hertz_contact_time(s.particles.mass[0], r, speed, modulus);
  s.time_step = expected / 4000.0;
  const auto result = collide(
      s, [&] { return s.particles.position[0].z - r - s.walls.box.lower.z; },
      [&] { return s.particles.velocity[0].z; });
  EXPECT_NEAR(result.duration / expected, 1.0, 0.01);
  EXPECT_NEAR(result.restitution, 1.0, 0.005);
}

TEST(HertzMindlin, SphereOnAWallOfTheSameMaterialLastsTheHertzContactTime) {
  expect_wall_impact_is_hertzs(hertz_system(), hertz_modulus);
}

// A steel wall (G = 79 GPa, nu = 0.3): 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2, each term
// (1 - nu)/(2 G).
TEST(HertzMindlin, SphereOnASteelWallLastsTheContactTimeOfTheTwoMaterials) {
  System s = hertz_system();
  s.model.wall.shear_modulus = 79e9;
  s.model.wall.poisson_ratio = 0.3;
  const double mixed = 1.0 / ((1.0 - poisson_ratio) / (2.0 * shear_modulus) + (1.0 - 0.3) / (2.0 * 79e9));
  ASSERT_GT(mixed, 1.3 * hertz_modulus);  // stiffer than the grains' own, and told apart
  expect_wall_impact_is_hertzs(s, mixed);
}

// A sphere pressed on another at constant overlap, then sheared: Mindlin's no-slip stiffness is
// the initial slope of the Cattaneo-Mindlin curve Fs = mu Fn (1 - (1 - u/u*)^1.5),
// u* = 3 mu Fn / (16 G* a). The law (no micro-slip: the friction law caps the force at mu Fn)
// follows the curve within 1 % while u/u* <= 0.035 (the curves part as 1 + u/(4 u*) + ...), and
// slides at mu Fn once kt u reaches it.
TEST(HertzMindlin, ShearingFollowsTheStartOfTheCattaneoMindlinCurveThenSlides) {
  const double mu = 0.5;
  System s = hertz_system(mu);
  const double r = 1e-3, overlap = 4e-6;
  s.particles.add_sphere({0, 0, 0}, r, testing::density);
  s.particles.add_sphere({2 * r - overlap, 0, 0}, r, testing::density);
  s.neighbours.build(s.particles);
  const double reduced_radius = 0.5 * r, a = std::sqrt(reduced_radius * overlap);
  const double normal_force = 4.0 / 3.0 * hertz_modulus * a * overlap;
  const double slip_displacement = 3.0 * mu * normal_force / (16.0 * mindlin_modulus * a);
  const int steps = 1000;
  const double du = 1.0 / steps * slip_displacement;  // to u = u*
  s.particles.velocity[1] = {0, du / 1e-6, 0};
  bool slid = false;
  for (int step = 1; step <= steps; ++step) {
    s.particles.position[1].y += du;
    compute_contact_forces(s.particles, s.neighbours, s.walls, s.near_walls, s.model, 1.0, 1e-6, s.pair_scratch);
    // Normal and shear parts of the force about the current normal (the sphere's path tilts it).
    const auto [normal_now, shear] = testing::force_parts(s, 0, 1);
    const double x = step * du / slip_displacement;
    const double cattaneo_mindlin = mu * normal_force * (1.0 - std::pow(1.0 - x, 1.5));
    if (x <= 0.035) {
      EXPECT_NEAR(shear / cattaneo_mindlin, 1.0, 0.01) << "u/u* = " << x;
    }
    const double elastic = 8.0 * mindlin_modulus * a * step * du;
    if (elastic < 0.999 * mu * normal_force) {
      // Sticking: kt u. The overlap shrinks by u^2 / (2 d) (3e-4 of it by u*), kt with its root.
      EXPECT_NEAR(shear, elastic, 1e-3 * elastic) << "step " << step;
    } else if (elastic > 1.01 * mu * normal_force) {
      slid = true;
      // Sliding: the cap at mu times the normal force of the current overlap (round-off only).
      EXPECT_NEAR(shear, mu * normal_now, 1e-12 * normal_now) << "step " << step;
    }
  }
  EXPECT_TRUE(slid);
}

// The time step is chosen from the stiffest contact the design overlap allows: 2 E* R* sqrt(ratio)
// (normal), 8 G* R* sqrt(ratio) (tangential), R* = r_max at a wall.
TEST(HertzMindlin, LargestStiffnessIsTheHertzStiffnessAtTheDesignOverlap) {
  System s = hertz_system();
  s.particles.add_sphere({0, 0, 0}, 1e-3, testing::density);
  s.particles.add_sphere({0.01, 0, 0}, 0.8e-3, testing::density);
  const double ratio = 0.01;
  s.model.spring_values.set("contact.design_overlap_ratio", ratio);
  const double wall = 2.0 * hertz_modulus * 1e-3 * std::sqrt(ratio);
  EXPECT_DOUBLE_EQ(s.max_stiffness(), wall);
  EXPECT_GT(wall, 8.0 * mindlin_modulus * 1e-3 * std::sqrt(ratio));  // nu = 0.15: the normal is stiffer
}

// A small sample compressed to 1 MPa: its contacts overlap by some 0.5 % of R*, 2.7 % at most.
// Under a design overlap of 0.2 % the run log says that the stiffest contacts are beyond what
// the time step was chosen for, and by how much; under 5 % it says nothing.
std::string compression_log(const std::string& design_line) {
  const std::string text = "[sample]\nlength_x = 0.008\nlength_y = 0.008\nlength_z = 0.016\nseed = 3\n"
                           "growth_steps = 3000\nsettle_steps = 1000\n"
                           "[contact]\nnormal_law = \"hertz\"\ntangential_law = \"mindlin\"\n" + design_line +
                           "[output]\nprogress = \"never\"\n"
                           "[[stage]]\nname = \"isotropic\"\nstop_at_target_stress = true\nmax_duration = 0.05\n";
  const std::filesystem::path folder = test::scratch("hertz_overlap");
  std::ostringstream log;
  run_scenario(io::parse_scenario(text, "overlap test", "."), folder, log);
  std::filesystem::remove_all(folder);
  return log.str();
}

TEST(HertzMindlin, RunLogWarnsOfOverlapsBeyondTheDesignOverlap) {
  const std::string warned = compression_log("design_overlap_ratio = 0.002\n");
  EXPECT_NE(warned.find("above contact.design_overlap_ratio = 0.002"), std::string::npos) << warned;
  EXPECT_NE(warned.find("raise contact.design_overlap_ratio"), std::string::npos);
  const std::string quiet = compression_log("design_overlap_ratio = 0.05\n");
  EXPECT_EQ(quiet.find("above contact.design_overlap_ratio"), std::string::npos) << quiet;
}

}  // namespace
}  // namespace creepdem
