#pragma once
// The curvature field kappa(s, t) of a design and gait on a grid, and comparisons between fields.
#include <Eigen/Core>

#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::optimizer {

// rows: t_k = k / nt (k = 0..nt-1); columns: s_j = j / (ns - 1). Joint modes contribute nothing
// (their curvature is a delta).
Eigen::MatrixXd curvature_field(const GaitFile& f, int ns = 50, int nt = 50);

// Normalised mean squared error sum (a - ref)^2 / sum ref^2.
double normalised_mse(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref);

}  // namespace swimbench::optimizer
