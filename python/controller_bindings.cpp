// Controllers written in Python (docs/python.md, "Your own controller"), registered as
// controller types the way a C++ one is (scenario/config/controller_registry.hpp), and the runs,
// suites and sweeps that fly them. The library's worker threads run with the GIL released;
// a Python controller takes it on every control tick, so its runs stay parallel between
// its calls and give the same bytes for any thread count (each run has its own object).

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <map>

#include "bindings.hpp"
#include "quadsim/scenario/run/run.hpp"
#include "quadsim/scenario/batch/suite.hpp"
#include "quadsim/scenario/batch/sweep.hpp"

namespace py = pybind11;

namespace quadsim {

namespace {

namespace fs = std::filesystem;

// A Python object that any thread may be the last to drop: released with the GIL held.
struct PyObjectRef {
  explicit PyObjectRef(py::object o) : object(std::move(o)) {}
  PyObjectRef(const PyObjectRef&) = delete;
  PyObjectRef& operator=(const PyObjectRef&) = delete;
  ~PyObjectRef() {
    const py::gil_scoped_acquire gil;
    object = py::object();
  }
  py::object object;
};

// A Python controller's parameters, typed by their defaults: a number, true/false, a
// name, or a list of numbers. Their keys are the controller's in a scenario file.
using ParamValue = std::variant<double, bool, std::string, std::vector<double>>;
struct PyParams {
  std::vector<std::pair<std::string, ParamValue>> entries;
};

void describe(Binder& b, PyParams& p) {
  for (auto& [key, value] : p.entries) {
    std::visit([&b, &key](auto& v) { b(v, {key, "", kAny, "a parameter of the Python controller"}); }, value);
  }
}

PyParams params_of(const py::dict& defaults, const std::string& type) {
  PyParams p;
  for (const auto& [k, v] : defaults) {
    const std::string key = py::cast<std::string>(k);
    if (py::isinstance<py::bool_>(v)) {
      p.entries.emplace_back(key, v.cast<bool>());
    } else if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)) {
      p.entries.emplace_back(key, v.cast<double>());
    } else if (py::isinstance<py::str>(v)) {
      p.entries.emplace_back(key, v.cast<std::string>());
    } else {
      try {
        p.entries.emplace_back(key, v.cast<std::vector<double>>());
      } catch (const py::cast_error&) {
        throw py::type_error("controller '" + type + "': parameter '" + key +
                             "' must default to a number, a bool, a str or a list of numbers, got " +
                             py::repr(v).cast<std::string>());
      }
    }
  }
  return p;
}

py::dict kwargs_of(const PyParams& p) {
  py::dict out;
  for (const auto& [key, value] : p.entries) {
    out[py::str(key)] = std::visit([](const auto& v) { return py::cast(v); }, value);
  }
  return out;
}

// What a Python controller sees on a control tick: a copy, its own to keep.
struct Measurement {
  double t_s = 0.0, dt_s = 0.0;
  Eigen::Vector3d p_W_m, v_W_m_s, eta_rad, w_B_rad_s;  // the scenario's measurement (truth, or pose and gyro)
  Eigen::Vector3d reference_p_W_m, reference_eta_rad;
  double reference_psi_rad = 0.0;
  bool attitude_direct = false;
  Eigen::Vector3d gyro_B_rad_s, accel_B_m_s2;  // the IMU
  bool range_valid = false;
  double range_m = 0.0;
};

Measurement measurement_of(const ControllerInput& in) {
  const FlightMeasurement& m = in.measurement;
  const Reference& r = in.reference;
  return {in.t_s,  in.dt_s,      m.p_W,          m.v_W, m.eta, m.w_B, r.p_W, r.eta_d, r.psi_rad, r.attitude_direct,
          in.sensors->imu.gyro_B_rad_s, in.sensors->imu.accel_B_m_s2, in.sensors->range.valid, in.sensors->range.range_m};
}

Command::Kind kind_named(const std::string& command, const std::string& type) {
  if (command == "control") return Command::Kind::control;
  if (command == "rotor_speeds") return Command::Kind::rotor_speeds;
  if (command == "thrust_rates") return Command::Kind::thrust_rates;
  throw py::value_error("controller '" + type + "': command must be 'rotor_speeds', 'thrust_rates' or 'control', got '" +
                        command + "'");
}

