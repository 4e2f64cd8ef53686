// Calibration on synthetic views with known cameras: intrinsics from chessboard and ChArUco views
// at known poses, and the tank homography from ArUco markers and from point pairs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "swimbench/vision/board_calibration.hpp"

namespace swimbench::vision {
namespace {

const cv::Matx33d kTrueK(800, 0, 322, 0, 805, 238, 0, 0, 1);

// A view of the board plane from a camera K at rotation `rvec` and translation `t`; `to_metres`
// maps board-image pixels to board metres.
cv::Mat view(const cv::Mat& board, const cv::Matx33d& to_metres, cv::Vec3d rvec, cv::Vec3d t) {
  cv::Matx33d r;
  cv::Rodrigues(rvec, r);
  const cv::Matx33d rt(r(0, 0), r(0, 1), t[0], r(1, 0), r(1, 1), t[1], r(2, 0), r(2, 1), t[2]);
  const cv::Matx33d m = kTrueK * rt * to_metres;
  cv::Mat out;
  cv::warpPerspective(board, out, cv::Mat(m), cv::Size(640, 480), cv::INTER_LINEAR,
                      cv::BORDER_CONSTANT, cv::Scalar(255));
  return out;
}

std::vector<std::pair<cv::Vec3d, cv::Vec3d>> poses(double cx, double cy) {
  // Board centred at (cx, cy) metres in its own frame; viewed from 0.45 to 0.6 m at up to 25 deg.
  std::vector<std::pair<cv::Vec3d, cv::Vec3d>> p;
  const double angles[][2] = {{0, 0},      {0.35, 0},     {-0.35, 0.1}, {0, 0.35},
                              {0.2, -0.3}, {-0.25, -0.2}, {0.3, 0.3}};
  for (int i = 0; i < 7; ++i) {
    const cv::Vec3d rvec(angles[i][0], angles[i][1], 0.1 * i);
    cv::Matx33d r;
    cv::Rodrigues(rvec, r);
    const cv::Vec3d centre = r * cv::Vec3d(cx, cy, 0);
    p.emplace_back(rvec, cv::Vec3d(-centre[0], -centre[1], 0.45 + 0.02 * i));
  }
  return p;
}

TEST(BoardCalibration, ChessboardViewsRecoverTheCamera) {
  const BoardSpec spec = parse_board_spec("chessboard:8x6:0.02");
  const double ppm = 4000;
  const cv::Mat board = draw_board(spec, ppm);
  const double sq = static_cast<double>(std::lround(spec.square * ppm));
  const cv::Matx33d to_metres(1 / ppm, 0, -2 * sq / ppm, 0, 1 / ppm, -2 * sq / ppm, 0, 0, 1);
  std::vector<cv::Mat> views;
  std::vector<std::string> names;
  for (const auto& [r, t] : poses(0.07, 0.05)) {
    views.push_back(view(board, to_metres, r, t));
    names.push_back("view" + std::to_string(views.size()));
  }
  views.push_back(cv::Mat(480, 640, CV_8U, cv::Scalar(255)));  // a blank: rejected, not fatal
  names.push_back("blank");
  const IntrinsicsResult r = calibrate_intrinsics(views, names, spec);
  EXPECT_EQ(r.views_used, 7);
  ASSERT_EQ(r.rejected.size(), 1U);
  EXPECT_NE(r.rejected[0].find("blank: chessboard not found"), std::string::npos);
  EXPECT_LT(r.rms_px, 0.3);
  EXPECT_NEAR(r.calibration.camera_matrix(0, 0), 800, 8);
  EXPECT_NEAR(r.calibration.camera_matrix(1, 1), 805, 8);
  EXPECT_NEAR(r.calibration.camera_matrix(0, 2), 322, 5);
  EXPECT_NEAR(r.calibration.camera_matrix(1, 2), 238, 5);
  EXPECT_EQ(r.calibration.image_width, 640);
}

TEST(BoardCalibration, CharucoViewsRecoverTheCamera) {
  const BoardSpec spec = parse_board_spec("charuco:7x5:0.025:0.018:DICT_4X4_50");
  const double ppm = 4000;
  const cv::Mat board = draw_board(spec, ppm);
  const cv::Matx33d to_metres(1 / ppm, 0, 0, 0, 1 / ppm, 0, 0, 0, 1);
  std::vector<cv::Mat> views;
  std::vector<std::string> names;
  for (const auto& [r, t] : poses(0.0875, 0.0625)) {
    views.push_back(view(board, to_metres, r, t));
    names.push_back("view" + std::to_string(views.size()));
  }
  const IntrinsicsResult r = calibrate_intrinsics(views, names, spec);
  EXPECT_GE(r.views_used, 6);
  EXPECT_LT(r.rms_px, 0.5);
  EXPECT_NEAR(r.calibration.camera_matrix(0, 0), 800, 12);
  EXPECT_NEAR(r.calibration.camera_matrix(1, 2), 238, 8);
}

TEST(BoardCalibration, TankHomographyFromArucoMarkers) {
  MarkerLayout layout;
  layout.markers = {{0, {-0.22, 0.17}, 0.06},
                    {1, {0.22, 0.17}, 0.06},
                    {2, {0.22, -0.17}, 0.06},
                    {3, {-0.22, -0.17}, 0.06},
                    {7, {0.0, 0.0}, 0.05}};
  const cv::Rect2d area(-0.3, -0.25, 0.6, 0.5);
  const double ppm = 2000;
  const cv::Mat floor = draw_markers(layout, area, ppm);
  // Floor image pixels -> tank metres -> camera pixels (a tilted view: keystone).
  const cv::Matx33d to_tank(1 / ppm, 0, area.x, 0, -1 / ppm, area.y + area.height, 0, 0, 1);
  const std::vector<cv::Point2f> tank_quad = {
      {-0.3f, 0.25f}, {0.3f, 0.25f}, {0.3f, -0.25f}, {-0.3f, -0.25f}};
  const std::vector<cv::Point2f> px_quad = {{40, 20}, {600, 30}, {630, 470}, {10, 460}};
  const cv::Matx33d tank_to_px(cv::getPerspectiveTransform(tank_quad, px_quad).ptr<double>());
  cv::Mat image;
  cv::warpPerspective(floor, image, cv::Mat(tank_to_px * to_tank), cv::Size(640, 480),
                      cv::INTER_AREA, cv::BORDER_CONSTANT, cv::Scalar(255));
  CameraCalibration ideal;
  ideal.image_width = 640;
  ideal.image_height = 480;
  const TankResult r = calibrate_tank(image, ideal, layout);
  EXPECT_EQ(r.markers_seen.size(), 5U);
  EXPECT_EQ(r.points, 20);
  EXPECT_LT(r.rms_m, 0.0005);
  // Independent check points: where known tank positions land, mapped back.
  const std::vector<cv::Point2d> checks = {{0.1, 0.1}, {-0.25, -0.2}, {0.27, 0.05}};
  std::vector<cv::Point2f> px;
  for (const auto& c : checks) {
    const cv::Vec3d h = tank_to_px * cv::Vec3d(c.x, c.y, 1);
    px.emplace_back(static_cast<float>(h[0] / h[2]), static_cast<float>(h[1] / h[2]));
  }
  const auto back = r.calibration.pixels_to_tank(px);
  for (std::size_t i = 0; i < checks.size(); ++i)
    EXPECT_LT(cv::norm(back[i] - checks[i]), 0.0008) << i;
  // A layout whose markers are not in the image says so.
  MarkerLayout other;
  other.markers = {{30, {0, 0}, 0.05}};
  EXPECT_THROW(calibrate_tank(image, ideal, other), std::runtime_error);
}

TEST(BoardCalibration, TankHomographyFromPointPairsAndBadFiles) {
  const std::vector<PointPair> pairs = {{{100, 100}, {-0.2, 0.15}},
                                        {{540, 110}, {0.2, 0.15}},
                                        {{560, 400}, {0.2, -0.15}},
                                        {{90, 390}, {-0.2, -0.15}},
                                        {{320, 250}, {0.0, 0.0}}};
  CameraCalibration ideal;
  ideal.image_width = 640;
  ideal.image_height = 480;
  const TankResult r = calibrate_tank(ideal, pairs);
  EXPECT_EQ(r.points, 5);
  EXPECT_LT(r.rms_m, 0.01);
  namespace fs = std::filesystem;
  const fs::path p =
      fs::temp_directory_path() / ("sb-layout-" + std::to_string(::getpid()) + ".json");
  auto message = [&](const std::string& text, bool markers) {
    std::ofstream(p) << text;
    try {
      if (markers)
        read_marker_layout(p.string());
      else
        read_point_pairs(p.string());
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("{\"markers\": []}", true).find("markers: expected a non-empty array"),
            std::string::npos);
  EXPECT_NE(message("{\"markers\": [{\"id\": 1, \"centre\": [0], \"size\": 0.05}]}", true)
                .find("markers[0].centre"),
            std::string::npos);
  EXPECT_NE(message("{\"markers\": [{\"id\": 1, \"centre\": [0, 0], \"size\": -1}]}", true)
                .find("markers[0].size"),
            std::string::npos);
  EXPECT_NE(message("{not json", true).find("not JSON"), std::string::npos);
  EXPECT_NE(
      message("{\"points\": [{\"pixel\": [1, 2], \"tank\": [0, 0]}]}", false).find("at least 4"),
      std::string::npos);
  fs::remove(p);
  EXPECT_THROW(parse_board_spec("chessboard:9:0.02"), std::invalid_argument);
  EXPECT_THROW(parse_board_spec("charuco:7x5:0.02:0.03"), std::invalid_argument);
  EXPECT_THROW(parse_board_spec("circles:7x5:0.02"), std::invalid_argument);
}

}  // namespace
}  // namespace swimbench::vision
