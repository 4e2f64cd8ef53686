#pragma once
// Tracks the robot's body curve in one overhead grayscale frame: background difference,
// segmentation, the body's outline, its two-sided midline (as worm trackers take it), tail-to-head
// order from the bright head marker (temporal continuity when the marker is not seen), M points
// evenly spaced in arclength in tank metres, signed curvature, centre and mean heading.
// A frame it cannot trust is returned invalid with the reason; none is dropped.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "swimbench/vision/body_curve.hpp"
#include "swimbench/vision/camera_calibration.hpp"

namespace swimbench::vision {

struct TrackerOptions {
  double body_length = 0.3;        // metres, known from the robot
  double max_half_width = 0.012;   // metres, the body's widest half-width (for the expected area)
  double marker_radius = 0.005;    // metres, the head marker's radius
  double marker_offset = 0.02;     // metres from the head end along the body to its centre
  int points = 50;                 // backbone points, tail to head
  bool dark_body = true;           // false: a bright body on a dark background
  double length_tolerance = 0.05;  // relative: a longer or shorter curve is not the body
  // Relative, with no marker seen: a curve this much shorter may have its head hidden (in glare,
  // say), where the marker would have shown it (a whole body measures about 1 % short).
  double unmarked_short_tolerance = 0.025;
  double curvature_smoothing = 1.5;  // Gaussian sigma on the tangent angle, in backbone points
  // A clean midline's residual (pixels; rounding to whole pixels, about 1/sqrt(12)). A noisier
  // midline has its curvature smoothed in proportion, up to twice as much (0: never).
  double clean_residual_px = 0.3;
  double untrusted_tips = 0.04;  // fraction of the points at each tip whose angle is extrapolated
  double min_contrast = 25;      // grey levels: differences below are never the body
  // Tuning with a physical reading; the defaults suit a slender body seen from above.
  double search_margin = 1.0 / 3;       // body lengths around the last body searched first
  double min_area_fraction = 0.4;       // of the expected silhouette area (a body partly hidden)
  double max_area_fraction = 2.5;       // of the expected area (the body plus a shadow or marker)
  double min_dark_fraction = 0.6;       // of a candidate's pixels: a body is mostly dark
  double marker_level_fraction = 0.4;   // of the body's threshold: the marker is less contrasted
  double min_tip_separation = 1.0 / 3;  // of the outline between the two ends
  double min_tip_distance = 0.25;       // body lengths between the ends (closer: coiled)
  double continuity_radius = 0.25;      // body lengths an end may move between frames
  // What a real tank puts beside the body (tank_artefacts.hpp) must not decide anything:
  double marker_end_fraction = 0.2;       // of the body length: the marker sits this near its end
  double marker_offset_tolerance = 0.02;  // of the body length (at least a marker radius, 3 px)
  double min_marker_fraction = 0.25;  // of the marker's disk area: smaller bright specks are not it
  double thin_fraction = 0.25;  // of the body's widest width: thinner parts (a tether) are cut
  // Of the body length: a thin part longer is not a tip (on a coarse camera, where the cut's
  // few-pixel floor is more than thin_fraction of the body, longer by the square of the ratio).
  double max_tip_fraction = 0.1;
  // Radians: a thin part leaving the body's axis by more is not a tip. The axis is carried on to
  // the part with the body's own bend near it, so this is for noise: a tip bends with the body
  // (22 degrees over the tail's thin last 1.8 cm at 21 /m, and more at a high-Re gait's tail).
  double max_tip_turn = CV_PI / 6;
  double max_width_ratio = 1.5;  // of the body's widest width: a wider silhouette is not the body
  double min_inside_fraction = 0.95;  // of the midline that must lie on the silhouette
  double min_bend_radius = 1.0;  // widest half-widths: a tighter bend would fold the inner side
};

enum class TrackFailure {
  kNone,
  kBadFrame,       // empty, wrong size or type
  kNoBody,         // nothing body-sized
  kSeveralBodies,  // more than one body-sized candidate
  kCoiled,         // touching itself (a hole in the silhouette) or ends too close together
  kLength,         // curve length off the known body length by more than the tolerance
  kHeadUnknown,    // no marker and no earlier frame to continue from
  kFlip,           // the marker puts the head at the end that was the tail a frame ago
  kShape,          // too wide for the body, or the midline leaves the silhouette
};
const char* describe(TrackFailure failure);

struct TrackedFrame {
  long frame = 0;
  double t = 0;
  bool valid = false;
  TrackFailure failure = TrackFailure::kNoBody;
  std::string detail;                 // numbers behind the failure
  BodyFrame body;                     // centre (metres) and heading (radians)
  std::vector<cv::Point2d> backbone;  // tail to head, metres
  std::vector<double> curvature;      // 1/m at the backbone points
  double length = 0;                  // measured curve length, metres
  double residual_px = 0;             // RMS of the midline about its smoothed curve, pixels
  bool head_from_marker = false;
  std::vector<cv::Point2f> midline_px;  // for drawing
};

class BodyTracker {
 public:
  BodyTracker(const CameraCalibration& calibration, const TrackerOptions& options);

  // A background frame (no robot in view), or the per-pixel median of several.
  void set_background(const cv::Mat& gray);
  void learn_background(const std::vector<cv::Mat>& frames);
  bool has_background() const { return !background_.empty(); }

  TrackedFrame track(const cv::Mat& frame, long index, double t);

