// Conversions between the engine's values and Python's: JSON documents to
// dicts and lists (non-finite numbers to None, as `--json` prints them),
// store tables to (columns, rows), and Python run keys to JSON.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include <nlohmann/json.hpp>

#include "engine/store/sqlite.h"

namespace jumpsweep::python {

namespace py = pybind11;

// A JSON document as Python objects; NaN and infinities become None, which is
// what nlohmann::json::dump() prints for them (so a dict equals json.loads of
// the CLI's --json output).
py::object ToPython(const nlohmann::json& j);

// Python run keys (dict, list, str, bool, int, float, None; NumPy scalars and
// arrays as their Python values) as JSON. Throws SpecError(where, ...) for a
// value of another type.
nlohmann::json ToJson(const py::handle& obj, const std::string& where);

// Time-series rows (TimeSeriesRows, or a stored run's samples) as a
// (steps, TimeSeriesColumns()) array.
py::array_t<double> SamplesArray(const std::vector<std::vector<double>>& rows);

// A store table as {"columns": [...], "rows": [[...], ...]}.
py::dict TableToPython(const store::Table& t);

}  // namespace jumpsweep::python
