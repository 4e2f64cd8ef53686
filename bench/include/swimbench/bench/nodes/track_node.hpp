#pragma once
// The track node behind `swimbench track`: the body curve from a camera, a video file, a folder
// of images, the LCM camera channel (a node then: BODY_STATE with --publish, NODE_STATUS at 1 Hz,
// SIGINT/SIGTERM) or a recorded session, written as swimbench.track/1 JSON Lines; on request
// drawn in a window or an annotated video.
#include <string>

#include "swimbench/vision/body_tracker.hpp"
#include "swimbench/vision/frame_source.hpp"

namespace swimbench::bench {

struct TrackOptions {
  std::string source, calib, out, record, background;
  std::string lcm_url, channel = "CAMERA", publish;
  vision::TrackerOptions tracker;
  vision::CameraSettings camera;
  double folder_fps = 60;
  int learn_background = 0;
  long max_frames = 0;
  bool show = false;
  bool bright_body = false;
  double period = 0;  // the gait period: report the displacement per cycle
};

// Tracks until the source ends (or SIGINT/SIGTERM for a live one); the exit status. Throws
// vision::CalibrationError or vision::FrameSourceError for a calibration or source it cannot use.
int run_track(TrackOptions o);

}  // namespace swimbench::bench
