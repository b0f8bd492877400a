// _jumpsweep: the engine's library as a Python extension module. The public
// API is python/jumpsweep/__init__.py, which wraps these calls in NumPy
// arrays and pandas frames (docs/python.md). Errors: bad input (a run key,
// a shape, a query) is ValueError naming it; the database's own failures are
// jumpsweep.DatabaseError; a stop (Ctrl-C) is KeyboardInterrupt.
#include <pybind11/pybind11.h>

#include "engine/run/optimize_run.h"
#include "engine/run/versions.h"
#include "engine/store/sqlite.h"
#include "python/bindings/modules.h"

PYBIND11_MODULE(_jumpsweep, m) {
  namespace py = pybind11;
  using namespace jumpsweep;
  m.doc() = "jumpsweep's engine (use the jumpsweep package, not this module)";
  m.attr("__version__") = run::EngineVersion();
  static py::exception<store::DbError> db_error(m, "DatabaseError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const store::DbInputError& e) {  // the file given is not a usable database
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const store::DbError& e) {
      db_error(e.what());
    } catch (const run::Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });
  python::AddSimulateBindings(m);
  python::AddRunBindings(m);
  python::AddStoreBindings(m);
}
