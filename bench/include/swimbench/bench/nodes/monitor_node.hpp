#pragma once
// The operator's live page behind `swimbench monitor`: an HTTP server (loopback unless told
// otherwise) with one page that shows the camera with the tracked midline over it, each node's
// status, each actuator's setpoint and measurement with its clamp counts, the measured curvature
// along the body beside the one the setpoints ask for (with the lab's actuate file), the gait plan
// and the last trial, and a large e-stop button that publishes ESTOP. It serves GET /, /frame.jpg,
// /state.json and POST /estop, and refuses (4xx, counted) every other request.
#include <string>

namespace swimbench::bench {

struct MonitorOptions {
  std::string bind = "127.0.0.1:8080";  // HOST:PORT
  std::string lcm_url;
  std::string calib;    // the camera's calibration, to draw the midline (optional)
  std::string actuate;  // the lab's actuate configuration, for the commanded curvature (optional)
  double seconds = 0;   // stop after this long (0: until SIGINT/SIGTERM)
  double max_fps = 0;   // the live image's rate to each page at most (0: the camera's)
};

// Serves until stopped; the exit status (2 for a bind address, calibration or actuate file it
// cannot use).
int run_monitor(const MonitorOptions& o);

}  // namespace swimbench::bench
