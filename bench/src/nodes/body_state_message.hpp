#pragma once
// The tracker's output for one frame as the BODY_STATE message (the fields of formats.md's
// swimbench.track/1 line), stamped with the camera frame's own time so that it joins the
// frame and, in simulation, the plant's truth; and back, as the bench measures with it.
#include <cmath>
#include <cstdint>
#include <swimbench_lcm/body_state_t.hpp>

#include "swimbench/vision/body_tracker.hpp"

namespace swimbench::bench {

inline swimbench_lcm::body_state_t body_state_message(const vision::TrackedFrame& f,
                                                      std::int64_t utime) {
  swimbench_lcm::body_state_t m;
  m.utime = utime;
  m.frame = f.frame;
  m.t = f.t;
  m.valid = f.valid;
  m.reason = f.valid ? "" : (f.detail.empty() ? vision::describe(f.failure) : f.detail);
  m.centroid[0] = f.valid ? f.body.centre.x : 0.0;
  m.centroid[1] = f.valid ? f.body.centre.y : 0.0;
  m.heading = f.valid ? f.body.heading : 0.0;
  m.points = static_cast<std::int16_t>(f.valid ? f.backbone.size() : 0);
  if (f.valid) {
    for (const auto& p : f.backbone) {
      m.backbone_x.push_back(p.x);
      m.backbone_y.push_back(p.y);
    }
    m.curvature = f.curvature;
  }
  m.residual_px = f.residual_px;
  return m;
}

inline bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// The frame a BODY_STATE message describes, at time t of the trial. A message whose arrays
// disagree with its count, or with a number that is not finite, is not a frame to measure with:
// invalid, "BODY_STATE out of range".
inline vision::TrackedFrame tracked_frame(const swimbench_lcm::body_state_t& m, double t) {
  vision::TrackedFrame f;
  f.frame = m.frame;
  f.t = t;
  const bool consistent = m.points >= 3 && static_cast<int>(m.curvature.size()) == m.points &&
                          static_cast<int>(m.backbone_x.size()) == m.points &&
                          static_cast<int>(m.backbone_y.size()) == m.points &&
                          std::isfinite(m.centroid[0]) && std::isfinite(m.centroid[1]) &&
                          std::isfinite(m.heading) && all_finite(m.curvature) &&
                          all_finite(m.backbone_x) && all_finite(m.backbone_y);
  f.valid = m.valid && consistent;
  f.detail = m.valid && !consistent ? "BODY_STATE out of range" : m.reason;
  if (!f.valid) return f;
  f.body.centre = {m.centroid[0], m.centroid[1]};
  f.body.heading = m.heading;
  f.curvature = m.curvature;
  for (int i = 0; i < m.points; ++i) f.backbone.push_back({m.backbone_x[i], m.backbone_y[i]});
  return f;
}

}  // namespace swimbench::bench
