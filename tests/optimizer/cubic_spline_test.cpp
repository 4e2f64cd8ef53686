#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "swimbench/optimizer/cubic_spline.hpp"

namespace swimbench::optimizer {
namespace {
constexpr double kPi = std::numbers::pi;

TEST(NaturalCubicSpline, InterpolatesAndReproducesStraightLines) {
  std::vector<double> y;
  for (int j = 0; j < 10; ++j) y.push_back(0.3 - 1.7 * j / 9.0);
  const NaturalCubicSpline sp(y);
  for (int j = 0; j < 10; ++j) EXPECT_NEAR(sp.value(j / 9.0), y[j], 1e-14);
  for (double s : {0.0, 0.123, 0.5, 0.77, 1.0}) {
    EXPECT_NEAR(sp.value(s), 0.3 - 1.7 * s, 1e-13);
    EXPECT_NEAR(sp.derivative(s), -1.7, 1e-12);
    EXPECT_NEAR(sp.integral(s), 0.3 * s - 0.85 * s * s, 1e-13);
  }
}

TEST(NaturalCubicSpline, EndCurvatureVanishes) {
  const NaturalCubicSpline sp({0.0, 1.0, -0.5, 2.0, 0.3});
  const double e = 1e-5;
  const double interior = (sp.value(0.5 + e) - 2 * sp.value(0.5) + sp.value(0.5 - e)) / (e * e);
  EXPECT_GT(std::abs(interior), 10.0);  // the spline does bend inside
  // One-sided difference of the analytic slope: error O(d) times the third derivative.
  const double d = 1e-7;
  EXPECT_NEAR((sp.derivative(d) - sp.derivative(0.0)) / d, 0.0, 1e-3);
  EXPECT_NEAR((sp.derivative(1.0) - sp.derivative(1.0 - d)) / d, 0.0, 1e-3);
}

TEST(NaturalCubicSpline, IntegralMatchesFineQuadrature) {
  const NaturalCubicSpline sp({0.1, 0.5, 0.9, 1.0, 0.8, 0.3, -0.2, -0.6, -0.9, -1.0});
  const int n = 20000;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) sum += sp.value((k + 0.5) * 0.73 / n) * 0.73 / n;
  EXPECT_NEAR(sp.integral(0.73), sum, 1e-9);
}

TEST(PeriodicCubicSpline, IsTwiceContinuousAcrossThePeriod) {
  const PeriodicCubicSpline sp({1.0, 0.2, -0.7, 0.4, 1.3, -0.1});
  const auto a = sp.sample(1.0 - 1e-9), b = sp.sample(1e-9);
  EXPECT_NEAR(a.value, b.value, 1e-7);
  EXPECT_NEAR(a.rate, b.rate, 1e-6);
  EXPECT_NEAR(a.acceleration, b.acceleration, 1e-5);
  EXPECT_NEAR(sp.value(1.0 / 6.0), 0.2, 1e-14);
  EXPECT_NEAR(sp.value(2.0 + 1.0 / 6.0), 0.2, 1e-12);  // periodic in t
}

TEST(PeriodicCubicSpline, ApproximatesACosineToFourthOrder) {
  auto max_error = [](int n) {
    std::vector<double> y;
    for (int j = 0; j < n; ++j) y.push_back(std::cos(2 * kPi * j / n));
    const PeriodicCubicSpline sp(y);
    double err = 0.0;
    for (int k = 0; k < 1000; ++k)
      err = std::max(err, std::abs(sp.value(k / 1000.0) - std::cos(2 * kPi * k / 1000.0)));
    return err;
  };
  const double e10 = max_error(10), e20 = max_error(20);
  EXPECT_LT(e10, 2e-3);
  EXPECT_GT(e10 / e20, 12.0);  // fourth order: 16
  EXPECT_LT(e10 / e20, 20.0);
}

}  // namespace
}  // namespace swimbench::optimizer
