// The tracker's defences against what a real tank puts beside the body (tank_artefacts.hpp):
// which bright regions may be the head marker, thin parts cut off the silhouette (a tether, a
// line crossing it), and which end the marker marks.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include <opencv2/imgproc.hpp>

#include "tracker_stages.hpp"

namespace swimbench::vision {
using detail::component_box;
using detail::cumulative_arclength;
using detail::project_arclength;
using detail::reject;
namespace {

// The pixels within 3 of region `id` (a 7x7 square's reach) but not in it, and how many of them
// are dark (dark_mask), by a separable maximum over the region's box alone: caustics make
// hundreds of small bright regions per frame, and whole-frame operations for each cost more
// than the rest of the tracker.
void count_surroundings(const cv::Mat& labels, const cv::Mat& dark_mask, int id, cv::Rect box,
                        std::vector<std::uint8_t>& near, int& around, int& dark) {
  constexpr int kReach = 3;
  box = (box - cv::Point(kReach, kReach) + cv::Size(2 * kReach, 2 * kReach)) &
        cv::Rect(0, 0, labels.cols, labels.rows);
  const int w = box.width, h = box.height;
  near.assign(static_cast<std::size_t>(2 * w * h), 0);
  std::uint8_t* rows = near.data();  // the region grown along rows
  std::uint8_t* both = near.data() + static_cast<std::ptrdiff_t>(w) * h;
  for (int y = 0; y < h; ++y) {
    const int* l = labels.ptr<int>(box.y + y) + box.x;
    for (int x = 0; x < w; ++x)
      if (l[x] == id)
        for (int k = std::max(0, x - kReach); k <= std::min(w - 1, x + kReach); ++k)
          rows[y * w + k] = 1;
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (rows[y * w + x])
        for (int k = std::max(0, y - kReach); k <= std::min(h - 1, y + kReach); ++k)
          both[k * w + x] = 1;
  around = dark = 0;
  for (int y = 0; y < h; ++y) {
    const int* l = labels.ptr<int>(box.y + y) + box.x;
    const std::uint8_t* d = dark_mask.ptr<std::uint8_t>(box.y + y) + box.x;
    for (int x = 0; x < w; ++x) {
      if (!both[y * w + x] || l[x] == id) continue;
      ++around;
      dark += d[x] != 0;
    }
  }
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

// The turn from axis b to axis a (radians, modulo pi), in (-pi/2, pi/2].
double axis_turn(double a, double b) {
  double d = std::fmod(a - b, CV_PI);
  if (d > CV_PI / 2) d -= CV_PI;
  if (d <= -CV_PI / 2) d += CV_PI;
  return d;
}

cv::Point2d centroid(const cv::Mat& mask) {
  const cv::Moments m = cv::moments(mask, true);
  return m.m00 > 0 ? cv::Point2d(m.m10 / m.m00, m.m01 / m.m00) : cv::Point2d(-1, -1);
}

// The body's axis where a piece joins it at `joint`, carried on to `at` with the body's own
// turning there (measured over two disks of radius r, the second one radius further in): a
// tapered tail bends with the body, and at a high-Re gait's tail the bend between the body's
// last disk and the tip is larger than any fixed allowance for noise. Only where the piece joins
// the body's end (the body lies ahead of the joint along its axis, not beside it): a tether's
// stub leaving the side of a bent body must not have the bend counted in its favour.
// `elongated` is false where the body near the joint is too round to have an axis.
double body_axis_at(const cv::Mat& body, cv::Point2d joint, cv::Point2d at, double r,
                    bool& elongated) {
  auto disk_axis = [&](cv::Point2d c, cv::Point2d& mid, double& elongation) {
    cv::Mat disk = cv::Mat::zeros(body.size(), CV_8U);
    cv::circle(disk, cv::Point(static_cast<int>(c.x), static_cast<int>(c.y)),
               static_cast<int>(std::ceil(r)), cv::Scalar(255), cv::FILLED);
    disk &= body;
    mid = centroid(disk);
    return principal_axis(disk, elongation);
  };
  cv::Point2d c1, c2;
  double e1 = 1, e2 = 1;
  const double a1 = disk_axis(joint, c1, e1);
  elongated = e1 >= 1.5;
  const cv::Point2d in = c1 - joint;
  const double depth = std::hypot(in.x, in.y);
  if (!elongated || depth < 1 || axis_angle(std::atan2(in.y, in.x), a1) > CV_PI / 4) return a1;
  const double a2 = disk_axis(joint + in * (r / depth), c2, e2);
  const double apart = std::hypot(c1.x - c2.x, c1.y - c2.y);
  if (e2 < 1.5 || apart < 1) return a1;
  const double ahead = std::hypot(at.x - c1.x, at.y - c1.y);
  const double turn = std::clamp(axis_turn(a1, a2) * ahead / apart, -CV_PI / 4, CV_PI / 4);
  return a1 + turn;
}

}  // namespace

// Keeps only the bright regions that could be (part of) the head marker: no larger than it,
// compact (a caustic's line or a glare's rim is not), and lying on something dark (a bubble
// beside the body, or a speck on the floor, is not). Only these join the silhouette; which of
// them decides the head is marker_end's question.
void BodyTracker::keep_marker_like(cv::Mat& bright) {
  const int n = detail::label_regions(bright, marker_labels_, marker_stats_, marker_centroids_);
  const auto count = static_cast<std::size_t>(std::max(n, 1));
  std::vector<std::uint8_t> candidate(count, 0);
  for (int i = 1; i < n; ++i) {
    // Compact: about the marker's size either way (a ring counts: with a background estimated
    // from the frame, only the marker's rim may stand out).
    const cv::Rect r = component_box(marker_stats_, i);
    const double aspect =
        std::max(r.width, r.height) / static_cast<double>(std::min(r.width, r.height));
    candidate[static_cast<std::size_t>(i)] =
        marker_stats_.at<int>(i, cv::CC_STAT_AREA) <= marker_area_px_ && aspect <= 2.5 &&
        std::max(r.width, r.height) <= 2.5 * marker_diameter_px_ + 2;
  }
  // Most of a caustic's regions lie on the floor with nothing dark within reach: one pass
  // finds the candidates that have some, and only those are looked at closely.
  cv::dilate(dark_mask_, near_dark_, cv::Mat(), cv::Point(-1, -1), 3);
  std::vector<std::uint8_t> reaches_dark(count, 0);
  for (int y = 0; y < marker_labels_.rows; ++y) {
    const int* l = marker_labels_.ptr<int>(y);
    const std::uint8_t* d = near_dark_.ptr<std::uint8_t>(y);
    for (int x = 0; x < marker_labels_.cols; ++x)
      if (l[x] > 0 && d[x]) reaches_dark[static_cast<std::size_t>(l[x])] = 1;
  }
  std::vector<int> around(count, 0), dark(count, 0);
  std::vector<std::uint8_t> near;
  for (int i = 1; i < n; ++i)
    if (candidate[static_cast<std::size_t>(i)] && reaches_dark[static_cast<std::size_t>(i)])
      count_surroundings(marker_labels_, dark_mask_, i, component_box(marker_stats_, i), near,
                         around[static_cast<std::size_t>(i)], dark[static_cast<std::size_t>(i)]);
  for (int y = 0; y < bright.rows; ++y) {
    const int* l = marker_labels_.ptr<int>(y);
    std::uint8_t* b = bright.ptr<std::uint8_t>(y);
    for (int x = 0; x < bright.cols; ++x) {
      const auto id = static_cast<std::size_t>(l[x]);
      if (id > 0 && !(candidate[id] && around[id] > 0 && dark[id] >= 0.25 * around[id])) b[x] = 0;
    }
  }
}

// A thin piece of the silhouette (what an opening by the tether-cutting disk took) is the body's
// own tapered tip when it is short, the body tapers where it joins, and it carries on along the
// body's axis there; a tether's stub leaves at an angle, or beside a wide part of the body.
bool BodyTracker::is_tip(const cv::Mat& labels, int id, cv::Rect box, const cv::Mat& kept,
                         const cv::Mat& dist, double r) const {
  // The disk's radius has a floor of a few pixels: on a coarse camera it is more than
  // thin_fraction of the body, and takes a longer piece of a rounded tip (whose width grows as
  // the square root of the distance from its end: the length by the square of the radius), and
  // the body is wider where that piece joins it.
  const double nominal = 0.5 * (options_.thin_fraction * width_px_ + 1);
  const double coarse = std::max(1.0, (r / nominal) * (r / nominal));
  if (std::max(box.width, box.height) > options_.max_tip_fraction * coarse * length_px_)
    return false;
  const int reach = static_cast<int>(std::ceil(2 * r));
  // Everything below happens near the piece: its box grown by what the tests reach (the body's
  // axis is measured up to two body widths in from the joint).
  const int grow = reach + 3 * static_cast<int>(std::ceil(width_px_)) + 1;
  const cv::Rect near_box = (box - cv::Point(grow, grow) + cv::Size(2 * grow, 2 * grow)) &
                            cv::Rect(0, 0, labels.cols, labels.rows);
  const cv::Mat piece = labels(near_box) == id, body = kept(near_box);
  cv::Mat near;
  cv::dilate(piece, near,
             cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * reach + 1, 2 * reach + 1}));
  double widest_near = 0;
  cv::minMaxLoc(dist(near_box), nullptr, &widest_near, nullptr, nullptr, near & body);
  if (widest_near > 1.8 * r * coarse) return false;
  const int longest = std::max(box.width, box.height);
  if (longest < reach) return true;  // a few pixels: harmless either way
  double piece_elongation = 1;
  double piece_axis = principal_axis(piece, piece_elongation);
  cv::Mat joint;
  cv::dilate(piece, joint, cv::Mat());
  joint &= body;
  const cv::Moments j = cv::moments(joint, true);
  if (j.m00 == 0) return true;  // not joined to the body: the largest part is kept anyway
  const cv::Point2d at(j.m10 / j.m00, j.m01 / j.m00), ahead = centroid(piece);
  // Too short or round to have an axis of its own: the way it leaves the body is its direction
  // (a tether's stub beside a tip washed out leaves at an angle, and it is long enough to make up
  // the body's lost length).
  if (piece_elongation < 3 || longest < 2 * reach)
    piece_axis = std::atan2(ahead.y - at.y, ahead.x - at.x);
  bool elongated = true;
  const double body_axis = body_axis_at(body, at, ahead, width_px_, elongated);
  return !elongated || axis_angle(piece_axis, body_axis) <= options_.max_tip_turn;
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
  const cv::Mat thin = body.region & ~keep;
  int n = detail::label_regions(thin, labels, stats, centroids);
  int dropped = 0;
  std::vector<int> tips;
  for (int i = 1; i < n; ++i) {
    if (is_tip(labels, i, component_box(stats, i), keep, dist, r))
      tips.push_back(i);
    else
      ++dropped;
  }
  if (dropped == 0) {
    body.tips = thin;
    return true;
  }
  body.tips = cv::Mat::zeros(thin.size(), CV_8U);
  for (int i : tips) {
    const cv::Rect b = component_box(stats, i);
    keep(b).setTo(255, labels(b) == i);
    body.tips(b).setTo(255, labels(b) == i);
  }
  n = detail::label_regions(keep, labels, stats, centroids);
  int best = 0;
  for (int i = 1; i < n; ++i)
    if (best == 0 || stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA))
      best = i;
  if (best == 0) return reject(out, TrackFailure::kNoBody, "only thin parts, no body");
  body.region = labels == best;
  body.tips &= body.region;
  body.box = component_box(stats, best) + body.offset;
  return true;
}

