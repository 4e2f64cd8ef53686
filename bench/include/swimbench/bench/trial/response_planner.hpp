#pragma once
// Planning on the identified frequency response: the setpoints (each actuator's first harmonics,
// clipped by the envelope as the client clips them) whose predicted field swims best under the
// experiment's objective. The field a plan would give comes from the response; how far it swims
// from the model of the water (the paper's connection, with the identified drag ratio); what it
// costs from the geometric cost of that field, or, for `energy`, from the actuators' positive
// work: each actuator's lagged state times the bending its footprint sees, scaled to joules by
// the trials that measured both.
#include <Eigen/Core>
#include <vector>

#include "swimbench/bench/trial/frequency_response.hpp"
#include "swimbench/bench/trial/objective.hpp"
#include "swimbench/optimizer/fluid.hpp"

namespace swimbench::bench {

struct ResponseModel {
  FrequencyResponse response;
  optimizer::FluidModel fluid;  // the water the field swims in (identified drag ratio)
  Objective objective = Objective::Geometric;
  // points x actuators: the lab's footprint of each actuator (its believed curvature per unit
  // setpoint) at the field's points, weighting the bending it works against.
  Eigen::MatrixXd footprints;
  double joules_per_work = 1.0;  // the modelled work's scale (fit_scale)
  // The same, actuator by actuator, where the board measured each one's power (empty: the common
  // scale for all). An actuator's moment per unit setpoint is the body's stiffness under its
  // footprint times its gain, which differ from actuator to actuator (a tapered body: by 7 x).
  std::vector<double> actuator_joules_per_work;
  // Measured over modelled displacement (fit_scale over the trials): what the connection and
  // the response's second-order error leave out, which matters where a floor is near.
  double displacement_scale = 1.0;
  double min_displacement = 0.0;  // L per cycle to count in full (floored_efficiency)
};

struct ResponsePrediction {
  double displacement = 0.0;  // body lengths per cycle
  double cost = 0.0;          // geometric cost, or joules per cycle (energy)
  double efficiency = 0.0;
};

// What the model predicts of setpoints over one cycle (samples x actuators, as sent).
ResponsePrediction predict(const ResponseModel& model, const Eigen::MatrixXd& setpoints);

// The body lengths per cycle the model's connection makes of the setpoints' predicted field
// (before displacement_scale).
double modelled_displacement(const ResponseModel& model, const Eigen::MatrixXd& setpoints);

// The actuators' positive work per cycle in the model's units (before joules_per_work).
double modelled_work(const ResponseModel& model, const Eigen::MatrixXd& setpoints);

// modelled_work actuator by actuator.
std::vector<double> modelled_actuator_work(const ResponseModel& model,
                                           const Eigen::MatrixXd& setpoints);

// The scale that best maps modelled to measured values (least squares through zero) over pairs
// (modelled, measured): work to joules, displacement to displacement. 1 when no pair has both
// or the fit is not positive (the model then has the sign wrong and no scale mends it).
double fit_scale(const std::vector<std::pair<double, double>>& pairs);

// What that scale leaves unexplained: sqrt(sum (measured - scale modelled)^2 / sum measured^2)
// over the pairs with both (0 when none has).
double relative_fit_residual(const std::vector<std::pair<double, double>>& pairs, double scale);

struct ResponsePlan {
  Eigen::MatrixXd setpoints;  // samples x actuators, within +-limit
  ResponsePrediction predicted;
  int evaluations = 0;
};

struct ResponsePlanOptions {
  double limit = 1.0;  // |setpoint| at most this (the envelope)
  int samples = 200;   // of the planned setpoints over one cycle
  int evaluations_per_start = 400;
};

// The best of local searches (BOBYQA over the identified harmonics' coefficients) from each
// start (setpoints over one cycle), improving efficiency in the direction `sign`.
ResponsePlan plan_on_response(const ResponseModel& model,
                              const std::vector<Eigen::MatrixXd>& starts, double sign,
                              const ResponsePlanOptions& options = {});

}  // namespace swimbench::bench
