// The Python module `creepdem`: a thin layer over the library, as the command line is.
// Scenarios are read and checked by the same key registry, runs write the same run folder,
// and a System built from a scenario can be stepped, measured and looked at from numpy.
#include <omp.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

#include "creepdem/measure/touching_pairs.hpp"
#include "creepdem/io/paraview.hpp"
#include "creepdem/io/scenario.hpp"
#include "creepdem/io/sphere_file.hpp"
#include "creepdem/io/timeseries.hpp"
#include "creepdem/measure/measurements.hpp"
#include "creepdem/protocol/run.hpp"

namespace py = pybind11;
using namespace creepdem;

namespace {

py::array_t<double> rows_of_three(const std::vector<Vec3>& v) {
  py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int axis = 0; axis < 3; ++axis) a(static_cast<py::ssize_t>(i), axis) = v[i][axis];
  return out;
}

template <typename T>
py::array_t<T> array_of(const std::vector<T>& v) {
  return py::array_t<T>(static_cast<py::ssize_t>(v.size()), v.data());
}

py::tuple triple(const Vec3& v) { return py::make_tuple(v.x, v.y, v.z); }

py::object python_value(const io::Value& value) {
  return std::visit([](const auto& v) -> py::object { return py::cast(v); }, value);
}

const char* type_name(io::ValueType type) {
  switch (type) {
    case io::ValueType::real: return "real";
    case io::ValueType::integer: return "integer";
    case io::ValueType::boolean: return "boolean";
    case io::ValueType::text: return "text";
    case io::ValueType::choice: return "choice";
  }
  return "?";
}

// The time series' measurement columns, by the same names, and the stresses, sizes and strains
// also as tuples.
py::dict measurement_dict(const Measurement& m) {
  py::dict d;
  for (const auto& [name, value] : io::measurement_values(m)) d[py::str(name)] = value;
  d["step"] = m.step;  // an integer here
  d["wall_stress_Pa"] = triple(m.wall_stress);
  d["contact_stress_Pa"] = py::make_tuple(m.contact_stress[0], m.contact_stress[1], m.contact_stress[2],
                                          m.contact_stress[3], m.contact_stress[4], m.contact_stress[5]);
  d["box_length_m"] = triple(m.box_length);
  d["strain"] = triple(m.strain);
  d["sphere_contacts"] = m.sphere_contacts;
  d["wall_contacts"] = m.wall_contacts;
  return d;
}

// A system built from a scenario, with the strain reference of its build.
struct PySystem {
  System system;
  StrainReference reference;
  std::shared_ptr<std::atomic<bool>> stepping = std::make_shared<std::atomic<bool>>(false);
};

constexpr const char* busy_message = "this System is being stepped by another thread: use a System per thread";

void refuse_if_busy(const PySystem& s) {
  if (s.stepping->load()) throw std::runtime_error(busy_message);
}

// Holds a System's flag for the length of a step() (set under the GIL).
class Stepping {
 public:
  explicit Stepping(const PySystem& s) : flag_(*s.stepping) {
    if (flag_.exchange(true)) throw std::runtime_error(busy_message);
  }
  ~Stepping() { flag_.store(false); }
  Stepping(const Stepping&) = delete;
  Stepping& operator=(const Stepping&) = delete;

 private:
  std::atomic<bool>& flag_;
};

// A scenario with the text it came from (resolved), as Python holds it.
struct PyScenario {
  io::Scenario scenario;
  std::string name;
};


py::dict run(const PyScenario& s, const std::filesystem::path& out, int threads, bool resume,
             std::optional<double> stop_after_seconds, bool echo) {
  if (threads < 1) throw py::value_error("threads must be >= 1");
  if (stop_after_seconds && !(*stop_after_seconds >= 0.0))
    throw py::value_error("stop_after_seconds must be a number >= 0");
  RunOptions options;
  options.resume = resume;
  options.stop_after_seconds = stop_after_seconds;
  // Ctrl-C: the run stops at its next check with a checkpoint, then KeyboardInterrupt is raised.
  bool interrupted = false;
  options.stop_requested = [&interrupted] {
    py::gil_scoped_acquire python;
    interrupted = interrupted || PyErr_CheckSignals() != 0;
    return interrupted;
  };
  std::ostringstream log;
  RunResult result;
  {
    py::gil_scoped_release free_python;
    omp_set_num_threads(threads);
    result = run_scenario(s.scenario, out, log, options);
  }
  if (echo) py::print(log.str(), py::arg("end") = "");
  if (interrupted) throw py::error_already_set();  // the KeyboardInterrupt PyErr_CheckSignals set
  py::list stages;
  for (const StageReport& r : result.stages) {
    py::dict d = measurement_dict(r.outcome.last);
    d["name"] = r.name;
    d["end"] = to_string(r.outcome.end);
    d["steps"] = r.outcome.steps;
    d["duration_s"] = r.outcome.duration;
    stages.append(d);
  }
  py::dict d;
  d["finished"] = result.finished;
  d["stages"] = stages;
  d["log"] = log.str();
  return d;
}

