// Sphere files: what the engine writes it reads back exactly; malformed lines are named.
#include <gtest/gtest.h>

#include <filesystem>

#include "creepdem/io/sphere_file.hpp"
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

}  // namespace
}  // namespace creepdem
