#pragma once
// Cubic splines on uniform knots over [0, 1]: natural (shape modes along the body) and
// periodic (shape variables over one gait period). Both are linear in their control values,
// which is what lets a mode and its shape variable trade scale without changing the body.
#include <vector>

namespace swimbench::optimizer {

class NaturalCubicSpline {
 public:
  // Knots at j/(n-1), j = 0..n-1; kappa'' = 0 at both ends. Requires n >= 2.
  explicit NaturalCubicSpline(std::vector<double> values);

  double value(double s) const;
  double derivative(double s) const;
  double integral(double s) const;  // integral of the spline from 0 to s
  const std::vector<double>& values() const { return values_; }

 private:
  int interval(double s) const;
  std::vector<double> values_;
  std::vector<double> second_;  // second derivatives at the knots
  std::vector<double> prefix_;  // integral from 0 to each knot
  double h_;
};

class PeriodicCubicSpline {
 public:
  // Knots at j/n, j = 0..n-1, period 1; value, slope and curvature continuous across the
  // period's end. Requires n >= 3.
  explicit PeriodicCubicSpline(std::vector<double> values);

  struct Sample {
    double value, rate, acceleration;
  };
  Sample sample(double t) const;
  double value(double t) const { return sample(t).value; }
  const std::vector<double>& values() const { return values_; }

 private:
  std::vector<double> values_;
  std::vector<double> second_;
  double h_;
};

}  // namespace swimbench::optimizer
