#pragma once
// What the bench needs from a window of tracked frames and the commanded gait period: the
// phase-averaged measured curvature field kappa(s, phase) and the displacement per cycle in the
// reported frame of conventions.md (g(t0)^-1 g(t0 + T), as x forward, y left, theta).
#include <string>
#include <vector>

#include "swimbench/vision/body_tracker.hpp"

namespace swimbench::vision {

struct MeasuredCurvatureField {
  int s_points = 0;           // along the body, tail to head
  int phase_bins = 0;         // phase in [0, 1) of the period
  std::vector<double> kappa;  // [bin * s_points + i], 1/m; NaN where no valid frame fell
  std::vector<int> frames;    // valid frames per bin
  double at(int bin, int i) const { return kappa[static_cast<std::size_t>(bin * s_points + i)]; }
};

MeasuredCurvatureField phase_averaged_curvature(const std::vector<TrackedFrame>& frames,
                                                double period, double t0, int phase_bins);

struct CycleDisplacement {
  bool valid = false;
  std::string reason;              // why not, when not valid
  int cycles = 0;                  // whole cycles averaged
  double x = 0, y = 0, theta = 0;  // metres, metres, radians per cycle
};

// Averages g(t)^-1 g(t + T) over the whole cycles from t0 in the window; the body frame at a
// given time is interpolated between the nearest valid frames (none further than `max_gap` s).
CycleDisplacement displacement_per_cycle(const std::vector<TrackedFrame>& frames, double period,
                                         double t0, double max_gap);

// The same, averaged over every start phase: starting at each valid frame of the first cycle
// [t0, t0 + period), as many whole cycles as the frames cover. Every frame then serves as a cycle
// boundary with a small weight, so one mis-tracked frame no longer decides a cycle's displacement.
CycleDisplacement displacement_per_cycle_over_phases(const std::vector<TrackedFrame>& frames,
                                                     double period, double t0, double max_gap);

// Each whole cycle from t0 on its own, averaged over its start phases, from its frames and those
// up to a tenth of a period past its end (for its end pose): `cycles` of them, or with cycles <= 0
// as many as end by the last frame. A cycle without a whole measurement is there, invalid.
std::vector<CycleDisplacement> displacement_of_each_cycle(const std::vector<TrackedFrame>& frames,
                                                          double period, double t0, double max_gap,
                                                          long cycles = 0);

}  // namespace swimbench::vision
