// The parts of the _jumpsweep extension module, each in its own file.
#pragma once

#include <pybind11/pybind11.h>

namespace jumpsweep::python {

namespace py = pybind11;

void AddSimulateBindings(py::module_& m);  // keys, Spec, simulate, simulate_batch
void AddRunBindings(py::module_& m);       // optimize, run_sweep, the CLI's validate and report
void AddStoreBindings(py::module_& m);     // Store: queries, read-only SQL, samples

}  // namespace jumpsweep::python
