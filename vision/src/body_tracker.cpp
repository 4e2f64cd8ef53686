#include "swimbench/vision/body_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include "swimbench/vision/frame_renderer.hpp"
#include "tracker_stages.hpp"

namespace swimbench::vision {
using detail::cumulative_arclength;
using detail::project_arclength;
using detail::reject;
namespace {

// Circular Gaussian smoothing of a closed contour (sigma in points).
std::vector<cv::Point2f> smooth_closed(const std::vector<cv::Point>& c, double sigma) {
  const int n = static_cast<int>(c.size());
  const int r = std::min(n / 2, static_cast<int>(std::ceil(3 * sigma)));
  std::vector<double> w(2 * r + 1);
  double norm = 0;
  for (int k = -r; k <= r; ++k) norm += w[k + r] = std::exp(-0.5 * k * k / (sigma * sigma));
  std::vector<cv::Point2f> out(n);
  for (int i = 0; i < n; ++i) {
    double x = 0, y = 0;
    for (int k = -r; k <= r; ++k) {
      const cv::Point& p = c[((i + k) % n + n) % n];
      x += w[k + r] * p.x;
      y += w[k + r] * p.y;
    }
    out[i] = cv::Point2f(static_cast<float>(x / norm), static_cast<float>(y / norm));
  }
  return out;
}

// Turning angle at each contour point over a span of k points on either side.
std::vector<double> turning(const std::vector<cv::Point2f>& c, int k) {
  const int n = static_cast<int>(c.size());
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) {
    const cv::Point2f a = c[i] - c[((i - k) % n + n) % n];
    const cv::Point2f b = c[(i + k) % n] - c[i];
    t[i] = std::abs(std::atan2(a.x * b.y - a.y * b.x, a.x * b.x + a.y * b.y));
  }
  return t;
}

// The arc of a closed contour from index a forward to index b, inclusive.
std::vector<cv::Point2d> arc(const std::vector<cv::Point2f>& c, int a, int b) {
  const int n = static_cast<int>(c.size());
  std::vector<cv::Point2d> out;
  for (int i = a;; i = (i + 1) % n) {
    out.emplace_back(c[i]);
    if (i == b) break;
  }
  return out;
}

// The side's position at midline arclength `target`, from its points sorted by projected arclength.
cv::Point2d side_at(const std::vector<std::pair<double, cv::Point2d>>& side, double target) {
  if (target <= side.front().first) return side.front().second;
  if (target >= side.back().first) return side.back().second;
  const auto it = std::lower_bound(side.begin(), side.end(), target,
                                   [](const auto& e, double v) { return e.first < v; });
  const auto& hi = *it;
  const auto& lo = *(it - 1);
  const double u = hi.first > lo.first ? (target - lo.first) / (hi.first - lo.first) : 0.0;
  return lo.second + (hi.second - lo.second) * u;
}

// Re-pairs the two sides by where they project onto the current midline, so that each pair is a
// cross-section of the body. Pairing by arclength fraction alone drifts where the bend changes
// sign (the inner side is the shorter one).
void pair_by_projection(std::vector<cv::Point2f>& mid, const std::vector<cv::Point2d>& a,
                        const std::vector<cv::Point2d>& b) {
  const std::vector<cv::Point2d> line(mid.begin(), mid.end());
  const std::vector<double> s = cumulative_arclength(line);
  auto project = [&](const std::vector<cv::Point2d>& side) {
    std::vector<std::pair<double, cv::Point2d>> out;
    for (const auto& p : side) out.emplace_back(project_arclength(line, s, p), p);
    std::stable_sort(out.begin(), out.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    return out;
  };
  const auto pa = project(a), pb = project(b);
  for (std::size_t k = 1; k + 1 < mid.size(); ++k) {
    const cv::Point2d m = 0.5 * (side_at(pa, s[k]) + side_at(pb, s[k]));
    mid[k] = cv::Point2f(static_cast<float>(m.x), static_cast<float>(m.y));
  }
}

}  // namespace

namespace detail {

std::vector<double> cumulative_arclength(const std::vector<cv::Point2d>& line) {
  std::vector<double> s(line.size(), 0.0);
  for (std::size_t j = 1; j < line.size(); ++j) s[j] = s[j - 1] + cv::norm(line[j] - line[j - 1]);
  return s;
}

int along(const std::vector<double>& s, int from, int step, double length) {
  const auto at = [&](int i) { return s[static_cast<std::size_t>(i)]; };
  int i = from;
  while (i + step >= 0 && i + step < static_cast<int>(s.size()) &&
         std::abs(at(i) - at(from)) < length)
    i += step;
  return i;
}

double project_arclength(const std::vector<cv::Point2d>& line, const std::vector<double>& s,
                         cv::Point2d q, double* distance) {
  double best = 1e300, at = 0;
  for (std::size_t j = 1; j < line.size(); ++j) {
    const cv::Point2d d = line[j] - line[j - 1];
    const double dd = d.dot(d);
    const double u = dd > 0 ? std::clamp((q - line[j - 1]).dot(d) / dd, 0.0, 1.0) : 0.0;
    const cv::Point2d e = line[j - 1] + d * u - q;
    const double dist = e.dot(e);
    if (dist < best) {
      best = dist;
      at = s[j - 1] + u * (s[j] - s[j - 1]);
    }
  }
  if (distance) *distance = std::sqrt(best);
  return at;
}

}  // namespace detail

const char* describe(TrackFailure f) {
  switch (f) {
    case TrackFailure::kNone:
      return "ok";
    case TrackFailure::kBadFrame:
      return "bad frame";
    case TrackFailure::kNoBody:
      return "body not found";
    case TrackFailure::kSeveralBodies:
      return "more than one candidate body";
    case TrackFailure::kCoiled:
      return "body coiled or touching itself";
    case TrackFailure::kLength:
      return "length off the known body length";
    case TrackFailure::kHeadUnknown:
      return "head end unknown (no marker, and no earlier frame or its end washed out)";
    case TrackFailure::kFlip:
      return "sudden head-tail flip";
    case TrackFailure::kShape:
      return "shape implausible for the body";
  }
  return "unknown";
}

BodyTracker::BodyTracker(const CameraCalibration& calibration, const TrackerOptions& options)
    : calibration_(calibration),
      options_(options),
      metres_per_pixel_(calibration.metres_per_pixel()) {
  length_px_ = options_.body_length / metres_per_pixel_;
  double mean_hw = 0;
  for (int i = 0; i <= 100; ++i) mean_hw += half_width_fraction(i / 100.0) / 101.0;
  expected_area_px_ = 2 * mean_hw * options_.max_half_width * options_.body_length /
                      (metres_per_pixel_ * metres_per_pixel_);
  const double marker_radius_px = options_.marker_radius / metres_per_pixel_;
  marker_area_px_ = 3.0 * CV_PI * marker_radius_px * marker_radius_px + 20;
  marker_disk_px_ = CV_PI * marker_radius_px * marker_radius_px;
  marker_diameter_px_ = 2 * marker_radius_px;
  width_px_ = 2 * options_.max_half_width / metres_per_pixel_;
}

void BodyTracker::set_background(const cv::Mat& gray) {
  gray.copyTo(background_);
  cv::pyrDown(background_, half_frame_background_);
  cv::pyrDown(half_frame_background_, quarter_frame_background_);
}

void BodyTracker::learn_background(const std::vector<cv::Mat>& frames) {
  if (frames.empty()) return;
  const int n = static_cast<int>(frames.size());
  cv::Mat bg(frames[0].size(), CV_8U);
  std::vector<std::uint8_t> v(n);
  for (int y = 0; y < bg.rows; ++y) {
    for (int x = 0; x < bg.cols; ++x) {
      for (int i = 0; i < n; ++i) v[i] = frames[i].at<std::uint8_t>(y, x);
      std::nth_element(v.begin(), v.begin() + n / 2, v.end());
      bg.at<std::uint8_t>(y, x) = v[n / 2];
    }
  }
  set_background(bg);
}

// Without a learned background: a grey closing (dark body) or opening (bright body) wider than
// the body removes it and keeps the slow lighting, at half resolution for speed. The marker
// (and any spot of its size or smaller) is taken out first by the opposite filter: a closing
// keeps bright spots, and a marker left in the background would stand out by its rim only, so
// the body's tip beyond it would come loose from the silhouette.
void BodyTracker::estimate_background(const cv::Mat& gray) {
  cv::pyrDown(gray, half_);
  const int k = std::max(3, static_cast<int>(std::ceil(width_px_ / 2 * 2.5)) | 1);  // half size
  const int m = std::max(3, static_cast<int>(std::ceil(1.5 * marker_diameter_px_ / 2)) | 1);
  const auto spot = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(m, m));
  const auto kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k));
  cv::morphologyEx(half_, half_background_, options_.dark_body ? cv::MORPH_OPEN : cv::MORPH_CLOSE,
                   spot);
  cv::morphologyEx(half_background_, half_background_,
                   options_.dark_body ? cv::MORPH_CLOSE : cv::MORPH_OPEN, kernel);
}

