// Scaling a mode by c and its shape variable by 1/c leaves the body, and so every result, alone.
#include <gtest/gtest.h>

#include "test_swimmers.hpp"

namespace swimbench::optimizer {
namespace {
using namespace testing;

TEST(Parametrisation, ScalingAModeAgainstItsShapeVariableChangesNothing) {
  for (const auto fluid : {low_re(), high_re()}) {
    const auto base_modes = two_spline_modes();
    const auto rows = circle_gait(3.0, 10, 0.4);
    const auto e0 = evaluate(SwimmerModel(base_modes, fluid, 100), Gait(rows));
    for (double c : {0.25, 3.0}) {
      auto cp = base_modes[1].control_points();
      for (auto& v : cp) v *= c;
      Design modes = {base_modes[0], ShapeMode::spline(cp)};
      auto scaled_rows = rows;
      for (auto& v : scaled_rows[1]) v /= c;
      const auto e = evaluate(SwimmerModel(modes, fluid, 100), Gait(scaled_rows));
      EXPECT_NEAR(e.displacement.x(), e0.displacement.x(), 1e-9) << fluid.name() << " c=" << c;
      EXPECT_NEAR(e.displacement.y(), e0.displacement.y(), 1e-9);
      EXPECT_NEAR(e.displacement.theta(), e0.displacement.theta(), 1e-9);
      EXPECT_NEAR(e.cost, e0.cost, 1e-9 * e0.cost) << fluid.name() << " c=" << c;
      EXPECT_NEAR(e.efficiency, e0.efficiency, 1e-7 * e0.efficiency);
    }
    // The invariance is not trivial: the reduced metric itself transforms as a tensor,
    // M'_11 = c^2 M_11 for the mode scaled by c (bdot'_1 = bdot_1 / c), so a cost on plain
    // |bdot| would change.
    const double c = 3.0;
    auto cp = base_modes[1].control_points();
    for (auto& v : cp) v *= c;
    const SwimmerModel scaled({base_modes[0], ShapeMode::spline(cp)}, fluid, 100);
    const auto m0 = SwimmerModel(base_modes, fluid, 100).evaluate(Eigen::Vector2d(1.0, 0.9)).metric;
    const auto m1 = scaled.evaluate(Eigen::Vector2d(1.0, 0.3)).metric;
    EXPECT_NEAR(m1(1, 1), c * c * m0(1, 1), 1e-12 * m1(1, 1));
    EXPECT_NEAR(m1(0, 1), c * m0(0, 1), 1e-12 * std::abs(m1(0, 1)));
    EXPECT_NEAR(m1(0, 0), m0(0, 0), 1e-12 * m0(0, 0));
  }
}

}  // namespace
}  // namespace swimbench::optimizer
