#pragma once
// The ArUco calls, behind one file: OpenCV 4.6 (Debian 12) has them in contrib's cv::aruco with
// free functions; 4.7 moved them to objdetect with ArucoDetector and CharucoDetector objects.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace swimbench::vision::aruco {

struct Detection {
  std::vector<int> ids;
  std::vector<std::vector<cv::Point2f>> corners;  // per marker: TL, TR, BR, BL in the marker
};
Detection detect_markers(const cv::Mat& gray, const std::string& dictionary);
cv::Mat draw_marker(const std::string& dictionary, int id, int side_px);

// ChArUco board corners seen in one view: their ids and pixel positions.
struct CharucoView {
  std::vector<int> ids;
  std::vector<cv::Point2f> corners;
};
CharucoView detect_charuco(const cv::Mat& gray, int squares_x, int squares_y, double square,
                           double marker, const std::string& dictionary);
// Board coordinates (metres, z = 0) of every ChArUco corner id.
std::vector<cv::Point3f> charuco_corner_positions(int squares_x, int squares_y, double square);
cv::Mat draw_charuco(int squares_x, int squares_y, double square, double marker,
                     const std::string& dictionary, cv::Size size);

}  // namespace swimbench::vision::aruco
