// optimize(), run_sweep() and the CLI's validate and report, from Python,
// interruptible with Ctrl-C (interruptible.h) and with progress polled on
// the calling thread (docs/python.md).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <iostream>
#include <mutex>
#include <sstream>

#include "engine/cli/command_line.h"
#include "engine/result/status.h"
#include "engine/run/optimize_run.h"
#include "engine/run/sweep_run.h"
#include "engine/spec/spec_error.h"
#include "python/bindings/convert.h"
#include "python/bindings/interruptible.h"
#include "python/bindings/modules.h"

namespace jumpsweep::python {
namespace {

// A stream the engine's threads write notes to, line by line, and the
// calling thread drains (with the GIL) into Python's sys.stderr.
class NoteBuffer : public std::streambuf {
 public:
  std::string Drain() {
    std::lock_guard<std::mutex> lock(mu_);
    std::string out;
    out.swap(text_);
    return out;
  }

 protected:
  int overflow(int c) override {
    if (c != EOF) {
      std::lock_guard<std::mutex> lock(mu_);
      text_.push_back(static_cast<char>(c));
    }
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    std::lock_guard<std::mutex> lock(mu_);
    text_.append(s, static_cast<size_t>(n));
    return n;
  }

 private:
  std::mutex mu_;
  std::string text_;
};

void WriteStderr(const std::string& text) {
  if (text.empty()) return;
  py::module_::import("sys").attr("stderr").attr("write")(text);
}

double Since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

py::tuple Optimize(const RunSpec& spec, int jobs, const std::string& db, bool reuse,
                   const py::object& progress, bool quiet) {
  if (jobs < 0 || jobs > 1024) throw SpecError("jobs", "must be 0 (all cores) to 1024");
  std::atomic<bool> stop{false};
  std::atomic<int64_t> tasks{0};
  NoteBuffer notes;
  std::ostream log(&notes);
  run::OptimizeOptions opt;
  opt.jobs = jobs;
  opt.db = db;
  opt.reuse = reuse;
  opt.stop = &stop;
  opt.tasks_done = &tasks;
  opt.log = &log;
  std::string all_notes;
  const auto t0 = std::chrono::steady_clock::now();
  const auto tick = [&] {
    const std::string text = notes.Drain();
    all_notes += text;
    if (!quiet) WriteStderr(text);
    if (!progress.is_none()) {
      py::dict p;
      p["tasks_done"] = tasks.load();
      p["evaluation_budget"] = spec.search.evaluations;
      p["elapsed_s"] = Since(t0);
      progress(p);
    }
  };
  const run::OptimizeOutput out = RunInterruptibly<run::OptimizeOutput>(
      [&] { return run::OptimizeRun(spec, opt); }, &stop, tick, std::chrono::milliseconds(100));
  return py::make_tuple(ToPython(run::OptimizeJson(spec, out)), SamplesArray(out.result.samples), all_notes,
                        out.stored);
}

py::dict RunSweepFrom(const py::object& sweep, const std::string& db_path, int jobs, bool retry_failed,
                      bool reuse, bool cross_seed, int cross_seed_passes, bool allow_large,
                      const py::object& progress, bool quiet) {
  if (jobs < 0 || jobs > 1024) throw SpecError("jobs", "must be 0 (all cores) to 1024");
  if (cross_seed_passes < 1 || cross_seed_passes > 1000) {
    throw SpecError("cross_seed_passes", "must be 1 to 1000");
  }
  SweepOptions sopt;
  sopt.allow_large = allow_large;
  Sweep s;
  std::string path;
  if (py::isinstance<py::str>(sweep) || py::hasattr(sweep, "__fspath__")) {
    path = py::str(py::module_::import("os").attr("fspath")(sweep)).cast<std::string>();
    s = LoadSweep(path, sopt);  // SpecError: nothing written
  } else if (py::isinstance<py::dict>(sweep)) {
    path = "(python)";
    s = LoadSweepText(ToJson(sweep, "sweep").dump(), path, sopt);
  } else {
    throw SpecError("sweep", "must be a sweep file's path or a sweep as a dict");
  }
  store::Store db = store::Store::Open(db_path);
  std::atomic<bool> stop{false};
  NoteBuffer notes;
  std::ostream log(&notes);
  std::mutex mu;
  sched::SchedulerProgress last;
  bool have = false;
  run::SweepRunOptions opt;
  opt.jobs = jobs;
  opt.retry_failed = retry_failed;
  opt.reuse = reuse;
  opt.cross_seed = cross_seed;
  opt.cross_seed_passes = cross_seed_passes;
  opt.log = &log;
  opt.stop = &stop;
  opt.on_progress = [&](const sched::SchedulerProgress& p) {
    std::lock_guard<std::mutex> lock(mu);
    last = p;
    have = true;
  };
  const auto tick = [&] {
    if (!quiet) WriteStderr(notes.Drain());
    if (progress.is_none()) return;
    sched::SchedulerProgress p;
    {
      std::lock_guard<std::mutex> lock(mu);
      if (!have) return;
      p = last;
    }
    py::dict d;
    d[StatusName(RunStatus::kOk)] = p.ok;
    d[StatusName(RunStatus::kInfeasible)] = p.infeasible;
    d[StatusName(RunStatus::kFailed)] = p.failed;
    d[StatusName(RunStatus::kRunning)] = p.running;
    d["to_run"] = p.to_run;
    d["elapsed_s"] = p.elapsed_s;
    d["final"] = p.final;
    progress(d);
  };
  const run::SweepRunReport rep = RunInterruptibly<run::SweepRunReport>(
      [&] { return run::RunSweep(db, s, path, opt); }, &stop, tick, std::chrono::milliseconds(100));
  if (rep.interrupted) throw run::Interrupted();  // stopped other than by this call's Ctrl-C
  py::dict out;
  out["sweep"] = s.name;
  out["runs"] = s.runs.size();
  out[StatusName(RunStatus::kOk)] = rep.runs.ok;
  out[StatusName(RunStatus::kInfeasible)] = rep.runs.infeasible;
  out[StatusName(RunStatus::kFailed)] = rep.runs.failed;
  out["wall_time_s"] = rep.runs.wall_time_s;
  out["failed_in_database"] = rep.failed;
  out["unfinished"] = rep.unfinished.size();
  py::dict cs;
  cs["done"] = rep.cross_seeded && rep.cross_seed.skipped.empty();
  cs["passes"] = rep.cross_seed.passes;
  cs["converged"] = rep.cross_seed.converged;
  cs["improved"] = rep.cross_seed.improved;
  cs["skipped"] = rep.cross_seed.skipped;
  out["cross_seed"] = cs;
  return out;
}

// `jumpsweep ARGS...` in this process, its standard output and error
// captured: (exit code, stdout, stderr).
py::tuple Cli(const std::vector<std::string>& args) {
  std::vector<const char*> argv{"jumpsweep"};
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  int code = 0;
  {
    py::gil_scoped_release release;
    std::streambuf* old_out = std::cout.rdbuf(out.rdbuf());
    std::streambuf* old_err = std::cerr.rdbuf(err.rdbuf());
    try {
      code = cli::RunCommandLine(static_cast<int>(argv.size()), argv.data());
    } catch (...) {
      std::cout.rdbuf(old_out);
      std::cerr.rdbuf(old_err);
      throw;
    }
    std::cout.rdbuf(old_out);
    std::cerr.rdbuf(old_err);
  }
  return py::make_tuple(code, out.str(), err.str());
}

}  // namespace

void AddRunBindings(py::module_& m) {
  m.def("_optimize", &Optimize, py::arg("spec"), py::arg("jobs"), py::arg("db"), py::arg("reuse"),
        py::arg("progress"), py::arg("quiet"));
  m.def("_run_sweep", &RunSweepFrom, py::arg("sweep"), py::arg("db"), py::arg("jobs"),
        py::arg("retry_failed"), py::arg("reuse"), py::arg("cross_seed"), py::arg("cross_seed_passes"),
        py::arg("allow_large"), py::arg("progress"), py::arg("quiet"));
  m.def("_cli", &Cli, py::arg("args"));
}

}  // namespace jumpsweep::python
