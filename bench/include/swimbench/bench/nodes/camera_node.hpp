#pragma once
// The camera node behind `swimbench camera`: frames from a V4L2 camera (or, for tests and
// replays, a video file or a folder of images, paced at their frame rate) published on the
// CAMERA channel, raw (GRAY8 or BGR8 with their row stride) or as JPEG, stamped with the
// driver's capture time. Frames the camera dropped (gaps in its time stamps) are counted and
// show as missing frame numbers downstream; NODE_STATUS once a second. A camera that stops
// delivering ends the node with status 1, saying so, so that the tracker's lost-frame rule and
// the trial supervisor take over.
#include <string>

#include "swimbench/vision/frame_source.hpp"

namespace swimbench::bench {

struct CameraNodeOptions {
  std::string source;
  vision::CameraSettings camera;
  double folder_fps = 60;  // a folder of images: their frame rate
  std::string lcm_url, publish = "CAMERA";
  int jpeg_quality = 0;  // 1 to 100; 0 publishes raw pixels
  bool gray = false;     // a colour camera's frames as grey (what the tracker uses)
  long max_frames = 0;   // stop after this many frames (0: until stopped or the source ends)
};

// Publishes until the source ends, max_frames, or SIGINT/SIGTERM; the exit status. Throws
// vision::FrameSourceError for a source it cannot open or an LCM provider that does not start.
int run_camera(const CameraNodeOptions& o);

}  // namespace swimbench::bench
