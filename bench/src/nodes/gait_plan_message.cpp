#include "gait_plan_message.hpp"

#include <cmath>
#include <stdexcept>

namespace swimbench::bench {

swimbench_lcm::gait_plan_t to_message(const GaitPlan& plan, std::int64_t utime) {
  swimbench_lcm::gait_plan_t m;
  m.utime = utime;
  m.plan_id = plan.id;
  m.period_s = plan.period_s;
  m.cycles = plan.cycles;
  m.direction = plan.direction;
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
  if (m.direction != "x" && m.direction != "y" && m.direction != "theta")
    return "direction must be x, y or theta";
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
  p.direction = m.direction;
  for (const auto& row : m.modes) p.modes.push_back(optimizer::ShapeMode::spline(row));
  p.gait = optimizer::Gait(m.gait);
  plan = std::move(p);
  return "";
}

}  // namespace swimbench::bench
