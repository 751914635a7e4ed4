#include "creepdem/io/paraview.hpp"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "creepdem/measure/touching_pairs.hpp"
#include "creepdem/io/atomic_file.hpp"

namespace creepdem::io {
namespace {

static_assert(std::endian::native == std::endian::little, "the snapshots declare byte_order=\"LittleEndian\"");

// Where an array goes in a PolyData piece, in the order the format lists them.
enum class Section { field, point_data, cell_data, points, verts, lines, polys };
constexpr Section sections[] = {Section::field, Section::point_data, Section::cell_data, Section::points,
                                Section::verts,  Section::lines,      Section::polys};

const char* element(Section s) {
  switch (s) {
    case Section::field: return "FieldData";
    case Section::point_data: return "PointData";
    case Section::cell_data: return "CellData";
    case Section::points: return "Points";
    case Section::verts: return "Verts";
    case Section::lines: return "Lines";
    case Section::polys: return "Polys";
  }
  return "?";
}

template <typename T>
constexpr const char* vtk_type() {
  if constexpr (std::is_same_v<T, double>) return "Float64";
  else if constexpr (std::is_same_v<T, std::int64_t>) return "Int64";
  else if constexpr (std::is_same_v<T, std::int32_t>) return "Int32";
  else static_assert(sizeof(T) == 0, "no VTK name for this type");
}

// One VTK XML PolyData file with every array in raw binary after the XML ("appended"): each
// array there is its byte count (UInt64) and its bytes, its offset counted from the '_'.
class PolyDataFile {
 public:
  PolyDataFile(std::size_t points, std::size_t verts, std::size_t lines, std::size_t polys)
      : points_(points), verts_(verts), lines_(lines), polys_(polys) {}

  template <typename T>
  void add(Section section, std::string name, int components, const std::vector<T>& values) {
    arrays_.push_back({section, std::move(name), vtk_type<T>(), components, values.size() / static_cast<std::size_t>(components), {}});
    arrays_.back().bytes.resize(values.size() * sizeof(T));
    if (!values.empty()) std::memcpy(arrays_.back().bytes.data(), values.data(), arrays_.back().bytes.size());
  }

  void write(const std::filesystem::path& file) const {
    AtomicFile out(file);
    out.write(R"(<?xml version="1.0"?>
<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" header_type="UInt64">
  <PolyData>
)");
    std::uint64_t offset = 0;
    const auto array_tags = [&](Section section, const char* indent) {
      for (const Array& a : arrays_) {
        if (a.section != section) continue;
        out.write(fmt::format("{}<DataArray type=\"{}\"{} NumberOfComponents=\"{}\"{} format=\"appended\" offset=\"{}\"/>\n",
                              indent, a.type, a.name.empty() ? "" : fmt::format(" Name=\"{}\"", a.name), a.components,
                              section == Section::field ? fmt::format(" NumberOfTuples=\"{}\"", a.tuples) : "",
                              offset));
        offset += sizeof(std::uint64_t) + a.bytes.size();
      }
    };
    out.write("    <FieldData>\n");
    array_tags(Section::field, "      ");
    out.write("    </FieldData>\n");
    out.write(fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" "
                          "NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n",
                          points_, verts_, lines_, polys_));
    for (const Section s : sections) {
      if (s == Section::field) continue;
      out.write(fmt::format("      <{}>\n", element(s)));
      array_tags(s, "        ");
      out.write(fmt::format("      </{}>\n", element(s)));
    }
    out.write("    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _");
    // The same order as the tags' offsets above.
    for (const Section s : sections)
      for (const Array& a : arrays_) {
        if (a.section != s) continue;
        const std::uint64_t count = a.bytes.size();
        out.stream().write(reinterpret_cast<const char*>(&count), sizeof count);
        out.stream().write(a.bytes.data(), static_cast<std::streamsize>(a.bytes.size()));
      }
    out.write("\n  </AppendedData>\n</VTKFile>\n");
    out.commit();
  }

 private:
  struct Array {
    Section section;
    std::string name;
    const char* type;
    int components;
    std::size_t tuples;
    std::string bytes;
  };
  std::size_t points_, verts_, lines_, polys_;
  std::vector<Array> arrays_;
};

std::vector<double> flattened(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& a : v) out.insert(out.end(), {a.x, a.y, a.z});
  return out;
}

