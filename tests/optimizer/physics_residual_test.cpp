// The solved body velocity balances the fluid: net drag force and torque vanish at low Re, and
// the total momentum of body and fluid vanishes at high Re. The check takes each node's world
// velocity by finite differences of the kinematics, not through the connection, and integrates
// force (or momentum) densities with the trapezoidal rule.
#include <gtest/gtest.h>

#include "test_swimmers.hpp"

namespace swimbench::optimizer {
namespace {
using namespace testing;

struct Balance {
  double residual, scale;
};

// Net wrench (low Re) or momentum (high Re) about the tail origin for a given tail velocity.
Balance net_balance(const SwimmerModel& model, const Gait& gait, double t, const Twist& xi_tail) {
  const int m = model.mode_count();
  const double dt = 1e-6;
  Eigen::VectorXd b(m), bd(m);
  gait.sample(t, b.data(), bd.data());
  const auto now = model.shape(b);
  const auto ahead = model.shape(gait.shape(t + dt));
  const auto behind = model.shape(gait.shape(t - dt));
  const SE2 g_ahead = SE2::exp(dt * xi_tail), g_behind = SE2::exp(-dt * xi_tail);
  const Eigen::Vector3d mu = model.fluid().local_metric();
  const int nodes = model.node_count();
  std::vector<Eigen::Vector3d> density(nodes), magnitude(nodes);
  for (int n = 0; n < nodes; ++n) {
    const Eigen::Vector2d v =
        (g_ahead.act(ahead.point[n]) - g_behind.act(behind.point[n])) / (2 * dt);
    const double w = (ahead.theta_after[n] - behind.theta_after[n]) / (2 * dt) + xi_tail.z();
    const double th = now.theta_after[n];
    const Eigen::Vector2d e(std::cos(th), std::sin(th)), perp(-std::sin(th), std::cos(th));
    const Eigen::Vector2d f = mu(0) * e.dot(v) * e + mu(1) * perp.dot(v) * perp;
    const Eigen::Vector2d p = now.point[n];
    density[n] = {f.x(), f.y(), p.x() * f.y() - p.y() * f.x() + mu(2) * w};
    magnitude[n] = density[n].cwiseAbs();
  }
  Eigen::Vector3d net = Eigen::Vector3d::Zero(), scale = Eigen::Vector3d::Zero();
  const auto& s = model.nodes();
  for (int n = 0; n + 1 < nodes; ++n) {
    net += (s[n + 1] - s[n]) / 2 * (density[n] + density[n + 1]);
    scale += (s[n + 1] - s[n]) / 2 * (magnitude[n] + magnitude[n + 1]);
  }
  return {net.norm(), scale.norm()};
}

TEST(PhysicsResidual, SolvedBodyVelocityBalancesTheFluid) {
  for (const auto fluid : {low_re(), high_re()}) {
    for (const auto& design : {serpenoid_modes(), two_spline_modes()}) {
      const SwimmerModel model(design, fluid, 400);
      const Gait gait(circle_gait(4.0, 10, 0.2));
      auto ws = model.make_workspace();
      LocalQuantities lq;
      for (double t : {0.0, 0.13, 0.37, 0.71}) {
        Eigen::VectorXd b(2), bd(2);
        gait.sample(t, b.data(), bd.data());
        model.evaluate(b.data(), Need::Connection, lq, ws);
        const Twist xi = lq.tail_connection * bd;
        const Balance solved = net_balance(model, gait, t, xi);
        EXPECT_LT(solved.residual, 1e-4 * solved.scale) << fluid.name() << " t=" << t;
        // Control: the same check rejects a body held still, so it can fail.
        const Balance held = net_balance(model, gait, t, Twist::Zero());
        EXPECT_GT(held.residual, 1e-2 * held.scale) << fluid.name() << " t=" << t;
      }
    }
  }
}

}  // namespace
}  // namespace swimbench::optimizer
