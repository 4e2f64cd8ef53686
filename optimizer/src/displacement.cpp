#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gait_sweep.hpp"
#include "swimbench/optimizer/evaluation.hpp"

namespace swimbench::optimizer {

namespace {
// Dormand-Prince 5(4) tableau.
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                 b6 = 11.0 / 84;
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;
// Shampine's continuous extension of the pair (fourth order inside a step, the solution itself
// at both ends), so that poses inside a step cost no extra evaluations.
constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                 d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                 d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;

using State = Eigen::Vector3d;

// Evaluates the body velocity of the reported frame at time t.
struct BodyVelocity {
  const SwimmerModel& model;
  const Gait& gait;
  SwimmerModel::Workspace ws;
  LocalQuantities lq;
  Eigen::VectorXd b, bdot;
  int calls = 0;

  BodyVelocity(const SwimmerModel& m, const Gait& g)
      : model(m), gait(g), ws(m.make_workspace()), b(m.mode_count()), bdot(m.mode_count()) {}

  Twist operator()(double t) {
    gait.sample(t, b.data(), bdot.data());
    model.evaluate(b.data(), Need::Connection, lq, ws);
    ++calls;
    return lq.connection * bdot;
  }
};

State rate(const State& y, const Twist& xi) {
  const double c = std::cos(y.z()), s = std::sin(y.z());
  return {c * xi.x() - s * xi.y(), s * xi.x() + c * xi.y(), xi.z()};
}

struct Step {
  State y5, k7, err;
  State dense;  // h * (d1 k1 + d3 k3 + ... + d7 k7)
};

// The pose at t + theta h inside an accepted step from y (first stage k1).
State dense_output(const State& y, const State& k1, double h, const Step& s, double theta) {
  const State r2 = s.y5 - y, r3 = h * k1 - r2, r4 = r2 - h * s.k7 - r3;
  return y + theta * (r2 + (1 - theta) * (r3 + theta * (r4 + (1 - theta) * s.dense)));
}

// One Dormand-Prince step from (t, y) with first stage k1.
Step dopri_step(BodyVelocity& xi, double t, const State& y, const State& k1, double h) {
  const State k2 = rate(y + h * a21 * k1, xi(t + c2 * h));
  const State k3 = rate(y + h * (a31 * k1 + a32 * k2), xi(t + c3 * h));
  const State k4 = rate(y + h * (a41 * k1 + a42 * k2 + a43 * k3), xi(t + c4 * h));
  const State k5 = rate(y + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4), xi(t + c5 * h));
  const State k6 = rate(y + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5), xi(t + h));
  Step s;
  s.y5 = y + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
  s.k7 = rate(s.y5, xi(t + h));
  s.err = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * s.k7);
  s.dense = h * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * s.k7);
  return s;
}
}  // namespace

DisplacementIntegration exact_displacement(const SwimmerModel& model, const Gait& gait,
                                           double tol) {
  std::vector<SE2> unused;
  return exact_displacement(model, gait, tol, {}, unused);
}

DisplacementIntegration exact_displacement(const SwimmerModel& model, const Gait& gait, double tol,
                                           const std::vector<double>& stops,
                                           std::vector<SE2>& poses) {
  if (gait.size() != model.mode_count())
    throw std::invalid_argument("the gait has a different number of shape variables than modes");
  if (!(tol > 0.0)) throw std::invalid_argument("the integration tolerance must be positive");
  BodyVelocity xi(model, gait);
  DisplacementIntegration out;
  State y = State::Zero();
  double t = 0.0, h = 0.02;
  State k1 = rate(y, xi(0.0));
  // Step between the gait's knots: inside each piece the body velocity is smooth, so the
  // fifth-order pair keeps its order and its error estimate stays honest. xi is continuous at
  // a knot, so the last stage still serves as the next first one. Stops do not shorten steps:
  // their poses come from the step's continuous extension.
  const std::vector<double> knots = gait.breakpoints();
  if (!std::is_sorted(stops.begin(), stops.end()))
    throw std::invalid_argument("integration stops must be sorted");
  poses.clear();
  std::size_t next_stop = 0;
  std::size_t next = 1;
  while (t < 1.0) {
    while (next + 1 < knots.size() && knots[next] <= t + 1e-14) ++next;
    const double stop = knots[next];
    const double proposed = h;
    bool last_in_piece = false;
    if (t + h >= stop - 1e-14) {
      h = stop - t;
      last_in_piece = true;
    }
    const Step step = dopri_step(xi, t, y, k1, h);
    const State& y5 = step.y5;
    const State& err = step.err;
    double norm = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double sc = tol + tol * std::max(std::abs(y(i)), std::abs(y5(i)));
      norm += (err(i) / sc) * (err(i) / sc);
    }
    norm = std::sqrt(norm / 3.0);
    if (norm <= 1.0) {
      const double end = last_in_piece ? stop : t + h;
      for (; next_stop < stops.size() && stops[next_stop] <= end + 1e-15; ++next_stop) {
        const double theta = std::clamp((stops[next_stop] - t) / h, 0.0, 1.0);
        const State p = dense_output(y, k1, h, step, theta);
        poses.emplace_back(p.x(), p.y(), p.z());
      }
      t = end;
      y = y5;
      k1 = step.k7;  // first same as last
      ++out.steps;
      out.step_times.push_back(t);
    } else {
      ++out.rejected_steps;
    }
    const double factor = norm == 0.0 ? 5.0 : std::clamp(0.9 * std::pow(norm, -0.2), 0.2, 5.0);
    if (norm > 1.0)
      h *= std::min(1.0, factor);
    else if (last_in_piece)
      h = std::max(proposed, h * factor);  // a step clipped at a knot says little about the next
    else
      h *= factor;
    if (h < 1e-12 || !y.allFinite()) {
      throw EvaluationRefused(
          "the SE(2) integration cannot follow this gait (step size collapsed at t = " +
          std::to_string(t) + "): the body velocity changes faster than any step resolves");
    }
    if (out.steps + out.rejected_steps >= kMaxIntegrationSteps) {
      throw EvaluationRefused("the SE(2) integration needs more than " +
                              std::to_string(kMaxIntegrationSteps) +
                              " steps (work limit), at t = " + std::to_string(t));
    }
  }
  out.displacement = SE2(y.x(), y.y(), y.z());
  out.evaluations = xi.calls;
  return out;
}

SE2 displacement_on_schedule(const SwimmerModel& model, const Gait& gait,
                             const std::vector<double>& times) {
  if (gait.size() != model.mode_count())
    throw std::invalid_argument("the gait has a different number of shape variables than modes");
  BodyVelocity xi(model, gait);
  State y = State::Zero();
  double t = 0.0;
  State k1 = rate(y, xi(0.0));
  for (const double next : times) {
    if (!(next > t)) throw std::invalid_argument("a step schedule must increase");
    const Step step = dopri_step(xi, t, y, k1, next - t);
    y = step.y5;
    k1 = step.k7;
    t = next;
  }
  return SE2(y.x(), y.y(), y.z());
}

Twist lie_bracket_estimate(const SwimmerModel& model, const Gait& gait, int samples, int radial,
                           int bracket_samples) {
  const auto sweep = detail::sweep_gait(model, gait, samples, false);
  return sweep.first_order + detail::cone_bracket(model, gait, bracket_samples, radial);
}

}  // namespace swimbench::optimizer
