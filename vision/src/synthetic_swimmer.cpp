#include "swimbench/vision/synthetic_swimmer.hpp"

#include <cmath>

namespace swimbench::vision {

std::vector<double> SyntheticSwimmer::curvature(double t) const {
  return curvature(t, samples);
}

std::vector<double> SyntheticSwimmer::curvature(double t, int points) const {
  std::vector<double> k(points);
  for (int i = 0; i < points; ++i) {
    const double s = static_cast<double>(i) / (points - 1);
    k[i] = amplitude * std::cos(2 * M_PI * (waves * s - t / period));
  }
  return k;
}

BodyFrame SyntheticSwimmer::frame(double t) const {
  BodyFrame f;
  if (turn_rate == 0) {
    f.heading = start.heading;
    f.centre = start.centre + cv::Point2d(std::cos(f.heading), std::sin(f.heading)) * (speed * t);
    return f;
  }
  // Constant speed along a circle of radius speed / turn_rate.
  const double r = speed / turn_rate, a = start.heading;
  f.heading = a + turn_rate * t;
  f.centre = start.centre + cv::Point2d(r * (std::sin(f.heading) - std::sin(a)),
                                        -r * (std::cos(f.heading) - std::cos(a)));
  return f;
}

std::vector<cv::Point2d> SyntheticSwimmer::backbone(double t) const {
  return backbone_from_curvature(curvature(t), length, frame(t));
}

}  // namespace swimbench::vision
