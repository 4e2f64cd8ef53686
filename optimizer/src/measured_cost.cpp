#include "swimbench/optimizer/measured_cost.hpp"

#include <stdexcept>

#include "swimbench/optimizer/evaluation.hpp"
#include "swimbench/optimizer/shape_mode.hpp"

namespace swimbench::optimizer {

namespace {

// The field's gait: unit spline mode j's shape variable is the curvature at s_j over the phases.
Gait field_gait(const Eigen::MatrixXd& kappa) {
  if (kappa.rows() < 3 || kappa.cols() < 3)
    throw std::invalid_argument("a measured curvature field needs at least 3 phases and 3 points");
  if (!kappa.allFinite())
    throw std::invalid_argument("the measured curvature field has missing or infinite values");
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(kappa.cols()));
  for (int j = 0; j < kappa.cols(); ++j)
    for (int k = 0; k < kappa.rows(); ++k) rows[static_cast<std::size_t>(j)].push_back(kappa(k, j));
  return Gait(rows);
}

}  // namespace

double measured_cost(const Eigen::MatrixXd& kappa, const FluidModel& fluid, int segments,
                     int time_samples) {
  const Gait gait = field_gait(kappa);
  const SwimmerModel model(unit_spline_modes(static_cast<int>(kappa.cols())), fluid, segments);
  return gait_cost(model, gait, time_samples);
}

SE2 measured_displacement(const Eigen::MatrixXd& kappa, const FluidModel& fluid, int segments) {
  const Gait gait = field_gait(kappa);
  const SwimmerModel model(unit_spline_modes(static_cast<int>(kappa.cols())), fluid, segments);
  return exact_displacement(model, gait, 1e-8).displacement;
}

}  // namespace swimbench::optimizer
