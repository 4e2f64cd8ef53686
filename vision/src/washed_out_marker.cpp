// A glare that saturates the picture over the head washes the marker out: as white as the water
// round it, the marker is not seen, and where it spans the head it cuts the head's tip off the
// body. The silhouette then ends at the marker, a small dark piece lies past it, and the frame
// was lost ("its end hidden", or "no marker seen and the head's end in saturated light").
#include <algorithm>
#include <cmath>
#include <cstdint>

#include <opencv2/imgproc.hpp>

#include "tracker_stages.hpp"

namespace swimbench::vision {
using detail::component_box;

// Where the last frame's head was, its end now in saturated light with no marker in sight (at
// most a speck of one, smaller than the tracker would take for it), and a dark piece the size of
// a tip past it across a gap no wider than the marker, where the light reaches the water's or
// more somewhere (the marker is white; the glare dims its contrast, not its light): the gap is
// taken for the marker. The piece and a marker's disk in the gap join the silhouette, the disk
// joins the marker mask, and the caller traces the outline again; every later check still holds,
// the marker's offset from the new end among them. Only at the head's end by continuity: a marker
// made up at the tail would swap the two.
bool BodyTracker::bridge_washed_out_marker(Silhouette& body, const std::vector<cv::Point2f>& mid) {
  if (!last_head_px_ || frame_background_.empty()) return false;
  const cv::Point2f& h = *last_head_px_;
  const bool front = cv::norm(h - mid.front()) < cv::norm(h - mid.back());
  const cv::Point2f end = front ? mid.front() : mid.back();
  if (cv::norm(h - end) > options_.continuity_radius * length_px_ || !in_saturated_light(end))
    return false;
  const cv::Point window = body.offset - body.roi.tl();
  const cv::Point c(static_cast<int>(std::lround(end.x)) - window.x,
                    static_cast<int>(std::lround(end.y)) - window.y);
  const int reach = static_cast<int>(std::ceil(marker_diameter_px_)) + 3;
  const cv::Rect near = cv::Rect(c.x - reach, c.y - reach, 2 * reach + 1, 2 * reach + 1) &
                        cv::Rect(0, 0, labels_.cols, labels_.rows);
  if (near.area() == 0 ||
      cv::countNonZero(marker_mask_(near)) >= options_.min_marker_fraction * marker_disk_px_)
    return false;
  // A tip's size (not a speck of noise, not the rest of the body), no line (a tether), and not
  // thinner on average than half a line's width even where shorter than one (a tether's
  // fragment 1.3 px wide on average, 22 px long, was once bridged to: a valid head 27 mm off).
  const auto tip_like = [&](int i) {
    const int area = stats_.at<int>(i, cv::CC_STAT_AREA);
    const cv::Rect b = component_box(stats_, i);
    return area >= 0.002 * expected_area_px_ && area <= 0.05 * expected_area_px_ &&
           !is_line(area, b) &&
           area >= 0.3 * options_.thin_fraction * width_px_ * std::hypot(b.width, b.height);
  };
  cv::Point at;
  const int id = detail::nearest_other_piece(labels_, body.label, c, reach, tip_like, at);
  if (id == 0) return false;
  // Across the gap, outside the dark regions, a pixel at least as light as the water there.
  bool light = false;
  cv::LineIterator gap(labels_, c, at, 8);
  for (int k = 0; k < gap.count && !light; ++k, ++gap) {
    const cv::Point p = gap.pos() + window;
    light = labels_.at<int>(gap.pos()) == 0 &&
            gray_.at<std::uint8_t>(p) >= frame_background_.at<std::uint8_t>(p);
  }
  if (!light) return false;
  const cv::Point centre((c.x + at.x) / 2, (c.y + at.y) / 2);
  const int radius = static_cast<int>(std::lround(0.5 * marker_diameter_px_));
  const cv::Rect disk(centre.x - radius, centre.y - radius, 2 * radius + 1, 2 * radius + 1);
  const cv::Rect grown = take_in_piece(body, id, disk);
  cv::circle(body.region, centre - grown.tl(), radius, 255, cv::FILLED);
  cv::circle(marker_mask_, centre, radius, 255, cv::FILLED);
  return true;
}

// The silhouette's box grown to hold piece `id` and `extra` (search-window pixels), the piece's
// pixels in it and labelled the body's (no longer a piece past an end); the new box, so that
// the caller can draw in `extra`.
cv::Rect BodyTracker::take_in_piece(Silhouette& body, int id, const cv::Rect& extra) {
  const cv::Point window = body.offset - body.roi.tl();
  const cv::Rect b = component_box(stats_, id);
  const cv::Rect grown = ((body.roi | b | extra) - cv::Point(2, 2) + cv::Size(4, 4)) &
                         cv::Rect(0, 0, labels_.cols, labels_.rows);
  cv::Mat region = cv::Mat::zeros(grown.size(), CV_8U), tips = region.clone();
  body.region.copyTo(region(body.roi - grown.tl()));
  if (!body.tips.empty()) body.tips.copyTo(tips(body.roi - grown.tl()));
  const cv::Mat piece = labels_(b) == id;
  region(b - grown.tl()).setTo(255, piece);
  labels_(b).setTo(body.label, piece);
  body.region = region;
  body.tips = tips;
  body.roi = grown;
  body.offset = grown.tl() + window;
  body.box |= b + window;
  return grown;
}

}  // namespace swimbench::vision
