#include "swimbench/vision/camera_calibration.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace swimbench::vision {

CalibrationError::CalibrationError(const std::string& file, const std::string& field,
                                   const std::string& expected)
    : std::runtime_error(file + ": " + field + ": expected " + expected), field_(field) {}

std::vector<cv::Point2d> CameraCalibration::pixels_to_tank(
    const std::vector<cv::Point2f>& pixels) const {
  std::vector<cv::Point2f> undistorted;
  if (pixels.empty()) return {};
  if (has_intrinsics && !distortion.empty()) {
    cv::undistortPoints(pixels, undistorted, cv::Mat(camera_matrix), distortion, cv::noArray(),
                        cv::Mat(camera_matrix));
  } else {
    undistorted = pixels;
  }
  std::vector<cv::Point2d> out;
  out.reserve(undistorted.size());
  const cv::Matx33d& h = tank_homography;
  for (const cv::Point2f& p : undistorted) {
    const double w = h(2, 0) * p.x + h(2, 1) * p.y + h(2, 2);
    out.emplace_back((h(0, 0) * p.x + h(0, 1) * p.y + h(0, 2)) / w,
                     (h(1, 0) * p.x + h(1, 1) * p.y + h(1, 2)) / w);
  }
  return out;
}

std::vector<cv::Point2f> CameraCalibration::tank_to_pixels(
    const std::vector<cv::Point2d>& tank) const {
  const cv::Matx33d inv = tank_homography.inv();
  std::vector<cv::Point2f> px;
  px.reserve(tank.size());
  for (const cv::Point2d& p : tank) {
    const double w = inv(2, 0) * p.x + inv(2, 1) * p.y + inv(2, 2);
    px.emplace_back(static_cast<float>((inv(0, 0) * p.x + inv(0, 1) * p.y + inv(0, 2)) / w),
                    static_cast<float>((inv(1, 0) * p.x + inv(1, 1) * p.y + inv(1, 2)) / w));
  }
  if (!has_intrinsics || distortion.empty()) return px;
  // Undistorted pixels -> normalised rays -> projectPoints applies the lens model.
  const cv::Matx33d& k = camera_matrix;
  std::vector<cv::Point3f> rays;
  rays.reserve(px.size());
  for (const cv::Point2f& p : px) {
    rays.emplace_back(static_cast<float>((p.x - k(0, 2)) / k(0, 0)),
                      static_cast<float>((p.y - k(1, 2)) / k(1, 1)), 1.0f);
  }
  std::vector<cv::Point2f> distorted;
  cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(camera_matrix),
                    distortion, distorted);
  return distorted;
}

double CameraCalibration::metres_per_pixel() const {
  const cv::Point2f c(static_cast<float>(image_width) * 0.5f,
                      static_cast<float>(image_height) * 0.5f);
  const auto t = pixels_to_tank({c, c + cv::Point2f(1, 0), c + cv::Point2f(0, 1)});
  return 0.5 * (cv::norm(t[1] - t[0]) + cv::norm(t[2] - t[0]));
}

CameraCalibration ideal_camera(int width, int height, double ppm, cv::Point2d origin) {
  CameraCalibration c;
  c.image_width = width;
  c.image_height = height;
  // x = (u - u0) / ppm, y = -(v - v0) / ppm
  c.tank_homography =
      cv::Matx33d(1 / ppm, 0, -origin.x / ppm, 0, -1 / ppm, origin.y / ppm, 0, 0, 1);
  return c;
}

CameraCalibration lens_camera(int width, int height, double ppm, const LensModel& lens) {
  CameraCalibration c = ideal_camera(width, height, ppm, {width / 2.0, height / 2.0});
  const bool distorted =
      std::any_of(lens.distortion.begin(), lens.distortion.end(), [](double k) { return k != 0; });
  if (distorted) {
    c.has_intrinsics = true;
    const double f = lens.focal_scale * width;
    c.camera_matrix = cv::Matx33d(f, 0, width / 2.0, 0, f, height / 2.0, 0, 0, 1);
    c.distortion = lens.distortion;
  }
  if (lens.keystone != 0) {
    const float w = static_cast<float>(width), h = static_cast<float>(height);
    const float hw = static_cast<float>(0.5 * width / ppm),
                hh = static_cast<float>(0.5 * height / ppm);
    const std::vector<cv::Point2f> tank = {{-hw, hh}, {hw, hh}, {hw, -hh}, {-hw, -hh}};
    const float k = static_cast<float>(lens.keystone) * w;
    const std::vector<cv::Point2f> px = {{k, 0}, {w - k, 0}, {w, h}, {0, h}};
    const cv::Mat hm = cv::getPerspectiveTransform(px, tank);
    c.tank_homography = cv::Matx33d(hm.ptr<double>());
  }
  return c;
}

}  // namespace swimbench::vision
