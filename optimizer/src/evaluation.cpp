#include "swimbench/optimizer/evaluation.hpp"

#include "gait_sweep.hpp"

#include <cmath>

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

Evaluation evaluate(const SwimmerModel& model, const Gait& gait, const EvaluationOptions& options) {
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
