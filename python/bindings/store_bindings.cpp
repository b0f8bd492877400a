// Store: a jumpsweep database from Python, read-only unless asked. Queries go
// through the engine's own query builder (values bound as parameters,
// columns checked against a list) and its read-only SQL (an authorizer and
// limits), the same as `jumpsweep query` and `jumpsweep sql`.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <filesystem>

#include "engine/store/queries.h"
#include "engine/store/read_only_sql.h"
#include "engine/store/results.h"
#include "engine/store/run_queue.h"
#include "engine/store/store.h"
#include "engine/store/stored_input.h"
#include "python/bindings/convert.h"
#include "python/bindings/modules.h"

namespace jumpsweep::python {
namespace {

store::Store Open(const std::string& path, bool read_only) {
  if (read_only && !std::filesystem::exists(path)) {
    throw store::QueryError("no database at '" + path + "'");
  }
  return store::Store::Open(path, read_only);
}

}  // namespace

void AddStoreBindings(py::module_& m) {
  py::class_<store::Store>(m, "_Store")
      .def(py::init(&Open), py::arg("path"), py::arg("read_only"))
      .def_property_readonly("path", &store::Store::path)
      .def(
          "query",
          [](const store::Store& s, const std::string& sweep, const std::vector<std::string>& where,
             const std::vector<std::string>& columns, const std::string& order_by, int64_t limit) {
            return TableToPython(store::Queries(s).Query(sweep, where, columns, order_by, limit));
          },
          py::arg("sweep"), py::arg("where"), py::arg("columns"), py::arg("order_by"),
          py::arg("limit"))
      .def("query_columns", [](const store::Store& s) { return store::Queries(s).QueryColumns(); })
      .def("sweeps", [](const store::Store& s) { return store::Queries(s).SweepNames(); })
      .def(
          "sweep_keys",
          [](const store::Store& s, const std::string& sweep) {
            return store::Queries(s).SweepKeys(sweep);
          },
          py::arg("sweep"))
      .def(
          "resolve_key",
          [](const store::Store& s, const std::string& prefix) {
            return store::Queries(s).ResolveKey(prefix);
          },
          py::arg("prefix"))
      .def(
          "status",
          [](store::Store& s, const std::string& key) -> py::object {
            const auto st = store::RunQueue(s).Status(key);
            if (!st) return py::none();
            return py::str(StatusName(*st));
          },
          py::arg("key"))
      .def(
          "spec",
          [](const store::Store& s, const std::string& key) -> py::object {
            const auto text = store::Queries(s).SpecJson(key);
            if (!text) return py::none();
            return ToPython(store::ParseStoredJson(*text, "run " + key + "'s spec_json"));
          },
          py::arg("key"))
      .def(
          "samples",
          [](store::Store& s, const std::string& key) {
            return SamplesArray(store::Results(s).Samples(key));
          },
          py::arg("key"));
  m.def("_sql",
        [](const std::string& path, const std::string& sql, double timeout_s, int64_t max_rows,
           int64_t max_bytes) {
          if (!std::filesystem::exists(path)) throw store::QueryError("no database at '" + path + "'");
          if (!(timeout_s >= 0.001 && timeout_s <= 1e6)) {
            throw store::QueryError("timeout must be a number of seconds from 0.001 to 1e6");
          }
          if (max_rows < 1 || max_rows > (int64_t{1} << 40)) throw store::QueryError("max_rows must be 1 to 2^40");
          if (max_bytes < 1024 || max_bytes > (int64_t{1} << 40)) {
            throw store::QueryError("max_bytes must be 1024 to 2^40");
          }
          store::SqlLimits limits;
          limits.timeout_s = timeout_s;
          limits.max_rows = max_rows;
          limits.max_bytes = max_bytes;
          store::Table t;
          {
            py::gil_scoped_release release;
            t = store::ReadOnlySql(path, sql, limits);
          }
          return TableToPython(t);
        },
        py::arg("path"), py::arg("sql"), py::arg("timeout_s"), py::arg("max_rows"), py::arg("max_bytes"));
}

}  // namespace jumpsweep::python
