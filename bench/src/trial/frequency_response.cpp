#include "swimbench/bench/trial/frequency_response.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace swimbench::bench {
namespace {

using cd = std::complex<double>;
constexpr double kTwoPi = 2 * M_PI;
// A harmonic counts as identified when the trials' setpoints on it, across actuators, are no
// worse conditioned than this (singular values, smallest over largest).
constexpr double kIdentifiable = 0.05;

// The mean of exp(2 pi i h phi) over phase bin k of `bins`.
cd bin_mean(int h, int k, int bins) {
  const double a = kTwoPi * h * k / bins, b = kTwoPi * h * (k + 1) / bins;
  return (std::polar(1.0, b) - std::polar(1.0, a)) / cd(0.0, b - a);
}

void check_evidence(const std::vector<ActuatorEvidence>& trials) {
  if (trials.empty()) throw IdentificationError("no trial to identify the response from");
  for (const auto& t : trials) {
    if (t.field.rows() < 3 || t.field.cols() != trials.front().field.cols() ||
        t.setpoints.cols() != trials.front().setpoints.cols() || t.setpoints.rows() < 8)
      throw IdentificationError("the trials' fields and setpoints do not have matching sizes");
    if (!t.field.allFinite() || !t.setpoints.allFinite())
      throw IdentificationError("a measured field or a setpoint history is not finite");
  }
}

bool excited(const std::vector<Eigen::MatrixXcd>& u, int h, int m) {
  if (static_cast<int>(u.size()) < m) return false;
  Eigen::MatrixXcd a(static_cast<Eigen::Index>(u.size()), m);
  for (std::size_t t = 0; t < u.size(); ++t) a.row(static_cast<Eigen::Index>(t)) = u[t].row(h);
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXcd>(a).singularValues();
  // Setpoint amplitudes below a thousandth of the range are no excitation at all.
  return sv(0) > 1e-3 && sv(sv.size() - 1) / sv(0) > kIdentifiable;
}

// The nearest shape x dead time x first-order lag to one actuator's response, by a grid over
// (dead time, time constant); returns the misfit and fills both.
double fit_lag(const FrequencyResponse& r, int i, double& dead, double& tau) {
  const double w = kTwoPi / r.period_s;
  double best = -1.0;
  for (int a = 0; a <= 50; ++a)
    for (int b = 0; b <= 80; ++b) {
      const double td = 0.002 * a, tc = 0.005 * b;
      Eigen::VectorXd num = Eigen::VectorXd::Zero(r.points());
      double den = 0.0;
      std::vector<cd> c(static_cast<std::size_t>(r.harmonics()));
      for (int h = 1; h <= r.harmonics(); ++h) {
        if (!r.identified[static_cast<std::size_t>(h - 1)]) continue;
        c[static_cast<std::size_t>(h - 1)] = std::polar(1.0, -h * w * td) / cd(1.0, h * w * tc);
        num += (std::conj(c[static_cast<std::size_t>(h - 1)]) * r.gain[h - 1].col(i)).real();
        den += std::norm(c[static_cast<std::size_t>(h - 1)]);
      }
      const Eigen::VectorXd shape = num / den;
      double miss = 0.0;
      for (int h = 1; h <= r.harmonics(); ++h)
        if (r.identified[static_cast<std::size_t>(h - 1)])
          miss += (r.gain[h - 1].col(i) - c[static_cast<std::size_t>(h - 1)] * shape).squaredNorm();
      if (best < 0 || miss < best) best = miss, dead = td, tau = tc;
    }
  return best;
}

}  // namespace

Eigen::MatrixXcd setpoint_harmonics(const Eigen::MatrixXd& u, int harmonics) {
  const Eigen::Index n = u.rows();
  Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(harmonics, u.cols());
  for (int h = 1; h <= harmonics; ++h)
    for (Eigen::Index k = 0; k < n; ++k)
      out.row(h - 1) += std::polar(2.0 / static_cast<double>(n),
                                   -kTwoPi * h * static_cast<double>(k) / static_cast<double>(n)) *
                        u.row(k).cast<cd>();
  return out;
}

Eigen::MatrixXd FrequencyResponse::field(const Eigen::MatrixXcd& u, int bins) const {
  Eigen::MatrixXd f = bias.transpose().replicate(bins, 1);
  for (int h = 1; h <= harmonics(); ++h) {
    const Eigen::VectorXcd g = gain[h - 1] * u.row(h - 1).transpose();
    for (int k = 0; k < bins; ++k) f.row(k) += (g * bin_mean(h, k, bins)).real().transpose();
  }
  return f;
}

Eigen::MatrixXd FrequencyResponse::curvature_at(const Eigen::MatrixXcd& u, int samples) const {
  Eigen::MatrixXd f = bias.transpose().replicate(samples, 1);
  for (int h = 1; h <= harmonics(); ++h) {
    const Eigen::VectorXcd g = gain[h - 1] * u.row(h - 1).transpose();
    for (int k = 0; k < samples; ++k)
      f.row(k) += (g * std::polar(1.0, kTwoPi * h * k / samples)).real().transpose();
  }
  return f;
}

