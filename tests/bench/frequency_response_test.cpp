// The frequency-response identification against a robot simulated in the time domain (a dead
// time, a first-order lag stepped in fine time steps, a bending wave that travels along the body),
// so its complex response is known in closed form and not computed the way the fit computes it;
// the identification trials' design against its own promises (orthogonal phases, the envelope,
// the slew); and the planner against the optimiser's own optimum of the same swimmer.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "swimbench/bench/trial/frequency_response.hpp"
#include "swimbench/bench/trial/response_planner.hpp"
#include "swimbench/optimizer/evaluation.hpp"
#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::bench {
namespace {

using cd = std::complex<double>;
constexpr int kPoints = 20, kBins = 20, kSamples = 1000;

struct Robot {
  std::vector<double> dead, tau;  // per actuator, seconds
  Eigen::MatrixXd shapes;         // points x actuators
  double wave_delay = 0.0;        // s: actuator 0's bending reaches s after wave_delay * s
};

// The state of a first-order lag behind a held setpoint, stepped 50 times per sample over five
// cycles (the last is the periodic steady state), `dead` seconds late.
Eigen::VectorXd lagged_state(const Eigen::VectorXd& u, double dead, double tau, double period) {
  const int n = static_cast<int>(u.size()), sub = 50;
  const double dt = period / n / sub;
  double x = 0.0;
  Eigen::VectorXd out(n * sub);
  for (int c = 0; c < 5; ++c)
    for (int k = 0; k < n * sub; ++k) {
      const double t = k * dt - dead;
      const int j = static_cast<int>(std::floor(t / (period / n)));
      const double uk = u(((j % n) + n) % n);
      x = tau > 0 ? x + (uk - x) * (1 - std::exp(-dt / tau)) : uk;
      out(k) = x;
    }
  return out;
}

// The robot's phase-averaged field under these setpoints: fine samples averaged per bin.
Eigen::MatrixXd field_of(const Robot& r, const Eigen::MatrixXd& u, double period) {
  const int m = static_cast<int>(u.cols());
  std::vector<Eigen::VectorXd> x;
  for (int i = 0; i < m; ++i)
    x.push_back(lagged_state(u.col(i), r.dead[static_cast<std::size_t>(i)],
                             r.tau[static_cast<std::size_t>(i)], period));
  const int fine = static_cast<int>(x.front().size());
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(kBins, kPoints);
  for (int k = 0; k < fine; ++k) {
    for (int j = 0; j < kPoints; ++j) {
      const double s = static_cast<double>(j) / (kPoints - 1);
      for (int i = 0; i < m; ++i) {
        const int late =
            i == 0 ? static_cast<int>(std::lround(r.wave_delay * s / period * fine)) : 0;
        f(k * kBins / fine, j) +=
            r.shapes(j, i) * x[static_cast<std::size_t>(i)]((k - late + fine) % fine);
      }
    }
  }
  return f / (static_cast<double>(fine) / kBins);
}

Robot three_actuators() {
  Robot r;
  r.dead = {0.010, 0.025, 0.0};
  r.tau = {0.060, 0.030, 0.100};
  r.wave_delay = 0.15;
  r.shapes.resize(kPoints, 3);
  for (int j = 0; j < kPoints; ++j) {
    const double s = static_cast<double>(j) / (kPoints - 1);
    r.shapes(j, 0) = 8 * std::exp(-std::pow((s - 0.2) / 0.2, 2));
    r.shapes(j, 1) = 6 * std::cos(2 * M_PI * s);
    r.shapes(j, 2) = -5 + 4 * s;
  }
  return r;
}

std::vector<ActuatorEvidence> identification_trials(const Robot& r, int harmonics, double period) {
  const int m = static_cast<int>(r.shapes.cols());
  std::vector<ActuatorEvidence> e;
  for (int t = 0; t < m; ++t) {
    const Eigen::MatrixXd u =
        response_identification_setpoints(m, t, harmonics, kSamples, 0.9, 8.0, period);
    e.push_back({field_of(r, u, period), u});
  }
  return e;
}

TEST(FrequencyResponse, RecoversEachActuatorsComplexResponseAlongTheBody) {
  const Robot r = three_actuators();
  const double period = 1.0, w = 2 * M_PI / period;
  const FrequencyResponse fr =
      identify_frequency_response(identification_trials(r, 3, period), 3, period);
  ASSERT_EQ(fr.harmonics(), 3);
  for (bool id : fr.identified) EXPECT_TRUE(id);
  EXPECT_LT(fr.relative_residual(), 0.01);
  // The closed form: shape x exp(-i h w (dead + delay along s)) / (1 + i h w tau). A held
  // setpoint lags half a sample more (0.5 ms here), as a controller's does.
  for (int h = 1; h <= 3; ++h)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < kPoints; ++j) {
        const double s = static_cast<double>(j) / (kPoints - 1);
        const double late = r.dead[i] + 0.5 * period / kSamples + (i == 0 ? r.wave_delay * s : 0.0);
        const cd expect =
            r.shapes(j, i) * std::polar(1.0, -h * w * late) / cd(1.0, h * w * r.tau[i]);
        EXPECT_LT(std::abs(fr.gain[h - 1](j, i) - expect), 0.02 * 8) << h << " " << i << " " << j;
      }
  // The lag-and-dead-time fit finds the actuators that are one, and says actuator 0 is not.
  EXPECT_NEAR(fr.dead_time_s[1], 0.025, 0.003);
  EXPECT_NEAR(fr.time_constant_s[1], 0.030, 0.006);
  EXPECT_NEAR(fr.dead_time_s[2], 0.0, 0.003);
  EXPECT_NEAR(fr.time_constant_s[2], 0.100, 0.006);
  EXPECT_GT(fr.lag_model_residual, 0.05);  // the travelling wave is no shape times a lag
}

