#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

#include "swimbench/optimizer/evaluation.hpp"

namespace swimbench::optimizer {

double gait_cost(const SwimmerModel& model, const Gait& gait, int samples) {
  if (gait.size() != model.mode_count())
    throw std::invalid_argument("the gait has a different number of shape variables than modes");
  if (samples < 4) throw std::invalid_argument("too few time samples for the cost");
  const int m = model.mode_count();
  const bool high = model.fluid().re == Regime::High;
  auto ws = model.make_workspace();
  LocalQuantities lq;
  Eigen::VectorXd b(m), bdot(m), bddot(m), c(m);
  double sum = 0.0;
  for (int j = 0; j < samples; ++j) {
    gait.sample(static_cast<double>(j) / samples, b.data(), bdot.data(), bddot.data());
    model.evaluate(b.data(), high ? Need::MetricDerivative : Need::Metric, lq, ws);
    if (!high) {
      sum += std::sqrt(std::max(0.0, bdot.dot(lq.metric * bdot)));
      continue;
    }
    // C_i = ((dM/dt) bdot)_i - 1/2 bdot' (dM/db_i) bdot.
    Eigen::MatrixXd mdot = Eigen::MatrixXd::Zero(m, m);
    for (int k = 0; k < m; ++k) mdot += lq.metric_derivative[k] * bdot(k);
    c = mdot * bdot;
    for (int i = 0; i < m; ++i) c(i) -= 0.5 * bdot.dot(lq.metric_derivative[i] * bdot);
    const Eigen::VectorXd a = bddot + lq.metric.ldlt().solve(c);
    sum += a.dot(lq.metric * a);
  }
  sum /= samples;
  return high ? std::pow(std::max(0.0, sum), 0.25) : sum;
}

}  // namespace swimbench::optimizer
