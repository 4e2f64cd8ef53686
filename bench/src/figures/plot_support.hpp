#pragma once
// Drawing helpers shared by the paper's figures and the experiment report's (OpenCV, BGR).
#include <algorithm>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "swimbench/bench/trial/trial_details.hpp"  // matrix_json
#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::bench::plot {

// The numbers a figure draws, as JSON beside its PNG (the same name, .json), so that a lab can
// replot or check them; `figure` names it. Non-finite numbers are written as null.
inline void save_data(const std::string& png_path, nlohmann::json data) {
  std::filesystem::path p(png_path);
  data["figure"] = p.stem().string();
  optimizer::write_json_file(p.replace_extension(".json"), data);
}

inline const cv::Scalar kInk(30, 30, 30), kGrid(210, 210, 210), kWhite(255, 255, 255);
inline constexpr auto kFont = cv::FONT_HERSHEY_SIMPLEX;

inline void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.5,
                 cv::Scalar c = kInk) {
  cv::putText(img, s, at, kFont, scale, c, 1, cv::LINE_AA);
}

inline std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

inline void save(const std::string& path, const cv::Mat& img) {
  if (!cv::imwrite(path, img)) throw std::runtime_error(path + ": cannot write the figure");
}

// Red for positive, white for zero, black for negative curvature, as the paper colours bodies.
inline cv::Vec3b diverging(double v) {
  v = std::clamp(v, -1.0, 1.0);
  if (v >= 0)
    return cv::Vec3b(static_cast<uchar>(255 * (1 - v)), static_cast<uchar>(255 * (1 - v)), 255);
  const auto g = static_cast<uchar>(255 * (1 + v));
  return cv::Vec3b(g, g, g);
}

inline void heat_map(cv::Mat& img, cv::Rect area, const Eigen::MatrixXd& field, double scale,
                     const std::string& title, const std::string& xlabel,
                     const std::string& ylabel) {
  for (int y = 0; y < area.height; ++y)
    for (int x = 0; x < area.width; ++x) {
      const int r = std::min<int>(static_cast<int>(field.rows()) - 1,
                                  y * static_cast<int>(field.rows()) / area.height);
      const int c = std::min<int>(static_cast<int>(field.cols()) - 1,
                                  x * static_cast<int>(field.cols()) / area.width);
      img.at<cv::Vec3b>(area.y + y, area.x + x) = diverging(field(r, c) / scale);
    }
  cv::rectangle(img, area, kInk);
  text(img, title, {area.x, area.y - 8}, 0.5);
  text(img, xlabel, {area.x + area.width / 2 - 20, area.y + area.height + 18}, 0.45);
  text(img, ylabel, {area.x - 28, area.y + area.height / 2}, 0.45);
  text(img, "0", {area.x - 4, area.y + area.height + 18}, 0.4);
  text(img, "1", {area.x + area.width - 4, area.y + area.height + 18}, 0.4);
}

}  // namespace swimbench::bench::plot
