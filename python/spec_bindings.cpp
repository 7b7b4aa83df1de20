// quadsim.Spec: a scenario as data (scenario/config/spec.hpp) from Python: read, edited by key
// path with typed values (no YAML text), written as YAML, compiled into a Scenario.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <map>

#include "bindings.hpp"
#include "quadsim/scenario/config/scenario.hpp"

namespace py = pybind11;

namespace quadsim {

namespace {

// A Python value as a spec's: a bool, an int, a float, a str, or a list of numbers or of
// names (a NumPy array: numbers).
FieldValue field_value(const py::handle& v, const std::string& key) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  if (py::isinstance<py::int_>(v)) return v.cast<std::int64_t>();
  if (py::isinstance<py::float_>(v)) return v.cast<double>();
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::array>(v)) {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
    if (a && a.ndim() == 1) return std::vector<double>(a.data(), a.data() + a.shape(0));
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    const py::sequence items = py::reinterpret_borrow<py::sequence>(v);
    bool names = items.size() > 0;
    for (const py::handle& item : items) names = names && py::isinstance<py::str>(item);
    if (names) return items.cast<std::vector<std::string>>();
    try {
      return items.cast<std::vector<double>>();
    } catch (const py::cast_error&) {
    }
  }
  throw py::type_error("spec['" + key + "'] takes a bool, an int, a float, a str, or a list of numbers or of names; got " +
                       py::repr(v).cast<std::string>());
}

py::object python_value(const std::optional<FieldValue>& v) {
  if (!v) return py::none();
  return std::visit([](const auto& x) -> py::object { return py::cast(x); }, *v);
}

std::vector<Override> overrides_of(const std::map<std::string, std::string>& set) {
  std::vector<Override> out;
  for (const auto& [key, yaml] : set) out.push_back({key, yaml, "overrides[" + key + "]"});
  return out;
}

}  // namespace

void bind_spec(py::module_& m) {
  py::class_<ScenarioSpec>(m, "Spec",
                           "A scenario as data (docs/scenarios.md): read from a file, edited by key path with typed "
                           "values (spec['airframe.mass_kg'] = 0.5), written as YAML, compiled into a Scenario. "
                           "Ranges are checked when it compiles.")
      .def("__getitem__", [](ScenarioSpec& s, const std::string& key) { return python_value(value_at(s, key)); })
      .def("__setitem__",
           [](ScenarioSpec& s, const std::string& key, const py::handle& value) {
             set_value(s, key, field_value(value, key), "spec['" + key + "']");
           })
      .def("numbers", [](const ScenarioSpec& s, const std::string& key) { return numbers_at(s, key); },
           py::arg("key"), "The number(s) at a key path, defaults included; [] if it names no number.")
      .def("copy", [](const ScenarioSpec& s) { return s; }, "An independent copy.")
      .def("__copy__", [](const ScenarioSpec& s) { return s; })
      .def("__deepcopy__", [](const ScenarioSpec& s, py::dict) { return s; })
      .def("yaml", &scenario_yaml, "The spec as a scenario file that reads back the same from any folder.")
      .def("compile",
           [](const ScenarioSpec& s) {
             const py::gil_scoped_release unlocked;  // the model's meshes load without Python
             return compile(s);
           },
           "The runnable Scenario; raises ScenarioError at the position of the field at fault.")
      .def_readwrite("name", &ScenarioSpec::name)
      .def_property_readonly("file", [](const ScenarioSpec& s) { return s.file.string(); })
      .def("__repr__", [](const ScenarioSpec& s) { return "<quadsim.Spec '" + s.name + "' from " + s.file.string() + ">"; });

  m.def(
      "read_spec",
      [](const std::filesystem::path& path, const std::map<std::string, std::string>& overrides,
         std::shared_ptr<const ControllerRegistry> controllers) {
        return read_scenario_spec(path, {overrides_of(overrides), "", std::move(controllers)});
      },
      py::arg("path"), py::arg("overrides") = std::map<std::string, std::string>{}, py::arg("controllers") = nullptr);
  m.def(
      "parse_spec",
      [](const std::string& text, const std::string& name, const std::map<std::string, std::string>& overrides,
         std::shared_ptr<const ControllerRegistry> controllers) {
        return parse_scenario_spec(text, name, {overrides_of(overrides), "", std::move(controllers)});
      },
      py::arg("text"), py::arg("name"), py::arg("overrides") = std::map<std::string, std::string>{},
      py::arg("controllers") = nullptr);
}

}  // namespace quadsim
