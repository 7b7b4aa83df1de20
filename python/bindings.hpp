#pragma once
// The Python module's parts, each binding one part of the library (docs/python.md):
// bindings.cpp the module, scenarios, the Sim and the environments; spec_bindings.cpp the
// typed spec; controller_bindings.cpp controllers written in Python and the runs, suites
// and sweeps that fly them.

#include <pybind11/pybind11.h>

namespace quadsim {

void bind_spec(pybind11::module_& m);
void bind_controllers(pybind11::module_& m);

}  // namespace quadsim
