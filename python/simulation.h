#pragma once
// porebox.Simulation's C++ side (simulation.cpp), bound into the module.
#include <pybind11/pybind11.h>

namespace porebox {

void bind_simulation(pybind11::module_& m);

}  // namespace porebox
