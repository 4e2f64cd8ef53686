#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "test_swimmers.hpp"

namespace swimbench::optimizer {
namespace {
using namespace testing;

TEST(SwimmerModel, StraightBodyLiesAlongTheTailAxis) {
  const SwimmerModel model(serpenoid_modes(), low_re(), 50);
  const auto shape = model.shape(Eigen::Vector2d::Zero());
  for (std::size_t n = 0; n < shape.s.size(); ++n) {
    EXPECT_NEAR(shape.point[n].x(), shape.s[n], 1e-14);
    EXPECT_NEAR(shape.point[n].y(), 0.0, 1e-14);
  }
  EXPECT_NEAR(shape.reported_frame.x(), 0.5, 1e-14);
  EXPECT_NEAR(shape.reported_frame.theta(), 0.0, 1e-14);
}

// A constant curvature kappa bends the body into an arc: head at (sin k / k, (1 - cos k) / k).
TEST(SwimmerModel, ConstantCurvatureGivesACircularArcWithSecondOrderError) {
  const double kappa = 2.0;
  auto head_error = [&](int n) {
    const SwimmerModel model({ShapeMode::spline({1.0, 1.0, 1.0})}, low_re(), n);
    const auto shape = model.shape(Eigen::VectorXd::Constant(1, kappa));
    const Eigen::Vector2d exact(std::sin(kappa) / kappa, (1.0 - std::cos(kappa)) / kappa);
    EXPECT_NEAR(shape.theta_after.back(), kappa, 1e-13);
    return (shape.point.back() - exact).norm();
  };
  const double e100 = head_error(100), e200 = head_error(200);
  EXPECT_LT(e100, 1e-4);
  EXPECT_NEAR(e100 / e200, 4.0, 0.1);
}

// Straight body: J(s) = [[1,0,0],[0,1,s],[0,0,1]], so Mff = int J^T mu J ds in closed form.
TEST(SwimmerModel, PulledBackMetricOfAStraightBodyIsAnalytic) {
  for (const auto fluid : {low_re(2.0), high_re(100.0)}) {
    const SwimmerModel model(serpenoid_modes(), fluid, 7);
    const auto lq = model.evaluate(Eigen::Vector2d::Zero(), Need::Metric);
    const Eigen::Vector3d mu = fluid.local_metric();
    Eigen::Matrix3d expected;
    expected << mu(0), 0, 0, 0, mu(1), mu(1) / 2, 0, mu(1) / 2, mu(1) / 3 + mu(2);
    EXPECT_TRUE((lq.pulled_back_metric.topLeftCorner<3, 3>().isApprox(expected, 1e-13)))
        << fluid.name();
  }
}

TEST(SwimmerModel, ReducedMetricIsSymmetricPositiveDefinite) {
  for (const auto fluid : {low_re(), high_re()}) {
    const SwimmerModel model(two_spline_modes(), fluid, 100);
    const auto lq = model.evaluate(Eigen::Vector2d(2.3, -1.1), Need::Metric);
    EXPECT_TRUE(lq.metric.isApprox(lq.metric.transpose(), 1e-14));
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(lq.metric);
    EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  }
}

TEST(SwimmerModel, MetricDerivativeMatchesCentralDifferences) {
  const Design mixed = {ShapeMode::spline({0.3, -0.2, 0.9, 0.4, -0.6}),
                        ShapeMode::fourier(1, FourierPhase::Sin), ShapeMode::joint(0.55)};
  for (const auto fluid : {low_re(), high_re()}) {
    const SwimmerModel model(mixed, fluid, 60);
    const Eigen::Vector3d b(1.2, -2.0, 0.7);
    const auto lq = model.evaluate(b, Need::MetricDerivative);
    for (int k = 0; k < 3; ++k) {
      const double e = 1e-5;
      Eigen::Vector3d bp = b, bm = b;
      bp(k) += e;
      bm(k) -= e;
      const Eigen::MatrixXd fd = (model.evaluate(bp).metric - model.evaluate(bm).metric) / (2 * e);
      EXPECT_LT((lq.metric_derivative[k] - fd).norm(), 1e-6 * (1.0 + fd.norm()))
          << fluid.name() << " k=" << k;
    }
  }
}

// Integrating the paper's field A(s) against a mode gives that mode's column of the connection:
// exactly for a joint (A at the joint), and to second order for a smooth mode.
TEST(SwimmerModel, ConnectionFieldReproducesTheReducedConnection) {
  const Design design = {ShapeMode::joint(0.4), ShapeMode::fourier(1, FourierPhase::Cos)};
  for (const auto fluid : {low_re(), high_re()}) {
    const SwimmerModel model(design, fluid, 400);
    const Eigen::Vector2d b(0.8, 3.0);
    const auto lq = model.evaluate(b, Need::Connection);
    const Matrix3X field = model.connection_field(b);
    const auto& s = model.nodes();
    const int joint_node = static_cast<int>(std::find(s.begin(), s.end(), 0.4) - s.begin());
    ASSERT_LT(joint_node, model.node_count());
    EXPECT_TRUE(field.col(joint_node).isApprox(lq.connection.col(0), 1e-11)) << fluid.name();
    Eigen::Vector3d integral = Eigen::Vector3d::Zero();
    for (int n = 0; n + 1 < model.node_count(); ++n)
      integral += (s[n + 1] - s[n]) / 2 *
                  (field.col(n) * design[1].curvature(s[n]) +
                   field.col(n + 1) * design[1].curvature(s[n + 1]));
    EXPECT_LT((integral - lq.connection.col(1)).norm(), 1e-3 * lq.connection.col(1).norm())
        << fluid.name();
  }
}

}  // namespace
}  // namespace swimbench::optimizer

namespace swimbench::optimizer {
namespace {
using namespace testing;

// The fixed-size fast path (1 to 10 modes) and the general path compute the same quantities.
TEST(SwimmerModel, FastPathAgreesWithTheGeneralPath) {
  const std::vector<Design> designs = {
      {ShapeMode::fourier(2, FourierPhase::Sin)},
      serpenoid_modes(),
      three_link_modes(),
      {ShapeMode::joint(0.3), ShapeMode::spline({0.2, 1.0, -0.4, 0.3}),
       ShapeMode::fourier(1, FourierPhase::Cos)},
      unit_spline_modes(10)};
  for (const auto& design : designs) {
    for (const auto fluid : {low_re(), high_re()}) {
      const SwimmerModel model(design, fluid, 57);
      auto ws = model.make_workspace();
      const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(model.mode_count(), 1.7, -0.9);
      for (const Need need : {Need::Connection, Need::Metric}) {
        LocalQuantities fast, general;
        model.evaluate(b.data(), need, fast, ws);
        model.evaluate_generic(b.data(), need, general, ws);
        EXPECT_TRUE(fast.connection.isApprox(general.connection, 1e-13)) << design[0].describe();
        EXPECT_NEAR(fast.reported_frame.x(), general.reported_frame.x(), 1e-14);
        EXPECT_NEAR(fast.reported_frame.theta(), general.reported_frame.theta(), 1e-14);
        if (need == Need::Metric) {
          EXPECT_TRUE(fast.metric.isApprox(general.metric, 1e-13));
        }
      }
    }
  }
}

}  // namespace
}  // namespace swimbench::optimizer
