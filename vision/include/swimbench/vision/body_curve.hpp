#pragma once
// The robot's body seen from above as a planar curve in metres, tail (first) to head (last):
// arclength resampling, signed curvature, and the reported frame of conventions.md (geometric
// centre and mean tangent angle). Used both for the tracker's output and for the renderer's truth.
#include <vector>

#include <opencv2/core/types.hpp>

namespace swimbench::vision {

struct BodyFrame {
  cv::Point2d centre;  // mean of the backbone positions over s
  double heading = 0;  // mean tangent angle over s (radians, tail to head)
};

// Total polyline length.
double curve_length(const std::vector<cv::Point2d>& points);
// `count` points evenly spaced in arclength along the polyline, ends kept.
std::vector<cv::Point2d> resample_by_arclength(const std::vector<cv::Point2d>& points, int count);
// Tangent angle at each point (central differences, one-sided at the ends), unwrapped.
std::vector<double> tangent_angles(const std::vector<cv::Point2d>& points);
// Signed curvature (1/m, positive = turning left going tail to head) of evenly spaced points,
// from the tangent angle smoothed with a Gaussian of `smoothing` points (0: none). The tangent
// angles of the first and last `untrusted_ends` points are replaced by linear extrapolation from
// their neighbours first (a tracked midline is least reliable at the tips).
std::vector<double> signed_curvature(const std::vector<cv::Point2d>& points, double smoothing,
                                     int untrusted_ends = 0);
// The reported frame of evenly spaced backbone points.
BodyFrame body_frame(const std::vector<cv::Point2d>& points);

// A backbone from a curvature profile (for truth and rendering): `count` points over `length`
// metres, kappa(s) sampled at the points (s = 0 tail), placed so that its body frame is `frame`.
std::vector<cv::Point2d> backbone_from_curvature(const std::vector<double>& kappa, double length,
                                                 const BodyFrame& frame);

// Gaussian smoothing of a sequence (reflecting at the ends), sigma in samples.
std::vector<double> smooth_sequence(const std::vector<double>& values, double sigma);

}  // namespace swimbench::vision
