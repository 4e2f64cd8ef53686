#pragma once
// What the tracker's stages share across its source files (body_tracker.cpp: segmentation,
// midline, orientation, measurement; silhouette_checks.cpp: what a real tank puts beside the
// body). Private to the library.
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "swimbench/vision/body_tracker.hpp"

namespace swimbench::vision {

// The body found in one frame: its pixels and the marker's, inside a box of the frame.
struct BodyTracker::Silhouette {
  cv::Mat region;    // 255 on the body, inside `roi` of the search window
  cv::Rect roi;      // in search-window coordinates
  cv::Point offset;  // roi's top-left corner in the frame
  cv::Rect box;      // the body's bounding box in the frame
  int label = 0;     // its label among the search window's dark regions
  // 255 on the thin pieces kept as the body's own tapered tips, in `region`'s coordinates (a
  // tether's short stub along the body's axis passes for one; the marker can tell).
  cv::Mat tips;
};

namespace detail {

// The 8-connected regions of a mask with their boxes and areas. Grana's block-based labelling
// (BBDT), because labelling is most of the tracking time and on caustic-filled masks it beat
// OpenCV 4.6's default (Spaghetti) and Wu's: with it in the bright regions' labelling alone, the
// whole tracker ran 15 % faster (bench_track --artefacts, everything on but the pole).
inline int label_regions(const cv::Mat& mask, cv::Mat& labels, cv::Mat& stats, cv::Mat& centroids) {
  return cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S, cv::CCL_GRANA);
}

// Region i's bounding box, from label_regions' stats.
inline cv::Rect component_box(const cv::Mat& stats, int i) {
  return {stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
          stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT)};
}

// The nearest pixel to c of a dark region other than the body's (labels) that `fits`, within
// `reach`; its label, or 0 if none.
template <typename Fits>
inline int nearest_other_piece(const cv::Mat& labels, int body_label, cv::Point c, int reach,
                               const Fits& fits, cv::Point& at) {
  const cv::Rect near = cv::Rect(c.x - reach, c.y - reach, 2 * reach + 1, 2 * reach + 1) &
                        cv::Rect(0, 0, labels.cols, labels.rows);
  int id = 0, nearest = reach * reach + 1;
  for (int y = near.y; y < near.br().y; ++y)
    for (int x = near.x; x < near.br().x; ++x) {
      const int i = labels.at<int>(y, x);
      const int d2 = (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y);
      if (i != 0 && i != body_label && d2 < nearest && fits(i)) {
        nearest = d2;
        id = i;
        at = {x, y};
      }
    }
  return id;
}

// Marks the frame invalid with the reason; returns false, so that a stage can end with it.
inline bool reject(TrackedFrame& out, TrackFailure failure, std::string detail) {
  out.failure = failure;
  out.detail = std::move(detail);
  return false;
}

// The arclength at each point of a polyline, from 0 at its first.
std::vector<double> cumulative_arclength(const std::vector<cv::Point2d>& line);

// The index of the first point at least `length` of arclength (cumulative lengths s) from point
// `from` towards `step`'s side (+1 or -1; the last one that way if the line is shorter).
int along(const std::vector<double>& s, int from, int step, double length);

// Arclength along the polyline (cumulative lengths s) of the point nearest to q, and if asked
// that point's distance from q.
double project_arclength(const std::vector<cv::Point2d>& line, const std::vector<double>& s,
                         cv::Point2d q, double* distance = nullptr);

}  // namespace detail
}  // namespace swimbench::vision
