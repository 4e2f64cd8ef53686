// Directional derivatives of the connection and the reduced metric, against central differences;
// the reverse pass (sensitivities) against those forward derivatives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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

// The reverse pass gives, for one scalar, what the forward pass gives direction by direction:
// checked on joint, fourier and spline modes together, along the shape variables, mode control
// points and one direction that changes every angle and every profile (tail and head side apart).
TEST(Adjoint, ReversePassMatchesTheForwardDerivativeAlongEveryDirection) {
  for (const auto fluid : {low_re(), high_re()}) {
    const SwimmerModel model(mixed(kControl), fluid, 60);
    const Eigen::Vector3d b(1.2, -2.0, 0.7), bd(0.4, 1.1, -0.8);
    const int nodes = model.node_count(), m = 3;
    std::vector<ShapeDirection> dirs;
    for (int k = 0; k < m; ++k) dirs.push_back(model.shape_direction(k));
    for (int j : {0, 2, 4}) {
      std::vector<double> unit(kControl.size(), 0.0);
      unit[j] = 1.0;
      const ShapeMode basis = ShapeMode::spline(unit);
      dirs.push_back(model.mode_direction(
          b, 0, [&](double s, bool after) { return basis.tangent_angle(s, after); }));
    }
    ShapeDirection any;
    for (int n = 0; n < nodes; ++n) {
      any.theta_before.push_back(std::sin(1.3 * n));
      any.theta_after.push_back(std::sin(1.3 * n + 0.2));
      for (int i = 0; i < m; ++i) {
        any.profile_before.push_back(std::cos(0.7 * n + i));
        any.profile_after.push_back(std::cos(0.7 * n + i + 0.1));
      }
    }
    dirs.push_back(any);
    LocalQuantities forward_base;
    const auto forward = model.derivatives(b, dirs, Need::Metric, &forward_base);

    const std::vector<Eigen::Vector3d> lambda = {
        {1.0, 0.0, 0.0}, {0.3, -1.2, 0.5}, {-0.4, 0.8, 2.0}};
    const Eigen::Vector3d v(0.9, -0.3, 0.6), w(-0.2, 1.4, 0.5);
    auto ws = model.make_workspace();
    LocalQuantities cbase, mbase;
    const auto cs = model.connection_sensitivities(b.data(), bd.data(), lambda, ws, &cbase);
    const auto ms = model.metric_sensitivity(b.data(), v, w, ws, &mbase);
    EXPECT_LT(rel(cbase.connection, forward_base.connection), 1e-12) << fluid.name();
    EXPECT_LT(rel(mbase.metric, forward_base.metric), 1e-12) << fluid.name();
    for (std::size_t k = 0; k < dirs.size(); ++k) {
      for (std::size_t r = 0; r < lambda.size(); ++r) {
        const double want = lambda[r].dot(forward[k].connection * bd);
        EXPECT_NEAR(cs[r].dot(dirs[k]), want, 1e-10 * (1.0 + std::abs(want)))
            << fluid.name() << " direction " << k << " lambda " << r;
      }
      const double want = v.dot(forward[k].metric * w);
      EXPECT_NEAR(ms.dot(dirs[k]), want, 1e-10 * (1.0 + std::abs(want)))
          << fluid.name() << " direction " << k;
    }
    // mode_weights against dot(): a mode direction's value from the accumulated weights.
    std::vector<double> before, after;
    ms.mode_weights(0, b(0), 1.0, before, after);
    std::vector<double> unit(kControl.size(), 0.0);
    unit[2] = 1.0;
    const ShapeMode basis = ShapeMode::spline(unit);
    double value = 0.0;
    for (int n = 0; n < nodes; ++n)
      value += before[n] * basis.tangent_angle(model.nodes()[n], false) +
               after[n] * basis.tangent_angle(model.nodes()[n], true);
    EXPECT_NEAR(value, ms.dot(dirs[m + 1]), 1e-12 * (1.0 + std::abs(value))) << fluid.name();
  }
}

// The pass on dual numbers: its value is the double pass's, its rate the derivative of the
// sensitivity as the body moves along a shape direction (against central differences of the
// double pass, which carry only their own truncation error, about 1e-8 here).
TEST(Adjoint, SensitivityRateIsTheDerivativeAlongTheShape) {
  for (const auto fluid : {low_re(), high_re()}) {
    const SwimmerModel model(mixed(kControl), fluid, 60);
    const Eigen::Vector3d b(1.2, -2.0, 0.7), along(0.5, -0.9, 1.3);
    const Eigen::Vector3d v(0.9, -0.3, 0.6), w(-0.2, 1.4, 0.5);
    auto ws = model.make_workspace();
    ShapeSensitivity value, rate;
    model.metric_sensitivity_rate(b.data(), along, v, w, value, rate);
    const ShapeSensitivity at = model.metric_sensitivity(b.data(), v, w, ws);
    const double h = 1e-5;
    const Eigen::Vector3d bp = b + h * along, bm = b - h * along;
    const ShapeSensitivity plus = model.metric_sensitivity(bp.data(), v, w, ws);
    const ShapeSensitivity minus = model.metric_sensitivity(bm.data(), v, w, ws);
    auto check = [&](const std::vector<double>& got_value, const std::vector<double>& want_value,
                     const std::vector<double>& got_rate, const std::vector<double>& p,
                     const std::vector<double>& q, const char* what) {
      ASSERT_EQ(got_rate.size(), p.size()) << what;
      double scale = 0.0;
      for (std::size_t k = 0; k < p.size(); ++k)
        scale = std::max(scale, std::abs((p[k] - q[k]) / (2 * h)));
      ASSERT_GT(scale, 0.0) << what;
      for (std::size_t k = 0; k < p.size(); ++k) {
        EXPECT_NEAR(got_value[k], want_value[k], 1e-12 * (1.0 + std::abs(want_value[k])))
            << fluid.name() << " " << what << " " << k;
        EXPECT_NEAR(got_rate[k], (p[k] - q[k]) / (2 * h), 1e-6 * scale)
            << fluid.name() << " " << what << " " << k;
      }
    };
    check(value.theta_before, at.theta_before, rate.theta_before, plus.theta_before,
          minus.theta_before, "theta before");
    check(value.theta_after, at.theta_after, rate.theta_after, plus.theta_after, minus.theta_after,
          "theta after");
    check(value.profile_before, at.profile_before, rate.profile_before, plus.profile_before,
          minus.profile_before, "profile before");
    check(value.profile_after, at.profile_after, rate.profile_after, plus.profile_after,
          minus.profile_after, "profile after");
  }
}

}  // namespace
}  // namespace swimbench::optimizer
