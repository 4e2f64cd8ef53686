// The elastic body's geometry: nodes, reported frame, placing, resampled backbone and curvature.
#include <algorithm>
#include <cmath>

#include "rod_kinematics.hpp"
#include "swimbench/bench/plant/elastic_body.hpp"

namespace swimbench::bench {

using optimizer::SE2;

std::vector<Eigen::Vector2d> ElasticBody::nodes() const {
  std::vector<Eigen::Vector2d> r(static_cast<std::size_t>(n_) + 1);
  r[0] = q_.head<2>();
  for (int i = 0; i < n_; ++i)
    r[i + 1] = r[i] + h_ * Eigen::Vector2d(std::cos(q_[2 + i]), std::sin(q_[2 + i]));
  return r;
}

// The reported frame of the model: the centre of the backbone (mean over arclength) and the
// mean tangent angle, both exact for straight segments.
void ElasticBody::update_pose() {
  const auto r = nodes();
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (int i = 0; i < n_; ++i) centre += 0.5 * (r[i] + r[i + 1]);
  pose_ = SE2(centre.x() / n_, centre.y() / n_, q_.tail(n_).mean());
}

void ElasticBody::reposition(const SE2& pose) {
  const SE2 move = pose * pose_.inverse();
  const Eigen::Vector2d tail = q_.head<2>();
  const double c = std::cos(move.theta()), s = std::sin(move.theta());
  q_[0] = move.x() + c * tail.x() - s * tail.y();
  q_[1] = move.y() + s * tail.x() + c * tail.y();
  q_.tail(n_).array() += move.theta();
  come_to_rest();
  update_pose();
}

void ElasticBody::come_to_rest() {
  v_.setZero();
  v_prev_.setZero();
  dq_prev_.setZero();
}

double ElasticBody::elastic_energy() const {
  const Eigen::VectorXd d = rod::joint_angles(q_, n_);
  double e = 0;
  for (int j = 0; j < n_ - 1; ++j) e += 0.5 * b_joint_[static_cast<std::size_t>(j)] * d[j] * d[j];
  return e;
}

void ElasticBody::place(const Eigen::VectorXd& states, const SE2& pose) {
  states_ = mid_states_ = states;
  q_ = v_ = v_prev_ = dq_prev_ = Eigen::VectorXd::Zero(n_ + 2);
  // At rest in the shape the actuators ask for (no bending moment anywhere).
  for (int i = 0; i < n_; ++i) {
    double theta = 0;
    for (std::size_t k = 0; k < shapes_.size(); ++k)
      theta += shapes_[k].tangent_angle((i + 0.5) / n_) * states[static_cast<Eigen::Index>(k)];
    q_[2 + i] = theta;
  }
  finite_ = q_.allFinite();
  if (!finite_) q_.setZero();
  const std::size_t a = shapes_.size();
  loads_ = BodyLoads{std::vector<double>(a, 0.0), std::vector<double>(a, 0.0),
                     std::vector<double>(a, 0.0)};
  energy_ = ElasticEnergy{};
  update_pose();
  reposition(pose);
  energy_.elastic = elastic_energy();
}

void ElasticBody::set_coordinates(const Eigen::VectorXd& q) {
  q_ = q;
  come_to_rest();
  energy_ = ElasticEnergy{};
  energy_.elastic = elastic_energy();
  update_pose();
}

std::vector<cv::Point2d> ElasticBody::backbone(int points) const {
  const auto r = nodes();
  std::vector<cv::Point2d> out;
  out.reserve(static_cast<std::size_t>(points));
  for (int k = 0; k < points; ++k) {
    const double u = static_cast<double>(k) / (points - 1) * n_;
    const int i = std::min(n_ - 1, static_cast<int>(u));
    const Eigen::Vector2d p = r[i] + (r[i + 1] - r[i]) * (u - i);
    out.emplace_back(p.x(), p.y());
  }
  return out;
}

// Curvature sits at the joints (s = j h); between them it is interpolated, beyond the outer
// joints held.
std::vector<double> ElasticBody::curvature(int points) const {
  std::vector<double> k(static_cast<std::size_t>(points));
  const Eigen::VectorXd d = rod::joint_angles(q_, n_) / h_;
  for (int p = 0; p < points; ++p) {
    const double u = std::clamp(static_cast<double>(p) / (points - 1) * n_, 1.0, n_ - 1.0) - 1;
    const int j = std::min(n_ - 3, static_cast<int>(u));
    k[static_cast<std::size_t>(p)] = d[j] + (d[j + 1] - d[j]) * (u - j);
  }
  return k;
}

}  // namespace swimbench::bench
