#pragma once
// A soft body's bending as a linear elastic beam in water, fitted to the response an experiment
// identified, so that the response of actuators the robot does not have can be predicted (the
// next build's design, docs/physics.md "For the next build").
//
// A small lateral deflection y(s) of a free-free beam of unit length (s in body lengths, tail 0)
// with bending stiffness EI(s) and internal damping time eta, in water that resists lateral
// motion by xi y' (drag, low Re) and mu y'' (the body's and the water's added mass, high Re),
// bent by a preferred curvature kappa0(s) exp(i w t):
//   (i w xi - w^2 mu) y = -d2/ds2 [EI ((1 + i w eta) y'' - kappa0)],  moment and shear 0 at both
//   ends.
// Only b = EI / xi and r = mu / xi shape the curvature (the sperm number at w is (w / b)^(1/4)).
// The actuators before it: a common dead time and first-order lag (one fabrication) and a gain
// each. Discretised as the plant's rod: nodes with lumped drag, joints carrying the moment.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "swimbench/bench/trial/frequency_response.hpp"

namespace swimbench::bench {

struct BodyResponseParameters {
  std::array<double, 3> stiffness{0.01, 0.01, 0.01};  // b = EI / xi at tail, middle, head (L^4/s)
  double damping_time = 0.0;                          // eta, s
  double inertia_time = 0.0;                          // r = mu / xi, s
  double dead_time = 0.0, time_constant = 0.0;        // the actuators', s
  std::vector<double> gains;                          // per actuator of the fitted robot

  // L (xi w / EI)^(1/4) at mid-body.
  double sperm_number(double omega) const;
};

// The body's curvature (at kappa0's points, evenly spaced tail to head, 1/L) bent at angular
// frequency `omega` by a preferred curvature kappa0 (no actuator dynamics). `links`: at least
// this many, rounded up so that a node sits on every point.
Eigen::VectorXcd body_curvature_response(const BodyResponseParameters& p, double omega,
                                         const Eigen::VectorXd& kappa0, int links = 48);

struct BodyResponseFit {
  BodyResponseParameters params;
  // sqrt(sum |identified - modelled|^2 / sum |identified|^2) over the identified harmonics
  // (weighted 1 / h^2: the higher ones are driven weaker and measured noisier) and the body but
  // its last tenth at each end (where a tracker extrapolates the curvature it cannot see).
  double relative_residual = 1.0;
  int evaluations = 0;
};

// The parameters whose response to the robot's footprints (curvature per unit setpoint as the
// lab believes it, at evenly spaced points as fine as its profiles need, x actuators) is nearest
// to the identified one. `start`: a fit to
// begin from (a jackknife refit), else a few stiffnesses from sperm number 2 to 12.
BodyResponseFit fit_body_response(const FrequencyResponse& identified,
                                  const Eigen::MatrixXd& footprints,
                                  const BodyResponseParameters* start = nullptr);

// The response of actuators with these footprints (evenly spaced samples x actuators), each of
// `gain`, as a FrequencyResponse on the harmonics `like` identified (its period, its points and
// flags).
FrequencyResponse predicted_response(const BodyResponseParameters& p,
                                     const Eigen::MatrixXd& footprints, double gain,
                                     const FrequencyResponse& like);

}  // namespace swimbench::bench
