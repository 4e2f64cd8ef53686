#pragma once
// What the monitor knows of the rig, from LCM, as the newest message of each kind: written by
// the LCM threads, read by the HTTP handlers, under one mutex.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace swimbench::bench::monitor {

struct NodeSeen {
  std::string state, detail;
  std::int64_t utime = 0, messages_in = 0, messages_rejected = 0, resident_bytes = 0;
};

struct ActuatorsSeen {
  std::int64_t utime = 0, plan_id = -1, magnitude_clamps = 0, slew_clamps = 0;
  std::string client_state, fault, node_state, vent_reason, commander;
  std::vector<double> sent, measured;
};

struct BodySeen {
  std::int64_t utime = 0, frame = -1;
  bool valid = false;
  std::string reason;
  std::vector<double> x, y, curvature;
};

struct RigState {
  std::mutex mutex;
  // The lab's model of its actuators (`--actuate`), for the curvature the setpoints ask for:
  // each actuator's curvature per unit setpoint (1/L, gain included) at evenly spaced points
  // from tail to head. Set before the listener starts; empty without --actuate.
  std::vector<std::vector<double>> footprints;
  double body_length_m = 0.0;  // the last valid tracked midline's length
  std::map<std::string, NodeSeen> nodes;
  ActuatorsSeen actuators;
  BodySeen body;
  cv::Mat frame;  // the newest camera image
  std::int64_t frame_number = -1, frame_utime = 0, frames = 0, frames_lost = 0;
  std::condition_variable frame_arrived;  // for pages that wait for the next frame
  std::string plan, last_trial, last_estop;
  std::string running_trial;  // the last TRIAL_PROGRESS, as a line
  std::int64_t running_utime = 0;
  std::int64_t undecodable = 0;
  // Requests refused, by status; those served.
  std::map<int, std::int64_t> refused;
  std::int64_t served = 0;
};

// The newest frame drawn and encoded once for every page that asks for it (the camera's rate
// times the pages would otherwise be as many encodings).
struct FrameCache {
  std::mutex mutex;
  std::int64_t frame = -1;
  std::vector<unsigned char> jpeg;
  std::chrono::steady_clock::time_point drawn_at{};
  int live_views = 0;  // pages following /frames.mjpg now
};

// The state as the page's JSON (times as ages in seconds against `now_utime`).
std::string state_json(RigState& s, std::int64_t now_utime);

}  // namespace swimbench::bench::monitor
