#include "engine/opt/lm_solve.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "engine/opt/cost_function.h"

namespace jumpsweep {
namespace {

// 0.5 |r|^2 at x, or nullopt when the simulation fails.
std::optional<double> CostAt(const JumpCost& cost, const std::vector<double>& x) {
  std::unique_ptr<ceres::CostFunction> f(MakeCostFunction(&cost));
  std::vector<double> r(cost.layout().num_residuals);
  const double* params[] = {x.data()};
  if (!f->Evaluate(params, r.data(), nullptr)) return std::nullopt;
  double c = 0;
  for (double ri : r) c += 0.5 * ri * ri;
  return c;
}

// The penalty weights (all but performance) times `scale`.
Weights ScalePenalties(Weights w, double scale) {
  for (double* x : {&w.torque, &w.velocity, &w.posture, &w.rate, &w.drift, &w.height, &w.touchdown}) {
    *x *= scale;
  }
  return w;
}

// Levenberg-Marquardt, dense QR, one thread, silent.
ceres::Solver::Options SolverOptions(const SolverSettings& s, int max_iterations) {
  ceres::Solver::Options opt;
  opt.minimizer_type = ceres::TRUST_REGION;
  opt.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  opt.linear_solver_type = ceres::DENSE_QR;
  opt.num_threads = 1;
  opt.max_num_iterations = max_iterations;
  opt.function_tolerance = s.function_tolerance;
  opt.gradient_tolerance = s.gradient_tolerance;
  opt.parameter_tolerance = s.parameter_tolerance;
  opt.logging_type = ceres::SILENT;
  opt.minimizer_progress_to_stdout = false;
  return opt;
}

// Keeps the point after every successful LM step: with
// update_state_every_iteration, Ceres has written it into the parameter
// block when the callback runs.
class PathRecorder : public ceres::IterationCallback {
 public:
  PathRecorder(const std::vector<double>* x, std::vector<std::vector<double>>* path)
      : x_(x), path_(path) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& it) override {
    if (it.iteration > 0 && it.step_is_successful) path_->push_back(*x_);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const std::vector<double>* x_;
  std::vector<std::vector<double>>* path_;
};

}  // namespace

LmSolution SolveLm(const JumpCostParams& params, const RobotModel& model, const JointSplines& splines,
                   const SolverSettings& solver, std::vector<double> x, int stages,
                   const std::string& label) {
  LmSolution out;
  out.x = std::move(x);
  out.initial_cost = CostAt(JumpCost(params, model, splines), out.x).value_or(0.0);
  out.path = {out.x};
  PathRecorder recorder(&out.x, &out.path);
  for (int stage = 0; stage < stages; ++stage) {
    JumpCostParams staged = params;
    staged.weights = ScalePenalties(params.weights, std::pow(10.0, stage - stages + 1));
    const JumpCost cost(staged, model, splines);
    ceres::Problem::Options popt;
    popt.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem problem(popt);
    problem.AddResidualBlock(MakeCostFunction(&cost), nullptr, out.x.data());
    const int budget = stage == stages - 1 ? std::max(solver.max_iterations - out.iterations, 0)
                                           : solver.max_iterations / stages;
    ceres::Solver::Summary summary;
    ceres::Solver::Options options = SolverOptions(solver, budget);
    options.update_state_every_iteration = true;
    options.callbacks.push_back(&recorder);
    ceres::Solve(options, &problem, &summary);
    // Debugging aid (optimize --ceres-report): Ceres' full report per stage.
    if (solver.print_ceres_report) {
      std::cerr << label << " stage " << stage << "\n" << summary.FullReport() << "\n";
    }
    out.final_cost = summary.final_cost;
    out.iterations += std::max(static_cast<int>(summary.iterations.size()) - 1, 0);
    out.failed = summary.termination_type == ceres::FAILURE;
    out.termination = ceres::TerminationTypeToString(summary.termination_type);
    out.message = summary.message;
    if (out.failed) break;
  }
  return out;
}

}  // namespace jumpsweep
