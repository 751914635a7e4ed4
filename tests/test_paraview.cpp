// ParaView snapshots: each .vtp holds the system's own numbers bit for bit (read back here by
// a reader of the format written independently of the writer), the contact network is every
// touching pair (counted against all pairs), the walls carry their stresses, the collection
// lists every snapshot once, and writing snapshots changes no result of a run.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "creepdem/io/paraview.hpp"
#include "creepdem/io/scenario.hpp"
#include "creepdem/io/sphere_file.hpp"
#include "creepdem/protocol/run.hpp"
#include "files.hpp"
#include "helpers.hpp"

namespace fs = std::filesystem;
using namespace creepdem;

namespace {

using test::read_bytes;

// A .vtp written with format="appended" and raw encoding, read by the format's rules: each
// DataArray tag's offset counts from the byte after the '_' that opens the appended data,
// where an array is a UInt64 byte count followed by its bytes.
struct VtpFile {
  std::string xml;
  std::map<std::string, std::string> arrays;  // by "Section/Name" (Points: "Points/")

  explicit VtpFile(const fs::path& file) {
    const std::string text = read_bytes(file);
    const std::size_t data = text.find("<AppendedData encoding=\"raw\">");
    EXPECT_NE(data, std::string::npos) << file;
    const std::size_t start = text.find('_', data) + 1;
    xml = text.substr(0, data);
    const std::regex section("<(FieldData|PointData|CellData|Points|Verts|Lines|Polys)>([^]*?)</\\1>");
    const std::regex tag("<DataArray ([^>]*)/>");
    const std::regex name("Name=\"([^\"]*)\""), offset("offset=\"([0-9]+)\"");
    for (std::sregex_iterator s(xml.begin(), xml.end(), section), end; s != end; ++s) {
      const std::string body = (*s)[2];
      for (std::sregex_iterator t(body.begin(), body.end(), tag); t != end; ++t) {
        const std::string attributes = (*t)[1];
        std::smatch n, o;
        const bool named = std::regex_search(attributes, n, name);
        EXPECT_TRUE(std::regex_search(attributes, o, offset)) << attributes;
        const std::size_t at = start + std::stoul(o[1]);
        std::uint64_t count = 0;
        std::memcpy(&count, text.data() + at, sizeof count);
        arrays[(*s)[1].str() + "/" + (named ? n[1].str() : "")] = text.substr(at + sizeof count, count);
      }
    }
  }

  template <typename T>
  std::vector<T> get(const std::string& key) const {
    const auto found = arrays.find(key);
    EXPECT_NE(found, arrays.end()) << key;
    if (found == arrays.end()) return {};
    std::vector<T> values(found->second.size() / sizeof(T));
    std::memcpy(values.data(), found->second.data(), found->second.size());
    return values;
  }
  long attribute(const std::string& what) const {
    std::smatch m;
    EXPECT_TRUE(std::regex_search(xml, m, std::regex(what + "=\"([0-9]+)\""))) << what;
    return std::stol(m[1]);
  }
};

std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> out;
  for (const Vec3& a : v) out.insert(out.end(), {a.x, a.y, a.z});
  return out;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The small packing (~200 spheres at 200 kPa), squeezed by moving platens for 300 steps so
// that spheres move, spin and press on every wall.
System loaded_packing(bool rolling = false) {
  const io::SpherePacking packing = io::read_sphere_file(fs::path(CREEPDEM_SOURCE_DIR) / "examples/small_packing.csv");
  System s;
  for (std::size_t i = 0; i < packing.centre.size(); ++i) s.particles.add_sphere(packing.centre[i], packing.radius[i], 2650.0);
  s.walls.box = packing.walls();
  if (rolling) s.model.rolling = laws::RollingLaws::index_of<laws::ElasticPlasticRolling>();
  s.time_step = 0.2 * critical_time_step(s.particles, s.max_stiffness());
  s.neighbours.set_skin(1e-4);
  s.prepare();
  s.walls.set_inward_speed(2, 0.01);
  for (int k = 0; k < 300; ++k) s.step();
  return s;
}

}  // namespace

