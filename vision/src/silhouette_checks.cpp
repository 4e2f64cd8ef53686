// The tracker's defences against what a real tank puts beside the body (tank_artefacts.hpp):
// which bright regions may be the head marker, thin parts cut off the silhouette (a tether, a
// line crossing it), and which end the marker marks.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include <opencv2/imgproc.hpp>

#include "tracker_stages.hpp"

namespace swimbench::vision {
using detail::project_arclength;
using detail::reject;
namespace {

cv::Rect component_box(const cv::Mat& stats, int i) {
  return {stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
          stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT)};
}

// Holes no larger than `max_hole` pixels are the body's (the marker's inside, when only its rim
// stands out) and are filled; larger ones are the body touching itself, which the outline
// refuses, and stay (`largest_hole` says how large the largest is).
cv::Mat with_small_holes_filled(const cv::Mat& region, double max_hole, double& largest_hole) {
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(region.clone(), contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
  cv::Mat filled = region.clone();
  largest_hole = 0;
  for (std::size_t i = 0; i < contours.size(); ++i) {
    if (hierarchy[i][3] < 0) continue;
    const double area = cv::contourArea(contours[i]);
    if (area <= max_hole)
      cv::drawContours(filled, contours, static_cast<int>(i), cv::Scalar(255), cv::FILLED);
    else
      largest_hole = std::max(largest_hole, area);
  }
  return filled;
}

// The principal axis of a mask's pixels (radians, modulo pi) and how elongated they are (the
// ratio of the spreads along and across it; 1 for a disk).
double principal_axis(const cv::Mat& mask, double& elongation) {
  const cv::Moments m = cv::moments(mask, true);
  elongation = 1;
  if (m.m00 < 3) return 0;
  const double a = m.mu20 / m.m00, b = m.mu11 / m.m00, c = m.mu02 / m.m00;
  const double root = std::sqrt(4 * b * b + (a - c) * (a - c));
  const double major = 0.5 * (a + c + root), minor = 0.5 * (a + c - root);
  elongation = std::sqrt(major / std::max(minor, 1e-9));
  return 0.5 * std::atan2(2 * b, a - c);
}

// Angle between two axes (radians, modulo pi), in [0, pi/2].
double axis_angle(double a, double b) {
  const double d = std::fmod(std::abs(a - b), CV_PI);
  return std::min(d, CV_PI - d);
}

}  // namespace

// Keeps only the bright regions that could be (part of) the head marker: no larger than it,
// compact (a caustic's line or a glare's rim is not), and lying on something dark (a bubble
// beside the body, or a speck on the floor, is not). Only these join the silhouette; which of
// them decides the head is marker_end's question.
void BodyTracker::keep_marker_like(cv::Mat& bright) const {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(bright, labels, stats, centroids, 8, CV_32S);
  std::vector<std::uint8_t> keep(static_cast<std::size_t>(std::max(n, 1)), 0);
  const cv::Rect all(0, 0, bright.cols, bright.rows);
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    const cv::Rect r = component_box(stats, i);
    // Compact: about the marker's size either way (a ring counts: with a background estimated
    // from the frame, only the marker's rim may stand out).
    const double aspect =
        std::max(r.width, r.height) / static_cast<double>(std::min(r.width, r.height));
    if (area > marker_area_px_ || aspect > 2.5 ||
        std::max(r.width, r.height) > 2.5 * marker_diameter_px_ + 2)
      continue;
    const cv::Rect around = (r - cv::Point(4, 4) + cv::Size(8, 8)) & all;
    const cv::Mat mine = labels(around) == i;
    cv::Mat ring;
    cv::dilate(mine, ring, cv::Mat(), cv::Point(-1, -1), 3);
    ring &= ~mine;
    const int ring_px = cv::countNonZero(ring);
    const int dark_px = cv::countNonZero(ring & dark_mask_(around));
    keep[static_cast<std::size_t>(i)] = ring_px > 0 && dark_px >= 0.25 * ring_px;
  }
  for (int y = 0; y < bright.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    std::uint8_t* b = bright.ptr<std::uint8_t>(y);
    for (int x = 0; x < bright.cols; ++x)
      if (l[x] > 0 && !keep[static_cast<std::size_t>(l[x])]) b[x] = 0;
  }
}

// A thin piece of the silhouette (what an opening by the tether-cutting disk took) is the body's
// own tapered tip when it is short, the body tapers where it joins, and it carries on along the
// body's axis there; a tether's stub leaves at an angle, or beside a wide part of the body.
bool BodyTracker::is_tip(const cv::Mat& piece, const cv::Mat& kept, const cv::Mat& dist,
                         double r) const {
  const cv::Rect box = cv::boundingRect(piece);
  if (std::max(box.width, box.height) > options_.max_tip_fraction * length_px_) return false;
  const int reach = static_cast<int>(std::ceil(2 * r));
  cv::Mat near;
  cv::dilate(piece, near,
             cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * reach + 1, 2 * reach + 1}));
  double widest_near = 0;
  cv::minMaxLoc(dist, nullptr, &widest_near, nullptr, nullptr, near & kept);
  if (widest_near > 1.8 * r) return false;
  double piece_elongation = 1, body_elongation = 1;
  const double piece_axis = principal_axis(piece, piece_elongation);
  // Too short or round to have a direction: harmless either way.
  if (piece_elongation < 3 || std::max(box.width, box.height) < 2 * reach) return true;
  cv::Mat joint;
  cv::dilate(piece, joint, cv::Mat());
  joint &= kept;
  const cv::Moments j = cv::moments(joint, true);
  if (j.m00 == 0) return true;  // not joined to the body: the largest part is kept anyway
  cv::Mat around = cv::Mat::zeros(kept.size(), CV_8U);
  cv::circle(around, cv::Point(static_cast<int>(j.m10 / j.m00), static_cast<int>(j.m01 / j.m00)),
             static_cast<int>(std::ceil(width_px_)), cv::Scalar(255), cv::FILLED);
  const double body_axis = principal_axis(around & kept, body_elongation);
  return body_elongation < 1.5 || axis_angle(piece_axis, body_axis) <= options_.max_tip_turn;
}

