// Sphere files: what the engine writes it reads back exactly; malformed lines are named; a
// packing the contacts cannot hold (spheres through one another or outside the box) is refused
// and a file without a box says what the walls become.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "creepdem/io/scenario.hpp"
#include "creepdem/io/sphere_file.hpp"
#include "creepdem/protocol/run.hpp"
#include "helpers.hpp"

namespace creepdem {
namespace {

TEST(SphereFile, WriteThenReadRoundTripsExactly) {
  Particles p;
  p.add_sphere({1e-3, 2.5e-3, 0.1 / 3.0}, 0.8e-3 + 1e-19, testing::density);
  p.add_sphere({-1.0 / 7.0, 0, 4e-3}, 1e-3, testing::density);
  const Box box{{-0.2, -0.01, 0.0}, {0.01, 0.01, 0.04}};
  const auto file = std::filesystem::temp_directory_path() / "creepdem_roundtrip.csv";
  io::write_sphere_file(file, p, box);
  const io::SpherePacking packing = io::read_sphere_file(file);
  ASSERT_EQ(packing.centre.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    for (int a = 0; a < 3; ++a) EXPECT_EQ(packing.centre[i][a], p.position[i][a]);
    EXPECT_EQ(packing.radius[i], p.radius[i]);
  }
  ASSERT_TRUE(packing.box.has_value());
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(packing.box->lower[a], box.lower[a]);
    EXPECT_EQ(packing.box->upper[a], box.upper[a]);
  }
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".part"));
  std::filesystem::remove(file);
}

TEST(SphereFile, PlainTextFromOtherCodesWithoutBoxUsesBoundingBox) {
  const auto packing = io::parse_sphere_text("# from elsewhere\n0 0 0 0.001\n0.003 0 0 0.002\n", "t");
  const Box walls = packing.walls();
  EXPECT_DOUBLE_EQ(walls.lower.x, -0.001);
  EXPECT_DOUBLE_EQ(walls.upper.x, 0.005);
  EXPECT_DOUBLE_EQ(walls.upper.z, 0.002);
}

TEST(SphereFile, MalformedLinesAreNamed) {
  EXPECT_THROW(io::parse_sphere_text("0 0 0\n", "f"), std::runtime_error);
  try {
    io::parse_sphere_text("x,y,z,r\n0,0,0,0.001\n0,0,zero,0.001\n", "f.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("f.csv:3"), std::string::npos) << e.what();
  }
  try {
    io::parse_sphere_text("0 0 0 -1\n", "f");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos) << e.what();
  }
}

TEST(SphereFile, EmptyColumnIsAnErrorNotAShiftedColumn) {
  try {
    io::parse_sphere_text("x,y,z,r,vx\n0,0,0,0.001,0\n0.003,0,,0.001,0\n", "f.csv");
    FAIL() << "a missing z was read as the radius";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("f.csv:3: column 3 is empty"), std::string::npos) << e.what();
  }
  // Blank-separated files (several blanks in a row) and a trailing comma stay readable.
  EXPECT_EQ(io::parse_sphere_text("0  0\t0   0.001\n0.003,0,0,0.001,\n", "f").centre.size(), 2u);
}

// The log and terminal of make_system for `spheres` (a sphere file's text), or the refusal.
std::string loaded(const std::string& spheres) {
  const auto dir = std::filesystem::temp_directory_path() / ("creepdem_sphere_checks_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "spheres.txt") << spheres;
  std::ostringstream log;
  try {
    make_system(io::parse_scenario("[sample]\nsource = \"file\"\nfile = \"spheres.txt\"\n", "t", dir), log);
  } catch (const io::ScenarioError& e) {
    log << "refused: " << e.what();
  }
  std::filesystem::remove_all(dir);
  return log.str();
}

TEST(SphereFile, PackingsTheContactsCannotHoldAreRefused) {
  const std::string box = "# box -0.002 0.006 -0.002 0.002 -0.002 0.002\n";
  // 1 mm spheres 1.98 mm apart: 0.02 mm, 2 % of the radius, is a (stiffly) loaded contact.
  EXPECT_EQ(loaded(box + "0 0 0 0.001\n0.00198 0 0 0.001\n").find("refused"), std::string::npos);
  // 1.8 mm apart: 20 % of the radius, spheres through one another.
  const std::string through = loaded(box + "0 0 0 0.001\n0.0018 0 0 0.001\n");
  EXPECT_NE(through.find("overlap by 0.0002 m, 0.2 of the smaller radius"), std::string::npos) << through;
  // Two 1 mm spheres (8.4e-9 m^3) in a 1.9 mm cube (6.9e-9 m^3), each centre inside it.
  const std::string full = loaded("# box -0.0003 0.0016 -0.0003 0.0016 -0.0003 0.0016\n0 0 0 0.001\n0.0013 0.0013 0.0013 0.001\n");
  EXPECT_NE(full.find("outside (0, 1)"), std::string::npos) << full;
  const std::string outside = loaded(box + "0 0 0 0.001\n0.007 0 0 0.001\n");
  EXPECT_NE(outside.find("lies outside the box given by its '# box' line"), std::string::npos) << outside;
}

TEST(SphereFile, FileWithoutABoxSaysWhereTheWallsGo) {
  const std::string log = loaded("0 0 0 0.001\n0.003 0 0 0.001\n");
  EXPECT_NE(log.find("has no '# box x_min x_max y_min y_max z_min z_max' line"), std::string::npos) << log;
  EXPECT_EQ(loaded("# box -0.002 0.005 -0.002 0.002 -0.002 0.002\n0 0 0 0.001\n0.003 0 0 0.001\n").find("no '# box"),
            std::string::npos);
}

}  // namespace
}  // namespace creepdem
