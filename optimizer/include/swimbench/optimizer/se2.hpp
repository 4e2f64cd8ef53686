#pragma once
// SE(2) as a small value type: poses (x, y, theta) and twists [v_x, v_y, omega],
// with the adjoint and co-adjoint operators the paper's kinematics are written in.
#include <Eigen/Core>
#include <cmath>
#include <utility>

namespace swimbench::optimizer {

using Twist = Eigen::Vector3d;  // [v_x, v_y, omega] in a body frame

class SE2 {
 public:
  SE2() = default;
  SE2(double x, double y, double theta) : x_(x), y_(y), theta_(theta) {}

  double x() const { return x_; }
  double y() const { return y_; }
  // Not wrapped: an integrated heading keeps its full turn count.
  double theta() const { return theta_; }
  Eigen::Vector2d translation() const { return {x_, y_}; }

  SE2 operator*(const SE2& o) const {
    const double c = std::cos(theta_), s = std::sin(theta_);
    return {x_ + c * o.x_ - s * o.y_, y_ + s * o.x_ + c * o.y_, theta_ + o.theta_};
  }
  SE2 inverse() const {
    const double c = std::cos(theta_), s = std::sin(theta_);
    return {-(c * x_ + s * y_), s * x_ - c * y_, -theta_};
  }
  Eigen::Vector2d act(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta_), s = std::sin(theta_);
    return {x_ + c * p.x() - s * p.y(), y_ + s * p.x() + c * p.y()};
  }

  // Ad_g maps a twist written in frame g to the same motion written in the parent frame.
  Eigen::Matrix3d adjoint() const {
    const double c = std::cos(theta_), s = std::sin(theta_);
    Eigen::Matrix3d m;
    m << c, -s, y_, s, c, -x_, 0, 0, 1;
    return m;
  }
  // Ad*_g = Ad_g^T acts on wrenches and momenta (the dual of the adjoint).
  Eigen::Matrix3d coadjoint() const { return adjoint().transpose(); }

  static SE2 exp(const Twist& xi) {
    const auto [a, b] = rotation_series(xi.z());
    return {a * xi.x() - b * xi.y(), b * xi.x() + a * xi.y(), xi.z()};
  }

  Twist log() const {
    const auto [a, b] = rotation_series(theta_);
    const double det = a * a + b * b;
    return {(a * x_ + b * y_) / det, (-b * x_ + a * y_) / det, theta_};
  }

 private:
  // sin(w)/w and (1 - cos(w))/w, with their series near zero: the translation part of exp.
  static std::pair<double, double> rotation_series(double w) {
    if (std::abs(w) < 1e-6) return {1.0 - w * w / 6.0, w / 2.0 - w * w * w / 24.0};
    return {std::sin(w) / w, (1.0 - std::cos(w)) / w};
  }

  double x_ = 0.0, y_ = 0.0, theta_ = 0.0;
};

// The se(2) Lie bracket [a, b] (matrix commutator of the twists' hat forms).
inline Twist lie_bracket(const Twist& a, const Twist& b) {
  return {-a.z() * b.y() + b.z() * a.y(), a.z() * b.x() - b.z() * a.x(), 0.0};
}

}  // namespace swimbench::optimizer