// Takes away the tip piece at a midline's end (full-frame pixels), when there is one: where the
// marker says that end runs on too far, the piece is a tether's stub and the body's own tip is
// the other piece there (or none). False if no tip piece lies within half a body width of it.
bool BodyTracker::without_tip_at(Silhouette& body, const cv::Point2f& end) const {
  if (body.tips.empty()) return false;
  const cv::Point c(static_cast<int>(std::lround(end.x)) - body.offset.x,
                    static_cast<int>(std::lround(end.y)) - body.offset.y);
  const int reach = std::max(2, static_cast<int>(std::ceil(0.5 * width_px_)));
  const cv::Rect near = cv::Rect(c.x - reach, c.y - reach, 2 * reach + 1, 2 * reach + 1) &
                        cv::Rect(0, 0, body.tips.cols, body.tips.rows);
  if (near.area() == 0 || cv::countNonZero(body.tips(near)) == 0) return false;
  cv::Mat labels, stats, centroids;
  detail::label_regions(body.tips, labels, stats, centroids);
  cv::Point at;
  const int id = detail::nearest_other_piece(
      labels, 0, c, reach, [](int) { return true; }, at);
  if (id == 0) return false;
  const cv::Mat piece = labels == id;
  body.region.setTo(0, piece);
  body.tips.setTo(0, piece);
  return true;
}

