// Convergence in the segment count N: second order for smooth modes, exact for joints.
#include <gtest/gtest.h>

#include "test_swimmers.hpp"

namespace swimbench::optimizer {
namespace {
using namespace testing;

double x_at(const Design& d, const FluidModel& f, const Gait& g, int n) {
  EvaluationOptions o;
  o.tolerance = 1e-12;
  return evaluate(SwimmerModel(d, f, n), g, o).displacement.x();
}

void expect_second_order(const Design& d, const FluidModel& f, const Gait& g) {
  const double ref = x_at(d, f, g, 3200);
  double prev = 0.0;
  for (int n : {50, 100, 200, 400}) {
    const double err = std::abs(x_at(d, f, g, n) - ref);
    if (prev > 0.0) {
      EXPECT_GT(prev / err, 3.2) << "N=" << n;  // N^-2: halving h divides the error by 4
      EXPECT_LT(prev / err, 5.0) << "N=" << n;
    }
    prev = err;
  }
}

TEST(Convergence, SerpenoidIsSecondOrderInSegments) {
  expect_second_order(serpenoid_modes(), low_re(), Gait(circle_gait(6.5)));
  expect_second_order(serpenoid_modes(), high_re(), Gait(circle_gait(6.5)));
}

TEST(Convergence, SplineModesAreSecondOrderInSegments) {
  expect_second_order(two_spline_modes(), low_re(), Gait(circle_gait(3.0)));
}

TEST(Convergence, JointSwimmerIsExactAtAnySegmentCount) {
  const Gait gait(circle_gait(1.0));
  for (const auto fluid : {low_re(), high_re()}) {
    EvaluationOptions o;
    o.tolerance = 1e-12;
    const auto ref = evaluate(SwimmerModel(three_link_modes(), fluid, 999), gait, o);
    for (int n : {2, 5, 10, 100}) {
      const auto e = evaluate(SwimmerModel(three_link_modes(), fluid, n), gait, o);
      EXPECT_NEAR(e.displacement.x(), ref.displacement.x(), 1e-10) << fluid.name() << " N=" << n;
      EXPECT_NEAR(e.displacement.y(), ref.displacement.y(), 1e-10) << fluid.name() << " N=" << n;
      EXPECT_NEAR(e.cost, ref.cost, 1e-10 * ref.cost) << fluid.name() << " N=" << n;
    }
  }
}

// The integration tolerance controls the error: tightening it converges.
TEST(Convergence, IntegrationToleranceControlsTheError) {
  const SwimmerModel model(two_spline_modes(), low_re(), 100);
  const Gait gait(circle_gait(3.0));
  const double ref = exact_displacement(model, gait, 1e-13).displacement.x();
  for (double tol : {1e-5, 1e-7, 1e-9}) {
    const auto r = exact_displacement(model, gait, tol);
    EXPECT_LT(std::abs(r.displacement.x() - ref), 20 * tol) << tol;
  }
  EXPECT_GT(exact_displacement(model, gait, 1e-11).steps,
            exact_displacement(model, gait, 1e-5).steps);
}

}  // namespace
}  // namespace swimbench::optimizer
