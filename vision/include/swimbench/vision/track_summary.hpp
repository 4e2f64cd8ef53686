#pragma once
// What a recorded track says about the swimming, measured the way a trial measures it
// (trial_measurement.hpp): the displacement per cycle averaged over every start phase, each whole
// cycle's own, and the phase-averaged curvature's amplitude along the body. `swimbench measure`
// prints it for a track file and `swimbench track --period` for the frames it tracked.
#include <optional>
#include <string>
#include <vector>

#include "swimbench/vision/cycle_analysis.hpp"

namespace swimbench::vision {

struct TrackSummaryOptions {
  double period = 0;            // seconds of the gait's cycle; 0: no per-cycle measures
  std::optional<double> start;  // the first cycle's start (default: the first valid frame)
  double max_gap = 0;           // seconds a pose may be interpolated across (0: 3 frame intervals)
  int phase_bins = 20;          // of the curvature field
};

struct TrackSummary {
  long frames = 0, valid_frames = 0;
  double duration = 0;        // first to last frame, seconds
  double frame_interval = 0;  // median between frames, seconds
  cv::Point2d net;            // last valid centre minus the first, tank metres
  double start = 0, max_gap = 0;
  CycleDisplacement per_cycle;  // averaged over start phases, in the body's frame at each start
  std::vector<double> cycle_x;  // forward displacement of each whole cycle with a measure, metres
  std::vector<double> curvature_amplitude;  // half the range over the cycle, tail to head, 1/m
  std::string curvature_reason;             // why there is none, when empty
};

// Refuses (std::invalid_argument) a period that is not finite and positive, one shorter than
// four frame intervals, or one the frames' span holds more times than it has frames, and phase
// bins outside 2 to 360.
TrackSummary summarise_track(const std::vector<TrackedFrame>& frames, const TrackSummaryOptions& o);

}  // namespace swimbench::vision
