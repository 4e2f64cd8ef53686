// What a backbone in the tank plane may look like: it bends no tighter than the body can, and
// near its ends it never runs back on itself. The second catches what the first cannot see:
// the curvature is smoothed and left out at the tips, and there a midline that ran into a
// tether's stub beside the real tip (the stub leaving the body a few millimetres short of its
// end, at the head where a glare washes the marker out, or at a tail the tether crosses) turns
// back in a hook. On a backbone that follows the body the run back is nil: the midline is
// smoothed, and the body's tip carries on along its line.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tracker_stages.hpp"

namespace swimbench::vision {
namespace {

// How far the last tenth of backbone `b` (at least 3 points) runs back against the direction
// it came in on, measured over `width` before it; the larger of the two ends, metres.
double run_back(const std::vector<cv::Point2d>& b, double width) {
  const int n = static_cast<int>(b.size());
  const int k = std::max(3, n / 10);
  double worst = 0;
  for (int end = 0; end < 2 && k < n; ++end) {
    const auto at = [&](int i) { return b[static_cast<std::size_t>(end ? n - 1 - i : i)]; };
    int w = k;
    while (w + 1 < n && cv::norm(at(w) - at(k)) < width) ++w;
    cv::Point2d dir = at(k) - at(w);
    const double len = cv::norm(dir);
    if (len <= 0) continue;
    dir *= 1.0 / len;
    double ahead = 0;
    for (int i = k; i >= 0; --i) {
      const double p = (at(i) - at(k)).dot(dir);
      ahead = std::max(ahead, p);
      worst = std::max(worst, ahead - p);
    }
  }
  return worst;
}

}  // namespace

// The smoothed curvature against the body's tightest bend, then the run back at each end
// against a quarter of a pixel: over 20 319 valid frames of the tracking benchmark it was
// under 0.1 mm in all but 11, and each of those looked at had an end in a stub, 8 to 25 mm off.
bool BodyTracker::backbone_bends_like_a_body(TrackedFrame& out) const {
  double sharpest = 0;
  for (double k : out.curvature) sharpest = std::max(sharpest, std::abs(k));
  const double tightest = options_.min_bend_radius * options_.max_half_width;
  if (sharpest * tightest > 1) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "a bend of radius %.1f mm, the body's at least %.1f mm",
                  1000 / sharpest, 1000 * tightest);
    return detail::reject(out, TrackFailure::kShape, buf);
  }
  const double back = run_back(out.backbone, 2 * options_.max_half_width);
  if (back > 0.25 * metres_per_pixel_) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "an end of the backbone runs back on itself by %.1f mm",
                  1000 * back);
    return detail::reject(out, TrackFailure::kShape, buf);
  }
  return true;
}

}  // namespace swimbench::vision
