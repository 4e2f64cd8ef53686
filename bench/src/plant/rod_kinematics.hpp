#pragma once
// The inextensible rod's kinematics in its generalised coordinates q = (x0, y0, theta_0..N-1):
// segment i runs from node i to node i+1, length h, tangent t_i = (cos, sin) theta_i, normal n_i
// (t_i turned a quarter left). Segment i's midpoint moves with
//   c_i' = (x0', y0') + sum_{k<i} h theta_k' n_k + h/2 theta_i' n_i,
// so every per-length tensor field A (drag or mass) pulls back to a dense metric
//   G = sum_i [ h J_i' A_i J_i + h^3/12 theta_i'^2 n_i' A_i n_i ]
// (the second term: the segment's own rotation, exact for a straight segment). Suffix sums
// make both the metric and the generalised forces O(N^2) and O(N).
#include <vector>

#include <Eigen/Core>

namespace swimbench::bench::rod {

struct Frames {
  std::vector<Eigen::Vector2d> t, n;  // per segment
};
Frames frames(const Eigen::VectorXd& q, int segments);

// G for per-segment tensors A_i (symmetric 2x2, per unit length), into `g` (resized).
void pull_back(const Frames& f, double h, const std::vector<Eigen::Matrix2d>& a,
               Eigen::MatrixXd& g);

// Segment midpoint velocities for generalised velocities `qdot`.
std::vector<Eigen::Vector2d> midpoint_velocities(const Frames& f, double h,
                                                 const Eigen::VectorXd& qdot);

// Generalised force of per-length forces f_i acting on segment i (uniform along it, so at its
// midpoint), and of a point force at the tail node.
Eigen::VectorXd generalised_force(const Frames& f, double h,
                                  const std::vector<Eigen::Vector2d>& per_length,
                                  const Eigen::Vector2d& tail_force = Eigen::Vector2d::Zero());

// Adds w_j * (d_j d_j') for the joint angle differences d_j = theta_j - theta_{j-1}, j = 1..N-1,
// (weights[j-1]) times `scale`: the stiffness or damping matrix of the bending joints.
void add_joint_matrix(const std::vector<double>& weights, double scale, Eigen::MatrixXd& g);
// The same operator applied: out += scale * D' diag(w) D q.
void apply_joint_matrix(const std::vector<double>& weights, double scale, const Eigen::VectorXd& q,
                        Eigen::VectorXd& out);
// Joint angle differences theta_j - theta_{j-1}, j = 1..N-1.
Eigen::VectorXd joint_angles(const Eigen::VectorXd& q, int segments);

}  // namespace swimbench::bench::rod
