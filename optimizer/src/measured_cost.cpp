#include "swimbench/optimizer/measured_cost.hpp"

#include <stdexcept>

#include "swimbench/optimizer/evaluation.hpp"
#include "swimbench/optimizer/shape_mode.hpp"

namespace swimbench::optimizer {

double measured_cost(const Eigen::MatrixXd& kappa, const FluidModel& fluid, int segments,
                     int time_samples) {
  if (kappa.rows() < 3 || kappa.cols() < 3)
    throw std::invalid_argument("a measured curvature field needs at least 3 phases and 3 points");
  if (!kappa.allFinite())
    throw std::invalid_argument("the measured curvature field has missing or infinite values");
  const int ns = static_cast<int>(kappa.cols());
  std::vector<std::vector<double>> rows(ns);
  for (int j = 0; j < ns; ++j)
    for (int k = 0; k < kappa.rows(); ++k) rows[j].push_back(kappa(k, j));
  const SwimmerModel model(unit_spline_modes(ns), fluid, segments);
  return gait_cost(model, Gait(rows), time_samples);
}

}  // namespace swimbench::optimizer
