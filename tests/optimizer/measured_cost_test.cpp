// The cost of a measured curvature field, against properties that do not come from its code:
// low-Re cost is the power path length, the same in any shape coordinates; the anchor S of
// conventions.md for the serpenoid; and at high Re a cost at least the design's own (the force
// along every unit mode includes the one along the design's modes).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "swimbench/optimizer/curvature_field.hpp"
#include "swimbench/optimizer/gait_file.hpp"
#include "swimbench/optimizer/measured_cost.hpp"
#include "swimbench/optimizer/swimmer_catalog.hpp"
#include "test_swimmers.hpp"

namespace swimbench::optimizer {
namespace {
using namespace testing;

// A two-mode spline design and gait (10 control points each), off the symmetric circle.
GaitFile two_mode(const FluidModel& fluid) {
  const auto kind = parse_swimmer("modes:2");
  GaitFile f = starting_design(kind, fluid, 10);
  for (std::size_t i = 0; i < f.gait.size(); ++i)
    for (std::size_t k = 0; k < f.gait[i].size(); ++k) f.gait[i][k] *= 1.5 + 0.1 * std::sin(k + i);
  return f;
}

TEST(MeasuredCost, LowReCostDoesNotDependOnTheShapeCoordinates) {
  // Ten unit modes at s_j = j / 9 carry a 10-point spline mode exactly, and the field's ten phases
  // are the gait's control points: the same motion, so the same power path length.
  const GaitFile f = two_mode(low_re());
  const double design = gait_cost(SwimmerModel(f.modes, f.fluid, 100), f.make_gait(), 100);
  const double measured = measured_cost(curvature_field(f, 10, 10), low_re(), 100, 100);
  EXPECT_NEAR(measured, design, 1e-9 * design);
}

TEST(MeasuredCost, SerpenoidFieldCostsTheAnchor) {
  // The serpenoid (Fourier modes) is not a spline: sampled on finer grids its field converges to
  // the anchor S = 0.690 of conventions.md.
  const auto file =
      read_gait_file(std::string(SWIMBENCH_EXAMPLES_DIR) + "/serpenoid_low_re_a6.5.json");
  const double coarse = measured_cost(curvature_field(file, 12, 12), low_re(), 200, 100);
  const double fine = measured_cost(curvature_field(file, 40, 40), low_re(), 200, 100);
  EXPECT_NEAR(fine, 0.690, 0.01 * 0.690);
  EXPECT_LT(std::abs(fine - 0.690), std::abs(coarse - 0.690) + 1e-4);
}

TEST(MeasuredCost, HighReCostCountsEveryUnitMode) {
  const GaitFile f = two_mode(high_re());
  const double design = gait_cost(SwimmerModel(f.modes, f.fluid, 100), f.make_gait(), 100);
  const double measured = measured_cost(curvature_field(f, 10, 10), high_re(), 100, 100);
  EXPECT_GT(measured, design);
}

TEST(MeasuredCost, RefusesFieldsItCannotUse) {
  EXPECT_THROW(measured_cost(Eigen::MatrixXd::Zero(2, 10), low_re()), std::invalid_argument);
  Eigen::MatrixXd gap = Eigen::MatrixXd::Ones(10, 10);
  gap(3, 4) = std::numeric_limits<double>::quiet_NaN();  // a phase bin no valid frame fell in
  EXPECT_THROW(measured_cost(gap, low_re()), std::invalid_argument);
}

}  // namespace
}  // namespace swimbench::optimizer
