// The elastic body's time steps (docs/physics.md, "The elastic plant: discretisation").
#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "rod_kinematics.hpp"
#include "swimbench/bench/plant/elastic_body.hpp"

namespace swimbench::bench {

namespace {

Eigen::Matrix2d outer(const Eigen::Vector2d& a) {
  return a * a.transpose();
}

void add_joint_moments(const Eigen::VectorXd& m, Eigen::VectorXd& out) {
  for (Eigen::Index j = 0; j < m.size(); ++j) {
    out[2 + j + 1] += m[j];
    out[2 + j] -= m[j];
  }
}

// sum_i h c_i' A_i c_i + h^3/12 w_i^2 n_i' A_i n_i: the rate the tensors dissipate at.
double dissipation_rate(const rod::Frames& f, double h, const std::vector<Eigen::Matrix2d>& a,
                        const Eigen::VectorXd& qdot) {
  const auto c = rod::midpoint_velocities(f, h, qdot);
  double p = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double w = qdot[static_cast<Eigen::Index>(2 + i)];
    p += h * c[i].dot(a[i] * c[i]) + h * h * h / 12 * w * w * f.n[i].dot(a[i] * f.n[i]);
  }
  return p;
}

}  // namespace

void ElasticBody::hold_tail(TailPath path, const void* user) {
  if (path && params_.water.high_re)
    throw std::invalid_argument("elastic body: a held tail is for the low-Re body");
  tail_path_ = path;
  tail_user_ = user;
  tail_reaction_.setZero();
}

// Low Re: (R + H + dt/2 K) dq = dt (Q_act - K q): the midpoint rule, exact in the (quadratic)
// elastic energy, with the drag metric R at the step's middle extrapolated from the last step.
void ElasticBody::step_low(const Eigen::VectorXd& moment, double dt) {
  const ElasticWater& w = params_.water;
  const rod::Frames f = rod::frames(q_ + 0.5 * dq_prev_, n_);
  std::vector<Eigen::Matrix2d> drag(static_cast<std::size_t>(n_));
  for (int i = 0; i < n_; ++i)
    drag[i] = w.tangential_drag * outer(f.t[i]) + w.normal_drag * outer(f.n[i]);
  Eigen::MatrixXd g;
  rod::pull_back(f, h_, drag, g);
  rod::add_joint_matrix(eta_joint_, 1.0, g);
  rod::add_joint_matrix(b_joint_, 0.5 * dt, g);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n_ + 2);
  add_joint_moments(moment, rhs);
  rod::apply_joint_matrix(b_joint_, -1.0, q_, rhs);
  rhs *= dt;
  Eigen::VectorXd dq(n_ + 2);
  if (tail_path_) {
    dq.head<2>() = tail_path_(t_ + dt, tail_user_) - q_.head<2>();
    const Eigen::VectorXd r = rhs.tail(n_) - g.bottomLeftCorner(n_, 2) * dq.head<2>();
    dq.tail(n_) = g.bottomRightCorner(n_, n_).ldlt().solve(r);
    tail_reaction_ = (g.topRows(2) * dq - rhs.head<2>()) / dt;
  } else {
    dq = g.ldlt().solve(rhs);
  }
  const Eigen::VectorXd q_old = q_;
  q_ += dq;
  v_ = dq / dt;
  dq_prev_ = dq;
  energy_.fluid_dissipation += dt * dissipation_rate(f, h_, drag, v_);
  if (tail_path_) energy_.actuator_work += dq.head<2>().dot(tail_reaction_);
  account_joints(q_old, dt);
}

