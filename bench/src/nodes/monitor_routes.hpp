#pragma once
// The operator page's HTTP routes (the page, its state, the camera frame, the e-stop) and the
// server's rules for requests it does not serve (counted by status, a short text answer, a
// Content-Length that is no number refused before any handler). Apart from the node so that the
// fuzzer drives the same server, request bytes to answer, without a socket.
#include <httplib.h>
#include <chrono>

#include "monitor_listener.hpp"
#include "monitor_state.hpp"
#include "swimbench/vision/camera_calibration.hpp"

namespace swimbench::bench::monitor {

struct RouteOptions {
  // Draws the tracked midline over the frame when set (the camera's calibration).
  const vision::CameraCalibration* calibration = nullptr;
  // Each page gets at most one new drawing per interval (0: every frame).
  std::chrono::nanoseconds min_interval{0};
  // How long a page's frame request waits for a frame newer than the one it has.
  std::chrono::milliseconds frame_wait{1000};
  // Pages that may follow the live view at once: each holds one of the server's threads, so
  // that the e-stop and the state always find one free.
  int max_live_views = 4;
};

void add_routes(httplib::Server& http, RigState& s, FrameCache& cache, RigListener& ears,
                const RouteOptions& o);
void count_requests(httplib::Server& http, RigState& s);

}  // namespace swimbench::bench::monitor