TEST(FrequencyResponse, APureLagRobotFitsTheLagModelExactly) {
  Robot r = three_actuators();
  r.wave_delay = 0.0;
  const FrequencyResponse fr =
      identify_frequency_response(identification_trials(r, 3, 1.0), 3, 1.0);
  EXPECT_LT(fr.lag_model_residual, 0.02);
  EXPECT_NEAR(fr.dead_time_s[0], 0.010, 0.003);
  EXPECT_NEAR(fr.time_constant_s[0], 0.060, 0.006);
}

TEST(FrequencyResponse, IdentificationTrialsAreOrthogonalAndWithinTheEnvelope) {
  const int m = 4, harmonics = 3;
  const double period = 0.8, rate = 8.0;
  std::vector<Eigen::MatrixXcd> u;
  for (int t = 0; t < m; ++t) {
    const Eigen::MatrixXd s =
        response_identification_setpoints(m, t, harmonics, kSamples, 0.9, rate, period);
    EXPECT_LE(s.cwiseAbs().maxCoeff(), 0.9 + 1e-12);
    for (int k = 0; k < kSamples; ++k)
      for (int i = 0; i < m; ++i)
        EXPECT_LE(std::abs(s((k + 1) % kSamples, i) - s(k, i)) / (period / kSamples), rate * 1.01);
    u.push_back(setpoint_harmonics(s, harmonics));
  }
  for (int h = 0; h < harmonics; ++h) {
    Eigen::MatrixXcd a(m, m);
    for (int t = 0; t < m; ++t) a.row(t) = u[static_cast<std::size_t>(t)].row(h);
    const Eigen::MatrixXcd gram = a.adjoint() * a;
    const Eigen::MatrixXcd off = gram - Eigen::MatrixXcd(gram.diagonal().asDiagonal());
    EXPECT_LT(off.cwiseAbs().maxCoeff(), 1e-9 * gram.cwiseAbs().maxCoeff()) << "harmonic " << h + 1;
    EXPECT_GT(gram(0, 0).real(), 0.0);
  }
}

TEST(FrequencyResponse, SaysWhichHarmonicsTheTrialsDidNotExcite) {
  const Robot r = three_actuators();
  // The three trials excite harmonics 1 and 2 only: harmonic 3 cannot be told apart.
  const FrequencyResponse fr =
      identify_frequency_response(identification_trials(r, 2, 1.0), 3, 1.0);
  EXPECT_TRUE(fr.identified[0]);
  EXPECT_TRUE(fr.identified[1]);
  EXPECT_FALSE(fr.identified[2]);
  EXPECT_EQ(fr.gain[2].cwiseAbs().maxCoeff(), 0.0);
  // One trial of three actuators does not tell them apart even at the fundamental.
  std::vector<ActuatorEvidence> one = identification_trials(r, 3, 1.0);
  one.resize(1);
  EXPECT_THROW(identify_frequency_response(one, 3, 1.0), IdentificationError);
  EXPECT_THROW(identify_frequency_response({}, 3, 1.0), IdentificationError);
  std::vector<ActuatorEvidence> bad = identification_trials(r, 3, 1.0);
  bad[1].field(3, 3) = std::nan("");
  EXPECT_THROW(identify_frequency_response(bad, 3, 1.0), IdentificationError);
  bad = identification_trials(r, 3, 1.0);
  bad[2].field = Eigen::MatrixXd::Zero(kBins, kPoints + 1);
  EXPECT_THROW(identify_frequency_response(bad, 3, 1.0), IdentificationError);
}