TEST(ParaView, SnapshotHoldsTheSystemBitForBit) {
  const System s = loaded_packing();
  const fs::path dir = test::scratch("paraview_bits");
  io::write_snapshot(dir, 7, s);
  const VtpFile spheres(dir / "spheres_000007.vtp");
  const std::size_t n = s.particles.size();
  EXPECT_EQ(spheres.attribute("NumberOfPoints"), static_cast<long>(n));
  EXPECT_EQ(spheres.attribute("NumberOfVerts"), static_cast<long>(n));
  EXPECT_TRUE(same_bits(spheres.get<double>("Points/"), flat(s.particles.position)));
  EXPECT_TRUE(same_bits(spheres.get<double>("PointData/radius_m"), s.particles.radius));
  EXPECT_TRUE(same_bits(spheres.get<double>("PointData/velocity_m_per_s"), flat(s.particles.velocity)));
  EXPECT_TRUE(same_bits(spheres.get<double>("PointData/angular_velocity_rad_per_s"), flat(s.particles.angular_velocity)));
  EXPECT_EQ(spheres.get<double>("FieldData/TimeValue"), std::vector<double>{s.time});
  EXPECT_EQ(spheres.get<std::int64_t>("Verts/offsets").back(), static_cast<std::int64_t>(n));

  // Every touching pair, found here over all pairs, once; its normal force the spring's.
  std::map<std::pair<std::int64_t, std::int64_t>, double> touching;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double overlap = s.particles.radius[i] + s.particles.radius[j] - norm(s.particles.position[j] - s.particles.position[i]);
      if (overlap > 0.0) touching[{static_cast<std::int64_t>(i), static_cast<std::int64_t>(j)}] = s.model.spring_values.real("contact.normal_stiffness") * overlap;
    }
  ASSERT_GT(touching.size(), n);  // a loaded packing: more contacts than spheres
  const VtpFile contacts(dir / "contacts_000007.vtp");
  const auto ends = contacts.get<std::int64_t>("Lines/connectivity");
  const auto normal = contacts.get<double>("CellData/normal_force_N");
  ASSERT_EQ(ends.size(), 2 * touching.size());
  ASSERT_EQ(normal.size(), touching.size());
  for (std::size_t c = 0; c < normal.size(); ++c) {
    const auto pair = std::minmax(ends[2 * c], ends[2 * c + 1]);
    ASSERT_EQ(touching.count(pair), 1u) << pair.first << " " << pair.second;
    // The same product of the same overlap, perhaps with the pair's spheres the other way round.
    EXPECT_NEAR(normal[c], touching[pair], 1e-12 * touching[pair]);
  }
  long sphere_contacts = 0;
  for (const std::int32_t z : spheres.get<std::int32_t>("PointData/sphere_contacts")) sphere_contacts += z;
  EXPECT_EQ(sphere_contacts, static_cast<long>(2 * touching.size()));

  // Six faces of the box, each wall's own stress.
  const VtpFile walls(dir / "walls_000007.vtp");
  const auto corners = walls.get<double>("Points/");
  const auto stress = walls.get<double>("CellData/normal_stress_Pa");
  const auto faces = walls.get<std::int64_t>("Polys/connectivity");
  ASSERT_EQ(corners.size(), 24u);
  ASSERT_EQ(stress.size(), 6u);
  ASSERT_EQ(faces.size(), 24u);
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int w = wall_index(axis, side);
      EXPECT_GT(stress[w], 0.0);  // loaded
      EXPECT_EQ(stress[w], s.walls.loads.normal_force[w] / s.walls.box.face_area(axis));
      // The face lies in its wall's plane.
      for (int corner = 0; corner < 4; ++corner)
        EXPECT_EQ(corners[3 * faces[4 * w + corner] + axis], side == 0 ? s.walls.box.lower[axis] : s.walls.box.upper[axis]);
    }
  // Mean of the two walls of each axis: the stress the servo reads.
  for (int axis = 0; axis < 3; ++axis)
    EXPECT_NEAR(0.5 * (stress[wall_index(axis, 0)] + stress[wall_index(axis, 1)]), s.walls.stress(axis),
                1e-12 * s.walls.stress(axis));
  fs::remove_all(dir);
}

// A tilted periodic cell is drawn tilted: its upper z face shifted in x by the (reduced) tilt,
// every sphere at its image inside it.
TEST(ParaView, TiltedCellIsDrawnTilted) {
  System s = creepdem::testing::small_sample(0.5, true);
  s.tilt = 0.3 * s.walls.box.length(0);
  s.prepare();
  const fs::path dir = test::scratch("paraview_tilted");
  io::write_snapshot(dir, 1, s);
  const auto corners = VtpFile(dir / "walls_000001.vtp").get<double>("Points/");
  ASSERT_EQ(corners.size(), 24u);
  const Box& box = s.walls.box;
  for (int c = 0; c < 8; ++c)
    EXPECT_DOUBLE_EQ(corners[3 * c], (c & 1 ? box.upper.x : box.lower.x) + (c & 4 ? s.tilt : 0.0)) << c;
  const auto points = VtpFile(dir / "spheres_000001.vtp").get<double>("Points/");
  const PeriodicCell cell = s.cell();
  ASSERT_EQ(points.size(), 3 * s.particles.size());
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const Vec3 own = cell.unsheared({points[3 * i], points[3 * i + 1], points[3 * i + 2]});
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(own[a], box.lower[a]) << i;
      EXPECT_LT(own[a], box.upper[a]) << i;
    }
  }
  fs::remove_all(dir);
}