// High Re: M v' + c(q, v) + (H + R_D) v + K q = Q_act + Q_tail, trapezoidal in v and q (the
// stiffness, damping and drag implicit, the mass and the velocity terms at the extrapolated
// middle of the step). Solved for the velocity change.
void ElasticBody::step_high(const Eigen::VectorXd& moment, double dt) {
  const ElasticWater& w = params_.water;
  const double m = params_.mass_per_length, ma = w.added_mass;
  const Eigen::VectorXd v_star = v_ + 0.5 * (v_ - v_prev_);
  const rod::Frames f = rod::frames(q_ + 0.5 * dt * v_star, n_);
  const auto vel = rod::midpoint_velocities(f, h_, v_star);
  std::vector<Eigen::Matrix2d> a(static_cast<std::size_t>(n_)), drag(a.size());
  std::vector<Eigen::Vector2d> inertial(a.size());
  Eigen::Vector2d centripetal = Eigen::Vector2d::Zero();  // sum_{k<i} h w_k^2 t_k
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n_ + 2);
  for (int i = 0; i < n_; ++i) {
    const double vt = vel[i].dot(f.t[i]), vn = vel[i].dot(f.n[i]), om = v_star[2 + i];
    const Eigen::Matrix2d mass = m * Eigen::Matrix2d::Identity() + ma * outer(f.n[i]);
    drag[i] = w.normal_quadratic * std::abs(vn) * outer(f.n[i]) +
              w.tangential_quadratic * std::abs(vt) * outer(f.t[i]);
    a[i] = mass / dt + 0.5 * drag[i];
    const Eigen::Vector2d acc = -centripetal - 0.5 * h_ * om * om * f.t[i];
    centripetal += h_ * om * om * f.t[i];
    inertial[i] = mass * acc - ma * om * (vn * f.t[i] + vt * f.n[i]);
    c[2 + i] += h_ * ma * vt * vn;  // -1/2 c' dM/dtheta_i c
  }
  c += rod::generalised_force(f, h_, inertial);
  Eigen::Vector2d tail = Eigen::Vector2d::Zero();
  if (w.trailing_edge) {
    const Eigen::Vector2d vtail = v_star.head<2>();
    const double vt = vtail.dot(f.t[0]), vn = vtail.dot(f.n[0]);
    tail = ma * (0.5 * vn * vn * f.t[0] - vn * vt * f.n[0]);
  }
  Eigen::MatrixXd g;
  rod::pull_back(f, h_, a, g);
  const double rot = h_ * params_.rotary_inertia / dt;
  for (int i = 0; i < n_; ++i) g(2 + i, 2 + i) += rot;
  rod::add_joint_matrix(eta_joint_, 0.5, g);
  rod::add_joint_matrix(b_joint_, 0.25 * dt, g);

  // Right-hand side: forces at the step's start, less the damping and drag of v_n.
  Eigen::VectorXd rhs = -c;
  rhs.head<2>() += tail;
  add_joint_moments(moment, rhs);
  rod::apply_joint_matrix(b_joint_, -1.0, q_ + 0.5 * dt * v_, rhs);
  rod::apply_joint_matrix(eta_joint_, -1.0, v_, rhs);
  std::vector<Eigen::Vector2d> drag_force(a.size());
  const auto vel_n = rod::midpoint_velocities(f, h_, v_);
  for (int i = 0; i < n_; ++i) drag_force[i] = -drag[i] * vel_n[i];
  rhs += rod::generalised_force(f, h_, drag_force);
  for (int i = 0; i < n_; ++i)
    rhs[2 + i] -= h_ * h_ * h_ / 12 * f.n[i].dot(drag[i] * f.n[i]) * v_[2 + i];

  const Eigen::VectorXd dv = g.ldlt().solve(rhs);
  const Eigen::VectorXd q_old = q_, v_mid = v_ + 0.5 * dv;
  v_prev_ = v_;
  v_ += dv;
  dq_prev_ = dt * v_mid;
  q_ += dq_prev_;
  energy_.fluid_dissipation +=
      dt * (dissipation_rate(f, h_, drag, v_mid) - tail.dot(v_mid.head<2>()));
  account_joints(q_old, dt);
}

// Actuator work, internal dissipation and the energies, from the joint angles' change.
void ElasticBody::account_joints(const Eigen::VectorXd& q_old, double dt) {
  const Eigen::VectorXd d0 = rod::joint_angles(q_old, n_), d1 = rod::joint_angles(q_, n_);
  const Eigen::VectorXd dd = d1 - d0;
  double internal = 0;
  for (int j = 0; j < n_ - 1; ++j)
    internal += eta_joint_[static_cast<std::size_t>(j)] * dd[j] * dd[j] / dt;
  // Each actuator's share of the active moment, times the bending it did.
  for (Eigen::Index i = 0; i < shape_joint_.rows(); ++i) {
    double wi = 0;
    for (int j = 0; j < n_ - 1; ++j)
      wi += b_joint_[static_cast<std::size_t>(j)] * shape_joint_(i, j) * dd[j];
    loads_.work[static_cast<std::size_t>(i)] += wi * mid_states_[i];
    energy_.actuator_work += wi * mid_states_[i];
  }
  energy_.elastic = elastic_energy();
  energy_.internal_dissipation += internal;
  energy_.kinetic = kinetic_energy();
}

double ElasticBody::kinetic_energy() const {
  if (!params_.water.high_re) return 0;
  const rod::Frames f = rod::frames(q_, n_);
  const auto c = rod::midpoint_velocities(f, h_, v_);
  const double m = params_.mass_per_length, ma = params_.water.added_mass;
  double t = 0;
  for (int i = 0; i < n_; ++i) {
    const double vn = c[i].dot(f.n[i]), om = v_[2 + i];
    t += 0.5 * h_ * (m * c[i].squaredNorm() + ma * vn * vn);
    t += 0.5 * (h_ * h_ * h_ / 12 * (m + ma) + h_ * params_.rotary_inertia) * om * om;
  }
  return t;
}

}  // namespace swimbench::bench
