// The calibration workflow against a camera whose lens is known because it drew the images: board
// views and a marker floor rendered through a distorted, tilted camera, then calibrated as the tank
// is (intrinsics from the views, the homography from the markers). The result must map pixels
// to the tank plane as the drawing camera does, across the image, to under a pixel.
#include <gtest/gtest.h>

#include <cmath>

#include "swimbench/vision/board_calibration.hpp"
#include "swimbench/vision/calibration_views.hpp"
#include "swimbench/vision/camera_calibration.hpp"

namespace swimbench::vision {
namespace {

CameraCalibration distorted_camera() {
  LensModel lens;
  lens.distortion = {-0.12, 0.04, 0.0, 0.0, 0.0};
  lens.keystone = 0.025;
  return lens_camera(640, 480, 533, lens);
}

// The worst disagreement between two calibrations' tank points over a grid of pixels.
double worst_tank_error(const CameraCalibration& a, const CameraCalibration& b) {
  std::vector<cv::Point2f> px;
  for (int y = 40; y <= 440; y += 40)
    for (int x = 40; x <= 600; x += 40)
      px.emplace_back(static_cast<float>(x), static_cast<float>(y));
  const auto ta = a.pixels_to_tank(px), tb = b.pixels_to_tank(px);
  double worst = 0.0;
  for (std::size_t i = 0; i < ta.size(); ++i)
    worst = std::max(worst, std::hypot(ta[i].x - tb[i].x, ta[i].y - tb[i].y));
  return worst;
}

CameraCalibration calibrate_through(const CameraCalibration& truth, const BoardSpec& board) {
  const std::vector<cv::Mat> views = render_board_views(truth, board, 12, {4.0, 7});
  std::vector<std::string> names;
  for (std::size_t i = 0; i < views.size(); ++i) names.push_back("view " + std::to_string(i));
  const IntrinsicsResult in = calibrate_intrinsics(views, names, board);
  EXPECT_GE(in.views_used, 10);
  EXPECT_LT(in.rms_px, 0.5);
  const MarkerLayout layout = tank_marker_layout(truth);
  const TankResult tank =
      calibrate_tank(render_tank_floor(truth, layout, {4.0, 7}), in.calibration, layout);
  EXPECT_EQ(tank.markers_seen.size(), layout.markers.size());
  return tank.calibration;
}

TEST(CalibrationViews, ChessboardViewsAndMarkersRecoverTheDrawingCamera) {
  const CameraCalibration truth = distorted_camera();
  const CameraCalibration c = calibrate_through(truth, parse_board_spec("chessboard:9x6:0.025"));
  ASSERT_TRUE(c.has_intrinsics);
  EXPECT_NEAR(c.camera_matrix(0, 0), truth.camera_matrix(0, 0), 0.01 * truth.camera_matrix(0, 0));
  EXPECT_NEAR(c.camera_matrix(0, 2), truth.camera_matrix(0, 2), 3.0);
  EXPECT_NEAR(c.distortion.at(0), -0.12, 0.02);
  // A pixel is 1.9 mm in the tank: the calibrated camera agrees to under one, to its corners.
  EXPECT_LT(worst_tank_error(c, truth), 1.5e-3);
}

TEST(CalibrationViews, CharucoViewsRecoverTheDrawingCamera) {
  const CameraCalibration truth = distorted_camera();
  const CameraCalibration c = calibrate_through(truth, parse_board_spec("charuco:7x5:0.04:0.03"));
  EXPECT_LT(worst_tank_error(c, truth), 1.5e-3);
}

TEST(CalibrationViews, AnUncalibratedCameraIsVisiblyWorse) {
  // The check above can fail: the ideal camera of the same scale is centimetres off at the edges.
  const CameraCalibration truth = distorted_camera();
  const CameraCalibration ideal = ideal_camera(640, 480, 533, {320, 240});
  EXPECT_GT(worst_tank_error(ideal, truth), 0.01);
  EXPECT_THROW(render_board_views(truth, parse_board_spec("chessboard:9x6:0.025"), 2),
               std::invalid_argument);
}

}  // namespace
}  // namespace swimbench::vision
