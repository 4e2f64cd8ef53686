#include "swimbench/vision/cycle_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>

namespace swimbench::vision {

MeasuredCurvatureField phase_averaged_curvature(const std::vector<TrackedFrame>& frames,
                                                double period, double t0, int bins) {
  MeasuredCurvatureField f;
  f.phase_bins = bins;
  for (const auto& fr : frames) {
    if (fr.valid) {
      f.s_points = static_cast<int>(fr.curvature.size());
      break;
    }
  }
  f.kappa.assign(static_cast<std::size_t>(bins * f.s_points), 0.0);
  f.frames.assign(static_cast<std::size_t>(bins), 0);
  for (const auto& fr : frames) {
    if (!fr.valid || static_cast<int>(fr.curvature.size()) != f.s_points) continue;
    double phase = std::fmod((fr.t - t0) / period, 1.0);
    if (phase < 0) phase += 1.0;
    const int bin = std::min(bins - 1, static_cast<int>(phase * bins));
    for (int i = 0; i < f.s_points; ++i)
      f.kappa[static_cast<std::size_t>(bin * f.s_points + i)] += fr.curvature[i];
    ++f.frames[static_cast<std::size_t>(bin)];
  }
  for (int b = 0; b < bins; ++b) {
    for (int i = 0; i < f.s_points; ++i) {
      double& v = f.kappa[static_cast<std::size_t>(b * f.s_points + i)];
      v = f.frames[b] > 0 ? v / f.frames[b] : std::numeric_limits<double>::quiet_NaN();
    }
  }
  return f;
}

namespace {

// The valid frames in time order (stable: of frames at one time the first counts, as in the
// file), so that the pose at any time is a binary search away: a long recording has many cycles
// and every frame of the first starts one.
class ValidTimeline {
 public:
  explicit ValidTimeline(const std::vector<TrackedFrame>& frames) {
    for (const auto& f : frames)
      if (f.valid) valid_.push_back(&f);
    std::stable_sort(valid_.begin(), valid_.end(),
                     [](const TrackedFrame* a, const TrackedFrame* b) { return a->t < b->t; });
  }

  bool empty() const { return valid_.empty(); }
  double last_t() const { return valid_.back()->t; }

  // The body frame at `t`, interpolated between the nearest valid frames (none further than
  // `max_gap`).
  std::optional<BodyFrame> at(double t, double max_gap) const {
    const auto by_t = [](const TrackedFrame* f, double v) { return f->t < v; };
    const auto after_it = std::lower_bound(valid_.begin(), valid_.end(), t, by_t);
    auto before_it = std::upper_bound(valid_.begin(), valid_.end(), t,
                                      [](double v, const TrackedFrame* f) { return v < f->t; });
    if (after_it == valid_.end() || before_it == valid_.begin()) return std::nullopt;
    const double tb = (*std::prev(before_it))->t;
    before_it = std::lower_bound(valid_.begin(), before_it, tb, by_t);
    const TrackedFrame* before = *before_it;
    const TrackedFrame* after = *after_it;
    if (t - before->t > max_gap || after->t - t > max_gap) return std::nullopt;
    if (after->t == before->t) return before->body;
    const double u = (t - before->t) / (after->t - before->t);
    BodyFrame g;
    g.centre = before->body.centre + (after->body.centre - before->body.centre) * u;
    double dh = after->body.heading - before->body.heading;
    dh = std::remainder(dh, 2 * M_PI);
    g.heading = before->body.heading + u * dh;
    return g;
  }

 private:
  std::vector<const TrackedFrame*> valid_;
};

// More cycles than a few per frame cannot be resolved: such a period is refused before it is
// counted out (an absurd one would take forever).
bool too_many_cycles(double span, double period, std::size_t frames) {
  return !(span / period <= 4.0 * static_cast<double>(frames) + 16.0);
}

CycleDisplacement displacement_on(const ValidTimeline& line, std::size_t frames, double period,
                                  double t0, double max_gap) {
  CycleDisplacement d;
  if (line.empty()) {
    d.reason = "no whole cycle with valid frames at both ends";
    return d;
  }
  const double t_end = line.last_t();
  if (too_many_cycles(t_end - t0, period, frames)) {
    d.reason = "a period this short is not resolved by the frames";
    return d;
  }
  int whole = 0;
  for (int k = 0; t0 + (k + 1) * period <= t_end + 1e-9; ++k) {
    const auto a = line.at(t0 + k * period, max_gap);
    const auto b = line.at(t0 + (k + 1) * period, max_gap);
    if (!a || !b) continue;
    const cv::Point2d w = b->centre - a->centre;
    const double c = std::cos(a->heading), s = std::sin(a->heading);
    d.x += c * w.x + s * w.y;
    d.y += -s * w.x + c * w.y;
    d.theta += std::remainder(b->heading - a->heading, 2 * M_PI);
    ++whole;
  }
  if (whole == 0) {
    d.reason = "no whole cycle with valid frames at both ends";
    return d;
  }
  d.x /= whole;
  d.y /= whole;
  d.theta /= whole;
  d.cycles = whole;
  d.valid = true;
  return d;
}

}  // namespace

CycleDisplacement displacement_per_cycle(const std::vector<TrackedFrame>& frames, double period,
                                         double t0, double max_gap) {
  return displacement_on(ValidTimeline(frames), frames.size(), period, t0, max_gap);
}

CycleDisplacement displacement_per_cycle_over_phases(const std::vector<TrackedFrame>& frames,
                                                     double period, double t0, double max_gap) {
  const ValidTimeline line(frames);
  CycleDisplacement sum;
  int starts = 0, cycles = 0;
  std::string last_reason = "no valid frame in the first cycle";
  for (const auto& f : frames) {
    if (!f.valid || f.t < t0 || f.t >= t0 + period) continue;
    const CycleDisplacement d = displacement_on(line, frames.size(), period, f.t, max_gap);
    if (!d.valid) {
      last_reason = d.reason;
      continue;
    }
    sum.x += d.x;
    sum.y += d.y;
    sum.theta += d.theta;
    cycles = std::max(cycles, d.cycles);
    ++starts;
  }
  if (starts == 0) {
    sum.reason = last_reason;
    return sum;
  }
  sum.x /= starts;
  sum.y /= starts;
  sum.theta /= starts;
  sum.cycles = cycles;
  sum.valid = true;
  return sum;
}

std::vector<CycleDisplacement> displacement_of_each_cycle(const std::vector<TrackedFrame>& frames,
                                                          double period, double t0, double max_gap,
                                                          long cycles) {
  // The frames in time order by index (a long track's frames are not copied), for a binary
  // search of each cycle's window: a track of N frames and C cycles costs C log N, not C N.
  std::vector<std::size_t> order(frames.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return frames[a].t < frames[b].t; });
  if (cycles <= 0)
    cycles = order.empty()
                 ? 0
                 : static_cast<long>(std::floor((frames[order.back()].t - t0) / period + 1e-9));
  const auto before = [&](std::size_t i, double t) { return frames[i].t < t; };
  std::vector<CycleDisplacement> out;
  for (long k = 0; k < cycles; ++k) {
    const double a = t0 + static_cast<double>(k) * period;
    const auto from = std::lower_bound(order.begin(), order.end(), a, before);
    const auto to = std::lower_bound(from, order.end(), a + 1.1 * period, before);
    std::vector<TrackedFrame> window;
    for (auto i = from; i != to; ++i) window.push_back(frames[*i]);
    out.push_back(displacement_per_cycle_over_phases(window, period, a, max_gap));
  }
  return out;
}

}  // namespace swimbench::vision
