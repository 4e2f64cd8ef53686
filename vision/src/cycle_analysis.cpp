#include "swimbench/vision/cycle_analysis.hpp"

#include <cmath>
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

std::optional<BodyFrame> frame_at(const std::vector<TrackedFrame>& frames, double t,
                                  double max_gap) {
  const TrackedFrame* before = nullptr;
  const TrackedFrame* after = nullptr;
  for (const auto& f : frames) {
    if (!f.valid) continue;
    if (f.t <= t && (before == nullptr || f.t > before->t)) before = &f;
    if (f.t >= t && (after == nullptr || f.t < after->t)) after = &f;
  }
  if (before == nullptr || after == nullptr) return std::nullopt;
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

}  // namespace

CycleDisplacement displacement_per_cycle(const std::vector<TrackedFrame>& frames, double period,
                                         double t0, double max_gap) {
  CycleDisplacement d;
  double t_end = -1e300;
  for (const auto& f : frames) t_end = std::max(t_end, f.t);
  int whole = 0;
  for (int k = 0; t0 + (k + 1) * period <= t_end + 1e-9; ++k) {
    const auto a = frame_at(frames, t0 + k * period, max_gap);
    const auto b = frame_at(frames, t0 + (k + 1) * period, max_gap);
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

CycleDisplacement displacement_per_cycle_over_phases(const std::vector<TrackedFrame>& frames,
                                                     double period, double t0, double max_gap) {
  CycleDisplacement sum;
  int starts = 0, cycles = 0;
  std::string last_reason = "no valid frame in the first cycle";
  for (const auto& f : frames) {
    if (!f.valid || f.t < t0 || f.t >= t0 + period) continue;
    const CycleDisplacement d = displacement_per_cycle(frames, period, f.t, max_gap);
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

}  // namespace swimbench::vision
