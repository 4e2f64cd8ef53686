#pragma once
// The cost S of a curvature field the robot really took (the phase-averaged field from the
// camera), with the model's reduced metric: the field on a grid becomes the swimmer of unit spline
// modes at the grid's arclengths whose shape variables are the measured curvatures, and its gait
// the periodic spline through the phases. At low Re S is the power path length, which does not
// depend on the shape coordinates, so a field a design's modes span costs what that design's gait
// costs. At high Re the force counted is the one along every unit mode, not only along the
// design's modes (the robot's structure carries the rest): S is then at least the design's.
#include <Eigen/Core>

#include "swimbench/optimizer/fluid.hpp"
#include "swimbench/optimizer/se2.hpp"

namespace swimbench::optimizer {

// kappa: rows phase k / rows (k = 0..rows-1, at least 3), columns s_j = j / (cols - 1) (at least
// 3), curvature in 1/L. Throws std::invalid_argument for a grid too small or not finite.
double measured_cost(const Eigen::MatrixXd& kappa, const FluidModel& fluid, int segments = 100,
                     int time_samples = 100);

// The net motion per cycle the model predicts for the same field (body lengths, radians): what a
// robot that made exactly this curvature would swim in `fluid`.
SE2 measured_displacement(const Eigen::MatrixXd& kappa, const FluidModel& fluid,
                          int segments = 100);

}  // namespace swimbench::optimizer
