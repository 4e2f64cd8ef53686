// The head marker sits a known distance from the head's end. Where the silhouette stops short of
// that, the head's last centimetres are there but not seen: the tapering tip fades below the
// body's threshold in a glare's bright rim, or at a low contrast where a tether leaves it. The
// marker then says where the end is, and the midline is carried on to it along its own line, but
// only over light that could hide a body (saturated, or still darker than the floor by a faint
// body's contrast): a midline end beside open floor is a real end, and a bright spot that merely
// sits near it is not the marker.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>

#include "tracker_stages.hpp"

namespace swimbench::vision {
namespace {

// The fraction of the carried-on stretch that must lie in light that could hide the body:
// the rest is the camera's noise and the rim of a caustic.
constexpr double kHiddenFraction = 0.8;

}  // namespace

bool BodyTracker::could_hide_body(const cv::Point& p) const {
  if (!cv::Rect(0, 0, gray_.cols, gray_.rows).contains(p)) return false;
  if (gray_.at<std::uint8_t>(p) >= kSaturatedLevel) return true;
  if (!frame_background_.empty() && frame_background_.at<std::uint8_t>(p) >= kSaturatedLevel)
    return true;
  return body_diff_.at<std::uint8_t>(p) >= gap_level_;
}

// `end` (0 the front, 1 the back) is the marker's end, `from_end` the marker's distance from it
// (metres). Where that end was the head in the last frame, carries the midline on by what the
// marker says is missing, along the direction of its last body width; false (mid untouched) where
// that stretch runs over open floor or leaves the frame. The midline keeps its point count and even
// spacing.
bool BodyTracker::extend_hidden_head(std::vector<cv::Point2f>& mid, int end,
                                     double from_end) const {
  const double missing_px = (options_.marker_offset - from_end) / metres_per_pixel_;
  if (missing_px <= 0 || mid.size() < 8 || !last_head_px_) return false;
  // Only the end that was the head a moment ago: a bright spot near the tail is not carried on.
  const cv::Point2f& was = *last_head_px_;
  const cv::Point2f& here = end == 1 ? mid.back() : mid.front();
  const cv::Point2f& other = end == 1 ? mid.front() : mid.back();
  if (cv::norm(was - here) >= cv::norm(was - other) ||
      cv::norm(was - here) >= options_.continuity_radius * length_px_)
    return false;
  std::vector<cv::Point2d> line(mid.begin(), mid.end());
  if (end == 0) std::reverse(line.begin(), line.end());
  const std::vector<double> s = detail::cumulative_arclength(line);
  const int back = detail::along(s, static_cast<int>(line.size()) - 1, -1, width_px_);
  const cv::Point2d tip = line.back();
  cv::Point2d dir = tip - line[static_cast<std::size_t>(back)];
  const double norm = cv::norm(dir);
  if (norm < 1e-6) return false;
  dir *= 1.0 / norm;
  const int steps = static_cast<int>(std::ceil(missing_px));
  int hidden = 0;
  for (int i = 1; i <= steps; ++i) {
    const cv::Point2d p = tip + dir * (missing_px * i / steps);
    const cv::Point q(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    if (!cv::Rect(0, 0, gray_.cols, gray_.rows).contains(q)) return false;
    hidden += could_hide_body(q);
  }
  if (hidden < kHiddenFraction * steps) return false;
  line.push_back(tip + dir * missing_px);
  std::vector<cv::Point2d> even = resample_by_arclength(line, static_cast<int>(mid.size()));
  if (end == 0) std::reverse(even.begin(), even.end());
  for (std::size_t i = 0; i < mid.size(); ++i)
    mid[i] = cv::Point2f(static_cast<float>(even[i].x), static_cast<float>(even[i].y));
  return true;
}

// The head's end lies where the marker says: nearer, it is hidden (glare, the frame's edge) and
// carried on where it can be; further, something thin follows it (a tether's stub), and
// track() tries once more without the tip piece there.
bool BodyTracker::head_end_at_marker(std::vector<cv::Point2f>& mid, int end, double from_end,
                                     TrackedFrame& out,
                                     std::optional<cv::Point2f>& stub_end) const {
  const double tolerance = std::max({options_.marker_radius, 3 * metres_per_pixel_,
                                     options_.marker_offset_tolerance * options_.body_length});
  if (options_.marker_offset - from_end > tolerance && extend_hidden_head(mid, end, from_end))
    return true;
  if (std::abs(from_end - options_.marker_offset) <= tolerance) return true;
  if (from_end > options_.marker_offset) stub_end = end == 1 ? mid.back() : mid.front();
  char buf[112];
  std::snprintf(buf, sizeof buf, "the marker %.0f mm from the head end, %.0f mm expected",
                1000 * from_end, 1000 * options_.marker_offset);
  return detail::reject(out, TrackFailure::kShape, buf);
}

}  // namespace swimbench::vision
