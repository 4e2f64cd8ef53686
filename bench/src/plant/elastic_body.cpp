#include "swimbench/bench/plant/elastic_body.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "rod_kinematics.hpp"

namespace swimbench::bench {

using optimizer::SE2;

namespace {

// A profile (evenly spaced tail to head, or one value) at u in [0, 1].
double profile_at(const std::vector<double>& p, double u) {
  if (p.size() == 1) return p[0];
  const double x = std::clamp(u, 0.0, 1.0) * static_cast<double>(p.size() - 1);
  const std::size_t i = std::min(p.size() - 2, static_cast<std::size_t>(x));
  return p[i] + (p[i + 1] - p[i]) * (x - static_cast<double>(i));
}

}  // namespace

double elastic_step_limit(const ElasticBodyParams& p) {
  double limit = 1e300;
  for (int k = 0; k <= 200; ++k) {
    const double u = k / 200.0;
    limit = std::min(limit, 2 * profile_at(p.damping, u) / profile_at(p.stiffness, u));
  }
  return limit;
}

ElasticBody::ElasticBody(optimizer::Design shapes, ElasticBodyParams params)
    : shapes_(std::move(shapes)), params_(std::move(params)), n_(params_.segments) {
  if (n_ < 4 || params_.length <= 0 || params_.time_step <= 0 || params_.stiffness.empty() ||
      params_.damping.empty())
    throw std::invalid_argument("elastic body: needs 4 or more segments, a length, a time step");
  h_ = params_.length / n_;
  for (int j = 1; j < n_; ++j) {
    const double u = static_cast<double>(j) / n_;
    b_joint_.push_back(profile_at(params_.stiffness, u) / h_);
    eta_joint_.push_back(profile_at(params_.damping, u) / h_);
  }
  // The preferred angle change across joint j: the shape's tangent angle between the two
  // segments' midpoints (exact for any mode, joints included).
  shape_joint_.resize(static_cast<Eigen::Index>(shapes_.size()), n_ - 1);
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    for (int j = 1; j < n_; ++j) {
      const double a = (j - 0.5) / n_, b = (j + 0.5) / n_;
      shape_joint_(static_cast<Eigen::Index>(i), j - 1) =
          shapes_[i].tangent_angle(b) - shapes_[i].tangent_angle(a);
    }
  }
  // Where each actuator bends the body most: the joint its reported moment is taken at.
  for (Eigen::Index i = 0; i < shape_joint_.rows(); ++i)
    shape_joint_.row(i).cwiseAbs().maxCoeff(&peak_joint_.emplace_back());
  place(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(shapes_.size())), SE2());
}

Eigen::VectorXd ElasticBody::active_moments(const Eigen::VectorXd& states) const {
  Eigen::VectorXd m = shape_joint_.transpose() * states;
  for (int j = 0; j < n_ - 1; ++j) m[j] *= b_joint_[static_cast<std::size_t>(j)];
  return m;
}

void ElasticBody::advance(const Eigen::VectorXd& states, double dt) {
  if (dt <= 0 || !finite_) return;
  if (states.size() != states_.size())
    throw std::invalid_argument("elastic body: wrong number of actuator states");
  const int steps = std::max(1, static_cast<int>(std::ceil(dt / params_.time_step - 1e-9)));
  const double sub = dt / steps;
  const Eigen::VectorXd from = states_;
  const Eigen::VectorXd work_before = Eigen::Map<const Eigen::VectorXd>(
      loads_.work.data(), static_cast<Eigen::Index>(loads_.work.size()));
  for (int k = 0; k < steps && finite_; ++k) {
    const double u = (k + 0.5) / steps;
    step(from + (states - from) * u, sub);
  }
  states_ = states;
  for (Eigen::Index i = 0; i < states_.size(); ++i) {
    const Eigen::Index peak = peak_joint_[static_cast<std::size_t>(i)];
    loads_.moment[static_cast<std::size_t>(i)] =
        b_joint_[static_cast<std::size_t>(peak)] * shape_joint_(i, peak) * states_[i];
    loads_.power[static_cast<std::size_t>(i)] =
        (loads_.work[static_cast<std::size_t>(i)] - work_before[i]) / dt;
  }
}

void ElasticBody::step(const Eigen::VectorXd& states_mid, double dt) {
  const Eigen::VectorXd q_old = q_, v_old = v_, dq_old = dq_prev_, vp_old = v_prev_;
  const ElasticEnergy e_old = energy_;
  const std::vector<double> w_old = loads_.work;
  mid_states_ = states_mid;
  const Eigen::VectorXd m = active_moments(states_mid);
  if (params_.water.high_re) {
    step_high(m, dt);
  } else {
    step_low(m, dt);
  }
  t_ += dt;
  if (!q_.allFinite() || !v_.allFinite() || !std::isfinite(energy_.fluid_dissipation)) {
    q_ = q_old, v_ = v_old, dq_prev_ = dq_old, v_prev_ = vp_old, energy_ = e_old;
    loads_.work = w_old;
    finite_ = false;
  }
  update_pose();
}

}  // namespace swimbench::bench
