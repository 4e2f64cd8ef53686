#pragma once
// The geometric model of a continuum swimmer (paper sections II-III): backbone frames from the
// product integral, local body velocities, the pulled-back metric, the local connection that
// maps shape velocity to body velocity, and the reduced shape metric with its derivatives.
//
// Discretisation: N uniform segments plus a node at every joint (so joints sit exactly).
// Positions follow the trapezoidal rule on the tangent; integrals along the body interpolate
// the local velocity field linearly between nodes and integrate it exactly, which is exact for
// straight links (joint swimmers) and second order for curved bodies.
#include <Eigen/Core>
#include <vector>

#include "swimbench/optimizer/fluid.hpp"
#include "swimbench/optimizer/se2.hpp"
#include "swimbench/optimizer/shape_mode.hpp"

namespace swimbench::optimizer {

namespace detail {
struct BodyGeometry;
}

using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// The body at one shape, in the tail frame.
struct BodyShape {
  std::vector<double> s;               // node arclengths, tail (0) to head (1)
  std::vector<Eigen::Vector2d> point;  // backbone positions
  std::vector<double> theta_before;    // tangent angle just tail-side of the node
  std::vector<double> theta_after;     // just head-side (differs only at a joint)
  SE2 reported_frame;                  // geometric centre, mean tangent angle
};

enum class Need { Connection, Metric, MetricDerivative };

// A change of the body's tangent-angle field: per node, the change of theta (tail side and head
// side of the node) and of each mode's tangent-angle profile Theta_i (node-major, n * m + i;
// empty when the profiles stay). Moving along b_k is theta = Theta_k; changing mode i's profile
// by phi is theta = b_i phi with Theta_i = phi.
struct ShapeDirection {
  std::vector<double> theta_before, theta_after;
  std::vector<double> profile_before, profile_after;
};

// The gradient of a scalar that changes linearly with a ShapeDirection, entry by entry in the
// direction's own layout: the scalar's change along d is dot(d). One reverse (adjoint) pass over
// the body gives it at the cost of about one evaluation, whatever the number of directions it is
// then applied to, which is what makes the co-optimisation's gradient cheap.
struct ShapeSensitivity {
  std::vector<double> theta_before, theta_after;      // per node
  std::vector<double> profile_before, profile_after;  // node-major, n * m + i
  double dot(const ShapeDirection& d) const;
  // Along changing mode i's profile by phi while the body sits at b: sum over nodes of
  // (s_theta b_i + s_profile_i) phi, i.e. these weights against phi at the nodes.
  void mode_weights(int mode, double b_mode, double scale, std::vector<double>& before,
                    std::vector<double>& after) const;
  // The angle part alone, scale * s_theta: what a mode direction's own change with b adds
  // (its angles are b_i phi, so moving b_i by db_i moves them by db_i phi).
  void angle_weights(double scale, std::vector<double>& before, std::vector<double>& after) const;
};

// First-order change of the local quantities along a ShapeDirection.
struct LocalDerivative {
  Matrix3X connection;     // reported frame
  Eigen::MatrixXd metric;  // reduced shape metric (when asked for)
};

struct LocalQuantities {
  Matrix3X connection;                             // reported frame: xi = connection * bdot
  Matrix3X tail_connection;                        // the same in the tail frame
  SE2 reported_frame;                              // in the tail frame
  Eigen::MatrixXd pulled_back_metric;              // on [xi_tail; bdot], (3+m) square
  Eigen::MatrixXd metric;                          // reduced shape metric M(b), m x m
  std::vector<Eigen::MatrixXd> metric_derivative;  // dM/db_k, k = 0..m-1
};

class SwimmerModel {
 public:
  SwimmerModel(Design design, FluidModel fluid, int segments = 100);

  int mode_count() const { return m_; }
  int segments() const { return segments_; }
  int node_count() const { return static_cast<int>(s_.size()); }
  const std::vector<double>& nodes() const { return s_; }
  const Design& design() const { return design_; }
  const FluidModel& fluid() const { return fluid_; }

  // Scratch buffers for one thread; evaluate() allocates nothing once it has one.
  struct Workspace {
    std::vector<double> th_m, th_p;                  // tangent angles at nodes
    std::vector<double> cos_m, sin_m, cos_p, sin_p;  // their cosines and sines, computed once
    std::vector<double> px, py;                      // positions
    std::vector<double> dpx, dpy;                    // d position / d b_i, node-major
    std::vector<double> ddpx, ddpy;                  // d2 position / d b_i d b_k
    std::vector<double> g_prev, g_cur, g_mid, dg_prev, dg_cur, dg_mid;
    Eigen::MatrixXd full;
    std::vector<Eigen::MatrixXd> dfull;
  };
  Workspace make_workspace() const;

  void evaluate(const double* b, Need need, LocalQuantities& out, Workspace& ws) const;
  // The same through the general-size code path only (tests compare the two).
  void evaluate_generic(const double* b, Need need, LocalQuantities& out, Workspace& ws) const;
  LocalQuantities evaluate(const Eigen::VectorXd& b, Need need = Need::Metric) const;

