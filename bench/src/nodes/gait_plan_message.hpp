#pragma once
// GAIT_PLAN messages to and from a design and gait, with every field checked: a plan that
// cannot be run is refused with the reason, never half-applied.
#include <string>

#include <swimbench_lcm/gait_plan_t.hpp>

#include "swimbench/optimizer/gait.hpp"
#include "swimbench/optimizer/shape_mode.hpp"

namespace swimbench::bench {

struct GaitPlan {
  std::int64_t id = 0;
  double period_s = 1.0;
  int cycles = 0;
  std::string direction = "x";
  optimizer::Design modes;
  optimizer::Gait gait{std::vector<std::vector<double>>{{0.0, 0.0, 0.0}}};
};

// Spline modes keep their control points; Fourier modes are sampled at 10 control points; a
// joint mode has no curvature profile a soft body can take and is refused (std::invalid_argument).
swimbench_lcm::gait_plan_t to_message(const GaitPlan& plan, std::int64_t utime);
// Empty string and `plan` filled, or the reason the message is refused.
std::string from_message(const swimbench_lcm::gait_plan_t& m, GaitPlan& plan);

}  // namespace swimbench::bench
