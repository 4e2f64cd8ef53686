#pragma once
// What the model got wrong about the robot, from what the camera saw: each actuator's realised
// bending shape per unit setpoint (its gain folded in) and the actuators' response lag, fitted to
// the measured curvature field against the commanded setpoints; and the fluid's drag ratio, from
// the displacement the measured field really made. The lag is a first-order one shared by every
// actuator (soft actuators of one build); a time constant of zero is a robot that follows at once.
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

struct IdentifiedActuators {
  double time_constant = 0.0;  // seconds
  Eigen::MatrixXd shapes;      // points x actuators: realised curvature per unit setpoint, 1/L
  double residual_rms = 0.0;   // what the fit leaves of the measured fields, 1/L
  double field_rms = 0.0;      // the measured fields themselves, 1/L
  // The shapes as spline modes through the points (s_j = j / (points - 1)).
  optimizer::Design design() const;
};

// The first-order response to a periodic setpoint history (rows: phases n / rows), in steady
// state, averaged over each of `bins` phase bins.
Eigen::MatrixXd lagged_bin_means(const Eigen::MatrixXd& setpoints, double time_constant,
                                 double period_s, int bins);
// The same response at the samples themselves (phases n / rows).
Eigen::MatrixXd lagged_response(const Eigen::MatrixXd& setpoints, double time_constant,
                                double period_s);

// Fits the time constant (0 to max_time_constant) and the shapes by least squares over every
// trial's field. IdentificationError when the setpoints do not tell the actuators apart.
IdentifiedActuators identify_actuators(const std::vector<ActuatorEvidence>& trials, double period_s,
                                       double max_time_constant = 0.4);

// Setpoints that excite each actuator on its own harmonic of the cycle (actuator i on harmonic
// i + 1), so that a single trial tells every actuator's shape and the lag apart; amplitudes stay
// within `amplitude` and within the envelope's slew of `max_rate` per second.
Eigen::MatrixXd identification_setpoints(int actuators, int samples, double amplitude,
                                         double max_rate_per_s, double period_s);

// The drag ratio at which the model swims a measured field (phase bins x points, 1/L) as far as
// the camera saw it swim (`displacement`, body lengths per cycle, forward). Low Re only; throws
// IdentificationError when no ratio in [1.02, 20] fits.
double identify_drag_ratio(const Eigen::MatrixXd& field, double displacement,
                           const optimizer::FluidModel& model_fluid);

}  // namespace swimbench::bench
