#pragma once
// Calibration images through a known camera (the simulated plant's): a board held at a spread
// of poses, and the empty tank floor with ArUco markers at known places. They let the tank's own
// calibration workflow (`swimbench calibrate intrinsics`, then `calibrate tank`) run against the
// simulated robot, so that its trials track with a calibration as good as the lab's, not with
// the exact lens that drew them.
#include <opencv2/core.hpp>
#include <vector>

#include "swimbench/vision/board_calibration.hpp"
#include "swimbench/vision/camera_calibration.hpp"

namespace swimbench::vision {

struct ViewNoise {
  double sigma = 0.0;  // grey levels of Gaussian noise per pixel
  unsigned seed = 1;
};

// `views` images of `board` (at least 3): its centre over nine places across the image in turn
// (so that it reaches the corners, where the distortion is strongest), tilted about 25 degrees.
std::vector<cv::Mat> render_board_views(const CameraCalibration& camera, const BoardSpec& board,
                                        int views, const ViewNoise& noise = {});

// Six markers of `size` metres, near the corners and the middle of the long sides of what the
// camera sees of the tank plane, well inside the image.
MarkerLayout tank_marker_layout(const CameraCalibration& camera, double size = 0.06);

// The tank floor with `layout`'s markers, as the camera sees it.
cv::Mat render_tank_floor(const CameraCalibration& camera, const MarkerLayout& layout,
                          const ViewNoise& noise = {});

}  // namespace swimbench::vision