// A body partly hidden (a pole across it, say) leaves what lies beyond the cover as a separate
// dark piece just past the gap: the silhouette ends short of the body's end, and the midline's
// zigzag along the cut can make up the lost length. So a dark piece within one body width of
// an end of the midline, a hundredth of the body or larger, no thin line (a tether's broken
// stretch: thin on average, and most of it survives no erosion by a few pixels) and at least
// 3/4 as dark as the body, makes the frame invalid. Only at the ends, and only that dark: elsewhere
// such pieces are the floor's, between a caustic's bright lines at a low contrast, and barely past
// the threshold.
bool BodyTracker::ends_in_view(const Silhouette& body, const std::vector<cv::Point2f>& mid,
                               TrackedFrame& out) const {
  const cv::Point window = body.offset - body.roi.tl();
  const int reach = static_cast<int>(std::ceil(width_px_));
  const int thin = static_cast<int>(std::max(2.0, 0.5 * options_.thin_fraction * width_px_));
  const cv::Mat core_disk =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * thin + 1, 2 * thin + 1});
  std::vector<int> checked;
  double body_dark = -1;  // the body's mean contrast, when first needed
  for (const cv::Point2f& end : {mid.front(), mid.back()}) {
    const cv::Point c(static_cast<int>(std::lround(end.x)) - window.x,
                      static_cast<int>(std::lround(end.y)) - window.y);
    const cv::Rect near = cv::Rect(c.x - reach, c.y - reach, 2 * reach + 1, 2 * reach + 1) &
                          cv::Rect(0, 0, labels_.cols, labels_.rows);
    for (int y = near.y; y < near.br().y; ++y)
      for (int x = near.x; x < near.br().x; ++x) {
        const int i = labels_.at<int>(y, x);
        if (i == 0 || i == body.label ||
            (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y) > reach * reach ||
            std::find(checked.begin(), checked.end(), i) != checked.end())
          continue;
        checked.push_back(i);
        const int area = stats_.at<int>(i, cv::CC_STAT_AREA);
        if (area < 0.01 * expected_area_px_) continue;
        const cv::Rect b = component_box(stats_, i);
        if (is_line(area, b)) continue;
        if (body_dark < 0) {
          const cv::Rect bb = component_box(stats_, body.label);
          body_dark = cv::mean(body_diff_(bb + window), labels_(bb) == body.label)[0];
        }
        const cv::Mat piece = labels_(b) == i;
        cv::Mat core;
        cv::erode(piece, core, core_disk);
        if (cv::countNonZero(core) > 0 &&
            cv::mean(body_diff_(b + window), piece)[0] >= 0.75 * body_dark)
          return reject(out, TrackFailure::kShape,
                        "a dark piece of " + std::to_string(area) +
                            " px past an end of the body: its end hidden (an object across it)");
      }
  }
  return true;
}