// With a rolling law each contact carries its rolling moment's magnitude, that of the pair's
// history; without one the array is absent.
TEST(ParaView, ContactsCarryTheRollingMomentWithARollingLaw) {
  const System s = loaded_packing(true);
  const fs::path dir = test::scratch("paraview_rolling");
  io::write_snapshot(dir, 1, s);
  const VtpFile contacts(dir / "contacts_000001.vtp");
  const auto ends = contacts.get<std::int64_t>("Lines/connectivity");
  const auto moment = contacts.get<double>("CellData/rolling_moment_N_m");
  ASSERT_EQ(2 * moment.size(), ends.size());
  const NeighbourList& list = s.neighbours;
  double largest = 0.0;
  for (std::size_t c = 0; c < moment.size(); ++c) {
    const auto [i, j] = std::minmax(ends[2 * c], ends[2 * c + 1]);
    const auto row = list.partner().begin();
    const auto at = std::lower_bound(row + list.row_start()[i], row + list.row_start()[i + 1], j);
    EXPECT_EQ(moment[c], norm(list.rolling_moment()[static_cast<std::size_t>(at - row)]));
    largest = std::max(largest, moment[c]);
  }
  EXPECT_GT(largest, 0.0);
  const fs::path plain_dir = test::scratch("paraview_plain");
  io::write_snapshot(plain_dir, 1, loaded_packing());
  EXPECT_EQ(VtpFile(plain_dir / "contacts_000001.vtp").arrays.count("CellData/rolling_moment_N_m"), 0u);
  fs::remove_all(dir);
  fs::remove_all(plain_dir);
}

TEST(ParaView, HalfAStepAheadIsRefused) {
  System s = loaded_packing();
  s.step_opening_next();
  EXPECT_THROW(io::write_snapshot(test::scratch("paraview_ahead"), 0, s), std::logic_error);
}

namespace {

std::string scenario_text(const std::string& snapshots) {
  return "[sample]\nsource = \"file\"\nfile = \"" + std::string(CREEPDEM_SOURCE_DIR) +
         "/examples/small_packing.csv\"\n"
         "[contact]\nfriction_law = \"rate_process\"\n"
         "[output]\nevery_steps = 300\nprogress = \"never\"\n" + snapshots +
         "[[stage]]\nname = \"triaxial\"\naxial_control = \"velocity\"\naxial_velocity = 0.004\n"
         "velocity_ramp_time = 0.001\nzero_strain = true\nmax_duration = 0.001\n"
         "[[stage]]\nname = \"creep\"\nhold_axial_stress = true\nmax_duration = 0.0007\n";
}

RunResult run(const std::string& snapshots, const fs::path& dir) {
  std::ostringstream log;
  omp_set_num_threads(1);
  return run_scenario(io::parse_scenario(scenario_text(snapshots), "paraview test", "."), dir, log);
}

}  // namespace

TEST(ParaView, SnapshotsChangeNoResultAndAreListedOnceEach) {
  const fs::path plain = test::scratch("paraview_plain"), with = test::scratch("paraview_with");
  run("", plain);
  const long every = 700;
  const RunResult result = run("snapshot_every_steps = " + std::to_string(every) + "\n", with);
  EXPECT_FALSE(fs::exists(plain / "paraview"));
  EXPECT_FALSE(fs::exists(plain / "snapshots.pvd"));
  for (const char* file : {"timeseries.csv", "creep_rates.csv", "stages.csv", "final_state.csv", "final_contacts.csv"})
    EXPECT_EQ(read_bytes(plain / file), read_bytes(with / file)) << file;

  // Each stage's start, its multiples of `every` and its end; a stage's start is its
  // predecessor's end, listed once.
  long expected = 1;
  for (const StageReport& stage : result.stages) expected += stage.outcome.steps / every + (stage.outcome.steps % every != 0);
  const std::string pvd = read_bytes(with / "snapshots.pvd");
  const std::regex entry("<DataSet timestep=\"([^\"]+)\" part=\"0\" name=\"spheres\" file=\"paraview/spheres_([0-9]{6}).vtp\"/>");
  long listed = 0;
  double last_time = -1.0;
  for (std::sregex_iterator e(pvd.begin(), pvd.end(), entry), end; e != end; ++e, ++listed) {
    EXPECT_EQ(std::stol((*e)[2]), listed);
    const double time = std::stod((*e)[1]);
    EXPECT_GT(time, last_time);
    last_time = time;
    EXPECT_EQ(VtpFile(with / "paraview" / fmt::format("spheres_{:06d}.vtp", listed)).get<double>("FieldData/TimeValue"),
              std::vector<double>{time});
  }
  EXPECT_EQ(listed, expected);
  EXPECT_EQ(std::distance(fs::directory_iterator(with / "paraview"), fs::directory_iterator{}), 3 * expected);

  // The last snapshot is the final state (written with shortest round-trip digits).
  const io::SpherePacking final_state = io::read_sphere_file(with / "final_state.csv");
  const auto last = VtpFile(with / "paraview" / fmt::format("spheres_{:06d}.vtp", listed - 1)).get<double>("Points/");
  EXPECT_TRUE(same_bits(last, flat(final_state.centre)));

  // A fresh run in the same folder with fewer snapshots leaves none of the earlier run's.
  run("snapshot_every_steps = 100000\n", with);
  EXPECT_EQ(std::distance(fs::directory_iterator(with / "paraview"), fs::directory_iterator{}),
            3 * (1 + static_cast<long>(result.stages.size())));
  fs::remove_all(plain);
  fs::remove_all(with);
}