py::dict contacts(const System& s) {
  std::vector<std::int64_t> i_of, j_of;
  std::vector<double> normal, shear, sliding, slip, rolling;
  for_each_touching_pair(s, [&](const TouchingPair& c) {
    rolling.push_back(c.rolling_moment);
    i_of.push_back(static_cast<std::int64_t>(c.i));
    j_of.push_back(c.j);
    normal.push_back(c.normal_force);
    shear.push_back(c.shear_force);
    sliding.push_back(c.state.sliding_speed);
    slip.push_back(c.state.accumulated_slip);
  });
  py::dict d;
  d["sphere_i"] = array_of(i_of);
  d["sphere_j"] = array_of(j_of);
  d["normal_force_N"] = array_of(normal);
  d["shear_force_N"] = array_of(shear);
  d["sliding_speed_m_per_s"] = array_of(sliding);
  d["accumulated_slip_m"] = array_of(slip);
  if (laws::rolls(s.model)) d["rolling_moment_N_m"] = array_of(rolling);  // as final_contacts.csv
  return d;
}

void refuse_if_ahead(const System& s) {
  if (s.spheres_ahead()) throw std::logic_error("the spheres are half a step ahead");
}

}  // namespace

PYBIND11_MODULE(creepdem, m) {
  m.doc() = "creepdem: DEM of granular soils with thermally activated (rate-process) contact friction";
  m.attr("__version__") = CREEPDEM_VERSION;
  m.attr("__license__") = "MIT";
  py::register_exception<io::ScenarioError>(m, "ScenarioError", PyExc_ValueError);

  m.def("default_scenario", [] { return std::string(io::default_scenario_text()); },
        "The built-in default scenario's TOML text (the paper's workflow, shortened).");
  m.def(
      "keys",
      [] {
        py::list out;
        for (const io::KeySpec& k : io::key_specs()) {
          py::dict d;
          d["key"] = k.key;
          d["type"] = type_name(k.type);
          d["unit"] = k.unit;
          d["default"] = k.default_value ? python_value(*k.default_value) : py::none();
          d["default_note"] = k.default_note;
          d["allowed"] = io::allowed_values(k);
          d["description"] = k.description;
          out.append(d);
        }
        return out;
      },
      "Every scenario key: type, unit, default, allowed values, description (as creepdem --help-keys).");

  py::class_<PyScenario>(m, "Scenario", "A scenario, read and checked against the key registry.")
      .def_static(
          "from_file", [](const std::filesystem::path& file) { return PyScenario{io::load_scenario(file), file.string()}; },
          py::arg("file"), "Reads a TOML scenario; raises ScenarioError naming a bad key, its value and what is allowed.")
      .def_static(
          "from_text",
          [](const std::string& text, const std::filesystem::path& base_directory) {
            return PyScenario{io::parse_scenario(text, "text", base_directory), "text"};
          },
          py::arg("text"), py::arg("base_directory") = ".",
          "Parses TOML text (relative file names resolve against base_directory).")
      .def_static(
          "default", [] { return PyScenario{io::parse_scenario(io::default_scenario_text(), "built-in default", "."), "default"}; },
          "The built-in default scenario.")
      .def_property_readonly("toml", [](const PyScenario& s) { return io::resolved_scenario_toml(s.scenario); },
                             "Every resolved value as TOML (what config.toml records).")
      .def_property_readonly("stage_names",
                             [](const PyScenario& s) {
                               std::vector<std::string> names;
                               for (const auto& stage : s.scenario.stages) names.push_back(stage.text("stage.name"));
                               return names;
                             })
      .def(
          "__getitem__",
          [](const PyScenario& s, const std::string& key) {
            const auto& values = s.scenario.global.values();
            const auto found = values.find(key);
            if (found == values.end()) throw py::key_error(key + " (a global key: section.name; not set and no default)");
            return python_value(found->second);
          },
          "A global key's resolved value, e.g. s['contact.friction_law'].")
      .def("__repr__", [](const PyScenario& s) {
        return "<creepdem.Scenario " + s.name + ", " + std::to_string(s.scenario.stages.size()) + " stages>";
      });

  m.def("run", &run, py::arg("scenario"), py::arg("out"), py::arg("threads") = 1, py::arg("resume") = false,
        py::arg("stop_after_seconds") = std::nullopt, py::arg("echo") = false,
        "Runs a scenario into the folder `out`, as `creepdem run` does (the same files, bit for bit). Returns "
        "{'finished', 'stages': [each stage's end, steps, duration and last measurement], 'log'}. threads: OpenMP "
        "threads (results do not depend on it); echo: print the log.");

  py::class_<PySystem>(m, "System",
                       "The sample a scenario builds (generated or read), before its stages: step it, move its "
                       "walls, measure it. Arrays are copies, in SI units.")
      .def(py::init([](const PyScenario& s) {
             std::ostringstream log;
             py::gil_scoped_release free_python;
             System system = make_system(s.scenario, log);
             const StrainReference reference = StrainReference::of(system.walls.box);
             return PySystem{std::move(system), reference};
           }),
           py::arg("scenario"))
      .def_property_readonly("size", [](const PySystem& s) { refuse_if_busy(s); return s.system.particles.size(); })
      .def_property_readonly("time", [](const PySystem& s) { refuse_if_busy(s); return s.system.time; }, "s")
      .def_property_readonly("time_step", [](const PySystem& s) { refuse_if_busy(s); return s.system.time_step; }, "s")
      .def_property_readonly("step_count", [](const PySystem& s) { refuse_if_busy(s); return s.system.step_count; })
      .def_property_readonly("positions", [](const PySystem& s) { refuse_if_busy(s); return rows_of_three(s.system.particles.position); },
                             "(n, 3) sphere centres, m")
      .def_property_readonly("velocities", [](const PySystem& s) { refuse_if_busy(s); return rows_of_three(s.system.particles.velocity); },
                             "(n, 3), m/s")
      .def_property_readonly("angular_velocities",
                             [](const PySystem& s) { refuse_if_busy(s); return rows_of_three(s.system.particles.angular_velocity); },
                             "(n, 3), rad/s")
      .def_property_readonly("forces", [](const PySystem& s) { refuse_if_busy(s); return rows_of_three(s.system.particles.force); },
                             "(n, 3) sum of contact forces of the last step, N")
      .def_property_readonly("radii", [](const PySystem& s) { refuse_if_busy(s); return array_of(s.system.particles.radius); }, "m")
      .def_property_readonly("box",
                             [](const PySystem& s) {
                               return py::make_tuple(triple(s.system.walls.box.lower), triple(s.system.walls.box.upper));
                             },
                             "((x_min, y_min, z_min), (x_max, y_max, z_max)): the walls' positions (a periodic "
                             "cell's faces), m")
      .def_property_readonly("periodic", [](const PySystem& s) { return s.system.periodic; },
                             "True for a periodic cell (sample.boundary = \"periodic\"), False between walls")
      .def_property_readonly("tilt", [](const PySystem& s) { return s.system.tilt; },
                             "m: a periodic cell's tilt, the x offset of its image across the z faces (simple "
                             "shear, stage.shear_control); 0 between walls")
      .def_property_readonly("shear_stress", [](const PySystem& s) { return s.system.shear_stress(); },
                             "Pa: a periodic cell's shear stress tau = -sigma_xz; 0 between walls")
      .def(
          "set_wall_inward_speed",
          [](PySystem& s, int axis, double speed) {
            refuse_if_busy(s);
            if (axis < 0 || axis > 2) throw py::value_error("axis must be 0 (x), 1 (y) or 2 (z)");
            if (!std::isfinite(speed)) throw py::value_error("speed must be a finite number (m/s)");
            s.system.walls.set_inward_speed(axis, speed);
          },
          py::arg("axis"), py::arg("speed"), "Both walls of an axis move towards each other at `speed` (m/s; < 0: apart).")
      .def(
          "step",
          [](PySystem& s, long steps) {
            if (steps < 0) throw py::value_error("steps must be >= 0");
            const Stepping one_thread(s);
            py::gil_scoped_release free_python;
            for (long k = 0; k < steps; ++k) s.system.step();
          },
          py::arg("steps") = 1, "Advances `steps` time steps with the walls' velocities as set.")
      .def(
          "measure",
          [](const PySystem& s) {
            refuse_if_busy(s);
            refuse_if_ahead(s.system);
            return measurement_dict(measure(s.system, s.reference));
          },
          "Stresses, strains (from the state the system was built in), packing, contacts and energies.")
      .def(
          "contacts", [](const PySystem& s) { refuse_if_busy(s); return contacts(s.system); },
          "The touching sphere pairs: sphere_i, sphere_j, normal and shear force, sliding speed, accumulated slip.")
      .def(
          "write_snapshot",
          [](const PySystem& s, const std::filesystem::path& folder, long index) {
            refuse_if_busy(s);
            if (index < 0) throw py::value_error("index must be >= 0");
            io::write_snapshot(folder, index, s.system);
          },
          py::arg("folder"), py::arg("index"), "ParaView snapshot files spheres/contacts/walls_NNNNNN.vtp.")
      .def(
          "write_sphere_file",
          [](const PySystem& s, const std::filesystem::path& file) {
            refuse_if_busy(s);
            io::write_sphere_file(file, s.system.particles, s.system.walls.box);
          },
          py::arg("file"), "A sphere file (final_state.csv format) a scenario can load with sample.source = 'file'.");
}