// Whether the background within a body width of a point (full-frame pixels) reaches the
// sensor's top: light added there (glare) has washed the body's contrast out, of either polarity.
bool BodyTracker::in_saturated_light(const cv::Point2f& px) const {
  if (frame_background_.empty()) return false;
  const int r = static_cast<int>(std::ceil(width_px_));
  const cv::Rect near =
      cv::Rect(static_cast<int>(px.x) - r, static_cast<int>(px.y) - r, 2 * r + 1, 2 * r + 1) &
      cv::Rect(0, 0, frame_background_.cols, frame_background_.rows);
  if (near.area() == 0) return false;
  double hi = 0;
  cv::minMaxLoc(frame_background_(near), nullptr, &hi);
  return hi >= kSaturatedLevel;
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
  const int n = detail::label_regions(here, labels, stats, centroids);
  const std::vector<cv::Point2d> line(mid.begin(), mid.end());
  const std::vector<double> s = cumulative_arclength(line);
  const double near = options_.marker_end_fraction * s.back();
  const double offset_px = options_.marker_offset / metres_per_pixel_;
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
    // Of two bright spots near one end (a bubble on the body beside the marker), the one at the
    // marker's offset from that end.
    const auto better = [&](bool seen, double was, double now) {
      return !seen || std::abs(now - offset_px) < std::abs(was - offset_px);
    };
    if (a <= near && better(front, at_front, a)) {
      front = true;
      at_front = a;
      off_front = off;
    }
    if (a >= s.back() - near && better(back, at_back, s.back() - a)) {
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
