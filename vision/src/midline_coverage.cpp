// A midline that misses part of the silhouette is not the body's: where the tip is lost (a
// faint tail, a glare) and a tether's stub, lengthened by a bubble on it, takes an end's place,
// the midline runs up the stub, and the body's real end hangs off its side, further from it than
// any part of a body lies from its own midline. Its length can still pass (the stub makes up for
// the end), and a bubble at the stub can pass for the marker there.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include <opencv2/imgproc.hpp>

#include "tracker_stages.hpp"

namespace swimbench::vision {

// Every silhouette pixel lies within the body's half-width of the midline, the marker's
// diameter more where a bubble joins its edge; pixels further than a whole body width, more than a
// marker's disk of them, make the frame invalid.
bool BodyTracker::midline_covers_body(const Silhouette& body, const std::vector<cv::Point2f>& mid,
                                      TrackedFrame& out, std::optional<cv::Point2f>& stub_end) {
  if (mid.size() < 2) return true;
  // Every fifth point or so: a chord between them strays well under a pixel from a body's bend,
  // and a stroke this wide costs in proportion to its segments.
  const std::size_t step = std::max<std::size_t>(1, mid.size() / 20);
  std::vector<cv::Point> line;
  const auto add = [&](const cv::Point2f& p) {
    line.emplace_back(static_cast<int>(std::lround(p.x)) - body.offset.x,
                      static_cast<int>(std::lround(p.y)) - body.offset.y);
  };
  for (std::size_t i = 0; i < mid.size(); i += step) add(mid[i]);
  if ((mid.size() - 1) % step != 0) add(mid.back());
  // What is left of the silhouette after a stroke a body width either side of the midline.
  body.region.copyTo(uncovered_);
  cv::polylines(uncovered_, line, false, cv::Scalar(0),
                2 * static_cast<int>(std::ceil(width_px_)) + 1);
  const cv::Moments m = cv::moments(uncovered_, true);
  const double far = m.m00;
  if (far <= marker_disk_px_) return true;
  // The end nearer the missed part is the stub's: track() tries once more without a tip piece
  // there.
  const cv::Point2f at(static_cast<float>(m.m10 / m.m00 + body.offset.x),
                       static_cast<float>(m.m01 / m.m00 + body.offset.y));
  stub_end = cv::norm(at - mid.front()) < cv::norm(at - mid.back()) ? mid.front() : mid.back();
  return detail::reject(out, TrackFailure::kShape,
                        std::to_string(static_cast<int>(far)) +
                            " px of the silhouette more than a body width off the midline (the "
                            "midline misses a part of the body)");
}

}  // namespace swimbench::vision