// One actuator whose bending follows its setpoint at once: the positive work per cycle of
// u = a cos(phi) against bending w(s) u is the rise of u^2 / 2 twice a cycle, a^2 int w^2 ds.
TEST(ResponsePlanner, ModelledWorkOfAnInstantActuatorIsItsHandDerivedValue) {
  ResponseModel m;
  m.response.period_s = 1.0;
  m.response.identified = {true};
  m.response.bias = Eigen::VectorXd::Zero(kPoints);
  m.response.dead_time_s = {0.0};
  m.response.time_constant_s = {0.0};
  Eigen::MatrixXd w(kPoints, 1);
  double ww = 0.0;
  for (int j = 0; j < kPoints; ++j) {
    w(j, 0) = 3 + 2 * static_cast<double>(j) / (kPoints - 1);
    ww += w(j, 0) * w(j, 0) * (j == 0 || j == kPoints - 1 ? 0.5 : 1.0) / (kPoints - 1);
  }
  m.response.gain = {w.cast<cd>()};
  m.footprints = w;
  const double a = 0.7;
  Eigen::MatrixXd u(kSamples, 1);
  for (int k = 0; k < kSamples; ++k) u(k, 0) = a * std::cos(2 * M_PI * k / kSamples);
  EXPECT_NEAR(modelled_work(m, u), a * a * ww, 0.01 * a * a * ww);
  EXPECT_NEAR(fit_scale({{2.0, 4.0}, {1.0, 2.0}, {std::nan(""), 7.0}}), 2.0, 1e-12);
}

// The scale of modelled to measured (work to joules, displacement to displacement): least squares
// through zero, its misfit, and no scale when the model has the sign wrong or nothing is known.
TEST(ResponsePlanner, ScalesTheModelToWhatTheTrialsMeasured) {
  // Backward swimmers the model overpredicts by two: the scale is 0.5, whatever the sign.
  const std::vector<std::pair<double, double>> back = {{-0.02, -0.01}, {-0.04, -0.02}};
  EXPECT_NEAR(fit_scale(back), 0.5, 1e-12);
  EXPECT_NEAR(relative_fit_residual(back, 0.5), 0.0, 1e-12);
  // By hand: pairs (1, 1) and (1, 3) give scale 2 and misfit sqrt((1 + 1) / (1 + 9)).
  const std::vector<std::pair<double, double>> spread = {{1.0, 1.0}, {1.0, 3.0}};
  EXPECT_NEAR(fit_scale(spread), 2.0, 1e-12);
  EXPECT_NEAR(relative_fit_residual(spread, 2.0), std::sqrt(0.2), 1e-12);
  EXPECT_EQ(fit_scale({{0.01, -0.01}, {0.02, -0.03}}), 1.0);  // the sign wrong
  EXPECT_EQ(fit_scale({}), 1.0);
  EXPECT_EQ(fit_scale({{std::nan(""), 1.0}, {0.0, 2.0}}), 1.0);
  EXPECT_EQ(relative_fit_residual({}, 1.0), 0.0);
}

// A robot whose actuators bend exactly as the paper's two-mode optimum's modes, instantly: the
// planner, from a small standing wave, must come close to what the optimiser's own model of the
// same swimmer gives the published optimum gait (which the envelope admits).
TEST(ResponsePlanner, FindsTheOptimumOfTheSwimmerItsResponseDescribes) {
  const optimizer::GaitFile g =
      optimizer::read_gait_file(std::string(SWIMBENCH_EXAMPLES_DIR) + "/two_mode_low_re.json");
  const optimizer::SwimmerModel sm(g.modes, g.fluid, 60);
  const double optimum = optimizer::evaluate(sm, g.make_gait()).efficiency;
  double peak = 0.0;
  for (const auto& row : g.gait)
    for (double v : row) peak = std::max(peak, std::abs(v));
  const double scale = peak / 0.85;  // curvature per unit setpoint: the optimum needs 0.85
  ResponseModel m;
  m.fluid = g.fluid;
  m.response.period_s = 1.0;
  m.response.bias = Eigen::VectorXd::Zero(kPoints);
  m.response.identified = {true, true, true};
  m.response.dead_time_s = {0.0, 0.0};
  m.response.time_constant_s = {0.0, 0.0};
  Eigen::MatrixXd shapes(kPoints, 2);
  for (int j = 0; j < kPoints; ++j)
    for (int i = 0; i < 2; ++i)
      shapes(j, i) = scale * g.modes[static_cast<std::size_t>(i)].curvature(static_cast<double>(j) /
                                                                            (kPoints - 1));
  m.response.gain.assign(3, shapes.cast<cd>());
  m.footprints = shapes;
  Eigen::MatrixXd start(200, 2);
  for (int k = 0; k < 200; ++k) start(k, 0) = start(k, 1) = 0.2 * std::sin(2 * M_PI * k / 200.0);
  const ResponsePlan plan = plan_on_response(m, {start}, optimum > 0 ? 1.0 : -1.0);
  ASSERT_EQ(plan.setpoints.rows(), 200);
  EXPECT_LE(plan.setpoints.cwiseAbs().maxCoeff(), 1.0 + 1e-12);
  EXPECT_GT(plan.predicted.efficiency / optimum, 0.95);
  EXPECT_LT(plan.predicted.efficiency / optimum, 1.25);
}

}  // namespace
}  // namespace swimbench::bench
