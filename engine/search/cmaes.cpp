#include "engine/search/cmaes.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace jumpsweep::search {

double Rng::Uniform() { return (engine_() >> 11) * (1.0 / 9007199254740992.0); }

double Rng::Normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Box-Muller on (0, 1] x [0, 1).
  const double u1 = 1.0 - Uniform(), u2 = Uniform();
  const double r = std::sqrt(-2.0 * std::log(u1)), a = 2.0 * 3.14159265358979323846 * u2;
  spare_ = r * std::sin(a);
  has_spare_ = true;
  return r * std::cos(a);
}

Cmaes::Cmaes(const Eigen::VectorXd& mean, double sigma, uint64_t seed, const CmaesOptions& options)
    : n_(static_cast<int>(mean.size())), mean_(mean), sigma_(sigma), rng_(seed), options_(options) {
  const double n = n_;
  lambda_ = options.lambda > 0 ? options.lambda : 4 + static_cast<int>(std::floor(3 * std::log(n)));
  lambda_ = std::max(lambda_, 2);
  mu_ = lambda_ / 2;
  // w'_i = ln((lambda + 1) / 2) - ln i, i = 1..mu, normalized to sum 1.
  weights_.resize(mu_);
  for (int i = 0; i < mu_; ++i) weights_(i) = std::log((lambda_ + 1) / 2.0) - std::log(i + 1.0);
  weights_ /= weights_.sum();
  mu_eff_ = 1.0 / weights_.squaredNorm();
  // Learning rates (Hansen 2016, Table 1).
  c_sigma_ = (mu_eff_ + 2) / (n + mu_eff_ + 5);
  d_sigma_ = 1 + 2 * std::max(0.0, std::sqrt((mu_eff_ - 1) / (n + 1)) - 1) + c_sigma_;
  c_c_ = (4 + mu_eff_ / n) / (n + 4 + 2 * mu_eff_ / n);
  c_1_ = 2 / ((n + 1.3) * (n + 1.3) + mu_eff_);
  c_mu_ = std::min(1 - c_1_, 2 * (mu_eff_ - 2 + 1 / mu_eff_) / ((n + 2) * (n + 2) + mu_eff_));
  chi_n_ = std::sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));  // E|N(0, I)|
  p_sigma_ = Eigen::VectorXd::Zero(n_);
  p_c_ = Eigen::VectorXd::Zero(n_);
  C_ = Eigen::MatrixXd::Identity(n_, n_);
  B_ = Eigen::MatrixXd::Identity(n_, n_);
  D_ = Eigen::VectorXd::Ones(n_);
  z_.assign(lambda_, Eigen::VectorXd(n_));
  y_.assign(lambda_, Eigen::VectorXd(n_));
  x_.assign(lambda_, Eigen::VectorXd(n_));
}

const std::vector<Eigen::VectorXd>& Cmaes::Ask() {
  for (int k = 0; k < lambda_; ++k) {
    for (int i = 0; i < n_; ++i) z_[k](i) = rng_.Normal();
    y_[k] = B_ * D_.cwiseProduct(z_[k]);
    x_[k] = mean_ + sigma_ * y_[k];
  }
  return x_;
}

void Cmaes::Tell(const std::vector<double>& fitness) {
  std::vector<int> order(lambda_);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return fitness[a] < fitness[b]; });
  ++generation_;
  const double n = n_;

  // Recombination: y_w = sum w_i y_{i:lambda}; m <- m + sigma y_w.
  Eigen::VectorXd y_w = Eigen::VectorXd::Zero(n_), z_w = Eigen::VectorXd::Zero(n_);
  for (int i = 0; i < mu_; ++i) {
    y_w += weights_(i) * y_[order[i]];
    z_w += weights_(i) * z_[order[i]];
  }
  const Eigen::VectorXd old_mean = mean_;
  mean_ += sigma_ * y_w;

  // Step-size path: p_sigma <- (1 - c_s) p_sigma + sqrt(c_s (2 - c_s) mu_eff) C^-1/2 y_w,
  // with C^-1/2 y_w = B z_w.
  p_sigma_ = (1 - c_sigma_) * p_sigma_ + std::sqrt(c_sigma_ * (2 - c_sigma_) * mu_eff_) * (B_ * z_w);
  const double ps_norm = p_sigma_.norm();
  const double h_sigma =
      ps_norm / std::sqrt(1 - std::pow(1 - c_sigma_, 2.0 * generation_)) < (1.4 + 2 / (n + 1)) * chi_n_
          ? 1.0
          : 0.0;
  // Covariance path and the rank-one + rank-mu update of C.
  p_c_ = (1 - c_c_) * p_c_ + h_sigma * std::sqrt(c_c_ * (2 - c_c_) * mu_eff_) * y_w;
  Eigen::MatrixXd rank_mu = Eigen::MatrixXd::Zero(n_, n_);
  for (int i = 0; i < mu_; ++i) rank_mu += weights_(i) * y_[order[i]] * y_[order[i]].transpose();
  const double delta_h = (1 - h_sigma) * c_c_ * (2 - c_c_);
  C_ = (1 - c_1_ - c_mu_ + c_1_ * delta_h) * C_ + c_1_ * p_c_ * p_c_.transpose() + c_mu_ * rank_mu;
  // sigma <- sigma exp((c_s / d_s)(|p_sigma| / E|N(0, I)| - 1)).
  sigma_ *= std::exp((c_sigma_ / d_sigma_) * (ps_norm / chi_n_ - 1));
  UpdateEigen();

  // Termination (Hansen 2016, B.3).
  best_history_.push_back(fitness[order[0]]);
  const int window = options_.tol_fun_generations > 0
                         ? options_.tol_fun_generations
                         : 10 + static_cast<int>(std::ceil(30 * n / lambda_));
  const double spread = sigma_ * C_.diagonal().cwiseSqrt().maxCoeff();
  if (spread < options_.tol_x) {
    stop_ = SearchStop::kTolX;
  } else if (static_cast<int>(best_history_.size()) > window) {
    const auto end = best_history_.end();
    const double recent = *std::min_element(end - window, end);
    const double before = *std::min_element(best_history_.begin(), end - window);
    if (before - recent < options_.tol_fun) stop_ = SearchStop::kTolFun;
  }
  if (stop_ == SearchStop::kNone && D_.maxCoeff() > std::sqrt(options_.max_condition) * D_.minCoeff()) {
    stop_ = SearchStop::kCondition;
  }
  if (stop_ == SearchStop::kNone && mean_ == old_mean) stop_ = SearchStop::kNoEffect;
}

void Cmaes::UpdateEigen() {
  // Keep C exactly symmetric, then C = B diag(D^2) B^T.
  C_ = 0.5 * (C_ + C_.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(C_);
  B_ = es.eigenvectors();
  D_ = es.eigenvalues().cwiseMax(1e-300).cwiseSqrt();
}

}  // namespace jumpsweep::search
