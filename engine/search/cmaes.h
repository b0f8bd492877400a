// CMA-ES, the covariance matrix adaptation evolution strategy, in the
// (mu/mu_w, lambda) form of N. Hansen, "The CMA Evolution Strategy: A
// Tutorial" (arXiv:1604.00772, 2016), Table 1 and Sec. B.3 (termination),
// with positive recombination weights only.
//
// Ask/tell: Ask() draws lambda candidates x_i = m + sigma B D z_i with
// z_i ~ N(0, I); the caller evaluates them (in any order, in parallel) and
// Tell() ranks them by fitness (lower is better; ties by index) and updates
// m, sigma, the evolution paths p_sigma, p_c and C. Everything is a pure
// function of the seed and the fitness values, so results do not depend on
// how the evaluations were scheduled.
//
// Random numbers: std::mt19937_64 (its output is fixed by the C++ standard)
// mapped to uniforms and normals (Box-Muller) here, because the standard
// library's distributions are implementation-defined.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "engine/search/search_stop.h"

namespace jumpsweep::search {

// Normal and uniform variates that are the same on every platform.
class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  double Uniform();  // [0, 1)
  double Normal();   // N(0, 1)

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0;
};

struct CmaesOptions {
  int lambda = 0;            // population (0: 4 + floor(3 ln n))
  double tol_x = 1e-5;       // stop when sigma * max sqrt(C_ii) < tol_x
  double tol_fun = 1e-7;     // stop when the best fitness improves by less over the history window
  // The history window, generations (0: Hansen's 10 + ceil(30 n / lambda),
  // 11 at lambda = 768 for n = 15).
  int tol_fun_generations = 0;
  double max_condition = 1e14;  // stop when cond(C) exceeds it
};

class Cmaes {
 public:
  Cmaes(const Eigen::VectorXd& mean, double sigma, uint64_t seed, const CmaesOptions& options = {});

  int lambda() const { return lambda_; }
  int mu() const { return mu_; }  // the candidates recombined (lambda / 2)
  int generation() const { return generation_; }
  double sigma() const { return sigma_; }
  const Eigen::VectorXd& mean() const { return mean_; }

  // The next generation's lambda candidates.
  const std::vector<Eigen::VectorXd>& Ask();
  // Their fitness, in Ask() order (lower is better).
  void Tell(const std::vector<double>& fitness);

  // Not kNone once a termination criterion holds: kTolX, kTolFun,
  // kCondition or kNoEffect (a step leaves the mean unchanged).
  SearchStop stop() const { return stop_; }

 private:
  void UpdateEigen();

  int n_, lambda_, mu_;
  Eigen::VectorXd weights_;  // mu positive weights, sum 1
  double mu_eff_, c_sigma_, d_sigma_, c_c_, c_1_, c_mu_, chi_n_;
  Eigen::VectorXd mean_, p_sigma_, p_c_;
  double sigma_;
  Eigen::MatrixXd C_, B_;     // C = B diag(D^2) B^T
  Eigen::VectorXd D_;
  std::vector<Eigen::VectorXd> z_, y_, x_;  // per candidate: N(0,I), B D z, m + sigma y
  Rng rng_;
  CmaesOptions options_;
  int generation_ = 0;
  std::vector<double> best_history_;  // best fitness per generation
  SearchStop stop_ = SearchStop::kNone;
};

}  // namespace jumpsweep::search
