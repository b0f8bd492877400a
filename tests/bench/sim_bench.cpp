// Benchmarks of the simulation, one optimizer start, one 8-start run, and
// the sweep engine's own overhead per run. Run: build/tests/jumpsweep_bench
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "engine/pipeline/optimize.h"
#include "engine/run/simulate_run.h"
#include "engine/sim/timeseries.h"
#include "engine/sched/scheduler.h"
#include "engine/search/initial_guess.h"
#include "engine/spec/run_motion.h"
#include "engine/sim/simulate_jet.h"
#include "engine/sim/summary.h"
#include "engine/store/run_queue.h"

using namespace jumpsweep;

namespace {
RunSpec BenchSpec() { return ResolveRunSpec({{"robot", "biarticular"}}); }

// The benchmark motion: the default biarticular run's hold-extend guess.
struct BenchMotion {
  RunSpec spec = BenchSpec();
  RobotModel model = spec.Model();
  JointSplines splines = MakeJointSplines(spec.sim);
  std::vector<double> x =
      MakeInitialGuess(InitialGuess::kHoldExtend, spec.sim.layout, spec.sim.q_start, spec.sim.q_final);
};
}  // namespace

// One 100-step vertical-jump simulation in double (hold-extend motion).
static void BM_SimulateDouble(benchmark::State& state) {
  const BenchMotion m;
  const auto& [spec, model, splines, x] = m;
  Trajectory<double> tr;
  for (auto _ : state) {
    Simulate<double>(model, spec.sim, splines, x.data(), &tr);
    benchmark::DoNotOptimize(tr.com.back());
  }
  state.counters["sims_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulateDouble)->Unit(benchmark::kMicrosecond);

// One evaluation of a global search's objective: the simulation above plus
// its summary (jump height, peaks, feasibility). evals_per_s is per core
// (single thread, CPU time).
static void BM_EvaluateDouble(benchmark::State& state) {
  const BenchMotion m;
  const auto& [spec, model, splines, x] = m;
  Trajectory<double> tr;
  for (auto _ : state) {
    Simulate<double>(model, spec.sim, splines, x.data(), &tr);
    const MotionSummary summary = Summarize(spec, model, tr);
    benchmark::DoNotOptimize(summary.performance);
  }
  state.counters["evals_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EvaluateDouble)->Unit(benchmark::kMicrosecond);

// What the Python module's simulate() does in C++ (the cost to compare its
// per-call overhead with, tests/bench/python_bench.py): the run layer's
// simulation at h, its judgement on the step ladder, the summary JSON and
// the time series rows. Arg 0: the default 0.5 s vertical jump (100 steps);
// arg 1: a 0.02 s motion (4 steps), where the call's fixed costs dominate.
static RunSpec PythonBenchSpec(int which) {
  if (which == 0) return BenchSpec();
  return ResolveRunSpec({{"robot", "biarticular"}, {"t_final", 0.02}});
}
static void BM_SimulateRun(benchmark::State& state) {
  const RunSpec spec = PythonBenchSpec(static_cast<int>(state.range(0)));
  const std::vector<double> x = run::ChooseMotion(spec, "hold-extend").free_points;
  for (auto _ : state) {
    const run::SimulateOutput out = run::SimulateRun(spec, x);
    const nlohmann::json j = run::SimulateSummaryJson(out, "free_points");
    const auto rows = TimeSeriesRows(out.trajectory);
    benchmark::DoNotOptimize(j.size() + rows.size());
  }
}
BENCHMARK(BM_SimulateRun)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// One motion of simulate_batch(): the judge's verdict on the step ladder.
static void BM_JudgeRun(benchmark::State& state) {
  const RunSpec spec = PythonBenchSpec(static_cast<int>(state.range(0)));
  const std::vector<double> x = run::ChooseMotion(spec, "hold-extend").free_points;
  for (auto _ : state) benchmark::DoNotOptimize(run::JudgeRun(spec, x).performance);
}
BENCHMARK(BM_JudgeRun)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The same with 15-dimensional Jets: value and full gradient.
static void BM_SimulateJet15(benchmark::State& state) {
  const RunSpec spec = BenchSpec();
  const RobotModel model = spec.Model();
  const JointSplines splines = MakeJointSplines(spec.sim);
  const auto x = MakeInitialGuess(InitialGuess::kHoldExtend, spec.sim.layout, spec.sim.q_start, spec.sim.q_final);
  std::vector<Jet> xj(15);
  for (int i = 0; i < 15; ++i) xj[i] = Jet(x[i], i);
  Trajectory<Jet> tr;
  for (auto _ : state) {
    Simulate<Jet>(model, spec.sim, splines, xj.data(), &tr);
    benchmark::DoNotOptimize(tr.com.back());
  }
}
BENCHMARK(BM_SimulateJet15)->Unit(benchmark::kMillisecond);

// One optimizer start (hold-extend, default solver settings), one core.
static void BM_OptimizeOneStart(benchmark::State& state) {
  const RunSpec spec = BenchSpec();
  for (auto _ : state) benchmark::DoNotOptimize(OptimizeStart(spec, 1).final_cost);
}
BENCHMARK(BM_OptimizeOneStart)->Unit(benchmark::kMillisecond)->Iterations(5);

// One 8-start run, starts in sequence on one core.
static void BM_Optimize8Starts(benchmark::State& state) {
  const RunSpec spec = BenchSpec();
  for (auto _ : state) benchmark::DoNotOptimize(Optimize(spec).objective);
}
BENCHMARK(BM_Optimize8Starts)->Unit(benchmark::kMillisecond)->Iterations(3);

// One run at the default search budget (40000 global evaluations, 3 LM
// starts, 4 polishes), one core: a plain run, a co-design run freeing k and
// theta0 (each evaluation builds its design's model), and a robust run over
// all 14 scenarios (each evaluation simulates 15 models). The time per run
// of a sweep on J cores is about this over J.
static void BM_RunPlain(benchmark::State& state) {
  const RunSpec spec = BenchSpec();
  for (auto _ : state) benchmark::DoNotOptimize(Optimize(spec).objective);
}
BENCHMARK(BM_RunPlain)->Unit(benchmark::kSecond)->Iterations(1);

static void BM_RunCodesign(benchmark::State& state) {
  const RunSpec spec = ResolveRunSpec(
      {{"robot", "biarticular"},
       {"design", {{"spring.stiffness", {0, 50000}}, {"spring.activation_angle_deg", {-130, -10}}}}});
  for (auto _ : state) benchmark::DoNotOptimize(Optimize(spec).objective);
}
BENCHMARK(BM_RunCodesign)->Unit(benchmark::kSecond)->Iterations(1);

static void BM_RunRobust(benchmark::State& state) {
  const RunSpec spec = ResolveRunSpec({{"robot", "biarticular"}, {"robust", {"all"}}});
  for (auto _ : state) benchmark::DoNotOptimize(Optimize(spec).objective);
}
BENCHMARK(BM_RunRobust)->Unit(benchmark::kSecond)->Iterations(1);

// The engine's own cost per run (claiming, scheduling, one transaction per
// finished run with its starts and 101 samples): 1000 runs with
// solver.max_iterations = 0, minus the time of those runs' Optimize calls.
static void BM_EngineOverheadPerRun(benchmark::State& state) {
  const int n = 1000;
  std::vector<SweepRun> runs;
  for (int i = 0; i < n; ++i) {
    SweepRun r;
    r.spec = ResolveRunSpec({{"robot", "conventional"}, {"starts", 1}, {"solver.max_iterations", 0},
                             {"seed", i}});
    r.canonical = CanonicalJson(r.spec);
    r.key = RunKey(r.spec);
    runs.push_back(r);
  }
  double optimize_s = 0;
  {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 50; ++i) benchmark::DoNotOptimize(Optimize(runs[i].spec).objective);
    optimize_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 50;
  }
  for (auto _ : state) {
    state.PauseTiming();
    const std::string path = "/tmp/jumpsweep_bench_" + std::to_string(getpid()) + ".db";
    std::filesystem::remove(path);
    auto db = store::Store::Open(path);
    store::RunList list;
    for (const auto& r : runs) list.emplace_back(r.key, r.canonical.dump());
    store::RunQueue(db).RegisterSweep("bench", "", "", list);
    sched::SchedulerOptions opt;
    opt.jobs = 1;
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    sched::RunAll(db, runs, opt, nullptr);
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.counters["overhead_ms_per_run"] = (total / n - optimize_s) * 1e3;
    state.counters["optimize_ms_per_run"] = optimize_s * 1e3;
    state.PauseTiming();
    std::filesystem::remove(path);
    state.ResumeTiming();
  }
}
BENCHMARK(BM_EngineOverheadPerRun)->Unit(benchmark::kSecond)->Iterations(1);
