// A body's tip carries on along its line; a tether's stub that takes the tip's place leaves it
// at an angle. Where a tether crosses the body just short of a faint tip, the crossing widens
// the body's end, so the body's axis measured on the silhouette there points up the tether and
// the stub passes for the tip (is_tip), the tip itself being refused. The midline a body width
// or two further in is clear of the crossing: the tip's direction is checked against it.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>

#include "tracker_stages.hpp"

namespace swimbench::vision {
using detail::along;

namespace {

// Direction of travel from a to b, radians.
double heading(const cv::Point2f& a, const cv::Point2f& b) {
  return std::atan2(static_cast<double>(b.y - a.y), static_cast<double>(b.x - a.x));
}

// a - b wrapped into (-pi, pi].
double turn_between(double a, double b) {
  double d = std::fmod(a - b, 2 * CV_PI);
  if (d > CV_PI) d -= 2 * CV_PI;
  if (d <= -CV_PI) d += 2 * CV_PI;
  return d;
}

}  // namespace

// For each end whose last stretch lies on a thin tip piece: the piece's direction (root to end)
// against the midline's, carried on to the piece's middle with the midline's own turning over
// the two body widths before it (a tail bends with the body). Off by more than max_tip_turn, the
// piece is not the body's tip: track() tries once more without it.
bool BodyTracker::tips_follow_axis(const Silhouette& body, const std::vector<cv::Point2f>& mid,
                                   TrackedFrame& out, std::optional<cv::Point2f>& stub_end) const {
  if (body.tips.empty() || mid.size() < 8) return true;
  const cv::Rect inner(0, 0, body.tips.cols, body.tips.rows);
  const auto on_tip = [&](const cv::Point2f& p) {
    const cv::Point q(static_cast<int>(std::lround(p.x)) - body.offset.x,
                      static_cast<int>(std::lround(p.y)) - body.offset.y);
    return inner.contains(q) && body.tips.at<std::uint8_t>(q) != 0;
  };
  const auto at = [&](int i) -> const cv::Point2f& { return mid[static_cast<std::size_t>(i)]; };
  const std::vector<double> s =
      detail::cumulative_arclength(std::vector<cv::Point2d>(mid.begin(), mid.end()));
  const int last = static_cast<int>(mid.size()) - 1;
  for (const int end : {0, last}) {
    // In the glare the midline near an end crosses a washed-out marker's bridged gap, whose
    // fill makes a bend of its own; there the bridge's rules judge the tip.
    if (in_saturated_light(at(end))) continue;
    const int in = end == 0 ? 1 : -1;  // the step from this end into the body
    // The tip piece's root: the innermost point on it within the longest tip's reach.
    const int reach = along(s, end, in, options_.max_tip_fraction * length_px_);
    int root = end;
    for (int i = end; i != reach + in; i += in)
      if (on_tip(at(i))) root = i;
    const double tip = cv::norm(at(root) - at(end));
    if (tip < 0.5 * width_px_) continue;  // too short to have a direction of its own
    const int a = along(s, root, in, width_px_), b = along(s, a, in, width_px_);
    if (a == root || b == a) continue;
    const double before = heading(at(a), at(root));
    const double further = heading(at(b), at(a));
    // The tangent at the tip's middle, (width + tip) / 2 past the first direction's middle.
    const double rate = turn_between(before, further) / width_px_;
    const double expected =
        before + std::clamp(rate * 0.5 * (width_px_ + tip), -CV_PI / 4, CV_PI / 4);
    const double off = std::abs(turn_between(heading(at(root), at(end)), expected));
    if (off <= options_.max_tip_turn) continue;
    stub_end = at(end);
    char buf[112];
    std::snprintf(buf, sizeof buf, "the thin end (%.0f px) turns %.0f deg off the body's line", tip,
                  off * 180 / CV_PI);
    return detail::reject(out, TrackFailure::kShape, buf);
  }
  return true;
}

}  // namespace swimbench::vision