// A silhouette wider than the body is something else (the body merged with an object). Parts
// much thinner than the body (a tether, a thin line crossing it) are cut off: an opening keeps
// what a disk of that width fits in, and of what it took, the body's own tips come back.
bool BodyTracker::cut_thin_parts(Silhouette& body, TrackedFrame& out) const {
  // The distance to the background is each pixel's half-width: one transform gives the widest
  // width and, thresholded and grown back, the opening by a disk.
  cv::Mat dist;
  double hole = 0;
  cv::distanceTransform(with_small_holes_filled(body.region, marker_area_px_, hole), dist,
                        cv::DIST_L2, 3);
  double widest = 0;
  cv::minMaxLoc(dist, nullptr, &widest);
  // Two parts of a body that touches itself lie side by side: wide, and with a hole between.
  if (hole > 0 && 2 * widest > options_.max_width_ratio * width_px_) {
    return reject(out, TrackFailure::kCoiled,
                  "a hole of " + std::to_string(static_cast<int>(hole)) + " px in the silhouette");
  }
  if (2 * widest > options_.max_width_ratio * width_px_) {
    return reject(out, TrackFailure::kShape,
                  "silhouette " + std::to_string(static_cast<int>(2 * widest)) +
                      " px wide, the body at most " + std::to_string(static_cast<int>(width_px_)));
  }
  if (options_.thin_fraction <= 0) return true;
  // A line w pixels wide has distances up to (w + 1) / 2 (to the nearest background pixel).
  const double r = 0.5 * (std::max(3.0, options_.thin_fraction * width_px_) + 1);
  cv::Mat keep, labels, stats, centroids;
  cv::threshold(dist, keep, r, 255, cv::THRESH_BINARY);
  keep.convertTo(keep, CV_8U);
  const int k = 2 * static_cast<int>(std::ceil(r)) + 1;
  cv::dilate(keep, keep, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
  keep &= body.region;
  const cv::Mat kept = keep.clone();
  int n =
      cv::connectedComponentsWithStats(body.region & ~keep, labels, stats, centroids, 8, CV_32S);
  int dropped = 0;
  for (int i = 1; i < n; ++i) {
    const cv::Mat piece = labels == i;
    if (is_tip(piece, kept, dist, r))
      keep |= piece;
    else
      ++dropped;
  }
  if (dropped == 0) return true;
  n = cv::connectedComponentsWithStats(keep, labels, stats, centroids, 8, CV_32S);
  int best = 0;
  for (int i = 1; i < n; ++i)
    if (best == 0 || stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA))
      best = i;
  if (best == 0) return reject(out, TrackFailure::kNoBody, "only thin parts, no body");
  body.region = labels == best;
  body.box = component_box(stats, best) + body.offset;
  return true;
}

// Which end of the midline (0 its front, 1 its back) the head marker marks: a marker-like
// bright region on the silhouette within marker_end_fraction of one end. Regions near both ends
// (a bubble on the tail) or none: unknown (false), and continuity decides. `from_end` is the
// marker's distance from its end along the midline, metres; `off_axis` its distance from the
// midline, pixels.
bool BodyTracker::marker_end(const Silhouette& body, const std::vector<cv::Point2f>& mid, int& end,
                             double& from_end, double& off_axis) const {
  cv::Mat grown, labels, stats, centroids, here;
  cv::dilate(body.region, grown, cv::Mat(), cv::Point(-1, -1), 2);
  // Pieces of one marker (its rim alone may stand out) are joined.
  cv::dilate(marker_mask_(body.roi) & grown, here, cv::Mat(), cv::Point(-1, -1), 1);
  const int n = cv::connectedComponentsWithStats(here, labels, stats, centroids, 8, CV_32S);
  const std::vector<cv::Point2d> line(mid.begin(), mid.end());
  std::vector<double> s(line.size(), 0.0);
  for (std::size_t j = 1; j < line.size(); ++j) s[j] = s[j - 1] + cv::norm(line[j] - line[j - 1]);
  const double near = options_.marker_end_fraction * s.back();
  bool front = false, back = false;
  double at_front = 0, at_back = 0, off_front = 0, off_back = 0;
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) < options_.min_marker_fraction * marker_disk_px_)
      continue;
    const cv::Point2d c(centroids.at<double>(i, 0), centroids.at<double>(i, 1));
    const cv::Point at(static_cast<int>(std::lround(c.x)), static_cast<int>(std::lround(c.y)));
    if (!cv::Rect(0, 0, body.region.cols, body.region.rows).contains(at) ||
        body.region.at<std::uint8_t>(at) == 0)
      continue;  // not on the body
    double off = 0;
    const double a = project_arclength(line, s, c + cv::Point2d(body.offset), &off);
    if (a <= near) {
      front = true;
      at_front = a;
      off_front = off;
    }
    if (a >= s.back() - near) {
      back = true;
      at_back = s.back() - a;
      off_back = off;
    }
  }
  if (front == back) return false;
  end = back ? 1 : 0;
  from_end = (back ? at_back : at_front) * metres_per_pixel_;
  off_axis = back ? off_back : off_front;
  return true;
}

}  // namespace swimbench::vision
