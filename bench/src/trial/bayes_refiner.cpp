// Measured refinement by Bayesian optimisation within a trust region: a Gaussian process (squared
// exponential kernel, length scale by marginal likelihood over a short grid) fitted to the trials
// so far, each trial's noise its own measured spread; the next trial the candidate of greatest
// expected improvement inside a box around the best, the box growing after successes and
// shrinking after failures (so that a handful of trials are not spent on the far corners).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <random>

#include "swimbench/bench/trial/gait_refiner.hpp"

namespace swimbench::bench {
namespace {

struct Observation {
  Eigen::VectorXd u;  // in the unit cube of the subspace's bounds
  double y = 0.0;     // signed efficiency, larger is better
  double noise = 0.0;
};

class Surrogate {
 public:
  Surrogate(const std::vector<Observation>& obs, double length) : obs_(obs), length_(length) {
    const Eigen::Index n = static_cast<Eigen::Index>(obs.size());
    Eigen::VectorXd y(n);
    for (Eigen::Index i = 0; i < n; ++i) y(i) = obs[static_cast<std::size_t>(i)].y;
    mean_ = y.mean();
    const double spread = y.size() > 1 ? (y.array() - mean_).square().mean() : 0.0;
    // The prior's scale: what the data vary by, and at least 5 % of the efficiency.
    signal_ = std::max({spread, std::pow(0.05 * y.cwiseAbs().maxCoeff(), 2), 1e-18});
    Eigen::MatrixXd k(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j)
        k(i, j) = kernel(obs[static_cast<std::size_t>(i)].u, obs[static_cast<std::size_t>(j)].u);
    for (Eigen::Index i = 0; i < n; ++i)
      k(i, i) += std::pow(obs[static_cast<std::size_t>(i)].noise, 2) + 1e-6 * signal_;
    llt_.compute(k);
    alpha_ = llt_.solve((y.array() - mean_).matrix());
    const Eigen::MatrixXd l = llt_.matrixL();
    likelihood_ =
        -0.5 * (y.array() - mean_).matrix().dot(alpha_) - l.diagonal().array().log().sum();
  }

  double log_likelihood() const { return likelihood_; }

  void predict(const Eigen::VectorXd& u, double& mean, double& sd) const {
    const Eigen::Index n = static_cast<Eigen::Index>(obs_.size());
    Eigen::VectorXd ks(n);
    for (Eigen::Index i = 0; i < n; ++i) ks(i) = kernel(u, obs_[static_cast<std::size_t>(i)].u);
    mean = mean_ + ks.dot(alpha_);
    const Eigen::VectorXd v = llt_.matrixL().solve(ks);
    sd = std::sqrt(std::max(1e-18, signal_ - v.squaredNorm()));
  }

 private:
  double kernel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
    return signal_ * std::exp(-(a - b).squaredNorm() / (2 * length_ * length_));
  }
  const std::vector<Observation>& obs_;
  double length_, mean_ = 0.0, signal_ = 1.0, likelihood_ = 0.0;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd alpha_;
};

Surrogate best_surrogate(const std::vector<Observation>& obs) {
  if (obs.size() < 4) return Surrogate(obs, 0.3);
  double best_length = 0.3, best = -HUGE_VAL;
  for (double length : {0.1, 0.2, 0.35, 0.6}) {
    const double ll = Surrogate(obs, length).log_likelihood();
    if (ll > best) best = ll, best_length = length;
  }
  return Surrogate(obs, best_length);
}

double expected_improvement(double mean, double sd, double incumbent) {
  const double z = (mean - incumbent) / sd;
  const double cdf = 0.5 * std::erfc(-z / std::sqrt(2.0));
  const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2 * M_PI);
  return (mean - incumbent) * cdf + sd * pdf;
}

// The candidate of greatest expected improvement in the box of half-width `radius` around
// `centre` (a seeded random sample: the same data give the same point).
Eigen::VectorXd next_point(const std::vector<Observation>& obs, const Eigen::VectorXd& centre,
                           double radius) {
  const Surrogate gp = best_surrogate(obs);
  double incumbent = -HUGE_VAL, m = 0, sd = 0;
  for (const auto& o : obs) {
    gp.predict(o.u, m, sd);
    incumbent = std::max(incumbent, m);  // the best believed, not the luckiest measured
  }
  std::mt19937 rng(static_cast<unsigned>(1000 + obs.size()));
  std::uniform_real_distribution<double> box(-1.0, 1.0);
  Eigen::VectorXd best = centre;
  double best_ei = -1.0;
  for (int c = 0; c < 2000; ++c) {
    Eigen::VectorXd u = centre;
    for (Eigen::Index i = 0; i < u.size(); ++i)
      u(i) = std::clamp(u(i) + radius * box(rng), 0.0, 1.0);
    gp.predict(u, m, sd);
    const double ei = expected_improvement(m, sd, incumbent);
    if (ei > best_ei) best_ei = ei, best = u;
  }
  return best;
}

}  // namespace

RefineResult refine_gait_bayes(const optimizer::GaitFile& start, int budget,
                               const std::function<RefineStep(const std::vector<double>&)>& trial,
                               const RefineStep* known_start, const std::vector<int>& harmonics) {
  const auto [lo, hi] = refine_bounds(start.gait.size(), harmonics);
  const std::size_t n = lo.size();
  auto to_point = [&](const Eigen::VectorXd& u) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i)
      x[i] = lo[i] + u(static_cast<Eigen::Index>(i)) * (hi[i] - lo[i]);
    return x;
  };
  const std::vector<double> x0 = open_loop_point(start, harmonics);
  Eigen::VectorXd u(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i)
    u(static_cast<Eigen::Index>(i)) = (x0[i] - lo[i]) / (hi[i] - lo[i]);
  RefineResult out;
  out.best = x0;
  std::vector<Observation> obs;
  double sign = 0.0, worst = 0.0, radius = 0.2;
  int best_index = -1, failures = 0, successes = 0;
  for (int k = 0; out.trials < budget || (k == 0 && known_start); ++k) {
    RefineStep s;
    if (k == 0 && known_start) {
      s = *known_start;
    } else {
      try {
        s = trial(to_point(u));
      } catch (const RefineStop&) {
        break;
      }
      ++out.trials;
    }
    if (s.valid && sign == 0.0) sign = s.efficiency < 0 ? -1.0 : 1.0;
    const double y = s.valid ? sign * s.efficiency : worst;
    worst = obs.empty() ? y : std::min(worst, y);
    const bool better =
        s.valid && (best_index < 0 || y > obs[static_cast<std::size_t>(best_index)].y);
    obs.push_back({u, y, s.valid ? std::abs(s.spread) : 0.0});
    if (better) {
      best_index = static_cast<int>(obs.size()) - 1;
      out.best = to_point(u);
      out.best_efficiency = s.efficiency;
      if (++successes >= 2) radius = std::min(0.5, 1.5 * radius), successes = 0;
      failures = 0;
    } else if (k > 0) {
      successes = 0;
      if (++failures >= 2) radius = std::max(0.03, 0.5 * radius), failures = 0;
    }
    if (out.trials >= budget) break;
    const Eigen::VectorXd centre =
        best_index >= 0 ? obs[static_cast<std::size_t>(best_index)].u : obs.front().u;
    u = next_point(obs, centre, radius);
  }
  return out;
}

}  // namespace swimbench::bench