 private:
  struct Silhouette;
  void estimate_background(const cv::Mat& gray);
  bool estimate_floor_light();
  void light_background(const cv::Mat& gray);
  // The stages of one frame, in order; each returns false with the reason in `out`.
  bool to_gray(const cv::Mat& input, cv::Mat& gray, TrackedFrame& out) const;
  bool segment(const cv::Mat& gray, Silhouette& body, TrackedFrame& out);
  int body_candidates(const cv::Rect& window, double level, std::vector<int>& candidates);
  bool cut_by_window(int id, const cv::Rect& window, const cv::Rect& full) const;
  bool two_halves(std::vector<int>& candidates);
  void keep_marker_like(cv::Mat& bright);
  bool cut_thin_parts(Silhouette& body, TrackedFrame& out) const;
  bool without_tip_at(Silhouette& body, const cv::Point2f& end) const;
  bool bridge_washed_out_marker(Silhouette& body, const std::vector<cv::Point2f>& mid);
  bool join_split_body(Silhouette& body, const std::vector<cv::Point2f>& mid);
  bool gap_is_dark(cv::Point c, cv::Point at, cv::Point window) const;
  void join_piece(Silhouette& body, int id, cv::Point c, cv::Point at, cv::Point window);
  cv::Rect take_in_piece(Silhouette& body, int id, const cv::Rect& extra);
  bool follow_body(Silhouette& body, std::vector<cv::Point2f>& mid, TrackedFrame& out,
                   std::optional<cv::Point2f>& stub_end);
  // A dark piece longer than the body is wide and this thin on average (its area over its box's
  // diagonal) is a line, whatever bits of it survive an erosion (where a broken tether crosses a
  // caustic's dark cell, or meets the body beside the marker); a body's end is twice as wide.
  bool is_line(int area, const cv::Rect& box) const {
    return std::max(box.width, box.height) > width_px_ &&
           area < 0.6 * options_.thin_fraction * width_px_ * std::hypot(box.width, box.height);
  }
  bool ends_in_view(const Silhouette& body, const std::vector<cv::Point2f>& mid,
                    TrackedFrame& out) const;
  bool midline_covers_body(const Silhouette& body, const std::vector<cv::Point2f>& mid,
                           TrackedFrame& out, std::optional<cv::Point2f>& stub_end);
  bool tips_follow_axis(const Silhouette& body, const std::vector<cv::Point2f>& mid,
                        TrackedFrame& out, std::optional<cv::Point2f>& stub_end) const;
  bool is_tip(const cv::Mat& labels, int id, cv::Rect box, const cv::Mat& kept, const cv::Mat& dist,
              double r) const;
  bool in_saturated_light(const cv::Point2f& px) const;
  bool could_hide_body(const cv::Point& p) const;
  bool extend_hidden_head(std::vector<cv::Point2f>& mid, int end, double from_end) const;
  bool head_end_at_marker(std::vector<cv::Point2f>& mid, int end, double from_end,
                          TrackedFrame& out, std::optional<cv::Point2f>& stub_end) const;
  bool marker_end(const Silhouette& body, const std::vector<cv::Point2f>& mid, int& end,
                  double& from_end, double& off_axis) const;
  bool outline(const Silhouette& body, std::vector<cv::Point>& contour, TrackedFrame& out);
  bool midline(const std::vector<cv::Point>& contour, std::vector<cv::Point2f>& mid,
               TrackedFrame& out) const;
  bool orient(const Silhouette& body, std::vector<cv::Point2f>& mid, TrackedFrame& out,
              std::optional<cv::Point2f>& stub_end);
  bool measure(const std::vector<cv::Point2f>& mid, TrackedFrame& out) const;
  bool backbone_bends_like_a_body(TrackedFrame& out) const;

  CameraCalibration calibration_;
  TrackerOptions options_;
  cv::Mat background_;
  double metres_per_pixel_;
  double length_px_, expected_area_px_, marker_area_px_;   // from the options, in pixels
  double marker_disk_px_, marker_diameter_px_, width_px_;  // the marker; the widest width
  std::optional<cv::Point2f> last_head_px_;
  static constexpr int kMarkerFramesToOverrule = 3;
  static constexpr double kSaturatedLevel = 250;  // grey levels: at the sensor's top, or nearly
  // Of the expected area: a dark piece this large beside an end is a part of the body (smaller:
  // a tip, a speck, a tether's fragment).
  static constexpr double kBodyPartFraction = 0.05;
  // Grey levels: the contrast a faint stretch of the body keeps (this frame).
  double gap_level_ = 0;
  int other_half_ = 0;  // a second body-sized region's label, this frame: it must join the body
  int marker_disagreements_ = 0;  // consecutive frames the marker contradicted continuity
  cv::Rect last_box_;             // the body's bounding box in the last valid frame
  // Per-frame buffers kept between frames: reallocating them costs more than using them.
  cv::Mat body_diff_, marker_diff_, body_mask_, marker_mask_, dark_mask_, marker_grown_;
  cv::Mat half_, half_background_, estimated_background_;     // estimate_background's
  cv::Mat half_frame_background_, quarter_frame_background_;  // the background frame, smaller
  cv::Mat half_estimate_;                                     // light_background's
  cv::Mat half_lit_, half_diff_, quarter_, quarter_lit_, quarter_diff_,
      quarter_floor_;  // estimate_floor_light's
  cv::Mat floor_weight_, floor_light_, half_floor_light_;
  cv::Mat lit_background_;    // the background frame with this frame's extra light (glare)
  cv::Mat frame_background_;  // the background this frame was measured against
  cv::Mat gray_;              // this frame, grey (a header on track's own)
  cv::Mat labels_, stats_, centroids_;
  cv::Mat uncovered_;                                                    // midline_covers_body's
  cv::Mat near_dark_, marker_labels_, marker_stats_, marker_centroids_;  // keep_marker_like's
};

}  // namespace swimbench::vision
