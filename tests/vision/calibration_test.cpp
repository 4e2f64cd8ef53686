// The calibration file (formats.md): round trips in YAML and JSON, OpenCV-compatible fields,
// malformed files named by field, and the pixel <-> tank maps with lens distortion.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "swimbench/vision/camera_calibration.hpp"
#include "test_camera.hpp"

namespace swimbench::vision {
namespace {

namespace fs = std::filesystem;

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("sb-calib-" + std::to_string(::getpid()) + "-" + name);
}

CameraCalibration distorted() {
  return test::distorted_camera();
}

TEST(Calibration, RoundTripsInYamlAndJson) {
  for (const char* ext : {".yaml", ".json"}) {
    const fs::path p = temp(std::string("rt") + ext);
    write_calibration(p.string(), distorted());
    const CameraCalibration c = read_calibration(p.string());
    EXPECT_EQ(c.image_width, 640);
    EXPECT_TRUE(c.has_intrinsics);
    EXPECT_EQ(c.distortion.size(), 5U);
    EXPECT_DOUBLE_EQ(c.camera_matrix(1, 2), 243);
    EXPECT_DOUBLE_EQ(c.tank_homography(0, 0), 1e-3);
    // What OpenCV's own tools read: the standard node names.
    cv::FileStorage fsr(p.string(), cv::FileStorage::READ);
    cv::Mat k;
    fsr["camera_matrix"] >> k;
    EXPECT_EQ(k.rows, 3);
    fs::remove(p);
  }
}

TEST(Calibration, PixelsToTankAndBackWithDistortion) {
  const CameraCalibration c = distorted();
  std::vector<cv::Point2d> tank = {{0, 0}, {0.25, 0.18}, {-0.28, -0.2}, {0.1, -0.05}};
  const auto px = c.tank_to_pixels(tank);
  const auto back = c.pixels_to_tank(px);
  for (std::size_t i = 0; i < tank.size(); ++i) EXPECT_NEAR(cv::norm(back[i] - tank[i]), 0, 2e-6);
  // Barrel distortion pulls the corners towards the centre.
  const auto ideal = ideal_camera(640, 480, 1000, {320, 240}).tank_to_pixels({{0.25, 0.18}});
  EXPECT_LT(cv::norm(px[1] - cv::Point2f(318, 243)), cv::norm(ideal[0] - cv::Point2f(320, 240)));
  EXPECT_NEAR(ideal_camera(640, 480, 1000, {320, 240}).metres_per_pixel(), 1e-3, 1e-12);
}

TEST(Calibration, LensCameraKeystoneMapsTheCornersItClaims) {
  // 640x480 at 500 px/m sees 1.28 m x 0.96 m; with keystone 0.05 the top image edge starts 32 px
  // in, so the tank's far corners (+-0.64, 0.48) land at (32, 0) and (608, 0).
  LensModel lens;
  lens.keystone = 0.05;
  const CameraCalibration c = lens_camera(640, 480, 500, lens);
  EXPECT_FALSE(c.has_intrinsics);
  const auto px = c.tank_to_pixels({{-0.64, 0.48}, {0.64, 0.48}, {0.64, -0.48}, {0.0, 0.0}});
  EXPECT_NEAR(cv::norm(px[0] - cv::Point2f(32, 0)), 0, 1e-3);
  EXPECT_NEAR(cv::norm(px[1] - cv::Point2f(608, 0)), 0, 1e-3);
  EXPECT_NEAR(cv::norm(px[2] - cv::Point2f(640, 480)), 0, 1e-3);
  EXPECT_NEAR(px[3].x, 320, 1e-3);  // left-right symmetry keeps the centre line
  EXPECT_LT(px[3].y, 240);          // the far half is squeezed: the origin sits above centre
  // No lens at all is the ideal camera.
  const CameraCalibration plain = lens_camera(640, 480, 500, LensModel{});
  const auto q = plain.tank_to_pixels({{0.1, -0.2}});
  EXPECT_NEAR(cv::norm(q[0] - cv::Point2f(370, 340)), 0, 1e-3);
}

TEST(Calibration, LensCameraDistortionKeepsThePrincipalPointOnTheOrigin) {
  LensModel lens;
  lens.distortion = {-0.12, 0.04, 0, 0, 0};
  const CameraCalibration c = lens_camera(640, 480, 500, lens);
  ASSERT_TRUE(c.has_intrinsics);
  const auto origin = c.pixels_to_tank({{320, 240}});
  EXPECT_NEAR(cv::norm(origin[0]), 0, 1e-9);
  // Barrel distortion: a tank corner appears closer to the centre than the ideal camera puts it.
  const auto corner = c.tank_to_pixels({{0.6, 0.45}});
  EXPECT_LT(cv::norm(corner[0] - cv::Point2f(320, 240)), std::hypot(0.6 * 500, 0.45 * 500));
}

TEST(Calibration, MalformedFilesNameTheField) {
  struct Case {
    std::string text;
    const char* field;
  };
  const Case cases[] = {
      {"%YAML:1.0\nimage_height: 480\ntank_homography: !!opencv-matrix\n  rows: 3\n  cols: 3\n  "
       "dt: d\n  data: [1,0,0,0,1,0,0,0,1]\n",
       "image_width"},
      {"%YAML:1.0\nimage_width: -5\nimage_height: 480\n", "image_width"},
      {"%YAML:1.0\nimage_width: 640\nimage_height: 480\n", "tank_homography"},
      {"%YAML:1.0\nimage_width: 640\nimage_height: 480\ntank_homography: !!opencv-matrix\n  rows: "
       "2\n  cols: 2\n  dt: d\n  data: [1,0,0,1]\n",
       "tank_homography"},
      {"%YAML:1.0\nimage_width: 640\nimage_height: 480\ntank_homography: !!opencv-matrix\n  rows: "
       "3\n  cols: 3\n  dt: d\n  data: [0,0,0,0,0,0,0,0,0]\n",
       "tank_homography"},
      {"%YAML:1.0\nimage_width: 640\nimage_height: 480\ntank_homography: !!opencv-matrix\n  rows: "
       "3\n  cols: 3\n  dt: d\n  data: [1,0,0,0,1,0,0,0,1]\ncamera_matrix: !!opencv-matrix\n  "
       "rows: 3\n  cols: 3\n  dt: d\n  data: [600,0,320,0,600,240,0,0,1]\n",
       "distortion_coefficients"},
      {"%YAML:1.0\nimage_width: 640\nimage_height: 480\ntank_homography: !!opencv-matrix\n  rows: "
       "3\n  cols: 3\n  dt: d\n  data: [1,0,0,0,1,0,0,0,1]\ncamera_matrix: !!opencv-matrix\n  "
       "rows: 3\n  cols: 3\n  dt: d\n  data: [600,0,320,0,600,240,0,0,1]\ndistortion_coefficients: "
       "!!opencv-matrix\n  rows: 1\n  cols: 3\n  dt: d\n  data: [0,0,0]\n",
       "distortion_coefficients"},
      {"this is not a calibration", "(top)"},
      // Found by fuzzing (tests/bench/fuzz): a top level that is a list, a matrix claiming
      // 10^6 x 10^6 entries (OpenCV allocated them before reading), a deep nest (OpenCV's
      // parser threw std::length_error), text and a NUL byte on which OpenCV's parser never
      // returned.
      {"%YAML:1.0\n- 1\n- 2\n", "(top)"},
      {"%YAML:1.0\nimage_width: 640\nimage_height: 480\ntank_homography: !!opencv-matrix\n  rows: "
       "1000000\n  cols: 1000000\n  dt: d\n  data: [1]\n",
       "tank_homography"},
      {"%YAML:1.0\n---\nimage_width: 178\nimage_h:" + std::string(40, '[') + "{\n", "image_height"},
      {"%YAML:1.--i\n   ws: 22\n0(--i\n   ws: 22\n   :YAML:t", "file"},
      {std::string("%YAML:1.0\n---") + std::string(5, '\0') + ":x\n", "file"},
      // A camera matrix whose last row is not 0 0 1, and a homography whose horizon crosses the
      // image: both map pixels to no point (NaN or infinity) of the tank plane.
      {"%YAML:1.0\nimage_width: 640\nimage_height: 480\ntank_homography: !!opencv-matrix\n  rows: "
       "3\n  cols: 3\n  dt: d\n  data: [1,0,0,0,1,0,0,0,1]\ncamera_matrix: !!opencv-matrix\n  "
       "rows: 3\n  cols: 3\n  dt: d\n  data: [600,0,320,0,600,240,0,0,0]\ndistortion_coefficients: "
       "!!opencv-matrix\n  rows: 1\n  cols: 4\n  dt: d\n  data: [0,0,0,0]\n",
       "camera_matrix"},
      {"%YAML:1.0\nimage_width: 640\nimage_height: 480\ntank_homography: !!opencv-matrix\n  rows: "
       "3\n  cols: 3\n  dt: d\n  data: [1,0,0,0,1,0,-0.0025,0,1]\n",
       "tank_homography"},
      {"%YAML:1.0\nimage_width: 640\nimage_height: 480\ntank_homography: !!opencv-matrix\n  rows: "
       "3\n  cols: 3\n  dt: d\n  data: [2e-3,0,-0.64,0,-2e303,0,0,0,1]\n",
       "tank_homography"},
  };
  for (const Case& c : cases) {
    const fs::path p = temp("bad.yaml");
    std::ofstream(p) << c.text;
    try {
      read_calibration(p.string());
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const CalibrationError& e) {
      EXPECT_EQ(e.field(), c.field) << e.what();
      EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos);
    }
    fs::remove(p);
  }
  EXPECT_THROW(read_calibration("/nonexistent/calibration.yaml"), CalibrationError);
}

}  // namespace
}  // namespace swimbench::vision
