#pragma once
// The elastic body model (plant YAML `body.model: elastic`): a planar, inextensible slender rod of
// N straight segments in SI units, whose shape comes from its actuators, its bending stiffness,
// its internal damping and the water (docs/physics.md, "The elastic plant").
//
// Generalised coordinates q = (x0, y0, theta_0 .. theta_{N-1}): the tail node and each segment's
// angle, so the rod cannot stretch. Each actuator drives a preferred curvature over its
// footprint; the bending moment at a joint is B (kappa - kappa_bar) + eta dkappa/dt.
// - Low Re: resistive-force drag (zeta_t, zeta_n), force and torque balance at every instant;
//   a linearly implicit midpoint step (stiffness and damping implicit, drag geometry
//   extrapolated to the step's middle).
// - High Re: body inertia and the water's added mass normal to the body in one mass matrix
//   (the Lagrangian of slender-body theory), quadratic resistive drag, and Lighthill's
//   trailing-edge force; a semi-implicit trapezoidal step on the velocities.
#include <vector>

#include "swimbench/bench/plant/plant_body.hpp"
#include "swimbench/optimizer/shape_mode.hpp"

namespace swimbench::bench {

struct ElasticWater {
  bool high_re = false;
  double normal_drag = 0, tangential_drag = 0;            // low Re: zeta_n, zeta_t [N s/m^2]
  double added_mass = 0;                                  // high Re: m_a normal to the body [kg/m]
  double normal_quadratic = 0, tangential_quadratic = 0;  // high Re: c_n, c_t [kg/m^2]
  bool trailing_edge = true;                              // high Re: Lighthill's tail force
};

struct ElasticBodyParams {
  double length = 0.3;  // m
  int segments = 60;
  // Profiles along the body, evenly spaced from tail to head (one value: uniform).
  std::vector<double> stiffness{0.01};  // B [N m^2]
  std::vector<double> damping{1e-4};    // eta, Kelvin-Voigt [N m^2 s]
  double mass_per_length = 0.45;        // kg/m (high Re)
  double rotary_inertia = 0;            // cross-section's, per length [kg m] (high Re)
  double time_step = 1e-3;              // s, the integrator's step (advance() substeps)
  ElasticWater water;
};

// The largest step for which the midpoint rule damps every bending mode without ringing:
// the stiffest modes relax at most at rate B/eta (internal damping), and the rule is dt <= 2
// eta / B everywhere along the body. Zero damping: no such step (returns 0).
double elastic_step_limit(const ElasticBodyParams& p);

// Energy bookkeeping since the body was placed (joules), for the energy balance.
struct ElasticEnergy {
  double elastic = 0;  // now: sum of B/2 kappa^2 ds
  double kinetic = 0;  // now: body and added mass (high Re)
  double actuator_work = 0;
  double fluid_dissipation = 0;     // drag (and the wake, high Re)
  double internal_dissipation = 0;  // Kelvin-Voigt
};

class ElasticBody : public PlantBody {
 public:
  // `shapes`: each actuator's preferred curvature per unit state (1/L, as the kinematic body's).
  ElasticBody(optimizer::Design shapes, ElasticBodyParams params);

  void advance(const Eigen::VectorXd& states, double dt) override;
  void reposition(const optimizer::SE2& pose_metres) override;
  void place(const Eigen::VectorXd& states, const optimizer::SE2& pose_metres) override;

  const optimizer::SE2& pose() const override { return pose_; }
  const Eigen::VectorXd& states() const override { return states_; }
  std::vector<cv::Point2d> backbone(int points) const override;
  std::vector<double> curvature(int points) const override;
  double length() const override { return params_.length; }
  BodyLoads loads() const override { return loads_; }
  bool finite() const override { return finite_; }

  // The rod itself, for tests and the truth: node positions (N + 1, tail first, metres), the
  // generalised coordinates and velocities, the energy account, the body's own clock.
  std::vector<Eigen::Vector2d> nodes() const;
  const Eigen::VectorXd& coordinates() const { return q_; }
  const Eigen::VectorXd& velocities() const { return v_; }
  // Sets the rod's coordinates directly (at rest); the actuator states stay as they are.
  void set_coordinates(const Eigen::VectorXd& q);
  const ElasticEnergy& energy() const { return energy_; }
  double time() const { return t_; }
  // Low Re only: holds the tail node on a prescribed path (a driven filament); the force the
  // holder applies to the body is then tail_reaction().
  using TailPath = Eigen::Vector2d (*)(double t, const void* user);
  void hold_tail(TailPath path, const void* user);  // nullptr: let go
  const Eigen::Vector2d& tail_reaction() const { return tail_reaction_; }

 private:
  void step(const Eigen::VectorXd& states_mid, double dt);
  void step_low(const Eigen::VectorXd& moment, double dt);
  void step_high(const Eigen::VectorXd& moment, double dt);
  Eigen::VectorXd active_moments(const Eigen::VectorXd& states) const;
  void account_joints(const Eigen::VectorXd& q_old, double dt);
  double kinetic_energy() const;
  double elastic_energy() const;  // sum of B/2 kappa^2 ds of the coordinates now
  void come_to_rest();            // velocities and the last step's increment to zero
  void update_pose();

  optimizer::Design shapes_;
  ElasticBodyParams params_;
  int n_;
  double h_;
  // Joint stiffness B_j / h and damping eta_j / h at joints j = 1 .. N-1 (index j - 1).
  std::vector<double> b_joint_, eta_joint_;
  std::vector<Eigen::Index> peak_joint_;  // per actuator: where its shape bends most
  Eigen::MatrixXd shape_joint_;           // actuator x joint: preferred angle change per unit state
  Eigen::VectorXd q_, v_, dq_prev_, v_prev_;
  Eigen::VectorXd states_, mid_states_;
  optimizer::SE2 pose_;
  BodyLoads loads_;
  ElasticEnergy energy_;
  double t_ = 0;
  bool finite_ = true;
  Eigen::Vector2d (*tail_path_)(double, const void*) = nullptr;
  const void* tail_user_ = nullptr;
  Eigen::Vector2d tail_reaction_ = Eigen::Vector2d::Zero();
};

}  // namespace swimbench::bench
