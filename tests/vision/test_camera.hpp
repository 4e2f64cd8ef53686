#pragma once
// The camera the vision tests look through: about 1 mm per pixel at 640x480, with the barrel
// distortion and off-centre principal point of a real lens.
#include "swimbench/vision/camera_calibration.hpp"

namespace swimbench::vision::test {

inline CameraCalibration distorted_camera() {
  CameraCalibration c = ideal_camera(640, 480, 1000, {320, 240});
  c.has_intrinsics = true;
  c.camera_matrix = cv::Matx33d(610, 0, 318, 0, 612, 243, 0, 0, 1);
  c.distortion = {-0.12, 0.04, 0.0005, -0.0003, 0.0};
  return c;
}

}  // namespace swimbench::vision::test
