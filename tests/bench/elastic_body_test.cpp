// The elastic body against numbers it does not compute itself: the optimiser's exact
// displacement in the stiff limit (both Re), the linear hyperdiffusion solution of a driven
// filament, the free-free beam's first relaxation rate, the energy balance and the mirror
// symmetry.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "swimbench/bench/plant/elastic_body.hpp"
#include "swimbench/optimizer/evaluation.hpp"
#include "swimbench/optimizer/gait_file.hpp"
#include "swimbench/optimizer/swimmer_model.hpp"

namespace swimbench::bench {
namespace {

using optimizer::SE2;

optimizer::GaitFile example(const char* name) {
  return optimizer::read_gait_file(std::string(SWIMBENCH_EXAMPLES_DIR) + "/" + name);
}

// The optimiser's exact one-cycle displacement, in body lengths.
SE2 model_displacement(const optimizer::GaitFile& g) {
  const optimizer::SwimmerModel model(g.modes, g.fluid, 400);
  return optimizer::exact_displacement(model, g.make_gait()).displacement;
}

// Drives the body with the gait for `cycles` periods and returns the displacement of the last,
// in body lengths, in the reported frame at that cycle's start.
SE2 swim(ElasticBody& body, const optimizer::Gait& gait, double period, int cycles, int steps) {
  body.place(gait.shape(0.0), SE2());
  SE2 start;
  for (int c = 0; c < cycles; ++c) {
    start = body.pose();
    for (int k = 1; k <= steps; ++k) body.advance(gait.shape(double(k) / steps), period / steps);
  }
  const SE2 d = start.inverse() * body.pose();
  return SE2(d.x() / body.length(), d.y() / body.length(), d.theta());
}

// Low Re, sperm number 0.3: the body follows its preferred curvature.
ElasticBodyParams stiff_low_re(double drag_ratio, int segments, double period) {
  ElasticBodyParams p;
  p.length = 0.3;
  p.segments = segments;
  p.water.tangential_drag = 1.0;
  p.water.normal_drag = drag_ratio;
  const double omega = 2 * M_PI / period, sp = 0.3;
  p.stiffness = {p.water.normal_drag * omega * std::pow(p.length, 4) / std::pow(sp, 4)};
  p.damping = {1e-4 * period * p.stiffness[0]};
  return p;
}

// High Re, neutrally buoyant, no drag and no wake: only the added mass acts, as in the model.
// Stiff: the first bending mode rings 60 times faster than the gait, damped to 0.2 of critical;
// the trapezoidal step's error grows with that stiffness (as (omega_1 dt)^2), hence the fine step.
ElasticBodyParams stiff_high_re(double slenderness, int segments, double period) {
  ElasticBodyParams p;
  p.length = 0.3;
  p.segments = segments;
  p.water.high_re = true;
  p.water.trailing_edge = false;
  p.mass_per_length = p.water.added_mass = 1.0;
  const double r = p.length / slenderness;
  p.rotary_inertia = p.mass_per_length * r * r / 4;
  const double beta = 4.7300 / p.length, omega1 = 60 * 2 * M_PI / period;
  p.stiffness = {omega1 * omega1 * 2 * p.mass_per_length / std::pow(beta, 4)};
  p.damping = {2 * 0.2 * omega1 * 2 * p.mass_per_length / std::pow(beta, 4)};
  p.time_step = period / 8000;
  return p;
}

void expect_close(const SE2& a, const SE2& b, double tol, const std::string& what) {
  const double scale = std::abs(b.x());
  EXPECT_NEAR(a.x(), b.x(), tol * scale) << what;
  EXPECT_NEAR(a.y(), b.y(), tol * scale) << what;
  EXPECT_NEAR(a.theta(), b.theta(), tol * scale) << what;
}

TEST(ElasticBody, StiffLowReBodySwimsAsTheModelSays) {
  for (const char* name : {"serpenoid_low_re_a6.5.json", "two_mode_low_re.json"}) {
    const auto g = example(name);
    const SE2 model = model_displacement(g);
    ElasticBody body(g.modes, stiff_low_re(g.fluid.drag_ratio, 60, 1.0));
    const SE2 d = swim(body, g.make_gait(), 1.0, 2, 400);
    expect_close(d, model, 0.01, name);
  }
}

TEST(ElasticBody, StiffHighReBodySwimsAsTheModelSays) {
  for (const char* name : {"serpenoid_high_re_a6.5.json", "two_mode_low_re.json"}) {
    auto g = example(name);
    g.fluid.re = optimizer::Regime::High;  // the two-mode gait, swum at high Re
    const SE2 model = model_displacement(g);
    ElasticBody body(g.modes, stiff_high_re(g.fluid.slenderness, 60, 1.0));
    const SE2 d = swim(body, g.make_gait(), 1.0, 3, 8000);
    expect_close(d, model, 0.01, name);
  }
}

TEST(ElasticBody, StiffLimitConvergesInSegmentsAndTimeStep) {
  const auto g = example("two_mode_low_re.json");
  const SE2 model = model_displacement(g);
  auto error = [&](int segments, int steps) {
    ElasticBody body(g.modes, stiff_low_re(g.fluid.drag_ratio, segments, 1.0));
    return std::abs(swim(body, g.make_gait(), 1.0, 2, steps).x() - model.x());
  };
  const double e30 = error(30, 400), e60 = error(60, 400), e120 = error(120, 400);
  EXPECT_LT(e60, e30);
  EXPECT_LT(e120, e60);
  const double s100 = error(60, 100), s200 = error(60, 200);
  EXPECT_LT(s200, s100);
  EXPECT_LT(e60, s200 * 1.01);
}

// A passive filament (no actuators) of B = zeta_n = omega = 1, so l = (B / zeta_n omega)^1/4 = 1.
ElasticBodyParams passive(double length, int segments, double dt) {
  ElasticBodyParams p;
  p.length = length;
  p.segments = segments;
  p.stiffness = {1.0};
  p.damping = {0.0};
  p.water.normal_drag = 1.0;
  p.water.tangential_drag = 0.5;
  p.time_step = dt;
  return p;
}

constexpr double kDriveAmplitude = 0.01;
Eigen::Vector2d drive(double t, const void*) {
  return {0.0, kDriveAmplitude * std::sin(t)};
}

// Wiggins & Goldstein's driven filament: y(0, t) given, zero moment there, a semi-infinite
// filament (here 20 l). The linear solution's envelope and the mean propulsive force.
TEST(ElasticBody, DrivenFilamentMatchesTheHyperdiffusionSolution) {
  const double length = 20, period = 2 * M_PI;
  const int segments = 240, steps = 200, cycles = 8;  // 12 segments per l
  ElasticBody body({}, passive(length, segments, period / steps));
  body.hold_tail(&drive, nullptr);
  const int probes[] = {12, 24, 48, 96};  // nodes at x = 1, 2, 4, 8 l
  std::complex<double> amp[4];
  double force = 0;
  for (int c = 0; c < cycles; ++c) {
    for (int k = 1; k <= steps; ++k) {
      body.advance(Eigen::VectorXd(), period / steps);
      if (c < cycles - 1) continue;
      const auto r = body.nodes();
      const std::complex<double> e = std::exp(std::complex<double>(0, -2 * M_PI * k / steps));
      for (int p = 0; p < 4; ++p) amp[p] += r[probes[p]].y() * e * (2.0 / steps);
      force += body.tail_reaction().x() / steps;
    }
  }
  const double expected[] = {0.437, 0.169, 0.115, 0.023};
  for (int p = 0; p < 4; ++p)
    EXPECT_NEAR(std::abs(amp[p]) / kDriveAmplitude, expected[p], 0.02 * expected[p]) << probes[p];
  // The filament pushes itself towards the driven end; the holder pushes back along +x.
  const double thrust = std::sqrt(2.0) / 8 * (1.0 - 0.5) * 1.0 * kDriveAmplitude * kDriveAmplitude;
  EXPECT_NEAR(force, thrust, 0.02 * thrust);
}

// A free-free filament released from a small bend in its first beam mode decays at
// B (4.7300 / L)^4 / zeta_n (the higher symmetric modes die far faster).
TEST(ElasticBody, FreeFilamentRelaxesAtTheFirstBeamModesRate) {
  const int segments = 100;
  const double beta = 4.7300, rate = std::pow(beta, 4);
  const double sigma = (std::cosh(beta) - std::cos(beta)) / (std::sinh(beta) - std::sin(beta));
  auto slope = [&](double x) {  // d/dx of the mode shape, x in [0, 1]
    return beta * (std::sinh(beta * x) - std::sin(beta * x) -
                   sigma * (std::cosh(beta * x) + std::cos(beta * x)));
  };
  ElasticBodyParams p = passive(1.0, segments, 0.02 / rate);
  p.water.tangential_drag = 1.0;
  ElasticBody body({}, p);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(segments + 2);
  for (int i = 0; i < segments; ++i) q[2 + i] = std::atan(1e-3 * slope((i + 0.5) / segments));
  body.set_coordinates(q);
  auto middle_curvature = [&] { return body.curvature(101)[50]; };
  const double t1 = 1.0 / rate, t2 = 3.0 / rate;
  body.advance(Eigen::VectorXd(), t1);
  const double k1 = middle_curvature();
  body.advance(Eigen::VectorXd(), t2 - t1);
  const double k2 = middle_curvature();
  EXPECT_NEAR(std::log(k1 / k2) / (t2 - t1), rate, 0.02 * rate);
}

// A realistic soft body (sperm number about 5 at low Re; at high Re with drag and the wake):
// over a cycle the actuators' work is what the body stored and the water and the material
// dissipated.
TEST(ElasticBody, ActuatorWorkBalancesEnergyAtBothRe) {
  const auto g = example("serpenoid_low_re_a6.5.json");
  for (bool high : {false, true}) {
    ElasticBodyParams p;
    p.stiffness = {high ? 2e-3 : 5e-4};
    p.damping = {high ? 2e-5 : 1e-5};
    p.water.high_re = high;
    p.water.normal_drag = 100, p.water.tangential_drag = 60;
    p.mass_per_length = 0.45, p.water.added_mass = 0.45, p.rotary_inertia = 0.45 * 1.4e-4 / 4;
    p.water.normal_quadratic = 12, p.water.tangential_quadratic = 0.2;
    ElasticBody body(g.modes, p);
    const auto gait = g.make_gait();
    body.place(gait.shape(0.0), SE2());
    for (int k = 1; k <= 1000; ++k) body.advance(gait.shape(k / 1000.0), 1e-3);
    const ElasticEnergy e0 = body.energy();
    for (int k = 1; k <= 1000; ++k) body.advance(gait.shape(k / 1000.0), 1e-3);
    const ElasticEnergy e1 = body.energy();
    const double work = e1.actuator_work - e0.actuator_work;
    const double spent = (e1.elastic - e0.elastic) + (e1.kinetic - e0.kinetic) +
                         (e1.fluid_dissipation - e0.fluid_dissipation) +
                         (e1.internal_dissipation - e0.internal_dissipation);
    EXPECT_GT(work, 0) << high;
    EXPECT_NEAR(spent, work, 1e-3 * work) << (high ? "high Re" : "low Re");
    double per_actuator = 0;
    for (double w : body.loads().work) per_actuator += w;
    EXPECT_NEAR(per_actuator, e1.actuator_work, 1e-9 * std::abs(e1.actuator_work));
  }
}

TEST(ElasticBody, MirroredActuationMirrorsTheBodyAndRestStaysRest) {
  const auto g = example("two_mode_low_re.json");
  for (bool high : {false, true}) {
    ElasticBodyParams p;
    p.water.high_re = high;
    p.water.normal_drag = 100, p.water.tangential_drag = 60;
    p.water.added_mass = 0.45, p.water.normal_quadratic = 12, p.water.tangential_quadratic = 0.2;
    ElasticBody a(g.modes, p), b(g.modes, p), rest(g.modes, p);
    const auto gait = g.make_gait();
    a.place(gait.shape(0.0), SE2());
    b.place(-gait.shape(0.0), SE2());
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
    const Eigen::VectorXd q0 = rest.coordinates();
    for (int k = 1; k <= 1500; ++k) {
      a.advance(gait.shape(k / 1000.0), 1e-3);
      b.advance(-gait.shape(k / 1000.0), 1e-3);
      rest.advance(zero, 1e-3);
    }
    EXPECT_GT(std::abs(a.pose().x()), 0.01);
    EXPECT_NEAR(a.pose().x(), b.pose().x(), 1e-9);
    EXPECT_NEAR(a.pose().y(), -b.pose().y(), 1e-9);
    EXPECT_NEAR(a.pose().theta(), -b.pose().theta(), 1e-9);
    const auto ka = a.curvature(30), kb = b.curvature(30);
    for (std::size_t i = 0; i < ka.size(); ++i) EXPECT_NEAR(ka[i], -kb[i], 1e-9);
    EXPECT_LT((rest.coordinates() - q0).cwiseAbs().maxCoeff(), 1e-14);
  }
}

}  // namespace
}  // namespace swimbench::bench
