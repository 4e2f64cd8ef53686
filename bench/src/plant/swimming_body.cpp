#include "swimbench/bench/plant/swimming_body.hpp"

#include <algorithm>
#include <cmath>

namespace swimbench::bench {

using optimizer::SE2;

SwimmingBody::SwimmingBody(optimizer::Design shapes, optimizer::FluidModel fluid, double length,
                           int segments)
    : model_(std::move(shapes), fluid, segments),
      length_(length),
      states_(Eigen::VectorXd::Zero(model_.mode_count())) {}

void SwimmingBody::advance(const Eigen::VectorXd& states, double dt) {
  if (dt <= 0) return;
  const Eigen::VectorXd bdot = (states - states_) / dt;
  const Eigen::VectorXd mid = 0.5 * (states + states_);
  const optimizer::LocalQuantities lq = model_.evaluate(mid, optimizer::Need::Connection);
  optimizer::Twist xi = lq.connection * bdot;  // model units: L per second, radians per second
  xi.x() *= length_;
  xi.y() *= length_;
  pose_ = pose_ * SE2::exp(xi * dt);
  states_ = states;
}

void SwimmingBody::reposition(const SE2& pose) {
  pose_ = pose;
}

void SwimmingBody::place(const Eigen::VectorXd& states, const SE2& pose) {
  states_ = states;
  pose_ = pose;
}

std::vector<cv::Point2d> SwimmingBody::backbone(int points) const {
  const optimizer::BodyShape shape = model_.shape(states_);
  // Tail-frame points (model units) -> reported frame -> metres -> tank.
  const SE2& r = shape.reported_frame;
  const double cr = std::cos(r.theta()), sr = std::sin(r.theta());
  const double c = std::cos(pose_.theta()), s = std::sin(pose_.theta());
  std::vector<cv::Point2d> raw;
  raw.reserve(shape.point.size());
  for (const auto& p : shape.point) {
    const double dx = p.x() - r.x(), dy = p.y() - r.y();
    const double bx = (cr * dx + sr * dy) * length_, by = (-sr * dx + cr * dy) * length_;
    raw.emplace_back(pose_.x() + c * bx - s * by, pose_.y() + s * bx + c * by);
  }
  if (points == static_cast<int>(raw.size())) return raw;
  // Nodes are evenly spaced in s; resample by linear interpolation in s.
  std::vector<cv::Point2d> out;
  out.reserve(static_cast<std::size_t>(points));
  const int n = static_cast<int>(raw.size());
  for (int k = 0; k < points; ++k) {
    const double u = static_cast<double>(k) / (points - 1) * (n - 1);
    const int i = std::min(n - 2, static_cast<int>(u));
    out.push_back(raw[i] + (raw[i + 1] - raw[i]) * (u - i));
  }
  return out;
}

std::vector<double> SwimmingBody::curvature(int points) const {
  std::vector<double> k(static_cast<std::size_t>(points), 0.0);
  for (int j = 0; j < points; ++j) {
    const double s = static_cast<double>(j) / (points - 1);
    double v = 0;
    for (int i = 0; i < model_.mode_count(); ++i) v += model_.design()[i].curvature(s) * states_[i];
    k[j] = v / length_;
  }
  return k;
}

}  // namespace swimbench::bench
