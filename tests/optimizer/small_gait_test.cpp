// Small gaits: the displacement scales with the enclosed area (amplitude squared), and the
// paper's total-Lie-bracket estimate agrees with it to leading order.
#include <gtest/gtest.h>

#include "test_swimmers.hpp"

namespace swimbench::optimizer {
namespace {
using namespace testing;

std::vector<std::vector<double>> small_circle(double eps, double cx, double cy) {
  auto rows = circle_gait(eps);
  for (auto& v : rows[0]) v += cx;
  for (auto& v : rows[1]) v += cy;
  return rows;
}

struct Case {
  Design design;
  FluidModel fluid;
  double cx, cy;
};

std::vector<Case> cases() {
  return {{serpenoid_modes(), low_re(), 0.0, 0.0},
          {serpenoid_modes(), high_re(), 1.0, 0.5},
          {two_spline_modes(), low_re(), 0.8, -0.4},
          {three_link_modes(), high_re(), 0.3, 0.2}};
}

TEST(SmallGaits, DisplacementScalesWithAmplitudeSquared) {
  for (const auto& c : cases()) {
    const SwimmerModel model(c.design, c.fluid, 100);
    const double e1 = 0.04, e2 = 0.02;
    const SE2 g1 =
        exact_displacement(model, Gait(small_circle(e1, c.cx, c.cy)), 1e-13).displacement;
    const SE2 g2 =
        exact_displacement(model, Gait(small_circle(e2, c.cx, c.cy)), 1e-13).displacement;
    const double n1 = g1.translation().norm(), n2 = g2.translation().norm();
    EXPECT_GT(n1, 1e-7);
    EXPECT_NEAR(n1 / n2, 4.0, 0.05) << c.fluid.name() << " " << c.design[0].describe();
  }
}

TEST(SmallGaits, LieBracketEstimateAgreesToLeadingOrder) {
  for (const auto& c : cases()) {
    const SwimmerModel model(c.design, c.fluid, 100);
    double prev = 1.0;
    for (double eps : {0.2, 0.1, 0.05}) {
      const Gait gait(small_circle(eps, c.cx, c.cy));
      const Twist exact = exact_displacement(model, gait, 1e-13).displacement.log();
      const Twist est = lie_bracket_estimate(model, gait, 200, 6, 100);
      const double rel = (est - exact).norm() / exact.norm();
      EXPECT_LT(rel, prev) << c.fluid.name() << " eps=" << eps;  // the gap closes as eps -> 0
      prev = rel;
    }
    EXPECT_LT(prev, 0.02) << c.fluid.name() << " " << c.design[0].describe();
  }
}

}  // namespace
}  // namespace swimbench::optimizer
