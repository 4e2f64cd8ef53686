#include "swimbench/bench/trial/actuator_identification.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "swimbench/optimizer/measured_cost.hpp"

namespace swimbench::bench {

optimizer::Design IdentifiedActuators::design() const {
  optimizer::Design d;
  for (int i = 0; i < shapes.cols(); ++i) {
    std::vector<double> c(static_cast<std::size_t>(shapes.rows()));
    for (int j = 0; j < shapes.rows(); ++j) c[static_cast<std::size_t>(j)] = shapes(j, i);
    d.push_back(optimizer::ShapeMode::spline(c));
  }
  return d;
}

Eigen::MatrixXd lagged_response(const Eigen::MatrixXd& u, double tau, double period_s) {
  const Eigen::Index n = u.rows();
  if (tau <= 0) return u;
  // x[k+1] = a x[k] + (1 - a) u[k] with the setpoint held over each sample, as a controller holds
  // it; the periodic solution starts from x[0] = (1 - a) sum_k a^(n-1-k) u[k] / (1 - a^n).
  const double a = std::exp(-period_s / static_cast<double>(n) / tau);
  Eigen::MatrixXd x(n, u.cols());
  for (Eigen::Index c = 0; c < u.cols(); ++c) {
    double acc = 0.0;
    for (Eigen::Index k = 0; k < n; ++k) acc = a * acc + (1 - a) * u(k, c);
    double v = acc / (1.0 - std::pow(a, static_cast<double>(n)));
    for (Eigen::Index k = 0; k < n; ++k) {
      x(k, c) = v;
      v = a * v + (1 - a) * u(k, c);
    }
  }
  return x;
}

Eigen::MatrixXd lagged_bin_means(const Eigen::MatrixXd& u, double tau, double period_s, int bins) {
  const Eigen::MatrixXd x = lagged_response(u, tau, period_s);
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(bins, u.cols());
  Eigen::VectorXd count = Eigen::VectorXd::Zero(bins);
  for (Eigen::Index k = 0; k < x.rows(); ++k) {
    const int b = static_cast<int>(std::min<Eigen::Index>(bins - 1, k * bins / x.rows()));
    out.row(b) += x.row(k);
    count(b) += 1;
  }
  for (int b = 0; b < bins; ++b)
    if (count(b) > 0) out.row(b) /= count(b);
  return out;
}

namespace {

struct Fit {
  double sse = 0.0;
  Eigen::MatrixXd shapes;
  double conditioning = 0.0;
};

Fit fit_shapes(const std::vector<ActuatorEvidence>& trials, double tau, double period_s) {
  Eigen::Index rows = 0;
  for (const auto& t : trials) rows += t.field.rows();
  const Eigen::Index m = trials.front().setpoints.cols();
  const Eigen::Index points = trials.front().field.cols();
  Eigen::MatrixXd X(rows, m), K(rows, points);
  Eigen::Index r = 0;
  for (const auto& t : trials) {
    const int bins = static_cast<int>(t.field.rows());
    X.middleRows(r, bins) = lagged_bin_means(t.setpoints, tau, period_s, bins);
    K.middleRows(r, bins) = t.field;
    r += bins;
  }
  Fit f;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(X, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  f.conditioning = sv(0) > 0 ? sv(sv.size() - 1) / sv(0) : 0.0;
  f.shapes = svd.solve(K).transpose();  // points x actuators
  f.sse = (K - X * f.shapes.transpose()).squaredNorm();
  return f;
}

}  // namespace

IdentifiedActuators identify_actuators(const std::vector<ActuatorEvidence>& trials, double period_s,
                                       double max_tau) {
  if (trials.empty()) throw IdentificationError("no trial to identify the actuators from");
  for (const auto& t : trials) {
    if (t.field.rows() < 3 || t.field.cols() != trials.front().field.cols() ||
        t.setpoints.cols() != trials.front().setpoints.cols() ||
        t.setpoints.rows() < t.field.rows())
      throw IdentificationError("the trials' fields and setpoints do not have matching sizes");
    if (!t.field.allFinite() || !t.setpoints.allFinite())
      throw IdentificationError("a measured field or a setpoint history is not finite");
  }
  // The residual against the time constant: scanned, then refined by golden sections around the
  // best grid point (it is smooth, but need not be unimodal over the whole range).
  const int grid = 41;
  double best_tau = 0.0, best = fit_shapes(trials, 0.0, period_s).sse;
  for (int i = 1; i < grid; ++i) {
    const double tau = max_tau * i / (grid - 1);
    const double sse = fit_shapes(trials, tau, period_s).sse;
    if (sse < best) best = sse, best_tau = tau;
  }
  const double h = max_tau / (grid - 1);
  double lo = std::max(0.0, best_tau - h), hi = std::min(max_tau, best_tau + h);
  const double g = (std::sqrt(5.0) - 1) / 2;
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  double fa = fit_shapes(trials, a, period_s).sse, fb = fit_shapes(trials, b, period_s).sse;
  for (int it = 0; it < 40 && hi - lo > 1e-5; ++it) {
    if (fa < fb) {
      hi = b, b = a, fb = fa, a = hi - g * (hi - lo);
      fa = fit_shapes(trials, a, period_s).sse;
    } else {
      lo = a, a = b, fa = fb, b = lo + g * (hi - lo);
      fb = fit_shapes(trials, b, period_s).sse;
    }
  }
  const double tau = fa < fb ? a : b;
  const Fit f = fit_shapes(trials, std::min(fa, fb) < best ? tau : best_tau, period_s);
  if (f.conditioning < 1e-3)
    throw IdentificationError(
        "the commanded setpoints do not tell the actuators apart (an identification trial "
        "drives each on its own harmonic)");
  IdentifiedActuators out;
  out.time_constant = std::min(fa, fb) < best ? tau : best_tau;
  out.shapes = f.shapes;
  Eigen::Index n = 0;
  double field_ss = 0.0;
  for (const auto& t : trials) {
    field_ss += t.field.squaredNorm();
    n += t.field.size();
  }
  out.residual_rms = std::sqrt(f.sse / static_cast<double>(n));
  out.field_rms = std::sqrt(field_ss / static_cast<double>(n));
  return out;
}

Eigen::MatrixXd identification_setpoints(int actuators, int samples, double amplitude,
                                         double max_rate, double period_s) {
  Eigen::MatrixXd u(samples, actuators);
  for (int i = 0; i < actuators; ++i) {
    const int h = i + 1;
    const double a = std::min(amplitude, max_rate * period_s / (2 * M_PI * h));
    for (int k = 0; k < samples; ++k)
      u(k, i) = a * std::sin(2 * M_PI * h * static_cast<double>(k) / samples);
  }
  return u;
}

double identify_drag_ratio(const Eigen::MatrixXd& field, double displacement,
                           const optimizer::FluidModel& model_fluid) {
  if (model_fluid.re != optimizer::Regime::Low)
    throw IdentificationError("the drag ratio is a low-Re parameter");
  if (!std::isfinite(displacement) || !field.allFinite())
    throw IdentificationError("no finite measurement to identify the drag ratio from");
  auto predicted = [&](double ratio) {
    optimizer::FluidModel f = model_fluid;
    f.drag_ratio = ratio;
    return optimizer::measured_displacement(field, f).x();
  };
  // Displacement grows in magnitude with the ratio (no motion at 1, drag-based thrust beyond).
  double lo = 1.02, hi = 20.0;
  double flo = std::abs(predicted(lo)) - std::abs(displacement);
  const double fhi = std::abs(predicted(hi)) - std::abs(displacement);
  if (flo > 0 || fhi < 0)
    throw IdentificationError("no drag ratio in [1.02, 20] swims the measured field " +
                              std::to_string(displacement) + " L per cycle");
  for (int it = 0; it < 40 && hi - lo > 1e-4; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double fm = std::abs(predicted(mid)) - std::abs(displacement);
    if ((fm < 0) == (flo < 0))
      lo = mid, flo = fm;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace swimbench::bench