// 0, 1, ..., n-1 and every `per_cell`-th end offset: cells of `per_cell` consecutive points.
void add_cells(PolyDataFile& file, Section section, std::vector<std::int64_t> connectivity, int per_cell) {
  std::vector<std::int64_t> offsets(connectivity.size() / static_cast<std::size_t>(per_cell));
  for (std::size_t c = 0; c < offsets.size(); ++c) offsets[c] = static_cast<std::int64_t>(c + 1) * per_cell;
  file.add(section, "connectivity", 1, connectivity);
  file.add(section, "offsets", 1, offsets);
}

std::string snapshot_name(const char* what, long index) { return fmt::format("{}_{:06d}.vtp", what, index); }

// The touching pairs, with the forces of final_contacts.csv.
struct ContactNetwork {
  std::vector<std::int64_t> ends;  // i, j of each contact
  std::vector<double> normal_force, shear_force, mobilised_friction, sliding_speed;
  std::vector<double> rolling_moment;  // with a rolling law only
  std::vector<std::int32_t> contacts_per_sphere;
};

// Where the spheres are drawn: in a periodic cell, their images in it.
std::vector<Vec3> drawn_positions(const System& s) {
  std::vector<Vec3> drawn = s.particles.position;
  if (s.periodic)
    for (Vec3& x : drawn) x = s.cell().wrapped(x);
  return drawn;
}

// A contact across a periodic cell's faces joins images the drawing does not hold: a line
// between the centres in the cell would cross the sample.
bool drawn_across(const PeriodicCell& cell, const Vec3& first, const Vec3& second) {
  for (int a = 0; a < 3; ++a)
    if (cell.period[a] > 0.0 && std::abs(second[a] - first[a]) > 0.5 * cell.period[a]) return true;
  return false;
}

ContactNetwork contact_network(const System& s) {
  ContactNetwork net;
  const std::vector<Vec3> drawn = drawn_positions(s);
  const PeriodicCell cell = s.cell();
  net.contacts_per_sphere.assign(s.particles.size(), 0);
  const bool rolls = laws::rolls(s.model);
  for_each_touching_pair(s, [&](const TouchingPair& c) {
    ++net.contacts_per_sphere[c.i];
    ++net.contacts_per_sphere[c.j];
    if (drawn_across(cell, drawn[c.i], drawn[c.j])) return;
    if (rolls) net.rolling_moment.push_back(c.rolling_moment);
    net.ends.insert(net.ends.end(), {static_cast<std::int64_t>(c.i), static_cast<std::int64_t>(c.j)});
    net.normal_force.push_back(c.normal_force);
    net.shear_force.push_back(c.shear_force);
    net.mobilised_friction.push_back(c.shear_force / c.normal_force);
    net.sliding_speed.push_back(c.state.sliding_speed);
  });
  return net;
}

void write_spheres(const std::filesystem::path& file, const System& s, const ContactNetwork& net) {
  const Particles& p = s.particles;
  const std::size_t n = p.size();
  PolyDataFile out(n, n, 0, 0);
  out.add(Section::field, "TimeValue", 1, std::vector<double>{s.time});
  std::vector<double> diameter(p.radius);
  for (double& d : diameter) d *= 2.0;
  out.add(Section::point_data, "radius_m", 1, p.radius);
  out.add(Section::point_data, "diameter_m", 1, diameter);
  out.add(Section::point_data, "velocity_m_per_s", 3, flattened(p.velocity));
  out.add(Section::point_data, "angular_velocity_rad_per_s", 3, flattened(p.angular_velocity));
  out.add(Section::point_data, "sphere_contacts", 1, net.contacts_per_sphere);
  std::vector<std::int64_t> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<std::int64_t>(i);
  out.add(Section::point_data, "sphere_id", 1, ids);
  out.add(Section::points, "", 3, flattened(drawn_positions(s)));
  add_cells(out, Section::verts, ids, 1);
  out.write(file);
}

