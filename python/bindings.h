#pragma once
// The parts of the Python module `isbs._isbs`, one file each, registering their
// functions with their docstrings (module.cpp calls them).

#include <pybind11/pybind11.h>

namespace isbs::python {

void bind_catalogues(pybind11::module_& module);     ///< parameters, faults, configurations, runways, outputs
void bind_simulate(pybind11::module_& module);       ///< simulate
void bind_simulate_many(pybind11::module_& module);  ///< simulate_many
void bind_campaign(pybind11::module_& module);       ///< run_campaign

}  // namespace isbs::python
