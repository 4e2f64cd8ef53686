#include "rod_kinematics.hpp"

#include <cmath>

namespace swimbench::bench::rod {

Frames frames(const Eigen::VectorXd& q, int segments) {
  Frames f;
  f.t.resize(static_cast<std::size_t>(segments));
  f.n.resize(static_cast<std::size_t>(segments));
  for (int i = 0; i < segments; ++i) {
    const double c = std::cos(q[2 + i]), s = std::sin(q[2 + i]);
    f.t[static_cast<std::size_t>(i)] = {c, s};
    f.n[static_cast<std::size_t>(i)] = {-s, c};
  }
  return f;
}

void pull_back(const Frames& f, double h, const std::vector<Eigen::Matrix2d>& a,
               Eigen::MatrixXd& g) {
  const int n = static_cast<int>(f.t.size());
  g.setZero(n + 2, n + 2);
  // tail_sum[k] = sum_{i >= k} h A_i
  std::vector<Eigen::Matrix2d> tail_sum(static_cast<std::size_t>(n) + 1, Eigen::Matrix2d::Zero());
  for (int k = n - 1; k >= 0; --k) tail_sum[k] = tail_sum[k + 1] + h * a[k];
  g.topLeftCorner<2, 2>() = tail_sum[0];
  const double h2 = h * h, h3 = h2 * h;
  std::vector<Eigen::Vector2d> u(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d& nk = f.n[k];
    const Eigen::Vector2d xy = (h * tail_sum[k + 1] + 0.5 * h2 * a[k]) * nk;
    g(0, 2 + k) = g(2 + k, 0) = xy.x();
    g(1, 2 + k) = g(2 + k, 1) = xy.y();
    u[k] = (h2 * tail_sum[k + 1] + 0.5 * h3 * a[k]) * nk;
    g(2 + k, 2 + k) = nk.dot((h2 * tail_sum[k + 1] + (h3 / 4 + h3 / 12) * a[k]) * nk);
  }
  for (int k = 1; k < n; ++k) {
    for (int j = 0; j < k; ++j) g(2 + j, 2 + k) = g(2 + k, 2 + j) = f.n[j].dot(u[k]);
  }
}

std::vector<Eigen::Vector2d> midpoint_velocities(const Frames& f, double h,
                                                 const Eigen::VectorXd& qdot) {
  const int n = static_cast<int>(f.t.size());
  std::vector<Eigen::Vector2d> c(static_cast<std::size_t>(n));
  Eigen::Vector2d node(qdot[0], qdot[1]);
  for (int i = 0; i < n; ++i) {
    c[i] = node + 0.5 * h * qdot[2 + i] * f.n[i];
    node += h * qdot[2 + i] * f.n[i];
  }
  return c;
}

Eigen::VectorXd generalised_force(const Frames& f, double h,
                                  const std::vector<Eigen::Vector2d>& per_length,
                                  const Eigen::Vector2d& tail_force) {
  const int n = static_cast<int>(f.t.size());
  Eigen::VectorXd out(n + 2);
  Eigen::Vector2d beyond = Eigen::Vector2d::Zero();  // sum_{i > k} h f_i
  for (int k = n - 1; k >= 0; --k) {
    out[2 + k] = f.n[k].dot(h * beyond + 0.5 * h * h * per_length[k]);
    beyond += h * per_length[k];
  }
  out[0] = beyond.x() + tail_force.x();
  out[1] = beyond.y() + tail_force.y();
  return out;
}

void add_joint_matrix(const std::vector<double>& weights, double scale, Eigen::MatrixXd& g) {
  for (std::size_t j = 1; j <= weights.size(); ++j) {
    const double w = scale * weights[j - 1];
    const Eigen::Index a = static_cast<Eigen::Index>(2 + j - 1), b = a + 1;
    g(a, a) += w;
    g(b, b) += w;
    g(a, b) -= w;
    g(b, a) -= w;
  }
}

void apply_joint_matrix(const std::vector<double>& weights, double scale, const Eigen::VectorXd& q,
                        Eigen::VectorXd& out) {
  for (std::size_t j = 1; j <= weights.size(); ++j) {
    const Eigen::Index a = static_cast<Eigen::Index>(2 + j - 1), b = a + 1;
    const double m = scale * weights[j - 1] * (q[b] - q[a]);
    out[b] += m;
    out[a] -= m;
  }
}

Eigen::VectorXd joint_angles(const Eigen::VectorXd& q, int segments) {
  Eigen::VectorXd d(segments - 1);
  for (int j = 1; j < segments; ++j) d[j - 1] = q[2 + j] - q[2 + j - 1];
  return d;
}

}  // namespace swimbench::bench::rod
