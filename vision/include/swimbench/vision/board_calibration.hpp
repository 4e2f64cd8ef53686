#pragma once
// The two calibration steps an operator runs (docs/tank-operator-guide.md):
//  1. intrinsics from views of a chessboard or ChArUco board (reprojection error reported);
//  2. the tank homography, from ArUco markers at known positions in the tank plane (at the
//     swimming depth), or from measured point pairs.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "swimbench/vision/camera_calibration.hpp"

namespace swimbench::vision {

struct BoardSpec {
  enum class Kind { kChessboard, kCharuco } kind = Kind::kChessboard;
  int cols = 9, rows = 6;  // chessboard: inner corners; ChArUco: squares
  double square = 0.025;   // metres
  double marker = 0.0;     // ChArUco marker side, metres
  std::string dictionary = "DICT_4X4_50";
};
// "chessboard:9x6:0.025" or "charuco:7x5:0.04:0.03[:DICT_4X4_50]"; throws std::invalid_argument.
BoardSpec parse_board_spec(const std::string& spec);

struct IntrinsicsResult {
  CameraCalibration calibration;  // tank_homography left as identity until the tank step
  double rms_px = 0;              // reprojection error
  int views_used = 0;
  std::vector<std::string> rejected;  // images where the board was not found, and why
};
IntrinsicsResult calibrate_intrinsics(const std::vector<std::string>& images,
                                      const BoardSpec& board);
// The same from images already in memory (named for the report).
IntrinsicsResult calibrate_intrinsics(const std::vector<cv::Mat>& images,
                                      const std::vector<std::string>& names,
                                      const BoardSpec& board);

struct TankMarker {
  int id = 0;
  cv::Point2d centre;  // metres in the tank plane
  double size = 0.05;  // side, metres; its top edge faces the tank's +y
};
struct MarkerLayout {
  std::string dictionary = "DICT_4X4_50";
  std::vector<TankMarker> markers;
};
struct PointPair {
  cv::Point2d pixel;
  cv::Point2d tank;
};
// JSON: {"dictionary": "DICT_4X4_50", "markers": [{"id": 0, "centre": [x, y], "size": 0.05}]}
// or {"points": [{"pixel": [u, v], "tank": [x, y]}, ...]}; throws std::runtime_error naming the
// field.
MarkerLayout read_marker_layout(const std::string& path);
std::vector<PointPair> read_point_pairs(const std::string& path);

struct TankResult {
  CameraCalibration calibration;  // the input intrinsics plus the new homography
  int points = 0;                 // correspondences used
  double rms_m = 0;               // residual in the tank plane
  std::vector<int> markers_seen;
};
TankResult calibrate_tank(const cv::Mat& image, const CameraCalibration& intrinsics,
                          const MarkerLayout& layout);
TankResult calibrate_tank(const CameraCalibration& intrinsics, const std::vector<PointPair>& pairs);

// Synthetic images for tests and for checking a setup: a board (chessboard or ChArUco) or a tank
// floor with ArUco markers, `pixels_per_metre` at the plane.
cv::Mat draw_board(const BoardSpec& board, double pixels_per_metre);
cv::Mat draw_markers(const MarkerLayout& layout, cv::Rect2d tank_area, double pixels_per_metre);

}  // namespace swimbench::vision
