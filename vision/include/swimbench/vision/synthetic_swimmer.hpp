#pragma once
// A prescribed swimmer with known truth for tests and benchmarks: a travelling curvature wave
// kappa(s, t) = amplitude * cos(2 pi (waves * s / L - t / T)) (tail to head), its reported frame
// moving straight ahead at `speed` while the heading turns at `turn_rate`.
#include <vector>

#include "swimbench/vision/body_curve.hpp"

namespace swimbench::vision {

struct SyntheticSwimmer {
  double length = 0.3;      // metres
  double amplitude = 21.7;  // 1/m (6.5 / L for L = 0.3 m: the paper's serpenoid)
  double waves = 1.0;       // wavelengths along the body
  double period = 1.0;      // seconds
  double speed = 0.05;      // metres per second
  double turn_rate = 0.0;   // radians per second
  BodyFrame start{{0.0, 0.0}, 0.0};
  int samples = 201;  // truth resolution along the body

  std::vector<double> curvature(double t) const;              // at `samples` points
  std::vector<double> curvature(double t, int points) const;  // at `points` evenly spaced points
  BodyFrame frame(double t) const;
  std::vector<cv::Point2d> backbone(double t) const;
};

}  // namespace swimbench::vision
