#include "aruco_compat.hpp"

#include <stdexcept>

#include <opencv2/core/version.hpp>
#if CV_VERSION_MAJOR > 4 || (CV_VERSION_MAJOR == 4 && CV_VERSION_MINOR >= 7)
#include <opencv2/objdetect/aruco_detector.hpp>
#include <opencv2/objdetect/charuco_detector.hpp>
#define SWIMBENCH_ARUCO_47 1
#else
#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#endif

namespace swimbench::vision::aruco {
namespace {

int dictionary_id(const std::string& name) {
  static const std::pair<const char*, int> kNames[] = {
      {"DICT_4X4_50", cv::aruco::DICT_4X4_50},
      {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
      {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
      {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
      {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
      {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
      {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL}};
  for (const auto& [n, id] : kNames) {
    if (name == n) return id;
  }
  throw std::invalid_argument(
      "unknown ArUco dictionary '" + name +
      "' (DICT_4X4_50, DICT_4X4_100, DICT_5X5_50, DICT_5X5_100, DICT_6X6_50, "
      "DICT_6X6_250, DICT_ARUCO_ORIGINAL)");
}

}  // namespace

#ifdef SWIMBENCH_ARUCO_47
Detection detect_markers(const cv::Mat& gray, const std::string& dictionary) {
  Detection d;
  cv::aruco::ArucoDetector detector(cv::aruco::getPredefinedDictionary(dictionary_id(dictionary)));
  detector.detectMarkers(gray, d.corners, d.ids);
  return d;
}
cv::Mat draw_marker(const std::string& dictionary, int id, int side_px) {
  cv::Mat m;
  cv::aruco::generateImageMarker(cv::aruco::getPredefinedDictionary(dictionary_id(dictionary)), id,
                                 side_px, m);
  return m;
}
CharucoView detect_charuco(const cv::Mat& gray, int sx, int sy, double square, double marker,
                           const std::string& dictionary) {
  cv::aruco::CharucoBoard board(cv::Size(sx, sy), static_cast<float>(square),
                                static_cast<float>(marker),
                                cv::aruco::getPredefinedDictionary(dictionary_id(dictionary)));
  cv::aruco::CharucoDetector detector(board);
  CharucoView v;
  detector.detectBoard(gray, v.corners, v.ids);
  return v;
}
cv::Mat draw_charuco(int sx, int sy, double square, double marker, const std::string& dictionary,
                     cv::Size size) {
  cv::aruco::CharucoBoard board(cv::Size(sx, sy), static_cast<float>(square),
                                static_cast<float>(marker),
                                cv::aruco::getPredefinedDictionary(dictionary_id(dictionary)));
  cv::Mat img;
  board.generateImage(size, img);
  return img;
}
#else
Detection detect_markers(const cv::Mat& gray, const std::string& dictionary) {
  Detection d;
  const auto dict = cv::aruco::getPredefinedDictionary(dictionary_id(dictionary));
  const auto params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  cv::aruco::detectMarkers(gray, dict, d.corners, d.ids, params);
  return d;
}
cv::Mat draw_marker(const std::string& dictionary, int id, int side_px) {
  cv::Mat m;
  cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(dictionary_id(dictionary)), id, side_px,
                        m);
  return m;
}
CharucoView detect_charuco(const cv::Mat& gray, int sx, int sy, double square, double marker,
                           const std::string& dictionary) {
  const auto dict = cv::aruco::getPredefinedDictionary(dictionary_id(dictionary));
  const auto board = cv::aruco::CharucoBoard::create(sx, sy, static_cast<float>(square),
                                                     static_cast<float>(marker), dict);
  std::vector<int> ids;
  std::vector<std::vector<cv::Point2f> > corners;
  cv::aruco::detectMarkers(gray, dict, corners, ids);
  CharucoView v;
  if (ids.empty()) return v;
  cv::aruco::interpolateCornersCharuco(corners, ids, gray, board, v.corners, v.ids);
  return v;
}
cv::Mat draw_charuco(int sx, int sy, double square, double marker, const std::string& dictionary,
                     cv::Size size) {
  const auto board = cv::aruco::CharucoBoard::create(
      sx, sy, static_cast<float>(square), static_cast<float>(marker),
      cv::aruco::getPredefinedDictionary(dictionary_id(dictionary)));
  cv::Mat img;
  board->draw(size, img);
  return img;
}
#endif

std::vector<cv::Point3f> charuco_corner_positions(int sx, int sy, double square) {
  // Inner corners row by row from the board's top-left, as OpenCV numbers them.
  std::vector<cv::Point3f> p;
  for (int y = 1; y < sy; ++y) {
    for (int x = 1; x < sx; ++x) {
      p.emplace_back(static_cast<float>(x * square), static_cast<float>(y * square), 0.f);
    }
  }
  return p;
}

}  // namespace swimbench::vision::aruco
