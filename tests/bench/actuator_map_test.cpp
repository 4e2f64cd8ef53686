// The actuator map against hand-derived cases, and GAIT_PLAN messages checked field by field.
#include <gtest/gtest.h>

#include <cmath>

#include "../../bench/src/nodes/gait_plan_message.hpp"
#include "swimbench/bench/plant/actuator_map.hpp"
#include "swimbench/bench/plant/plant_config.hpp"

namespace swimbench::bench {
namespace {

using optimizer::FourierPhase;
using optimizer::ShapeMode;

TEST(ActuatorMap, SerpenoidActuatorsReproduceASerpenoidGait) {
  // Actuators shaped 6.5 cos / 6.5 sin of one wave (splines), the plan in Fourier modes: the
  // setpoints for b = 6.5 (cos, sin)(phase) are (cos, sin)(phase) / gain, up to the splines' error.
  const ActuatorMap map(nominal_actuator_shapes(2, "serpenoid", 6.5), {0.8, 1.25});
  const optimizer::Design plan = {ShapeMode::fourier(1, FourierPhase::Cos),
                                  ShapeMode::fourier(1, FourierPhase::Sin)};
  for (double phase : {0.0, 0.13, 0.5, 0.77}) {
    Eigen::VectorXd b(2);
    b << 6.5 * std::cos(2 * M_PI * phase), 6.5 * std::sin(2 * M_PI * phase);
    const auto u = map.setpoints(plan, b);
    EXPECT_NEAR(u[0], std::cos(2 * M_PI * phase) / 0.8, 0.02);
    EXPECT_NEAR(u[1], std::sin(2 * M_PI * phase) / 1.25, 0.02);
    EXPECT_LT(map.residual(plan, b), 0.05 * 6.5);
  }
}

TEST(ActuatorMap, WhatTheActuatorsCannotBendIsTheResidual) {
  // Two bumps, one per half of the body, asked for a constant curvature: a least-squares fit with
  // both setpoints equal, and a residual where the bumps do not reach (near the ends, the middle).
  const ActuatorMap map(nominal_actuator_shapes(2, "segments", 4.0), {1.0, 1.0});
  const optimizer::Design plan = {ShapeMode::spline(std::vector<double>(10, 1.0))};
  Eigen::VectorXd b(1);
  b << 2.0;
  const auto u = map.setpoints(plan, b);
  EXPECT_NEAR(u[0], u[1], 1e-9);  // the body is symmetric about its middle
  EXPECT_GT(u[0], 0.0);
  EXPECT_GT(map.residual(plan, b), 0.1);
  EXPECT_THROW(ActuatorMap({ShapeMode::joint(0.5)}, {1.0}), std::invalid_argument);
}

TEST(GaitPlanMessage, RoundTripAndEveryBadFieldRefused) {
  GaitPlan p;
  p.id = 3;
  p.period_s = 2.0;
  p.cycles = 4;
  p.modes = {ShapeMode::fourier(1, FourierPhase::Cos),
             ShapeMode::spline({0, 1, 2, 3, 4, 5, 6, 7, 8, 9})};
  p.gait = optimizer::Gait({{1, 0, -1, 0}, {0, 1, 0, -1, 0, 1}});
  const auto m = to_message(p, 42);
  EXPECT_EQ(m.mode_points, 10);
  EXPECT_EQ(m.gait_points, 6);
  EXPECT_EQ(m.direction, swimbench_lcm::gait_plan_t::DIRECTION_X);
  GaitPlan q;
  ASSERT_EQ(from_message(m, q), "");
  EXPECT_EQ(q.id, 3);
  EXPECT_NEAR(q.modes[0].curvature(0.3), std::cos(2 * M_PI * 0.3), 0.02);  // sampled Fourier mode
  EXPECT_NEAR(q.modes[1].curvature(0.5), 4.5, 1e-9);
  EXPECT_NEAR(q.gait.shape(0.25)[0], p.gait.shape(0.25)[0], 0.05);
  auto bad = [&](auto change) {
    auto copy = m;
    change(copy);
    GaitPlan r;
    return from_message(copy, r);
  };
  EXPECT_EQ(bad([](auto& x) { x.period_s = 0; }), "period_s must be 0.05..600 s");
  EXPECT_EQ(bad([](auto& x) { x.mode_count = 11; }), "mode_count must be 1..10");
  EXPECT_EQ(bad([](auto& x) { x.direction = 3; }),
            "direction must be DIRECTION_X, _Y or _THETA (0..2), not 3");
  EXPECT_EQ(bad([](auto& x) { x.direction = -1; }),
            "direction must be DIRECTION_X, _Y or _THETA (0..2), not -1");
  EXPECT_EQ(bad([](auto& x) { x.gait[0][1] = std::nan(""); }),
            "gait control points must be finite, |v| <= 1000");
  EXPECT_EQ(bad([](auto& x) { x.modes[1][0] = 1e9; }),
            "mode control points must be finite, |v| <= 1000");
  EXPECT_EQ(bad([](auto& x) { x.cycles = -1; }), "cycles must be >= 0");
  GaitPlan joint;
  joint.modes = {ShapeMode::joint(0.5)};
  EXPECT_THROW(to_message(joint, 0), std::invalid_argument);
  // The direction travels as its constant and comes back as the gait file's word.
  GaitPlan turning = p;
  turning.direction = "theta";
  const auto t = to_message(turning, 0);
  EXPECT_EQ(t.direction, swimbench_lcm::gait_plan_t::DIRECTION_THETA);
  ASSERT_EQ(from_message(t, q), "");
  EXPECT_EQ(q.direction, "theta");
  turning.direction = "z";
  EXPECT_THROW(to_message(turning, 0), std::invalid_argument);
}

}  // namespace
}  // namespace swimbench::bench
