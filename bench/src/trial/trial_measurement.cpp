#include "swimbench/bench/trial/trial_measurement.hpp"

#include <algorithm>

#include "swimbench/optimizer/measured_cost.hpp"
#include "swimbench/vision/cycle_analysis.hpp"

namespace swimbench::bench {
namespace {

namespace vis = swimbench::vision;

// The phase-averaged field (bins x tracker points, 1/m) at `points` evenly spaced points, in 1/L.
Eigen::MatrixXd resample_field(const vis::MeasuredCurvatureField& f, int points, double length) {
  Eigen::MatrixXd out(f.phase_bins, points);
  for (int k = 0; k < f.phase_bins; ++k)
    for (int j = 0; j < points; ++j) {
      const double u = static_cast<double>(j) / (points - 1) * (f.s_points - 1);
      const int i = std::min(static_cast<int>(u), f.s_points - 2);
      const double w = u - i;
      out(k, j) = length * ((1 - w) * f.at(k, i) + w * f.at(k, i + 1));
    }
  return out;
}

}  // namespace

void measure_trial(const std::vector<vis::TrackedFrame>& tracked, double measure_t0,
                   const TrialSpec& spec, double max_gap, double body_length,
                   const optimizer::FluidModel& model_fluid, TrialResult& r) {
  r.frames = static_cast<int>(tracked.size());
  r.valid_frames = 0;
  for (const auto& t : tracked) r.valid_frames += t.valid ? 1 : 0;
  std::vector<vis::TrackedFrame> valid;
  for (const auto& t : tracked)
    if (t.valid) valid.push_back(t);
  if (r.frames == 0 || r.valid_frames < 0.9 * r.frames) {
    r.reason = "tracking lost: " + std::to_string(r.valid_frames) + " of " +
               std::to_string(r.frames) + " frames valid";
    return;
  }
  const vis::CycleDisplacement d =
      vis::displacement_per_cycle_over_phases(valid, spec.period_s, measure_t0, max_gap);
  if (!d.valid) {
    r.reason = "displacement per cycle: " + d.reason;
    return;
  }
  r.displacement = d.x / body_length;
  std::vector<vis::TrackedFrame> in_window;
  for (const auto& t : valid)
    if (t.t < measure_t0 + spec.measure_cycles * spec.period_s) in_window.push_back(t);
  const vis::MeasuredCurvatureField field =
      // Phases count from the plan's own cycle start, so that the measured field lines up with
      // the commanded setpoints (the identification depends on it).
      vis::phase_averaged_curvature(in_window, spec.period_s, measure_t0, spec.phase_bins);
  r.measured_field = resample_field(field, spec.field_points, body_length);
  if (!r.measured_field.allFinite()) {
    r.reason = "a phase of the cycle has no valid frame";
    return;
  }
  r.cost = optimizer::measured_cost(r.measured_field, model_fluid);
  r.efficiency = r.displacement / r.cost;
  r.valid = true;
  // The same measurement cycle by cycle, for its spread (a cycle without a whole measurement is
  // left out of the spread, not of the trial).
  const auto each = vis::displacement_of_each_cycle(valid, spec.period_s, measure_t0, max_gap,
                                                    spec.measure_cycles);
  for (int k = 0; k < spec.measure_cycles; ++k) {
    const double a = measure_t0 + k * spec.period_s, b = a + spec.period_s;
    std::vector<vis::TrackedFrame> cycle;
    for (const auto& t : valid)
      if (t.t >= a && t.t < b) cycle.push_back(t);
    const vis::CycleDisplacement& dk = each[static_cast<std::size_t>(k)];
    const Eigen::MatrixXd fk = resample_field(
        vis::phase_averaged_curvature(cycle, spec.period_s, measure_t0, spec.phase_bins),
        spec.field_points, body_length);
    if (!dk.valid || !fk.allFinite()) continue;
    const double ck = optimizer::measured_cost(fk, model_fluid);
    r.cycle_displacement.push_back(dk.x / body_length);
    r.cycle_cost.push_back(ck);
    r.cycle_efficiency.push_back(dk.x / body_length / ck);
  }
}

}  // namespace swimbench::bench
