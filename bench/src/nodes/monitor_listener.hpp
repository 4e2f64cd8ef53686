#pragma once
// The monitor's ears: one thread on the status channels (NODE_STATUS, ACTUATOR_STATUS,
// BODY_STATE, GAIT_PLAN, TRIAL_RESULT, ESTOP), one on CAMERA (the tracker's frame source, so raw
// and JPEG frames decode alike), each keeping the newest of each in a RigState; and its voice,
// the e-stop.
#include <lcm/lcm.h>
#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "monitor_state.hpp"
#include "swimbench/vision/frame_source.hpp"

namespace swimbench::bench::monitor {

class RigListener {
 public:
  // Throws vision::FrameSourceError when the LCM provider does not start.
  RigListener(const std::string& url, RigState& state);
  ~RigListener();
  RigListener(const RigListener&) = delete;
  RigListener& operator=(const RigListener&) = delete;
  // Publishes one ESTOP; true when LCM took it.
  bool publish_estop(const std::string& source, const std::string& reason);

 private:
  void status_loop();
  void camera_loop();
  RigState& state_;
  lcm_t* lcm_ = nullptr;
  std::unique_ptr<vision::FrameSource> camera_;
  std::atomic<bool> quit_{false};
  std::thread status_thread_, camera_thread_;
};

}  // namespace swimbench::bench::monitor
