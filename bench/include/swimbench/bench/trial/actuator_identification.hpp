#pragma once
// What identification shares: the evidence of one trial (its measured field against what was
// commanded), the first-order lag a planner undoes, and the fluid's drag ratio from the
// displacement a measured field really made. The actuators' response itself is identified in
// frequency_response.hpp.
#include <Eigen/Core>
#include <stdexcept>
#include <vector>

#include "swimbench/optimizer/fluid.hpp"
#include "swimbench/optimizer/shape_mode.hpp"

namespace swimbench::bench {

class IdentificationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One trial's evidence: its phase-averaged curvature (phase bins x points along the body, 1/L; bin
// k covers phases [k, k+1) / bins) and the setpoints commanded over one cycle (fine samples at
// phases n / rows x actuators, periodic steady state).
struct ActuatorEvidence {
  Eigen::MatrixXd field;
  Eigen::MatrixXd setpoints;
};

// The first-order response x' = (u - x) / time_constant to a periodic setpoint history (rows:
// phases n / rows), in steady state, at the samples themselves.
Eigen::MatrixXd lagged_response(const Eigen::MatrixXd& setpoints, double time_constant,
                                double period_s);

// The drag ratio at which the model swims a measured field (phase bins x points, 1/L) as far as
// the camera saw it swim (`displacement`, body lengths per cycle, forward). Low Re only; throws
// IdentificationError when no ratio in [1.02, 20] fits.
double identify_drag_ratio(const Eigen::MatrixXd& field, double displacement,
                           const optimizer::FluidModel& model_fluid);

}  // namespace swimbench::bench
