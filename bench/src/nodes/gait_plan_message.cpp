#include "gait_plan_message.hpp"

#include <cmath>
#include <stdexcept>

namespace swimbench::bench {
namespace {

// The gait file's direction words in the order of gait_plan_t's DIRECTION_ constants.
constexpr const char* kDirections[] = {"x", "y", "theta"};
static_assert(swimbench_lcm::gait_plan_t::DIRECTION_X == 0 &&
                  swimbench_lcm::gait_plan_t::DIRECTION_Y == 1 &&
                  swimbench_lcm::gait_plan_t::DIRECTION_THETA == 2,
              "kDirections follows the DIRECTION_ constants");

std::int8_t direction_constant(const std::string& word) {
  for (std::size_t i = 0; i < std::size(kDirections); ++i)
    if (word == kDirections[i]) return static_cast<std::int8_t>(i);
  throw std::invalid_argument("direction must be x, y or theta, not \"" + word + "\"");
}

}  // namespace

swimbench_lcm::gait_plan_t to_message(const GaitPlan& plan, std::int64_t utime) {
  swimbench_lcm::gait_plan_t m;
  m.utime = utime;
  m.plan_id = plan.id;
  m.period_s = plan.period_s;
  m.cycles = plan.cycles;
  m.direction = direction_constant(plan.direction);
  m.mode_count = static_cast<std::int16_t>(plan.modes.size());
  m.mode_points = 10;
  for (const auto& mode : plan.modes) {
    if (mode.joint_position())
      throw std::invalid_argument("a joint mode cannot be sent to a soft robot");
    std::vector<double> row;
    if (mode.control_points().size() == 10) {
      row = mode.control_points();
    } else {
      for (int j = 0; j < 10; ++j) row.push_back(mode.curvature(j / 9.0));
    }
    m.modes.push_back(row);
  }
  // Every shape variable resampled at one common count of periodic control points (a row of that
  // length keeps its own points: the periodic spline passes through them).
  std::size_t n = 0;
  for (const auto& r : plan.gait.control_points()) n = std::max(n, r.size());
  m.gait_points = static_cast<std::int16_t>(n);
  m.gait.assign(plan.modes.size(), {});
  for (std::size_t j = 0; j < n; ++j) {
    const Eigen::VectorXd b = plan.gait.shape(static_cast<double>(j) / static_cast<double>(n));
    for (std::size_t i = 0; i < plan.modes.size(); ++i)
      m.gait[i].push_back(b[static_cast<Eigen::Index>(i)]);
  }
  return m;
}

std::string from_message(const swimbench_lcm::gait_plan_t& m, GaitPlan& plan) {
  if (m.mode_count < 1 || m.mode_count > 10) return "mode_count must be 1..10";
  if (m.mode_points < 3 || m.mode_points > 100) return "mode_points must be 3..100";
  if (m.gait_points < 3 || m.gait_points > 100) return "gait_points must be 3..100";
  if (!(m.period_s >= 0.05 && m.period_s <= 600)) return "period_s must be 0.05..600 s";
  if (m.cycles < 0) return "cycles must be >= 0";
  if (m.direction < 0 || m.direction >= static_cast<std::int8_t>(std::size(kDirections)))
    return "direction must be DIRECTION_X, _Y or _THETA (0..2), not " + std::to_string(m.direction);
  for (const auto& row : m.modes) {
    for (double v : row) {
      if (!std::isfinite(v) || std::abs(v) > 1000)
        return "mode control points must be finite, |v| <= 1000";
    }
  }
  for (const auto& row : m.gait) {
    for (double v : row) {
      if (!std::isfinite(v) || std::abs(v) > 1000)
        return "gait control points must be finite, |v| <= 1000";
    }
  }
  GaitPlan p;
  p.id = m.plan_id;
  p.period_s = m.period_s;
  p.cycles = m.cycles;
  p.direction = kDirections[m.direction];
  for (const auto& row : m.modes) p.modes.push_back(optimizer::ShapeMode::spline(row));
  p.gait = optimizer::Gait(m.gait);
  plan = std::move(p);
  return "";
}

}  // namespace swimbench::bench
