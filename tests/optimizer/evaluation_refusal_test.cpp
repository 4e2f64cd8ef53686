// What the model refuses to integrate, and where the line lies: a body coiled through itself
// (the limit derived by hand for the serpenoid) and an integration past its work limit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "swimbench/optimizer/evaluation.hpp"
#include "test_swimmers.hpp"

namespace swimbench::optimizer {
namespace {
using testing::circle_gait;
using testing::low_re;
using testing::serpenoid_modes;

// The cos mode bends the body by kappa(s) = a cos(2 pi s): its tangent angle a sin(2 pi s) / (2 pi)
// spans a / pi, so two full turns (4 pi) are reached at a = 4 pi^2 (about 39.5).
TEST(EvaluationRefusal, ACoiledBodyIsRefusedAtTheHandDerivedAmplitude) {
  const SwimmerModel model(serpenoid_modes(), low_re(), 100);
  const double limit = 4 * std::numbers::pi * std::numbers::pi;
  EXPECT_NO_THROW(require_body_shapes(model, Gait(circle_gait(0.98 * limit))));
  EXPECT_THROW(require_body_shapes(model, Gait(circle_gait(1.02 * limit))), EvaluationRefused);
  EXPECT_THROW(evaluate(model, Gait(circle_gait(1e6))), EvaluationRefused);
  try {
    evaluate(model, Gait(circle_gait(1e300)));
    ADD_FAILURE() << "a gait of amplitude 1e300 was evaluated";
  } catch (const EvaluationRefused& e) {
    EXPECT_NE(std::string(e.what()).find("two full turns"), std::string::npos) << e.what();
  }
}

// Past the shape check (called directly), an absurd amplitude ends in a refusal within the work
// limit rather than a minute-long integration or an arithmetic fault.
TEST(EvaluationRefusal, TheIntegrationStopsAtItsWorkLimit) {
  const SwimmerModel model(serpenoid_modes(), low_re(), 6);
  for (const double a : {1e5, 1e12, 1e300}) {
    EXPECT_THROW(exact_displacement(model, Gait(circle_gait(a)), 1e-9), EvaluationRefused)
        << "amplitude " << a;
  }
  // An ordinary gait is far from the limit, even at the tightest tolerance the CLI accepts.
  const auto ordinary = exact_displacement(model, Gait(circle_gait(6.5)), 1e-14);
  EXPECT_LT(ordinary.steps + ordinary.rejected_steps, kMaxIntegrationSteps / 20);
}

}  // namespace
}  // namespace swimbench::optimizer
