#include "swimbench/bench/trial/actuator_identification.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "swimbench/optimizer/measured_cost.hpp"

namespace swimbench::bench {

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
