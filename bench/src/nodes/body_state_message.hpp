#pragma once
// The tracker's output for one frame as the BODY_STATE message (the fields of formats.md's
// swimbench.track/1 line), stamped with the camera frame's own time so that it joins the
// frame and, in simulation, the plant's truth.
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

}  // namespace swimbench::bench
