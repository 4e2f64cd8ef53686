#pragma once
// The tank camera's calibration (formats.md): OpenCV FileStorage (YAML or JSON) with
// image_width, image_height, camera_matrix, distortion_coefficients and tank_homography, the map
// from undistorted pixel coordinates to the tank plane in metres. A file with only the image size
// and the homography is an ideal camera.
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace swimbench::vision {

class CalibrationError : public std::runtime_error {
 public:
  CalibrationError(const std::string& file, const std::string& field, const std::string& expected);
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

struct CameraCalibration {
  int image_width = 0;
  int image_height = 0;
  bool has_intrinsics = false;
  cv::Matx33d camera_matrix = cv::Matx33d::eye();
  std::vector<double> distortion;                    // k1 k2 p1 p2 [k3 ...], OpenCV's order
  cv::Matx33d tank_homography = cv::Matx33d::eye();  // undistorted pixel -> metres

  // Image pixels (as the camera delivers them) to tank-plane metres.
  std::vector<cv::Point2d> pixels_to_tank(const std::vector<cv::Point2f>& pixels) const;
  // Tank-plane metres to image pixels (distortion applied), for rendering and drawing.
  std::vector<cv::Point2f> tank_to_pixels(const std::vector<cv::Point2d>& tank) const;
  // Metres per pixel near the image centre (for sizes such as the expected body width).
  double metres_per_pixel() const;
};

CameraCalibration read_calibration(const std::string& path);
// Writes atomically (temporary file then rename); the extension chooses YAML or JSON.
void write_calibration(const std::string& path, const CameraCalibration& calibration);

// An ideal camera looking straight down: `pixels_per_metre`, the tank origin at pixel `origin`,
// y up in the tank (image rows grow downwards).
CameraCalibration ideal_camera(int width, int height, double pixels_per_metre, cv::Point2d origin);

// How a real overhead camera departs from the ideal one: lens distortion (OpenCV's k1 k2 p1 p2
// k3) and a slight tilt, seen as keystone (the tank's far edge, at the top of the image, appears
// shorter by `keystone` of the image width at each end).
struct LensModel {
  std::vector<double> distortion;
  double keystone = 0;
  double focal_scale = 0.95;  // focal length in pixels over the image width
};

// A camera with `lens`, centred on the tank origin at about `pixels_per_metre`. With no
// distortion and no keystone it is ideal_camera centred in the image.
CameraCalibration lens_camera(int width, int height, double pixels_per_metre,
                              const LensModel& lens);

}  // namespace swimbench::vision