Eigen::MatrixXd FrequencyResponse::curvature_rate_at(const Eigen::MatrixXcd& u, int samples) const {
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(samples, points());
  for (int h = 1; h <= harmonics(); ++h) {
    const Eigen::VectorXcd g =
        gain[h - 1] * u.row(h - 1).transpose() * cd(0, kTwoPi * h / period_s);
    for (int k = 0; k < samples; ++k)
      f.row(k) += (g * std::polar(1.0, kTwoPi * h * k / samples)).real().transpose();
  }
  return f;
}

FrequencyResponse identify_frequency_response(const std::vector<ActuatorEvidence>& trials,
                                              int harmonics, double period_s) {
  check_evidence(trials);
  const int m = static_cast<int>(trials.front().setpoints.cols());
  const Eigen::Index points = trials.front().field.cols();
  std::vector<Eigen::MatrixXcd> u;
  for (const auto& t : trials) u.push_back(setpoint_harmonics(t.setpoints, harmonics));
  FrequencyResponse r;
  r.period_s = period_s;
  std::vector<int> used;  // harmonics fitted
  for (int h = 1; h <= harmonics; ++h) {
    r.identified.push_back(excited(u, h - 1, m));
    if (r.identified.back()) used.push_back(h);
  }
  if (used.empty() || used.front() != 1)
    throw IdentificationError(
        "the trials do not excite every actuator independently at the gait frequency (the "
        "identification trials drive them with orthogonal phases)");
  // Columns: the bias, then Re and Im of every used harmonic's gain for every actuator.
  Eigen::Index rows = 0;
  for (const auto& t : trials) rows += t.field.rows();
  const Eigen::Index cols = 1 + 2 * m * static_cast<Eigen::Index>(used.size());
  Eigen::MatrixXd x(rows, cols), k(rows, points);
  Eigen::Index row = 0;
  for (std::size_t t = 0; t < trials.size(); ++t) {
    const int bins = static_cast<int>(trials[t].field.rows());
    for (int b = 0; b < bins; ++b, ++row) {
      x(row, 0) = 1.0;
      for (std::size_t q = 0; q < used.size(); ++q)
        for (int i = 0; i < m; ++i) {
          const cd z = u[t](used[q] - 1, i) * bin_mean(used[q], b, bins);
          const Eigen::Index c = 1 + 2 * (static_cast<Eigen::Index>(q) * m + i);
          x(row, c) = z.real();
          x(row, c + 1) = -z.imag();
        }
      k.row(row) = trials[t].field.row(b);
    }
  }
  const Eigen::MatrixXd sol = x.colPivHouseholderQr().solve(k);  // cols x points
  r.bias = sol.row(0).transpose();
  r.gain.assign(static_cast<std::size_t>(harmonics), Eigen::MatrixXcd::Zero(points, m));
  for (std::size_t q = 0; q < used.size(); ++q)
    for (int i = 0; i < m; ++i) {
      const Eigen::Index c = 1 + 2 * (static_cast<Eigen::Index>(q) * m + i);
      r.gain[static_cast<std::size_t>(used[q] - 1)].col(i) =
          (sol.row(c).transpose().cast<cd>() + cd(0, 1) * sol.row(c + 1).transpose().cast<cd>());
    }
  const double n = static_cast<double>(rows * points);
  r.residual_rms = std::sqrt((k - x * sol).squaredNorm() / n);
  r.field_rms = std::sqrt(k.squaredNorm() / n);
  double miss = 0.0, size = 0.0;
  for (int i = 0; i < m; ++i) {
    double dead = 0, tau = 0;
    miss += fit_lag(r, i, dead, tau);
    r.dead_time_s.push_back(dead);
    r.time_constant_s.push_back(tau);
  }
  for (const auto& g : r.gain) size += g.squaredNorm();
  r.lag_model_residual = size > 0 ? std::sqrt(miss / size) : 1.0;
  return r;
}

namespace {

// The unscaled trial: harmonic h with amplitude 1 / h, its phases from one row of the DFT matrix.
void unit_identification_trial(int m, int trial, int harmonics, double period_s, Eigen::MatrixXd& u,
                               Eigen::MatrixXd& rate) {
  const int samples = static_cast<int>(u.rows());
  u.setZero();
  rate.setZero();
  for (int h = 1; h <= harmonics; ++h) {
    const int row = (trial + h - 1) % m;
    for (int i = 0; i < m; ++i) {
      const double phase = kTwoPi * row * i / m;
      for (int k = 0; k < samples; ++k) {
        const double a = kTwoPi * h * k / samples + phase;
        u(k, i) += std::cos(a) / h;
        rate(k, i) -= kTwoPi / period_s * std::sin(a);
      }
    }
  }
}

}  // namespace

Eigen::MatrixXd response_identification_setpoints(int m, int trial, int harmonics, int samples,
                                                  double amplitude, double max_rate,
                                                  double period_s) {
  // One scale for the whole set, so that each harmonic's setpoints stay orthogonal across it.
  Eigen::MatrixXd u(samples, m), rate(samples, m);
  double peak = 0.0, peak_rate = 0.0;
  for (int t = 0; t < m; ++t) {
    unit_identification_trial(m, t, harmonics, period_s, u, rate);
    peak = std::max(peak, u.cwiseAbs().maxCoeff());
    peak_rate = std::max(peak_rate, rate.cwiseAbs().maxCoeff());
  }
  unit_identification_trial(m, trial, harmonics, period_s, u, rate);
  return u * std::min(amplitude / peak, max_rate / peak_rate);
}

}  // namespace swimbench::bench
