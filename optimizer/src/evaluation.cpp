#include "swimbench/optimizer/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "gait_sweep.hpp"

namespace swimbench::optimizer {

std::string to_string(Direction d) {
  switch (d) {
    case Direction::X:
      return "x";
    case Direction::Y:
      return "y";
    case Direction::Theta:
      return "theta";
  }
  return "x";
}

Direction parse_direction(const std::string& text) {
  for (Direction d : {Direction::X, Direction::Y, Direction::Theta})
    if (text == to_string(d)) return d;
  throw std::invalid_argument("direction: expected \"x\", \"y\" or \"theta\", got \"" + text +
                              "\"");
}

double component(const SE2& g, Direction d) {
  switch (d) {
    case Direction::X:
      return g.x();
    case Direction::Y:
      return g.y();
    case Direction::Theta:
      return g.theta();
  }
  return g.x();
}

void require_body_shapes(const SwimmerModel& model, const Gait& gait) {
  for (const double t : gait.breakpoints()) {
    const Eigen::VectorXd b = gait.shape(t);
    if (!b.allFinite())
      throw EvaluationRefused("the gait's shape at t = " + std::to_string(t) + " is not finite");
    const BodyShape shape = model.shape(b);
    double lo = 0, hi = 0;
    for (std::size_t i = 0; i < shape.theta_before.size(); ++i) {
      lo = std::min({lo, shape.theta_before[i], shape.theta_after[i]});
      hi = std::max({hi, shape.theta_before[i], shape.theta_after[i]});
    }
    const double turn = hi - lo;
    if (!(turn <= kMaxBodyTurn)) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "at t = %.4g the gait bends the body's tangent through %.3g rad, more than two "
                    "full turns (%.3g rad): no body takes that shape",
                    t, turn, kMaxBodyTurn);
      throw EvaluationRefused(buf);
    }
  }
}

Evaluation evaluate(const SwimmerModel& model, const Gait& gait, const EvaluationOptions& options) {
  if (options.check_body_shapes) require_body_shapes(model, gait);
  Evaluation e;
  const auto integration = exact_displacement(model, gait, options.tolerance);
  e.displacement = integration.displacement;
  const auto sweep = detail::sweep_gait(model, gait, options.time_samples, true);
  e.lie_bracket_twist =
      sweep.first_order +
      detail::cone_bracket(model, gait, options.bracket_time_samples, options.radial_points);
  e.lie_bracket_estimate = SE2::exp(e.lie_bracket_twist);
  e.cost = detail::finish_cost(model, sweep);
  e.direction = options.direction;
  e.efficiency =
      e.cost > 0.0 ? std::abs(component(e.displacement, options.direction)) / e.cost : 0.0;
  e.segments = model.segments();
  e.time_samples = options.time_samples;
  e.integration_steps = integration.steps;
  e.connection_evaluations = integration.evaluations + options.time_samples +
                             options.bracket_time_samples * options.radial_points;
  return e;
}

}  // namespace swimbench::optimizer
