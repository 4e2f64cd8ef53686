// A glare across the body lowers its contrast where it passes: at the body's threshold the
// silhouette falls apart there, in two pieces a few pixels apart, and the part beyond the gap
// (often the head, with the tether leaving it) was lost ("no marker seen and the head's end in
// saturated light", or the length short). The gap is still darker than the water.
#include <cmath>
#include <cstdint>

#include <opencv2/imgproc.hpp>

#include "tracker_stages.hpp"

namespace swimbench::vision {

// Where a midline end lies in saturated light and another dark piece of a body's part lies
// within two body widths of it (the midline stops short of the silhouette's end), across a gap
// darker than the water all the way (gap_level_: a third of the body's threshold, at least
// half the floor of contrast, above the camera's noise): the piece and the gap's dark pixels
// within half a body's width of the line across it join the silhouette. The caller cuts thin parts
// (a tether on the piece) and traces the outline again; every later check still holds. False where
// nothing was joined.
bool BodyTracker::join_split_body(Silhouette& body, const std::vector<cv::Point2f>& mid) {
  if (frame_background_.empty() || mid.empty()) return false;
  const cv::Point window = body.offset - body.roi.tl();
  const int reach = static_cast<int>(std::ceil(2 * width_px_));
  const auto body_part = [&](int i) {
    return stats_.at<int>(i, cv::CC_STAT_AREA) >= kBodyPartFraction * expected_area_px_;
  };
  bool joined = false;
  for (const cv::Point2f& end : {mid.front(), mid.back()}) {
    if (!in_saturated_light(end)) continue;
    const cv::Point c(static_cast<int>(std::lround(end.x)) - window.x,
                      static_cast<int>(std::lround(end.y)) - window.y);
    cv::Point at;
    const int id = detail::nearest_other_piece(labels_, body.label, c, reach, body_part, at);
    if (id == 0 || !gap_is_dark(c, at, window)) continue;
    join_piece(body, id, c, at, window);
    joined = true;
  }
  return joined;
}

// Along the line from c to `at` (search-window pixels), every pixel outside the dark regions is
// still darker than the water by the gap's level.
bool BodyTracker::gap_is_dark(cv::Point c, cv::Point at, cv::Point window) const {
  cv::LineIterator gap(labels_, c, at, 8);
  for (int k = 0; k < gap.count; ++k, ++gap) {
    if (labels_.at<int>(gap.pos()) != 0) continue;
    if (body_diff_.at<std::uint8_t>(gap.pos() + window) < gap_level_) return false;
  }
  return true;
}

// Piece `id` and the gap's dark pixels near the line c-`at` into the silhouette.
void BodyTracker::join_piece(Silhouette& body, int id, cv::Point c, cv::Point at,
                             cv::Point window) {
  const int half = std::max(1, static_cast<int>(std::lround(0.5 * width_px_)));
  const cv::Rect band =
      cv::Rect(std::min(c.x, at.x) - half, std::min(c.y, at.y) - half,
               std::abs(c.x - at.x) + 2 * half + 1, std::abs(c.y - at.y) + 2 * half + 1);
  const cv::Rect grown = take_in_piece(body, id, band);
  cv::Mat line = cv::Mat::zeros(grown.size(), CV_8U);
  cv::line(line, c - grown.tl(), at - grown.tl(), 255, 2 * half + 1);
  cv::Mat faint;
  cv::threshold(body_diff_(grown + window), faint, gap_level_ - 1, 255, cv::THRESH_BINARY);
  body.region |= line & faint;
  if (id == other_half_) other_half_ = 0;
}

}  // namespace swimbench::vision
