// Convergence in the segment count N: second order for smooth modes, exact for joints.
#include <gtest/gtest.h>

#include <algorithm>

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

// Poses inside steps come from the pair's continuous extension: against a fixed-step
// integration to each stop (4000 steps plus the gait's knots, whose own error is far below the
// tolerance), and recording them changes no step.
TEST(Convergence, PosesAtStopsMatchAFineIntegrationToThem) {
  const SwimmerModel model(two_spline_modes(), low_re(), 60);
  const Gait gait(circle_gait(3.0));
  const std::vector<double> stops = {0.013, 0.25, 0.31, 0.5, 0.777, 0.9501, 1.0};
  std::vector<SE2> poses;
  const auto with = exact_displacement(model, gait, 1e-10, stops, poses);
  const auto without = exact_displacement(model, gait, 1e-10);
  EXPECT_EQ(with.steps, without.steps);
  EXPECT_EQ(with.displacement.x(), without.displacement.x());
  ASSERT_EQ(poses.size(), stops.size());
  for (std::size_t k = 0; k < stops.size(); ++k) {
    std::vector<double> schedule;
    for (int j = 1; j <= 4000; ++j) schedule.push_back(stops[k] * j / 4000.0);
    for (double knot : gait.breakpoints())
      if (knot > 0.0 && knot < stops[k]) schedule.push_back(knot);
    std::sort(schedule.begin(), schedule.end());
    schedule.erase(std::unique(schedule.begin(), schedule.end(),
                               [](double l, double r) { return r - l < 1e-12; }),
                   schedule.end());
    const SE2 fine = displacement_on_schedule(model, gait, schedule);
    EXPECT_NEAR(poses[k].x(), fine.x(), 1e-8) << "stop " << stops[k];
    EXPECT_NEAR(poses[k].y(), fine.y(), 1e-8) << "stop " << stops[k];
    EXPECT_NEAR(poses[k].theta(), fine.theta(), 1e-8) << "stop " << stops[k];
  }
  EXPECT_THROW(exact_displacement(model, gait, 1e-10, {0.5, 0.2}, poses), std::invalid_argument);
}

}  // namespace
}  // namespace swimbench::optimizer
