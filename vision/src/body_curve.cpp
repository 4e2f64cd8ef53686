#include "swimbench/vision/body_curve.hpp"

#include <cmath>
#include <numbers>

namespace swimbench::vision {

double curve_length(const std::vector<cv::Point2d>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i)
    l += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  return l;
}

std::vector<cv::Point2d> resample_by_arclength(const std::vector<cv::Point2d>& p, int count) {
  std::vector<cv::Point2d> out;
  if (p.size() < 2 || count < 2) return p;
  std::vector<double> s(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i)
    s[i] = s[i - 1] + std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  const double total = s.back();
  std::size_t j = 1;
  for (int k = 0; k < count; ++k) {
    const double target = total * k / (count - 1);
    while (j + 1 < p.size() && s[j] < target) ++j;
    const double seg = s[j] - s[j - 1];
    const double u = seg > 0 ? (target - s[j - 1]) / seg : 0.0;
    out.push_back(p[j - 1] + (p[j] - p[j - 1]) * std::clamp(u, 0.0, 1.0));
  }
  return out;
}

std::vector<double> tangent_angles(const std::vector<cv::Point2d>& p) {
  const std::size_t n = p.size();
  std::vector<double> a(n, 0.0);
  if (n < 2) return a;
  // Segment directions, unwrapped; a point takes the mean of its two segments (the chord angle,
  // exact on an arc) and the end points extrapolate linearly, which a one-sided difference would
  // get wrong by half a step of turning.
  std::vector<double> phi(n - 1);
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const cv::Point2d d = p[j + 1] - p[j];
    phi[j] = std::atan2(d.y, d.x);
    if (j > 0) {
      while (phi[j] - phi[j - 1] > std::numbers::pi) phi[j] -= 2 * std::numbers::pi;
      while (phi[j] - phi[j - 1] < -std::numbers::pi) phi[j] += 2 * std::numbers::pi;
    }
  }
  if (n == 2) return {phi[0], phi[0]};
  for (std::size_t i = 1; i + 1 < n; ++i) a[i] = 0.5 * (phi[i - 1] + phi[i]);
  a[0] = 1.5 * phi[0] - 0.5 * phi[1];
  a[n - 1] = 1.5 * phi[n - 2] - 0.5 * phi[n - 3];
  return a;
}

std::vector<double> smooth_sequence(const std::vector<double>& v, double sigma) {
  if (sigma <= 0 || v.size() < 3) return v;
  const int n = static_cast<int>(v.size());
  const int r = static_cast<int>(std::ceil(3 * sigma));
  std::vector<double> w(2 * r + 1);
  for (int k = -r; k <= r; ++k) w[k + r] = std::exp(-0.5 * k * k / (sigma * sigma));
  std::vector<double> out(v.size());
  for (int i = 0; i < n; ++i) {
    double acc = 0, norm = 0;
    for (int k = -r; k <= r; ++k) {
      int j = i + k;
      // Odd reflection about the end point keeps a linear trend (a constant slope) unbiased.
      double value;
      if (j < 0)
        value = 2 * v[0] - v[std::min(-j, n - 1)];
      else if (j >= n)
        value = 2 * v[n - 1] - v[std::max(2 * (n - 1) - j, 0)];
      else
        value = v[j];
      acc += w[k + r] * value;
      norm += w[k + r];
    }
    out[i] = acc / norm;
  }
  return out;
}

std::vector<double> signed_curvature(const std::vector<cv::Point2d>& p, double smoothing,
                                     int untrusted_ends) {
  const std::size_t n = p.size();
  std::vector<double> k(n, 0.0);
  if (n < 3) return k;
  const double ds = curve_length(p) / static_cast<double>(n - 1);
  std::vector<double> raw = tangent_angles(p);
  const int e = std::min(untrusted_ends, static_cast<int>(n) / 4);
  if (e > 0) {
    // Extrapolate with the slope (curvature) of the next few trusted points.
    const int m = static_cast<int>(n);
    const double head_slope = (raw[e + 3] - raw[e]) / 3.0,
                 tail_slope = (raw[m - 1 - e] - raw[m - 4 - e]) / 3.0;
    for (int i = 0; i < e; ++i) {
      raw[i] = raw[e] - head_slope * (e - i);
      raw[m - 1 - i] = raw[m - 1 - e] + tail_slope * (e - i);
    }
  }
  const std::vector<double> a = smooth_sequence(raw, smoothing);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i == 0 ? 0 : i - 1, hi = std::min(i + 1, n - 1);
    k[i] = (a[hi] - a[lo]) / (static_cast<double>(hi - lo) * ds);
  }
  return k;
}

BodyFrame body_frame(const std::vector<cv::Point2d>& p) {
  BodyFrame f;
  if (p.empty()) return f;
  for (const auto& q : p) f.centre += q;
  f.centre *= 1.0 / static_cast<double>(p.size());
  const std::vector<double> a = tangent_angles(p);
  double mean = 0;
  for (double x : a) mean += x;
  f.heading = mean / static_cast<double>(a.size());
  return f;
}

std::vector<cv::Point2d> backbone_from_curvature(const std::vector<double>& kappa, double length,
                                                 const BodyFrame& frame) {
  const std::size_t n = kappa.size();
  std::vector<cv::Point2d> p(n);
  if (n < 2) return p;
  const double ds = length / static_cast<double>(n - 1);
  // Tangent angle by the trapezoidal rule, positions by the midpoint angle of each segment.
  std::vector<double> theta(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
    theta[i] = theta[i - 1] + 0.5 * (kappa[i] + kappa[i - 1]) * ds;
  for (std::size_t i = 1; i < n; ++i) {
    const double mid = 0.5 * (theta[i] + theta[i - 1]);
    p[i] = p[i - 1] + cv::Point2d(std::cos(mid), std::sin(mid)) * ds;
  }
  const BodyFrame here = body_frame(p);
  const double rot = frame.heading - here.heading;
  const double c = std::cos(rot), s = std::sin(rot);
  for (auto& q : p) {
    const cv::Point2d d = q - here.centre;
    q = frame.centre + cv::Point2d(c * d.x - s * d.y, s * d.x + c * d.y);
  }
  return p;
}

}  // namespace swimbench::vision
