#pragma once
// What a soft body does with each actuator's setpoint, as a lab measures a linear system: per
// actuator and per harmonic h of the gait frequency, the complex response from the setpoint to
// the curvature at every point along the body. Amplitude and phase may both vary with s (an
// elastic body's bending travels along it), so no single "shape times lag" is assumed. The fit
// is linear least squares over every trial's phase-averaged field; a harmonic that the trials'
// setpoints do not excite independently for every actuator is reported as not identified (its
// response is left at zero rather than guessed). Beside it, the best "shape times lag times dead
// time" per actuator is fitted to the response, so the report can say how far from a first-order
// lag the robot is, and what its dead time looks like.
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "swimbench/bench/trial/actuator_identification.hpp"

namespace swimbench::bench {

// Harmonics 1..H of periodic setpoints (rows: phases n / rows x actuators): row h-1 holds the
// complex amplitudes U with u(phi) = sum_h Re(U_h exp(2 pi i h phi)).
Eigen::MatrixXcd setpoint_harmonics(const Eigen::MatrixXd& setpoints, int harmonics);

struct FrequencyResponse {
  double period_s = 1.0;
  std::vector<Eigen::MatrixXcd> gain;  // [h - 1]: points x actuators, curvature (1/L) per setpoint
  Eigen::VectorXd bias;                // points: the part of the field no setpoint explains
  std::vector<bool> identified;        // [h - 1]: every actuator excited independently
  double residual_rms = 0.0, field_rms = 0.0;  // 1/L, over every bin of every trial
  // Per actuator, the nearest "real shape x exp(-i h w dead_time) / (1 + i h w time_constant)".
  std::vector<double> dead_time_s, time_constant_s;
  double lag_model_residual = 0.0;  // that model's misfit, as a fraction of the response's size

  int harmonics() const { return static_cast<int>(gain.size()); }
  int points() const { return gain.empty() ? 0 : static_cast<int>(gain.front().rows()); }
  int actuators() const { return gain.empty() ? 0 : static_cast<int>(gain.front().cols()); }
  double relative_residual() const { return field_rms > 0 ? residual_rms / field_rms : 1.0; }
  // The phase-averaged field (bins x points, bin k covering phases [k, k+1) / bins) that
  // setpoints with these harmonics (rows h - 1 x actuators) would give.
  Eigen::MatrixXd field(const Eigen::MatrixXcd& harmonics, int bins) const;
  // The curvature and its rate (1/L per second) at phases n / samples (samples x points).
  Eigen::MatrixXd curvature_at(const Eigen::MatrixXcd& harmonics, int samples) const;
  Eigen::MatrixXd curvature_rate_at(const Eigen::MatrixXcd& harmonics, int samples) const;
};

// Throws IdentificationError on mismatched or non-finite evidence, or when not even the
// fundamental is identified.
FrequencyResponse identify_frequency_response(const std::vector<ActuatorEvidence>& trials,
                                              int harmonics, double period_s);

// Identification trial `trial` of `actuators` (0 <= trial < actuators): every actuator driven at
// harmonics 1..harmonics at once, its phase on harmonic h taken from row (trial + h - 1) mod
// actuators of the discrete Fourier matrix, so that over the set of trials each harmonic's
// setpoints are orthogonal across actuators (the best-conditioned fit for a given amplitude).
// Amplitudes fall off as 1 / h and stay within `amplitude` and the slew `max_rate_per_s`.
Eigen::MatrixXd response_identification_setpoints(int actuators, int trial, int harmonics,
                                                  int samples, double amplitude,
                                                  double max_rate_per_s, double period_s);

}  // namespace swimbench::bench
