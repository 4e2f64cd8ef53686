#pragma once
// Design-and-gait co-optimisation on NLopt (paper section IV): maximise the exact efficiency in a
// target direction, subject to no self-collision, fixed mode scale and, optionally, zero net
// motion in the other directions.
#include <functional>
#include <string>

#include "swimbench/optimizer/design_variables.hpp"
#include "swimbench/optimizer/evaluation.hpp"

namespace swimbench::optimizer {

// How the search's gradient is taken. kExact: the SE(2) variation of the displacement and the
// derivative of the cost (efficiency_gradient.hpp). kLieBracket: the paper's, the displacement's
// gradient from its Lie-bracket estimate (by central differences of the estimate), the cost's as
// kExact, while the objective stays the exact efficiency. kDifferences: central differences on a
// frozen integration schedule.
enum class GradientKind { kExact, kLieBracket, kDifferences };
// The text form ("exact", "lie-bracket", "differences"), the command line's and the output's.
const char* describe(GradientKind kind);
// Throws std::invalid_argument naming the text and the three accepted.
GradientKind parse_gradient_kind(const std::string& text);

struct OptimizeProgress {
  int iteration = 0;
  double efficiency = 0.0, best = 0.0, seconds = 0.0, min_distance = 0.0;
};

struct OptimizeOptions {
  Direction direction = Direction::X;
  std::string algorithm =
      "slsqp";  // slsqp, mma, ccsaq, lbfgs (lbfgs via NLopt's augmented Lagrangian)
  int segments = 100;
  int time_samples = 100;
  double tolerance = 1e-9;    // SE(2) integration, per step
  double clearance = 0.02;    // L; 0 switches the self-collision constraint off
  bool straight = false;      // also hold the net motion in the other two directions at zero
  int max_evaluations = 400;  // objective evaluations (each with its gradient)
  double xtol_rel = 1e-5, ftol_rel = 1e-6;  // step size and optimality, as the paper stops
  int threads = 2;                          // for the gradient's finite differences
  // > 0: every gait control point stays within [-gait_bound, gait_bound] (an actuator's reach).
  double gait_bound = 0.0;
  GradientKind gradient = GradientKind::kExact;
  std::function<void(const OptimizeProgress&)> progress;
};

struct OptimizationResult {
  GaitFile file;
  Evaluation evaluation;
  double min_distance = 0.0;
  int iterations = 0;  // objective-and-gradient calls made by NLopt
  // Objective values computed: one per iteration with exact gradients, 1 + 2n with differences.
  int evaluations = 0;
  double seconds = 0.0;
  std::string algorithm, termination, gradient;
};

// Names NLopt algorithms the optimiser accepts; throws std::invalid_argument for others.
void check_algorithm(const std::string& name);

OptimizationResult co_optimize(const DesignVariables& variables, const OptimizeOptions& options);

}  // namespace swimbench::optimizer
