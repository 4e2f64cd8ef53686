#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "swimbench/optimizer/shape_mode.hpp"

namespace swimbench::optimizer {
namespace {

TEST(ShapeMode, TangentAngleIsTheIntegralOfCurvature) {
  for (const auto& mode :
       {ShapeMode::fourier(1, FourierPhase::Cos), ShapeMode::fourier(3, FourierPhase::Sin),
        ShapeMode::spline({0.2, -1.0, 0.5, 0.7})}) {
    EXPECT_DOUBLE_EQ(mode.tangent_angle(0.0), 0.0) << mode.describe();
    for (double s : {0.1, 0.45, 0.9}) {
      const double e = 1e-6;
      EXPECT_NEAR((mode.tangent_angle(s + e) - mode.tangent_angle(s - e)) / (2 * e),
                  mode.curvature(s), 1e-7)
          << mode.describe() << " at " << s;
    }
  }
}

TEST(ShapeMode, JointJumpsByOneAtItsPosition) {
  const auto j = ShapeMode::joint(0.4);
  EXPECT_EQ(j.tangent_angle(0.3999), 0.0);
  EXPECT_EQ(j.tangent_angle(0.4, false), 0.0);
  EXPECT_EQ(j.tangent_angle(0.4, true), 1.0);
  EXPECT_EQ(j.tangent_angle(1.0), 1.0);
  EXPECT_EQ(*j.joint_position(), 0.4);
  EXPECT_THROW(ShapeMode::joint(0.0), std::invalid_argument);
  EXPECT_THROW(ShapeMode::joint(1.0), std::invalid_argument);
  EXPECT_THROW(ShapeMode::fourier(0, FourierPhase::Cos), std::invalid_argument);
}

TEST(ShapeMode, UnitModesSumToTheConstantMode) {
  const auto modes = unit_spline_modes(10);
  ASSERT_EQ(modes.size(), 10u);
  for (double s : {0.0, 0.31, 0.5, 1.0}) {
    double sum = 0.0;
    for (const auto& m : modes) sum += m.curvature(s);
    EXPECT_NEAR(sum, 1.0, 1e-13);  // the cardinal splines form a partition of unity
  }
}

}  // namespace
}  // namespace swimbench::optimizer
