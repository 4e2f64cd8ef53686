#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

#include "gait_sweep.hpp"
#include "gauss_legendre.hpp"

namespace swimbench::optimizer {
namespace detail {

GaitSweep sweep_gait(const SwimmerModel& model, const Gait& gait, int samples, bool with_cost) {
  if (gait.size() != model.mode_count())
    throw std::invalid_argument("the gait has a different number of shape variables than modes");
  if (samples < 4) throw std::invalid_argument("too few time samples");
  const int m = model.mode_count();
  const bool high = model.fluid().re == Regime::High;
  const Need need = !with_cost ? Need::Connection : high ? Need::MetricDerivative : Need::Metric;
  auto ws = model.make_workspace();
  LocalQuantities lq;
  GaitSweep out;
  Eigen::VectorXd b(m), bdot(m), bddot(m), c(m);
  Eigen::MatrixXd mdot(m, m);
  for (int j = 0; j < samples; ++j) {
    gait.sample(static_cast<double>(j) / samples, b.data(), bdot.data(), bddot.data());
    model.evaluate(b.data(), need, lq, ws);
    out.first_order += lq.connection * bdot / samples;
    if (!with_cost) continue;
    if (!high) {
      out.cost_rate_mean += std::sqrt(std::max(0.0, bdot.dot(lq.metric * bdot))) / samples;
      continue;
    }
    // Covariant acceleration a = bddot + M^-1 C, C_i = ((dM/dt) bdot)_i - 1/2 bdot' dM/db_i bdot.
    mdot.setZero();
    for (int k = 0; k < m; ++k) mdot += lq.metric_derivative[k] * bdot(k);
    c = mdot * bdot;
    for (int i = 0; i < m; ++i) c(i) -= 0.5 * bdot.dot(lq.metric_derivative[i] * bdot);
    const Eigen::VectorXd a = bddot + lq.metric.ldlt().solve(c);
    out.cost_rate_mean += a.dot(lq.metric * a) / samples;
  }
  return out;
}

double finish_cost(const SwimmerModel& model, const GaitSweep& sweep) {
  // Low Re: path length in the power metric; high Re: fourth root of the squared-force integral.
  return model.fluid().re == Regime::High ? std::pow(std::max(0.0, sweep.cost_rate_mean), 0.25)
                                          : sweep.cost_rate_mean;
}

Twist cone_bracket(const SwimmerModel& model, const Gait& gait, int samples, int radial) {
  if (radial < 1 || samples < 4)
    throw std::invalid_argument("too few quadrature points for the bracket");
  const int m = model.mode_count();
  std::vector<Eigen::VectorXd> b(samples, Eigen::VectorXd(m)), bdot(samples, Eigen::VectorXd(m));
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(m);
  for (int j = 0; j < samples; ++j) {
    gait.sample(static_cast<double>(j) / samples, b[j].data(), bdot[j].data());
    mean += b[j] / samples;
  }
  std::vector<double> r, w;
  gauss_legendre(radial, r, w);
  auto ws = model.make_workspace();
  LocalQuantities lq;
  Twist second = Twist::Zero();
  Eigen::VectorXd point(m), radial_dir(m);
  for (int j = 0; j < samples; ++j) {
    radial_dir = b[j] - mean;
    for (int q = 0; q < radial; ++q) {
      point = mean + r[q] * radial_dir;
      model.evaluate(point.data(), Need::Connection, lq, ws);
      // Surface element of the cone: d/dr = b - mean, d/dt = r bdot.
      second +=
          w[q] * r[q] * lie_bracket(lq.connection * radial_dir, lq.connection * bdot[j]) / samples;
    }
  }
  return second;
}

}  // namespace detail

double gait_cost(const SwimmerModel& model, const Gait& gait, int samples) {
  return detail::finish_cost(model, detail::sweep_gait(model, gait, samples, true));
}

}  // namespace swimbench::optimizer