// Light that comes and goes over the floor (a glare patch), carried across the body from the
// floor beside it: over a box two body widths wide, the mean of what the floor shows above the
// background frame, the body and the pixels next to it left out
// (their first threshold against the background so far, the brighter of the closing and the
// background frame). The closing bridges the
// body only at the level of the dimmer of its two sides: under a patch not much wider than the
// body, the body kept half its contrast and fell apart at a lower contrast. At quarter
// resolution, as light this smooth allows, into half_floor_light_. False, and not to be used,
// without a background frame, where the closing shows no light above it by min_contrast or
// more, or where the light carried across raises the background nowhere by that much (a frame
// without glare: the closing is as bright as the floor beside the body already). Without a
// background frame the tracker stays as it was: worked out in every frame there, this cost
// 0.12 ms a frame and made the sanitizer build's live rig (monitor_browser) fail once in five.
bool BodyTracker::estimate_floor_light() {
  if (quarter_frame_background_.empty()) return false;
  const bool dark = options_.dark_body;
  cv::subtract(half_background_, half_frame_background_, half_diff_);
  double most = 0;
  cv::minMaxLoc(half_diff_, nullptr, &most);
  if (most < options_.min_contrast) return false;
  cv::max(half_frame_background_, half_background_, half_lit_);
  cv::pyrDown(half_, quarter_);
  cv::pyrDown(half_lit_, quarter_lit_);
  cv::subtract(dark ? quarter_lit_ : quarter_, dark ? quarter_ : quarter_lit_, quarter_diff_);
  const double otsu =
      cv::threshold(quarter_diff_, quarter_floor_, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  cv::threshold(quarter_diff_, quarter_floor_, std::max(otsu, options_.min_contrast), 255,
                cv::THRESH_BINARY_INV);
  cv::erode(quarter_floor_, quarter_floor_, cv::Mat());
  quarter_floor_.convertTo(floor_weight_, CV_32F, 1.0 / 255);
  cv::subtract(quarter_, quarter_frame_background_, floor_light_, cv::noArray(), CV_32F);
  cv::multiply(floor_light_, floor_weight_, floor_light_);
  const int k = std::max(3, static_cast<int>(std::ceil(width_px_ / 4 * 2)) | 1);  // quarter size
  cv::boxFilter(floor_light_, floor_light_, -1, cv::Size(k, k));
  cv::boxFilter(floor_weight_, floor_weight_, -1, cv::Size(k, k));
  cv::max(floor_weight_, 1e-3, floor_weight_);  // no floor in the box: no light carried
  cv::divide(floor_light_, floor_weight_, floor_light_);
  cv::max(floor_light_, 0.0, floor_light_);  // light is only ever added
  cv::add(floor_light_, quarter_frame_background_, floor_light_, cv::noArray(), CV_32F);
  floor_light_.convertTo(quarter_diff_, CV_8U);
  cv::resize(quarter_diff_, half_floor_light_, half_.size(), 0, 0, cv::INTER_LINEAR);
  cv::subtract(half_floor_light_, half_lit_, half_diff_);
  double raised = 0;
  cv::minMaxLoc(half_diff_, nullptr, &raised);
  return raised >= options_.min_contrast;
}

// The background this frame is measured against: the background frame (without one, the
// frame's own estimate), raised wherever the estimate, or the floor's light carried across the
// body, is brighter: light that comes and goes is not in a background frame.
void BodyTracker::light_background(const cv::Mat& gray) {
  estimate_background(gray);
  const cv::Mat* estimate = &half_background_;
  if (estimate_floor_light()) {
    cv::max(half_background_, half_floor_light_, half_estimate_);
    estimate = &half_estimate_;
  }
  cv::resize(*estimate, estimated_background_, gray.size(), 0, 0, cv::INTER_LINEAR);
  if (background_.empty()) {
    frame_background_ = estimated_background_;
  } else {
    cv::max(background_, estimated_background_, lit_background_);
    frame_background_ = lit_background_;
  }
}

TrackedFrame BodyTracker::track(const cv::Mat& input, long index, double t) {
  TrackedFrame out;
  out.frame = index;
  out.t = t;
  cv::Mat gray;
  Silhouette body;
  std::vector<cv::Point2f> mid;
  std::optional<cv::Point2f> stub_end;
  out.valid = false;
  if (!to_gray(input, gray, out) || !segment(gray, body, out) || !cut_thin_parts(body, out))
    return out;
  bool followed = follow_body(body, mid, out, stub_end);
  // Where the marker says the head's end runs on too far, or the midline misses a part of the
  // silhouette beside an end, a tether's stub kept as the tip may have taken the tip's place:
  // once more without that piece, and the first reason if that fails.
  if (!followed && stub_end && without_tip_at(body, *stub_end)) {
    const TrackFailure first = out.failure;
    const std::string why = out.detail;
    std::optional<cv::Point2f> again;
    followed = follow_body(body, mid, out, again);
    if (!followed) detail::reject(out, first, why);
  }
  if (!followed || !measure(mid, out)) return out;
  out.valid = true;
  out.failure = TrackFailure::kNone;
  last_head_px_ = mid.back();
  last_box_ = body.box;
  return out;
}

bool BodyTracker::to_gray(const cv::Mat& input, cv::Mat& gray, TrackedFrame& out) const {
  if (input.empty() || input.cols != calibration_.image_width ||
      input.rows != calibration_.image_height) {
    return reject(out, TrackFailure::kBadFrame,
                  "frame is empty or not " + std::to_string(calibration_.image_width) + "x" +
                      std::to_string(calibration_.image_height));
  }
  if (input.type() == CV_8UC1) {
    gray = input;
  } else if (input.type() == CV_8UC3) {
    cv::cvtColor(input, gray, cv::COLOR_BGR2GRAY);
  } else {
    return reject(out, TrackFailure::kBadFrame, "frame is not 8-bit grey or BGR");
  }
  return true;
}

// Background difference, then the one body-sized, mostly dark region. The threshold comes from
// the whole frame, never from the search window: a tracker that skipped frames (a live node that
// fell behind, or one started late) must find the same silhouette as one that saw them all.
bool BodyTracker::segment(const cv::Mat& gray, Silhouette& body, TrackedFrame& out) {
  gray_ = gray;
  light_background(gray);
  const cv::Mat& bg = frame_background_;
  // Body: darker than the background (or brighter, by polarity). Marker: the opposite sign.
  cv::subtract(options_.dark_body ? bg : gray, options_.dark_body ? gray : bg, body_diff_);
  cv::subtract(options_.dark_body ? gray : bg, options_.dark_body ? bg : gray, marker_diff_);
  const double otsu =
      cv::threshold(body_diff_, dark_mask_, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  const double level = std::max(otsu, options_.min_contrast);
  // Where a glare lowers the body's contrast, its faint stretch still stands out of the camera's
  // noise by this much, even where it does not reach the body's threshold.
  gap_level_ = std::max(0.5 * options_.min_contrast, level / 3);
  // Search near the last body first: most of the cost is per pixel, and the robot moves far
  // less than a third of its length between frames. The whole frame if lost.
  const cv::Rect full(0, 0, gray.cols, gray.rows);
  cv::Rect window = full;
  if (last_box_.area() > 0) {
    const int grow = static_cast<int>(length_px_ * options_.search_margin);
    window = cv::Rect(last_box_.x - grow, last_box_.y - grow, last_box_.width + 2 * grow,
                      last_box_.height + 2 * grow) &
             full;
  }
  std::vector<int> candidates;
  int largest = body_candidates(window, level, candidates);
  if (window != full && (candidates.size() != 1 || cut_by_window(candidates[0], window, full))) {
    window = full;
    largest = body_candidates(window, level, candidates);
  }
  last_box_ = cv::Rect();
  if (candidates.empty()) {
    return reject(out, TrackFailure::kNoBody,
                  "largest dark region " + std::to_string(largest) + " px, expected about " +
                      std::to_string(static_cast<int>(expected_area_px_)) + " px");
  }
  if (!two_halves(candidates) && candidates.size() > 1) {
    return reject(out, TrackFailure::kSeveralBodies,
                  std::to_string(candidates.size()) + " body-sized regions");
  }
  const int id = candidates[0];
  const cv::Rect box(stats_.at<int>(id, cv::CC_STAT_LEFT), stats_.at<int>(id, cv::CC_STAT_TOP),
                     stats_.at<int>(id, cv::CC_STAT_WIDTH), stats_.at<int>(id, cv::CC_STAT_HEIGHT));
  body.roi = (box + cv::Size(4, 4) - cv::Point(2, 2)) & cv::Rect(0, 0, window.width, window.height);
  body.region = (labels_(body.roi) == id);
  body.offset = body.roi.tl() + window.tl();
  body.box = box + window.tl();
  body.label = id;
  return true;
}

// Two body-sized regions no larger together than a body may be one body cut in two (a glare
// across its middle): the larger is followed, and the frame stays valid only if the other joins
// it at an end (join_split_body), else "2 body-sized regions" stands.
bool BodyTracker::two_halves(std::vector<int>& candidates) {
  other_half_ = 0;
  if (candidates.size() != 2) return false;
  const int a = stats_.at<int>(candidates[0], cv::CC_STAT_AREA);
  const int b = stats_.at<int>(candidates[1], cv::CC_STAT_AREA);
  if (a + b > options_.max_area_fraction * expected_area_px_) return false;
  if (a < b) std::swap(candidates[0], candidates[1]);
  other_half_ = candidates[1];
  candidates.pop_back();
  return true;
}

// A body that crosses an edge of the window lying inside the frame is cut by it (the robot was
// moved): searched again over the whole frame. Not so a line much thinner than the body (a
// tether), which leaves any window: where it crosses the edge it covers fewer pixels of it than
// twice the thinnest part cut off later, and searching the whole frame for it would double the
// tracking time of every frame. (A body cut there anyway is short of its length: invalid.)
bool BodyTracker::cut_by_window(int id, const cv::Rect& window, const cv::Rect& full) const {
  const int x = stats_.at<int>(id, cv::CC_STAT_LEFT), y = stats_.at<int>(id, cv::CC_STAT_TOP);
  const int x1 = x + stats_.at<int>(id, cv::CC_STAT_WIDTH);
  const int y1 = y + stats_.at<int>(id, cv::CC_STAT_HEIGHT);
  const double thin = 2 * std::max(3.0, options_.thin_fraction * width_px_);
  auto wide = [&](const cv::Mat& edge) { return cv::countNonZero(edge == id) >= thin; };
  return (x == 0 && window.x > 0 && wide(labels_.col(0))) ||
         (y == 0 && window.y > 0 && wide(labels_.row(0))) ||
         (x1 == window.width && window.br().x < full.width && wide(labels_.col(x1 - 1))) ||
         (y1 == window.height && window.br().y < full.height && wide(labels_.row(y1 - 1)));
}

// Thresholds the window at `level`, labels it, and lists the body-sized, mostly dark regions;
// returns the largest region's area for the failure message.
int BodyTracker::body_candidates(const cv::Rect& window, double level,
                                 std::vector<int>& candidates) {
  cv::threshold(body_diff_(window), body_mask_, level, 255, cv::THRESH_BINARY);
  // The marker is less contrasted against the background than the body (it is bright on a
  // light tank), so it gets a lower bar, still above the noise.
  cv::threshold(marker_diff_(window), marker_mask_,
                std::max(options_.min_contrast, options_.marker_level_fraction * level), 255,
                cv::THRESH_BINARY);
  body_mask_.copyTo(dark_mask_);
  keep_marker_like(marker_mask_);
  // The marker belongs to the body's silhouette (it may cut it in two otherwise); a bright spot
  // on its own is refused below because a body is mostly dark. Its antialiased rim is neither
  // dark nor bright, so it is grown by two pixels first.
  cv::dilate(marker_mask_, marker_grown_, cv::Mat(), cv::Point(-1, -1), 2);
  body_mask_ |= marker_grown_;
  const int n = detail::label_regions(body_mask_, labels_, stats_, centroids_);
  candidates.clear();
  int largest = 0;
  for (int i = 1; i < n; ++i) {
    const int area = stats_.at<int>(i, cv::CC_STAT_AREA);
    largest = std::max(largest, area);
    if (area < options_.min_area_fraction * expected_area_px_ ||
        area > options_.max_area_fraction * expected_area_px_)
      continue;
    const cv::Rect r(stats_.at<int>(i, cv::CC_STAT_LEFT), stats_.at<int>(i, cv::CC_STAT_TOP),
                     stats_.at<int>(i, cv::CC_STAT_WIDTH), stats_.at<int>(i, cv::CC_STAT_HEIGHT));
    const int dark = cv::countNonZero((labels_(r) == i) & dark_mask_(r));
    if (dark >= options_.min_dark_fraction * area) candidates.push_back(i);
  }
  return largest;
}

// The silhouette's outer contour in frame pixels. Holes: the marker (bright, small) is filled;
// anything larger is the body touching itself.
bool BodyTracker::outline(const Silhouette& body, std::vector<cv::Point>& contour,
                          TrackedFrame& out) {
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(body.region, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  int outer = -1;
  double outer_area = 0;
  for (std::size_t i = 0; i < contours.size(); ++i) {
    const double a = hierarchy[i][3] < 0 ? cv::contourArea(contours[i]) : 0;
    if (a > outer_area) {
      outer_area = a;
      outer = static_cast<int>(i);
    }
  }
  if (outer < 0 || contours[outer].size() < 20)
    return reject(out, TrackFailure::kNoBody, "no outline");
  for (std::size_t i = 0; i < contours.size(); ++i) {
    const double a = hierarchy[i][3] == outer ? cv::contourArea(contours[i]) : 0;
    if (a > marker_area_px_) {
      return reject(out, TrackFailure::kCoiled,
                    "a hole of " + std::to_string(static_cast<int>(a)) + " px in the silhouette");
    }
  }
  contour = std::move(contours[outer]);
  for (auto& p : contour) p += body.offset;
  return true;
}

// The two-sided midline between the outline's two ends (its two sharpest turns, well apart):
// both sides resampled alike, averaged, then re-paired by projection.
bool BodyTracker::midline(const std::vector<cv::Point>& contour, std::vector<cv::Point2f>& mid,
                          TrackedFrame& out) const {
  const std::vector<cv::Point2f> c = smooth_closed(contour, 1.5);
  const int m = static_cast<int>(c.size());
  const int span = std::max(3, static_cast<int>(std::lround(width_px_ * 0.8)));
  const std::vector<double> turn = turning(c, span);
  const int tip1 = static_cast<int>(std::max_element(turn.begin(), turn.end()) - turn.begin());
  const int apart = static_cast<int>(options_.min_tip_separation * m);
  int tip2 = -1;
  double best = -1;
  for (int i = 0; i < m; ++i) {
    const int d = std::abs(i - tip1);
    if (std::min(d, m - d) >= apart && turn[i] > best) {
      best = turn[i];
      tip2 = i;
    }
  }
  if (tip2 < 0) return reject(out, TrackFailure::kNoBody, "outline has no two ends");
  const int k = std::max(40, options_.points * 2);
  std::vector<cv::Point2d> side_a = resample_by_arclength(arc(c, tip1, tip2), k);
  std::vector<cv::Point2d> side_b = resample_by_arclength(arc(c, tip2, tip1), k);
  std::reverse(side_b.begin(), side_b.end());
  mid.resize(k);
  for (int i = 0; i < k; ++i)
    mid[i] = cv::Point2f(0.5f * static_cast<float>(side_a[i].x + side_b[i].x),
                         0.5f * static_cast<float>(side_a[i].y + side_b[i].y));
  pair_by_projection(mid, side_a, side_b);
  const float tip_distance = static_cast<float>(cv::norm(mid.front() - mid.back()));
  if (tip_distance < options_.min_tip_distance * length_px_) {
    return reject(out, TrackFailure::kCoiled,
                  "ends " + std::to_string(static_cast<int>(tip_distance)) + " px apart");
  }
  return true;
}

// The outline, its midline, both ends in view, and which end is the head.
bool BodyTracker::follow_body(Silhouette& body, std::vector<cv::Point2f>& mid, TrackedFrame& out,
                              std::optional<cv::Point2f>& stub_end) {
  std::vector<cv::Point> contour;
  if (!outline(body, contour, out) || !midline(contour, mid, out)) return false;
  if (join_split_body(body, mid) &&
      (!cut_thin_parts(body, out) || !outline(body, contour, out) || !midline(contour, mid, out)))
    return false;
  if (other_half_ != 0)
    return reject(out, TrackFailure::kSeveralBodies, "2 body-sized regions, not joined");
  if (bridge_washed_out_marker(body, mid) &&
      (!outline(body, contour, out) || !midline(contour, mid, out)))
    return false;
  return ends_in_view(body, mid, out) && midline_covers_body(body, mid, out, stub_end) &&
         tips_follow_axis(body, mid, out, stub_end) && orient(body, mid, out, stub_end);
}

// Tail to head: the marker if seen at one end of the body, else the end nearest the last head.
// First, the midline must lie on the silhouette (a midline cut across a gap is not the body's).
bool BodyTracker::orient(const Silhouette& body, std::vector<cv::Point2f>& mid, TrackedFrame& out,
                         std::optional<cv::Point2f>& stub_end) {
  int inside = 0;
  const cv::Rect inner(0, 0, body.region.cols, body.region.rows);
  for (const auto& p : mid) {
    const cv::Point q(static_cast<int>(std::lround(p.x)) - body.offset.x,
                      static_cast<int>(std::lround(p.y)) - body.offset.y);
    inside += inner.contains(q) && body.region.at<std::uint8_t>(q) != 0;
  }
  if (inside < options_.min_inside_fraction * static_cast<double>(mid.size())) {
    return reject(out, TrackFailure::kShape,
                  std::to_string(mid.size() - static_cast<std::size_t>(inside)) + " of " +
                      std::to_string(mid.size()) + " midline points off the silhouette");
  }
  int end = 0;
  double from_end = 0, off_axis = 0;
  const bool from_marker = marker_end(body, mid, end, from_end, off_axis);
  // The marker sits on the body's axis: one beside the midline says the midline is not it (it
  // follows a tether's stub, say, where the head is hidden).
  if (from_marker && off_axis > 0.5 * width_px_) {
    stub_end = end == 1 ? mid.back() : mid.front();
    return reject(
        out, TrackFailure::kShape,
        "the marker " + std::to_string(static_cast<int>(off_axis)) + " px off the midline");
  }
  if (from_marker && !head_end_at_marker(mid, end, from_end, out, stub_end)) return false;
  bool reversed = from_marker && end == 0;
  if (last_head_px_) {
    const cv::Point2f& h = *last_head_px_;
    const bool continuity_reversed = cv::norm(h - mid.front()) < cv::norm(h - mid.back());
    const bool ends_moved_little = std::min(cv::norm(h - mid.front()), cv::norm(h - mid.back())) <
                                   options_.continuity_radius * length_px_;
    if (from_marker && continuity_reversed != reversed && ends_moved_little) {
      // A marker that disagrees for one or two frames is a reflection or a misread; one that
      // keeps disagreeing is right (the robot was turned round or put back by hand).
      if (++marker_disagreements_ < kMarkerFramesToOverrule)
        return reject(out, TrackFailure::kFlip,
                      "marker at the end that was the tail in the last frame");
    }
    marker_disagreements_ = 0;
    if (!from_marker) reversed = continuity_reversed;
  } else if (!from_marker) {
    return reject(out, TrackFailure::kHeadUnknown, "no head marker seen yet");
  }
  if (reversed) std::reverse(mid.begin(), mid.end());
  // The marker confirms the head's end; without it, an end in washed-out light may be hidden, or
  // something else may have taken its place (a tether's stub), and nothing would show it.
  if (!from_marker && in_saturated_light(mid.back()))
    return reject(out, TrackFailure::kHeadUnknown,
                  "no marker seen and the head's end in saturated light (glare)");
  out.head_from_marker = from_marker;
  return true;
}

namespace {

// The RMS of the raw midline about a smoothed copy of itself (pixels): rounding to whole pixels
// alone gives about 0.3; edge noise (caustics, a low contrast, camera noise) gives more.
double midline_residual(const std::vector<cv::Point2f>& mid) {
  const int k = static_cast<int>(mid.size());
  std::vector<double> xs(k), ys(k);
  for (int i = 0; i < k; ++i) {
    xs[i] = mid[i].x;
    ys[i] = mid[i].y;
  }
  const auto sx = smooth_sequence(xs, 2.0), sy = smooth_sequence(ys, 2.0);
  double r2 = 0;
  for (int i = 0; i < k; ++i)
    r2 += (xs[i] - sx[i]) * (xs[i] - sx[i]) + (ys[i] - sy[i]) * (ys[i] - sy[i]);
  return std::sqrt(r2 / std::max(k, 1));
}

}  // namespace

// Into the tank plane: the length check, the backbone evenly resampled, its curvature and frame,
// and the midline's residual. The bend check uses the curvature at the set smoothing; the
// curvature kept is smoothed more on a noisy midline (see TrackerOptions::clean_residual_px).
bool BodyTracker::measure(const std::vector<cv::Point2f>& mid, TrackedFrame& out) const {
  const std::vector<cv::Point2d> tank = calibration_.pixels_to_tank(mid);
  out.length = curve_length(tank);
  const double rel = std::abs(out.length - options_.body_length) / options_.body_length;
  if (rel > options_.length_tolerance) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "length %.4f m, known %.4f m (%.0f %% off)", out.length,
                  options_.body_length, 100 * rel);
    return reject(out, TrackFailure::kLength, buf);
  }
  const double short_by = (options_.body_length - out.length) / options_.body_length;
  if (!out.head_from_marker && short_by > options_.unmarked_short_tolerance) {
    char buf[112];
    std::snprintf(buf, sizeof buf, "length %.4f m, %.1f %% short with no marker: the head hidden?",
                  out.length, 100 * short_by);
    return reject(out, TrackFailure::kLength, buf);
  }
  out.backbone = resample_by_arclength(tank, options_.points);
  const int untrusted = static_cast<int>(std::lround(options_.untrusted_tips * options_.points));
  out.curvature = signed_curvature(out.backbone, options_.curvature_smoothing, untrusted);
  if (!backbone_bends_like_a_body(out)) return false;
  out.body = body_frame(out.backbone);
  out.residual_px = midline_residual(mid);
  const double noise = options_.clean_residual_px > 0
                           ? std::clamp(out.residual_px / options_.clean_residual_px, 1.0, 2.0)
                           : 1.0;
  if (noise > 1)
    out.curvature = signed_curvature(out.backbone, options_.curvature_smoothing * noise, untrusted);
  out.midline_px = mid;
  return true;
}

}  // namespace swimbench::vision