void write_contacts(const std::filesystem::path& file, const System& s, const ContactNetwork& net) {
  PolyDataFile out(s.particles.size(), 0, net.normal_force.size(), 0);
  out.add(Section::field, "TimeValue", 1, std::vector<double>{s.time});
  out.add(Section::cell_data, "normal_force_N", 1, net.normal_force);
  out.add(Section::cell_data, "shear_force_N", 1, net.shear_force);
  out.add(Section::cell_data, "mobilised_friction", 1, net.mobilised_friction);
  out.add(Section::cell_data, "sliding_speed_m_per_s", 1, net.sliding_speed);
  if (laws::rolls(s.model)) out.add(Section::cell_data, "rolling_moment_N_m", 1, net.rolling_moment);
  out.add(Section::points, "", 3, flattened(drawn_positions(s)));
  add_cells(out, Section::lines, net.ends, 2);
  out.write(file);
}

void write_walls(const std::filesystem::path& file, const System& s) {
  const Box& box = s.walls.box;
  // Corner c has x from bit 0, y from bit 1, z from bit 2; a tilted cell's upper z corners are
  // shifted by its tilt, as its spheres are drawn.
  const double tilt = s.cell().tilt;
  std::vector<double> corners;
  for (int c = 0; c < 8; ++c)
    for (int axis = 0; axis < 3; ++axis)
      corners.push_back(((c >> axis) & 1 ? box.upper[axis] : box.lower[axis]) + (axis == 0 && (c & 4) ? tilt : 0.0));
  std::vector<std::int64_t> faces;
  std::vector<double> stress;
  std::vector<std::int32_t> axis_of_wall;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int base = side << axis;
      // The face's four corners in order round it.
      faces.insert(faces.end(), {base, base | (1 << u), base | (1 << u) | (1 << v), base | (1 << v)});
      stress.push_back(s.walls.loads.normal_force[wall_index(axis, side)] / box.face_area(axis));
      axis_of_wall.push_back(axis);
    }
  PolyDataFile out(8, 0, 0, 6);
  out.add(Section::field, "TimeValue", 1, std::vector<double>{s.time});
  out.add(Section::cell_data, "normal_stress_Pa", 1, stress);
  out.add(Section::cell_data, "axis", 1, axis_of_wall);
  out.add(Section::points, "", 3, corners);
  add_cells(out, Section::polys, faces, 4);
  out.write(file);
}

}  // namespace

void write_snapshot(const std::filesystem::path& folder, long index, const System& system) {
  if (system.spheres_ahead())
    throw std::logic_error("write_snapshot: the spheres are half a step ahead (System::step_opening_next)");
  std::filesystem::create_directories(folder);
  const ContactNetwork net = contact_network(system);
  write_spheres(folder / snapshot_name("spheres", index), system, net);
  write_contacts(folder / snapshot_name("contacts", index), system, net);
  write_walls(folder / snapshot_name("walls", index), system);
}

int remove_snapshots(const std::filesystem::path& folder) {
  std::error_code none;
  if (!std::filesystem::is_directory(folder, none)) return 0;
  std::vector<std::filesystem::path> ours;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    for (const char* what : {"spheres_", "contacts_", "walls_"}) {
      const std::string prefix = what;
      const bool numbered = name.size() >= prefix.size() + 6 + 4 && name.starts_with(prefix) && name.ends_with(".vtp") &&
                            name.find_first_not_of("0123456789", prefix.size()) == name.size() - 4;
      if (numbered) ours.push_back(entry.path());
    }
  }
  for (const auto& path : ours) std::filesystem::remove(path);
  return static_cast<int>(ours.size());
}

void write_snapshot_collection(const std::filesystem::path& file, const std::string& folder_name,
                               const std::vector<double>& times) {
  std::string text =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (std::size_t k = 0; k < times.size(); ++k) {
    int part = 0;
    for (const char* what : {"spheres", "contacts", "walls"})
      text += fmt::format("    <DataSet timestep=\"{}\" part=\"{}\" name=\"{}\" file=\"{}/{}\"/>\n", times[k], part++,
                          what, folder_name, snapshot_name(what, static_cast<long>(k)));
  }
  text += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(file, text);
}

}  // namespace creepdem::io
