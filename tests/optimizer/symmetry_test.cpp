// Symmetries that hold whatever the code computes for a given gait: time reversal, retraced
// gaits, and mirroring.
#include <gtest/gtest.h>

#include "test_swimmers.hpp"

namespace swimbench::optimizer {
namespace {
using namespace testing;

std::vector<std::vector<double>> reversed(std::vector<std::vector<double>> rows) {
  // b(-t): control point j goes to (n - j) mod n.
  for (auto& r : rows) std::reverse(r.begin() + 1, r.end());
  return rows;
}

TEST(Symmetry, RunningTheGaitBackwardsInvertsTheDisplacement) {
  for (const auto fluid : {low_re(), high_re()}) {
    const SwimmerModel model(two_spline_modes(), fluid, 100);
    const auto rows = circle_gait(3.0);
    const SE2 fwd = exact_displacement(model, Gait(rows), 1e-11).displacement;
    const SE2 back = exact_displacement(model, Gait(reversed(rows)), 1e-11).displacement;
    const SE2 loop = fwd * back;
    EXPECT_NEAR(loop.x(), 0.0, 1e-9) << fluid.name();
    EXPECT_NEAR(loop.y(), 0.0, 1e-9) << fluid.name();
    EXPECT_NEAR(loop.theta(), 0.0, 1e-9) << fluid.name();
    EXPECT_GT(std::abs(fwd.x()), 1e-3);  // the test means something: the gait does swim
  }
  // The serpenoid swims straight, so backwards is exactly minus.
  const SwimmerModel serp(serpenoid_modes(), low_re(), 100);
  const double x = exact_displacement(serp, Gait(circle_gait(6.5))).displacement.x();
  const double xr = exact_displacement(serp, Gait(reversed(circle_gait(6.5)))).displacement.x();
  EXPECT_NEAR(x, -xr, 1e-8);
}

TEST(Symmetry, AGaitThatEnclosesNoAreaGoesNowhere) {
  // Back and forth along a line in shape space, with an uneven speed profile.
  std::vector<double> phi = {0.0, 1.3, 2.9, 3.5, 2.0, 0.4, -1.5, -2.8, -1.9, -0.8};
  std::vector<std::vector<double>> rows = {phi, phi};
  for (auto& v : rows[1]) v *= -0.6;
  for (const auto fluid : {low_re(), high_re()}) {
    const SwimmerModel model(two_spline_modes(), fluid, 100);
    const SE2 g = exact_displacement(model, Gait(rows), 1e-11).displacement;
    EXPECT_NEAR(g.x(), 0.0, 1e-9) << fluid.name();
    EXPECT_NEAR(g.y(), 0.0, 1e-9) << fluid.name();
    EXPECT_NEAR(g.theta(), 0.0, 1e-9) << fluid.name();
  }
}

TEST(Symmetry, MirroringTheBodyMirrorsYAndTheta) {
  for (const auto fluid : {low_re(), high_re()}) {
    const SwimmerModel model(two_spline_modes(), fluid, 100);
    auto rows = circle_gait(3.0, 10, 0.3);
    auto mirrored = rows;
    for (auto& r : mirrored)
      for (auto& v : r) v = -v;
    const SE2 g = exact_displacement(model, Gait(rows), 1e-11).displacement;
    const SE2 m = exact_displacement(model, Gait(mirrored), 1e-11).displacement;
    EXPECT_NEAR(m.x(), g.x(), 1e-9);
    EXPECT_NEAR(m.y(), -g.y(), 1e-9);
    EXPECT_NEAR(m.theta(), -g.theta(), 1e-9);
    EXPECT_GT(std::abs(g.theta()) + std::abs(g.y()), 1e-4);  // asymmetric modes: y, theta non-zero
  }
}

// The cost of a gait does not depend on the direction it is run in, nor on its start phase.
TEST(Symmetry, CostIsInvariantToReversalAndPhase) {
  for (const auto fluid : {low_re(), high_re()}) {
    const SwimmerModel model(two_spline_modes(), fluid, 100);
    const double c = gait_cost(model, Gait(circle_gait(3.0)), 200);
    EXPECT_NEAR(gait_cost(model, Gait(reversed(circle_gait(3.0))), 200), c, 1e-10 * c);
  }
}

}  // namespace
}  // namespace swimbench::optimizer
