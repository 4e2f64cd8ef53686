#include "swimbench/optimizer/cubic_spline.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swimbench::optimizer {

NaturalCubicSpline::NaturalCubicSpline(std::vector<double> values) : values_(std::move(values)) {
  const int n = static_cast<int>(values_.size());
  if (n < 2) throw std::invalid_argument("a natural cubic spline needs at least 2 control points");
  h_ = 1.0 / (n - 1);
  second_.assign(n, 0.0);
  if (n > 2) {
    // Thomas algorithm on the interior equations M[j-1] + 4 M[j] + M[j+1] = 6 d2y[j] / h^2.
    const int m = n - 2;
    std::vector<double> c(m), d(m);
    for (int i = 0; i < m; ++i) {
      const int j = i + 1;
      const double rhs = 6.0 * (values_[j + 1] - 2.0 * values_[j] + values_[j - 1]) / (h_ * h_);
      if (i == 0) {
        c[i] = 1.0 / 4.0;
        d[i] = rhs / 4.0;
      } else {
        const double den = 4.0 - c[i - 1];
        c[i] = 1.0 / den;
        d[i] = (rhs - d[i - 1]) / den;
      }
    }
    for (int i = m - 1; i >= 0; --i)
      second_[i + 1] = d[i] - (i + 1 < m ? c[i] * second_[i + 2] : 0.0);
  }
  prefix_.assign(n, 0.0);
  for (int j = 0; j + 1 < n; ++j) {
    // Exact integral of the cubic over a whole interval.
    prefix_[j + 1] = prefix_[j] + h_ * (values_[j] + values_[j + 1]) / 2.0 -
                     h_ * h_ * h_ * (second_[j] + second_[j + 1]) / 24.0;
  }
}

int NaturalCubicSpline::interval(double s) const {
  const int n = static_cast<int>(values_.size());
  const int j = static_cast<int>(std::floor(s / h_));
  return std::clamp(j, 0, n - 2);
}

double NaturalCubicSpline::value(double s) const {
  const int j = interval(s);
  const double a = (j + 1) * h_ - s, b = s - j * h_;
  return (second_[j] * a * a * a + second_[j + 1] * b * b * b) / (6.0 * h_) +
         (values_[j] / h_ - second_[j] * h_ / 6.0) * a +
         (values_[j + 1] / h_ - second_[j + 1] * h_ / 6.0) * b;
}

double NaturalCubicSpline::derivative(double s) const {
  const int j = interval(s);
  const double a = (j + 1) * h_ - s, b = s - j * h_;
  return (-second_[j] * a * a + second_[j + 1] * b * b) / (2.0 * h_) -
         (values_[j] / h_ - second_[j] * h_ / 6.0) +
         (values_[j + 1] / h_ - second_[j + 1] * h_ / 6.0);
}

double NaturalCubicSpline::integral(double s) const {
  const int j = interval(s);
  const double a = (j + 1) * h_ - s, b = s - j * h_;
  // Antiderivative of value() in terms of a and b, taken from the knot j (a = h, b = 0).
  auto anti = [&](double aa, double bb) {
    return (-second_[j] * aa * aa * aa * aa + second_[j + 1] * bb * bb * bb * bb) / (24.0 * h_) -
           (values_[j] / h_ - second_[j] * h_ / 6.0) * aa * aa / 2.0 +
           (values_[j + 1] / h_ - second_[j + 1] * h_ / 6.0) * bb * bb / 2.0;
  };
  return prefix_[j] + anti(a, b) - anti(h_, 0.0);
}

PeriodicCubicSpline::PeriodicCubicSpline(std::vector<double> values) : values_(std::move(values)) {
  const int n = static_cast<int>(values_.size());
  if (n < 3) throw std::invalid_argument("a periodic cubic spline needs at least 3 control points");
  h_ = 1.0 / n;
  // Cyclic system M[j-1] + 4 M[j] + M[j+1] = 6 d2y[j] / h^2; n is small, so solve it densely.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rhs(n);
  for (int j = 0; j < n; ++j) {
    const int jm = (j + n - 1) % n, jp = (j + 1) % n;
    a(j, j) += 4.0;
    a(j, jm) += 1.0;
    a(j, jp) += 1.0;
    rhs(j) = 6.0 * (values_[jp] - 2.0 * values_[j] + values_[jm]) / (h_ * h_);
  }
  const Eigen::VectorXd m = a.partialPivLu().solve(rhs);
  second_.assign(m.data(), m.data() + n);
}

PeriodicCubicSpline::Sample PeriodicCubicSpline::sample(double t) const {
  const int n = static_cast<int>(values_.size());
  double u = t - std::floor(t);
  int j = static_cast<int>(u / h_);
  if (j >= n) j = n - 1;
  const int jp = (j + 1) % n;
  const double a = (j + 1) * h_ - u, b = u - j * h_;
  const double ca = values_[j] / h_ - second_[j] * h_ / 6.0;
  const double cb = values_[jp] / h_ - second_[jp] * h_ / 6.0;
  Sample out;
  out.value = (second_[j] * a * a * a + second_[jp] * b * b * b) / (6.0 * h_) + ca * a + cb * b;
  out.rate = (-second_[j] * a * a + second_[jp] * b * b) / (2.0 * h_) - ca + cb;
  out.acceleration = (second_[j] * a + second_[jp] * b) / h_;
  return out;
}

}  // namespace swimbench::optimizer
