#include "swimbench/vision/track_summary.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swimbench::vision {
namespace {

// Between consecutive distinct times, valid frames or not (a file's frames are in time order;
// others may not be).
double median_interval(const std::vector<TrackedFrame>& frames) {
  std::vector<double> t, dt;
  for (const auto& f : frames) t.push_back(f.t);
  std::sort(t.begin(), t.end());
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i] > t[i - 1]) dt.push_back(t[i] - t[i - 1]);
  if (dt.empty()) return 0;
  std::nth_element(dt.begin(), dt.begin() + static_cast<long>(dt.size() / 2), dt.end());
  return dt[dt.size() / 2];
}

void check(const TrackSummaryOptions& o, const TrackSummary& s,
           const std::vector<TrackedFrame>& v) {
  if (o.phase_bins < 2 || o.phase_bins > 360) throw std::invalid_argument("phase bins: 2 to 360");
  if (!std::isfinite(s.start)) throw std::invalid_argument("start: not a number of seconds");
  if (o.period == 0) return;
  if (!std::isfinite(o.period) || o.period < 0)
    throw std::invalid_argument("period: not a positive number of seconds");
  if (o.period < 4 * s.frame_interval)
    throw std::invalid_argument("period: shorter than four frame intervals (" +
                                std::to_string(s.frame_interval) + " s)");
  if (!v.empty() && !((v.back().t - s.start) / o.period <= static_cast<double>(v.size())))
    throw std::invalid_argument("period: the frames span more cycles of it than they have frames");
}

void curvature_amplitude(const std::vector<TrackedFrame>& valid, const TrackSummaryOptions& o,
                         TrackSummary& s) {
  const double end = s.start + std::floor((valid.back().t - s.start) / o.period + 1e-9) * o.period;
  std::vector<TrackedFrame> whole;
  for (const auto& f : valid)
    if (f.t >= s.start && f.t < end) whole.push_back(f);
  if (whole.empty()) {
    s.curvature_reason = "no whole cycle of valid frames";
    return;
  }
  const MeasuredCurvatureField f = phase_averaged_curvature(whole, o.period, s.start, o.phase_bins);
  for (int b = 0; b < f.phase_bins; ++b)
    if (f.frames[static_cast<std::size_t>(b)] == 0) {
      s.curvature_reason = "phase bin " + std::to_string(b + 1) + " of " +
                           std::to_string(f.phase_bins) + " has no valid frame";
      return;
    }
  for (int i = 0; i < f.s_points; ++i) {
    double lo = f.at(0, i), hi = lo;
    for (int b = 1; b < f.phase_bins; ++b)
      lo = std::min(lo, f.at(b, i)), hi = std::max(hi, f.at(b, i));
    s.curvature_amplitude.push_back(0.5 * (hi - lo));
  }
}

}  // namespace

TrackSummary summarise_track(const std::vector<TrackedFrame>& frames,
                             const TrackSummaryOptions& o) {
  TrackSummary s;
  std::vector<TrackedFrame> valid;
  for (const auto& f : frames)
    if (f.valid) valid.push_back(f);
  std::stable_sort(valid.begin(), valid.end(),
                   [](const TrackedFrame& a, const TrackedFrame& b) { return a.t < b.t; });
  s.frames = static_cast<long>(frames.size());
  s.valid_frames = static_cast<long>(valid.size());
  if (!frames.empty()) {
    const auto [first, last] =
        std::minmax_element(frames.begin(), frames.end(),
                            [](const TrackedFrame& a, const TrackedFrame& b) { return a.t < b.t; });
    s.duration = last->t - first->t;
  }
  s.frame_interval = median_interval(frames);
  s.max_gap = o.max_gap > 0 ? o.max_gap : 3 * s.frame_interval;
  s.start = o.start ? *o.start : (valid.empty() ? 0.0 : valid.front().t);
  check(o, s, valid);
  if (valid.empty()) {
    s.per_cycle.reason = "no valid frame";
    s.curvature_reason = s.per_cycle.reason;
    return s;
  }
  s.net = valid.back().body.centre - valid.front().body.centre;
  if (o.period == 0) {
    s.per_cycle.reason = s.curvature_reason = "no gait period given";
    return s;
  }
  s.per_cycle = displacement_per_cycle_over_phases(valid, o.period, s.start, s.max_gap);
  for (const auto& d : displacement_of_each_cycle(valid, o.period, s.start, s.max_gap))
    if (d.valid) s.cycle_x.push_back(d.x);
  curvature_amplitude(valid, o, s);
  return s;
}

}  // namespace swimbench::vision
