// keys(), spec(), simulate(), simulate_batch(): the run keys, a validated
// run, and motions simulated and judged at native speed (docs/python.md).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <thread>

#include "engine/run/simulate_run.h"
#include "engine/sim/timeseries.h"
#include "engine/spec/run_keys.h"
#include "python/bindings/convert.h"
#include "python/bindings/interruptible.h"
#include "python/bindings/modules.h"

namespace jumpsweep::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string ShapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// One motion's free points from a (3 n,) or (3, n) array.
std::vector<double> FreePoints(const RunSpec& spec, const py::handle& obj) {
  const int n = spec.sim.layout.num_free;
  const Array a = Array::ensure(obj);
  if (!a) throw SpecError("free_points", "must be an array of numbers");
  const bool flat = a.ndim() == 1 && a.shape(0) == 3 * n;
  const bool by_joint = a.ndim() == 2 && a.shape(0) == 3 && a.shape(1) == n;
  if (!flat && !by_joint) {
    throw SpecError("free_points", "expected shape (" + std::to_string(3 * n) + ",) or (3, " +
                                       std::to_string(n) + ") (hip, knee, ankle x " + std::to_string(n) +
                                       " free control points, rad), got " + ShapeText(a));
  }
  std::vector<double> x(a.data(), a.data() + 3 * n);
  run::CheckFreePoints(spec, x);
  return x;
}

py::tuple Simulate(const RunSpec& spec, const py::object& free_points, const std::string& init) {
  std::vector<double> free;
  std::string origin;
  if (free_points.is_none()) {
    run::ChosenMotion m = run::ChooseMotion(spec, init);
    free = std::move(m.free_points);
    origin = std::move(m.origin);
  } else {
    free = FreePoints(spec, free_points);
    origin = "free_points";
  }
  nlohmann::json summary;
  std::vector<std::vector<double>> rows;
  {
    py::gil_scoped_release release;
    const run::SimulateOutput out = run::SimulateRun(spec, free);
    summary = run::SimulateSummaryJson(out, origin);
    rows = TimeSeriesRows(out.trajectory);
  }
  return py::make_tuple(ToPython(summary), SamplesArray(rows));
}

// N motions judged on the TBB workers (at most `jobs` at once), each into its
// own slot: the same values as N calls of simulate().
py::dict SimulateBatch(const RunSpec& spec, const py::object& points, int jobs) {
  const int n = spec.sim.layout.num_free;
  const Array a = Array::ensure(points);
  if (!a) throw SpecError("points", "must be an array of numbers");
  const bool ok = (a.ndim() == 2 && a.shape(1) == 3 * n) ||
                  (a.ndim() == 3 && a.shape(1) == 3 && a.shape(2) == n);
  if (!ok) {
    throw SpecError("points", "expected shape (N, " + std::to_string(3 * n) + ") or (N, 3, " +
                                  std::to_string(n) + "), got " + ShapeText(a));
  }
  if (jobs < 0 || jobs > 1024) throw SpecError("jobs", "must be 0 (all cores) to 1024");
  const py::ssize_t count = a.shape(0);
  std::vector<std::vector<double>> x(count);
  for (py::ssize_t i = 0; i < count; ++i) {
    x[i].assign(a.data() + i * 3 * n, a.data() + (i + 1) * 3 * n);
    try {
      run::CheckFreePoints(spec, x[i]);
    } catch (const SpecError& e) {
      throw SpecError("points[" + std::to_string(i) + "]", e.issues().front().message);
    }
  }
  std::vector<MotionVerdict> verdicts(count);
  std::atomic<bool> stop{false};
  const int threads = jobs > 0 ? jobs : static_cast<int>(std::thread::hardware_concurrency());
  RunInterruptibly<int>([&] {
    tbb::task_arena arena(std::max(threads, 1));
    arena.execute([&] {
      tbb::parallel_for(py::ssize_t{0}, count, [&](py::ssize_t i) {
        if (!stop.load()) verdicts[i] = run::JudgeRun(spec, x[i]);
      });
    });
    return 0;
  }, &stop, {});
  py::array_t<double> performance(count), violation(count), height(count), distance(count),
      torque_ratio(count), velocity_ratio(count), drift(count);
  py::array_t<bool> feasible(count), simulated(count);
  for (py::ssize_t i = 0; i < count; ++i) {
    const MotionVerdict& v = verdicts[i];
    const MotionSummary& s = v.nominal.steps.front();
    performance.mutable_at(i) = v.performance;
    violation.mutable_at(i) = v.violation;
    feasible.mutable_at(i) = v.feasible;
    simulated.mutable_at(i) = v.simulated;
    height.mutable_at(i) = s.jump_height_m;
    distance.mutable_at(i) = s.jump_distance_m;
    torque_ratio.mutable_at(i) = s.feasibility.torque_ratio;
    velocity_ratio.mutable_at(i) = s.feasibility.velocity_ratio;
    drift.mutable_at(i) = v.nominal.drift;
  }
  py::dict out;
  out["performance"] = performance;
  out["feasible"] = feasible;
  out["violation"] = violation;
  out["simulated"] = simulated;
  out["jump_height_m"] = height;
  out["jump_distance_m"] = distance;
  out["torque_ratio"] = torque_ratio;
  out["velocity_ratio"] = velocity_ratio;
  out["step_drift"] = drift;
  return out;
}

}  // namespace

void AddSimulateBindings(py::module_& m) {
  m.def("keys", [] { return ToPython(RunKeysJson()); },
        "The run keys: name, type, range, default, unit and meaning (as `jumpsweep keys --format json`).");

  py::class_<RunSpec>(m, "Spec", "A validated run: its resolved keys (spec(), not built directly).")
      .def_property_readonly("keys", [](const RunSpec& s) { return ToPython(CanonicalJson(s)); },
                             "The canonical keys, every default explicit (what the run key hashes).")
      .def_property_readonly("run_key", [](const RunSpec& s) { return RunKey(s); })
      .def_property_readonly("free_point_count", [](const RunSpec& s) { return run::FreePointCount(s); })
      .def_property_readonly("num_free", [](const RunSpec& s) { return s.sim.layout.num_free; })
      .def_property_readonly("dt_s", [](const RunSpec& s) { return s.sim.dt_s; })
      .def_property_readonly("t_final_s", [](const RunSpec& s) { return s.sim.t_final_s; })
      .def_property_readonly("free_points",
                             [](const RunSpec& s) -> py::object {
                               if (!s.free_points) return py::none();
                               return py::array_t<double>(s.free_points->size(), s.free_points->data());
                             })
      .def("__repr__", [](const RunSpec& s) {
        return "<jumpsweep.Spec " + RunKey(s).substr(0, 12) + " " + CanonicalJson(s).dump() + ">";
      });

  m.def("_spec", [](const py::dict& keys) { return ResolveRunSpec(ToJson(keys, "")); }, py::arg("keys"));
  m.def("_simulate", &Simulate, py::arg("spec"), py::arg("free_points"), py::arg("init"));
  m.def("_simulate_batch", &SimulateBatch, py::arg("spec"), py::arg("points"), py::arg("jobs"));
  m.def("_initial_guess", [](const RunSpec& spec, const std::string& init) {
    const run::ChosenMotion c = run::ChooseMotion(spec, init);
    return py::array_t<double>(c.free_points.size(), c.free_points.data());
  }, py::arg("spec"), py::arg("init"));
  m.def("_columns", [] { return TimeSeriesColumns(); });
}

}  // namespace jumpsweep::python