  BodyShape shape(const Eigen::VectorXd& b) const;
  // The paper's local connection field A(s): xi = integral A(s) dkappa/dt(s) ds, one column per
  // node (reported frame). A joint mode's column of the reduced connection is A at the joint.
  Matrix3X connection_field(const Eigen::VectorXd& b) const;
  // d/de of the connection (and with Need::Metric, the reduced metric) at b moved along `dir`.
  LocalDerivative derivative(const Eigen::VectorXd& b, const ShapeDirection& dir, Need need) const;
  // The same for many directions at once (one pass over the body); `base`, when given, receives
  // the local quantities at b themselves, which that pass computes anyway.
  std::vector<LocalDerivative> derivatives(const Eigen::VectorXd& b,
                                           const std::vector<ShapeDirection>& dirs, Need need,
                                           LocalQuantities* base = nullptr) const;
  // The direction of changing mode i's tangent-angle profile by `profile` (a function of s).
  template <class F>
  ShapeDirection mode_direction(const Eigen::VectorXd& b, int mode, F&& profile) const {
    ShapeDirection d;
    const int nodes = node_count();
    d.profile_before.assign(nodes * m_, 0.0);
    d.profile_after.assign(nodes * m_, 0.0);
    for (int n = 0; n < nodes; ++n) {
      const double before = profile(s_[n], false), after = profile(s_[n], true);
      d.theta_before.push_back(b(mode) * before);
      d.theta_after.push_back(b(mode) * after);
      d.profile_before[n * m_ + mode] = before;
      d.profile_after[n * m_ + mode] = after;
    }
    return d;
  }
  ShapeDirection shape_direction(int k) const;  // along b_k

  // Reverse counterparts of derivatives(), one pass for all directions: the sensitivity of
  // lambda_r . (dA bdot) for each lambda_r (A the reported-frame connection at b), and of
  // v' dM w (M the reduced metric). `base` receives the connection (and, for the metric, the
  // metric) at b.
  std::vector<ShapeSensitivity> connection_sensitivities(const double* b, const double* bdot,
                                                         const std::vector<Eigen::Vector3d>& lambda,
                                                         Workspace& ws,
                                                         LocalQuantities* base = nullptr) const;
  ShapeSensitivity metric_sensitivity(const double* b, const Eigen::VectorXd& v,
                                      const Eigen::VectorXd& w, Workspace& ws,
                                      LocalQuantities* base = nullptr) const;
  // The metric sensitivity at b and its exact rate of change as b moves along `along` (the pass
  // run on dual numbers): the second derivatives of M the high-Re cost gradient needs.
  void metric_sensitivity_rate(const double* b, const Eigen::VectorXd& along,
                               const Eigen::VectorXd& v, const Eigen::VectorXd& w,
                               ShapeSensitivity& value, ShapeSensitivity& rate) const;
  // Local body velocity [v_t, v_n, omega] of every node's frame (head side at a joint) while the
  // shape moves at bdot and the body swims as the connection says: what the drag acts on.
  Matrix3X local_velocities(const Eigen::VectorXd& b, const Eigen::VectorXd& bdot) const;

 private:
  struct CentreSums {
    double cx = 0.0, cy = 0.0, mean_theta = 0.0;
    Eigen::Matrix<double, 2, Eigen::Dynamic> rate;  // d centroid / d b
    Eigen::RowVectorXd theta_rate;                  // d mean theta / d b
  };
  // How every node moves along one direction: changes of theta, of the position and of the
  // position's shape derivatives (node-major), and of the profiles (empty: unchanged).
  struct NodeTangent {
    std::vector<double> th_m, th_p, px, py, Px, Py, Th_m, Th_p;
  };
  void kinematics(const double* b, bool second_order, Workspace& ws) const;
  std::vector<NodeTangent> shape_tangents(const Workspace& ws) const;
  NodeTangent tangent_of(const ShapeDirection& dir, const Workspace& ws) const;
  CentreSums centre_of(const NodeTangent& t) const;
  void generic_quadrature(const std::vector<NodeTangent>& tangents, int rows, Workspace& ws,
                          CentreSums& centre) const;
  void tangent_row_block(int node, bool after, const NodeTangent& t, const Workspace& ws,
                         const double* g, double* dg) const;
  // One pass over the nodes for up to 10 modes, sizes known at compile time; fills the same upper
  // triangle of ws.full as generic_quadrature.
  template <int M, bool kRotational, bool kAllRows>
  void fused_quadrature(const double* b, Workspace& ws, CentreSums& centre) const;
  void finish(Need need, const CentreSums& centre, LocalQuantities& out, Workspace& ws) const;
  void node_row_block(int node, bool after, const Workspace& ws, double* g) const;
  // The reverse pass (swimmer_adjoint.cpp): what it needs of the model, and the local
  // quantities at b from the same pass (left in a per-thread body state for the seeds).
  void body_geometry(detail::BodyGeometry& g) const;
  void reverse_base(const double* b, Need need, LocalQuantities& out, CentreSums& centre,
                    Workspace& ws) const;

  Design design_;
  FluidModel fluid_;
  Eigen::Vector3d mu_;
  int segments_;
  int m_;
  std::vector<double> s_, h_;           // nodes and piece lengths
  std::vector<double> Th_m, Th_p;       // d theta / d b at nodes, node-major (n * m + i)
  std::vector<bool> jump_;              // node carries a joint
  Eigen::RowVectorXd mean_theta_rate_;  // d(mean theta)/db
};

}  // namespace swimbench::optimizer