// Four finite numbers, as `kind` reads them.
Command command_of(const py::object& value, Command::Kind kind, const std::string& type) {
  py::object four = value;
  std::optional<Eigen::Vector3d> attitude;
  if (py::isinstance<py::tuple>(value) && py::len(value) == 2) {  // (command, commanded attitude)
    four = value[py::int_(0)];
    attitude = value[py::int_(1)].cast<Eigen::Vector3d>();
  }
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(four);
  if (!a || a.ndim() != 1 || a.shape(0) != 4 || !std::all_of(a.data(), a.data() + 4, [](double x) { return std::isfinite(x); })) {
    throw std::runtime_error("controller '" + type + "' returned " + py::repr(value).cast<std::string>() +
                             "; it must return 4 finite numbers (or them and the attitude it commands)");
  }
  const Eigen::Vector4d v(a.at(0), a.at(1), a.at(2), a.at(3));
  Command c;
  c.kind = kind;
  c.U = v;
  c.w_cmd_rad_s = v;
  c.thrust_N = v[0];
  c.w_des_B_rad_s = v.tail<3>();
  if (attitude) c.commanded.eta_rad = *attitude;
  return c;
}

class PyController final : public Controller {
 public:
  PyController(std::shared_ptr<PyObjectRef> object, Command::Kind kind, std::string type)
      : object_(std::move(object)), kind_(kind), type_(std::move(type)) {}

  // A Python exception as the run's error, naming the controller.
  template <class Fn>
  auto call(Fn&& fn) {
    try {
      return fn();
    } catch (py::error_already_set& e) {
      throw std::runtime_error("controller '" + type_ + "': " + std::string(e.what()));
    }
  }

  void reset(std::uint64_t seed) override {
    const py::gil_scoped_acquire gil;
    if (py::hasattr(object_->object, "reset")) call([&] { object_->object.attr("reset")(seed); });
  }

  Command update(const ControllerInput& in) override {
    const Measurement m = measurement_of(in);
    const py::gil_scoped_acquire gil;
    return call([&] { return command_of(object_->object(in.t_s, m), kind_, type_); });
  }

 private:
  std::shared_ptr<PyObjectRef> object_;
  Command::Kind kind_;
  std::string type_;
};

// A type whose runs each call factory(**params) for a controller of their own.
ControllerType python_type(const std::string& name, const py::object& factory, const py::dict& defaults,
                           const std::string& command, const std::string& doc) {
  ControllerType t;
  t.name = name;
  t.doc = doc;
  const PyParams params = params_of(defaults, name);
  const Command::Kind kind = kind_named(command, name);
  const auto made_by = std::make_shared<PyObjectRef>(factory);
  t.default_params = [params] { return ControllerParams(params); };
  t.compile = [made_by, kind, name](const ControllerParams& p, const ControllerContext& context) {
    const PyParams chosen = p.get<PyParams>();
    return closed_loop_design(
        [made_by, kind, name, chosen]() -> std::unique_ptr<Controller> {
          const py::gil_scoped_acquire gil;
          try {
            auto object = std::make_shared<PyObjectRef>(made_by->object(**kwargs_of(chosen)));
            return std::make_unique<PyController>(std::move(object), kind, name);
          } catch (py::error_already_set& e) {
            throw std::runtime_error("controller '" + name + "': " + std::string(e.what()));
          }
        },
        context);
  };
  return t;
}

// The registry of the built-ins and these types: (name, factory, params, command, doc).
std::shared_ptr<const ControllerRegistry> registry_of(const std::vector<py::tuple>& types) {
  auto registry = std::make_shared<ControllerRegistry>(default_controllers());
  for (const py::tuple& t : types) {
    try {
      registry->add(python_type(t[0].cast<std::string>(), t[1], t[2].cast<py::dict>(), t[3].cast<std::string>(),
                                t[4].cast<std::string>()));
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
  }
  return registry;
}

py::dict suite_entry(const SuiteEntry& e) {
  py::dict out;
  out["file"] = e.file.string();
  out["result"] = result_word(e);
  out["problem"] = first_problem(e);
  out["summary"] = e.report ? py::object(py::str(summary_json(*e.report))) : py::object(py::none());
  return out;
}

}  // namespace

