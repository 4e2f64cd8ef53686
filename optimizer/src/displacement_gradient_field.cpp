#include "swimbench/optimizer/displacement_gradient_field.hpp"

#include <cmath>

namespace swimbench::optimizer {

DisplacementGradientField displacement_gradient_field(const SwimmerModel& model, const Gait& gait,
                                                      Direction direction, int time_samples) {
  const int m = model.mode_count(), nodes = model.node_count(), nt = time_samples;
  DisplacementGradientField out;
  out.s = model.nodes();
  for (int q = 0; q < nt; ++q) out.t.push_back(static_cast<double>(q) / nt);
  std::vector<SE2> inner;
  const std::vector<double> stops(out.t.begin() + 1, out.t.end());
  const SE2 g1 = exact_displacement(model, gait, 1e-10, stops, inner).displacement;
  std::vector<SE2> poses{SE2()};
  poses.insert(poses.end(), inner.begin(), inner.end());
  Eigen::Matrix3d to_coordinates = Eigen::Matrix3d::Identity();
  to_coordinates.topLeftCorner<2, 2>() << std::cos(g1.theta()), -std::sin(g1.theta()),
      std::sin(g1.theta()), std::cos(g1.theta());
  const int row = static_cast<int>(direction);

  // A unit curvature impulse at node n: the tangent angle steps by one there (head side).
  std::vector<ShapeDirection> impulses(nodes);
  for (int n = 0; n < nodes; ++n) {
    for (int k = 0; k < nodes; ++k) {
      impulses[n].theta_before.push_back(k > n ? 1.0 : 0.0);
      impulses[n].theta_after.push_back(k >= n ? 1.0 : 0.0);
    }
  }
  out.field.setZero(nt, nodes);
  out.connection.setZero(nt, nodes);
  Eigen::VectorXd b(m), bd(m);
  for (int q = 0; q < nt; ++q) {
    gait.sample(out.t[q], b.data(), bd.data());
    const Eigen::RowVector3d w = (to_coordinates * (g1.inverse() * poses[q]).adjoint()).row(row);
    out.connection.row(q) = w * model.connection_field(b);
    const auto d = model.derivatives(b, impulses, Need::Connection);
    for (int n = 0; n < nodes; ++n) out.field(q, n) = w * (d[n].connection * bd);
  }
  // Minus the time derivative of w' A, periodic, fourth-order central differences.
  const double dt = 1.0 / nt;
  for (int q = 0; q < nt; ++q) {
    auto at = [&](int k) { return out.connection.row(((q + k) % nt + nt) % nt); };
    out.field.row(q) -= (8.0 * (at(1) - at(-1)) - (at(2) - at(-2))) / (12.0 * dt);
  }
  return out;
}

}  // namespace swimbench::optimizer
