// Directional derivatives of the connection and the reduced metric, against central differences.
#include <gtest/gtest.h>

#include "test_swimmers.hpp"

namespace swimbench::optimizer {
namespace {
using namespace testing;

const std::vector<double> kControl = {0.3, -0.2, 0.9, 0.4, -0.6};

Design mixed(const std::vector<double>& control) {
  return {ShapeMode::spline(control), ShapeMode::fourier(1, FourierPhase::Sin),
          ShapeMode::joint(0.55)};
}

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / (1e-12 + b.norm());
}

TEST(Derivative, AlongShapeVariablesMatchesDifferences) {
  for (const auto fluid : {low_re(), high_re()}) {
    const SwimmerModel model(mixed(kControl), fluid, 60);
    const Eigen::Vector3d b(1.2, -2.0, 0.7);
    for (int k = 0; k < 3; ++k) {
      const auto d = model.derivative(b, model.shape_direction(k), Need::Metric);
      const double h = 1e-6;
      Eigen::Vector3d bp = b, bm = b;
      bp(k) += h;
      bm(k) -= h;
      const auto p = model.evaluate(bp), m = model.evaluate(bm);
      EXPECT_LT(rel(d.connection, (p.connection - m.connection) / (2 * h)), 1e-6)
          << fluid.name() << " k=" << k;
      EXPECT_LT(rel(d.metric, (p.metric - m.metric) / (2 * h)), 1e-6) << fluid.name() << " k=" << k;
      // The same derivative as the metric-derivative path.
      EXPECT_LT(rel(d.metric, model.evaluate(b, Need::MetricDerivative).metric_derivative[k]),
                1e-10);
    }
  }
}

TEST(Derivative, AlongAModeControlPointMatchesDifferences) {
  for (const auto fluid : {low_re(), high_re()}) {
    const Eigen::Vector3d b(1.2, -2.0, 0.7);
    for (int j : {0, 2, 4}) {
      std::vector<double> unit(kControl.size(), 0.0);
      unit[j] = 1.0;
      const ShapeMode basis = ShapeMode::spline(unit);
      const SwimmerModel model(mixed(kControl), fluid, 60);
      const auto dir = model.mode_direction(
          b, 0, [&](double s, bool after) { return basis.tangent_angle(s, after); });
      const auto d = model.derivative(b, dir, Need::Metric);
      const double h = 1e-6;
      auto cp = kControl, cm = kControl;
      cp[j] += h;
      cm[j] -= h;
      const auto p = SwimmerModel(mixed(cp), fluid, 60).evaluate(b),
                 m = SwimmerModel(mixed(cm), fluid, 60).evaluate(b);
      EXPECT_LT(rel(d.connection, (p.connection - m.connection) / (2 * h)), 1e-6)
          << fluid.name() << " j=" << j;
      EXPECT_LT(rel(d.metric, (p.metric - m.metric) / (2 * h)), 1e-6) << fluid.name() << " j=" << j;
    }
  }
}

}  // namespace
}  // namespace swimbench::optimizer