void bind_controllers(py::module_& m) {
  py::class_<ControllerRegistry, std::shared_ptr<ControllerRegistry>>(
      m, "ControllerRegistry", "Controller types by name: the built-ins and Python ones (quadsim.controllers()).")
      .def_property_readonly("names", [](const ControllerRegistry& r) {
        return std::vector<std::string>(r.names().begin(), r.names().end());
      });
  m.def("_registry", &registry_of, py::arg("types"));

  py::class_<Measurement>(m, "Measurement",
                          "What a Python controller sees on a control tick (a copy, its own): the scenario's "
                          "measurement (truth, or pose sensor and gyro), the set point, and the IMU and rangefinder.")
      .def_readonly("t_s", &Measurement::t_s, "now [s]")
      .def_readonly("dt_s", &Measurement::dt_s, "the control period [s]")
      .def_readonly("p_W_m", &Measurement::p_W_m, "position, world frame (z up) [m]")
      .def_readonly("v_W_m_s", &Measurement::v_W_m_s, "velocity, world frame [m/s]")
      .def_readonly("eta_rad", &Measurement::eta_rad, "(phi, theta, psi), ZYX [rad]")
      .def_readonly("w_B_rad_s", &Measurement::w_B_rad_s, "body rates (p, q, r) [rad/s]")
      .def_readonly("reference_p_W_m", &Measurement::reference_p_W_m, "the position set point [m]")
      .def_readonly("reference_psi_rad", &Measurement::reference_psi_rad, "the yaw set point [rad]")
      .def_readonly("attitude_direct", &Measurement::attitude_direct, "track reference_eta_rad directly, hold z")
      .def_readonly("reference_eta_rad", &Measurement::reference_eta_rad, "the attitude set point (attitude_direct) [rad]")
      .def_readonly("gyro_B_rad_s", &Measurement::gyro_B_rad_s, "the IMU's gyro [rad/s]")
      .def_readonly("accel_B_m_s2", &Measurement::accel_B_m_s2, "the IMU's specific force, body frame [m/s^2]")
      .def_readonly("range_valid", &Measurement::range_valid, "the rangefinder sees a surface")
      .def_readonly("range_m", &Measurement::range_m, "the rangefinder's range [m]");

  m.def(
      "run_scenario",
      [](const Scenario& s, std::optional<fs::path> out_dir) {
        RunRequest request;
        request.out_dir = std::move(out_dir);
        RunReport r;
        {
          const py::gil_scoped_release unlocked;
          r = run_scenario(s, request);
        }
        return summary_json(r);
      },
      py::arg("scenario"), py::arg("out_dir") = py::none());
  m.def("collect_scenario_files", &collect_scenario_files, py::arg("paths"));
  m.def(
      "run_suite",
      [](const std::vector<Scenario>& scenarios, int jobs, std::optional<fs::path> junit, std::optional<fs::path> out_dir) {
        if (junit) write_junit(*junit, {});  // an unwritable report fails now, not after the runs
        std::vector<SuiteEntry> entries;
        {
          const py::gil_scoped_release unlocked;
          SuiteOptions options;
          options.jobs = std::max(1, jobs);
          options.out_dir = std::move(out_dir);
          entries = run_suite(scenarios, options);
        }
        if (junit) write_junit(*junit, entries);
        py::list out;
        for (const SuiteEntry& e : entries) out.append(suite_entry(e));
        return py::make_tuple(out, suite_exit_code(entries));
      },
      py::arg("scenarios"), py::arg("jobs") = 1, py::arg("junit") = py::none(), py::arg("out_dir") = py::none());
  m.def(
      "run_sweep",
      [](const fs::path& file, std::shared_ptr<const ControllerRegistry> controllers, int jobs, const fs::path& out_dir,
         std::optional<std::uint64_t> samples) {
        const py::gil_scoped_release unlocked;
        SweepLoadOptions load;
        load.jobs = std::max(1, jobs);
        load.samples = samples;
        load.controllers = std::move(controllers);
        const SweepSpec spec = load_sweep(file, load);
        fs::create_directories(out_dir);
        SweepRunOptions run;
        run.jobs = load.jobs;
        const std::vector<SampleResult> results = run_sweep(spec, run);
        write_samples_csv(spec, results, out_dir / "samples.csv");
        write_sweep_summary(spec, results, out_dir / "summary.json");
        write_sweep_report(spec, results, out_dir / "report.md");
        write_sweep_junit(spec, results, out_dir / "junit.xml");
        return sweep_exit_code(spec, results);
      },
      py::arg("file"), py::arg("controllers"), py::arg("jobs"), py::arg("out_dir"), py::arg("samples") = py::none());
}

}  // namespace quadsim
