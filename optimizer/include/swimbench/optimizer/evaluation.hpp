#pragma once
// One-cycle performance of a design and gait: exact displacement (integrated on SE(2)), the
// paper's total-Lie-bracket estimate, the cost S of conventions.md and the efficiency.
#include <stdexcept>
#include <string>
#include <vector>

#include "swimbench/optimizer/gait.hpp"
#include "swimbench/optimizer/se2.hpp"
#include "swimbench/optimizer/swimmer_model.hpp"

namespace swimbench::optimizer {

enum class Direction { X, Y, Theta };
std::string to_string(Direction d);
// "x", "y" or "theta"; throws std::invalid_argument naming the text otherwise.
Direction parse_direction(const std::string& text);
double component(const SE2& g, Direction d);

// An input the model will not integrate: a body shape no robot takes, or more work than the
// stated limit. Commands report it as bad input (exit 2) with this reason.
class EvaluationRefused : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// The work limit of one SE(2) integration, in Dormand-Prince steps (accepted and rejected). A gait
// a robot can swim needs a few hundred at the default tolerance, a few thousand at 1e-14.
constexpr int kMaxIntegrationSteps = 200000;

// A body whose tangent angle spans more than two full turns at some knot of the gait has coiled
// through itself. Refuses such a gait (and one whose shape is not finite) before any
// integration, naming the time and the turn.
constexpr double kMaxBodyTurn = 4 * 3.14159265358979323846;
void require_body_shapes(const SwimmerModel& model, const Gait& gait);

struct EvaluationOptions {
  int time_samples = 100;   // cost and the line integral of the Lie-bracket estimate
  double tolerance = 1e-8;  // relative and absolute error per step of the SE(2) integration
  // The bracket's surface integral over the cone spanning the gait: its integrand is smooth, so
  // a coarser grid suffices (25 x 3 agrees with 800 x 8 to about 3e-6 relative).
  int bracket_time_samples = 25;
  int radial_points = 3;
  Direction direction = Direction::X;
  // require_body_shapes first. Off only where the caller asked for coiled bodies itself (a
  // search with the self-collision constraint switched off reports what it found).
  bool check_body_shapes = true;
};

struct DisplacementIntegration {
  SE2 displacement;  // g_c(0)^-1 g_c(1) as (x, y, theta)
  int steps = 0, rejected_steps = 0, evaluations = 0;
  std::vector<double> step_times;  // accepted step ends, from 0 to 1
};

// Integrates d/dt g = g xi^, xi = A(b) bdot, from the identity over one period with an embedded
// Dormand-Prince 5(4) pair in the global chart (x, y, theta) of SE(2).
DisplacementIntegration exact_displacement(const SwimmerModel& model, const Gait& gait,
                                           double tolerance = 1e-8);
// The same, also recording the pose at `stops` (sorted, inside [0, 1]) from the continuous
// extension of the step that covers each (fourth order: errors of the steps' own size, and no
// step is shortened for a stop).
DisplacementIntegration exact_displacement(const SwimmerModel& model, const Gait& gait,
                                           double tolerance, const std::vector<double>& stops,
                                           std::vector<SE2>& poses);

// The same fifth-order formula on a given step schedule (0 = t_0 < ... < t_n = 1), without error
// control: a smooth function of the design and gait, so finite differences taken on one schedule
// are consistent.
SE2 displacement_on_schedule(const SwimmerModel& model, const Gait& gait,
                             const std::vector<double>& times);

// First order: the line integral of the connection (Stokes for dA); second order: the local
// Lie bracket [A db, A db] over the cone from the mean shape to the gait curve. Returns the
// estimate of log(g) as a twist.
Twist lie_bracket_estimate(const SwimmerModel& model, const Gait& gait, int time_samples = 100,
                           int radial_points = 3, int bracket_time_samples = 25);

// S of conventions.md: low Re, integral of sqrt(bdot' M bdot); high Re, (integral of a' M a)^1/4
// with the covariant acceleration a = bddot + M^-1 C.
double gait_cost(const SwimmerModel& model, const Gait& gait, int time_samples = 100);

struct Evaluation {
  SE2 displacement;
  SE2 lie_bracket_estimate;  // exp of the estimated twist, comparable with displacement
  Twist lie_bracket_twist;
  double cost = 0.0;
  double efficiency = 0.0;
  Direction direction = Direction::X;
  int segments = 0, time_samples = 0, integration_steps = 0, connection_evaluations = 0;
};

Evaluation evaluate(const SwimmerModel& model, const Gait& gait,
                    const EvaluationOptions& options = {});

}  // namespace swimbench::optimizer
