#include "swimbench/bench/trial/trial_sequencer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "swimbench/bench/trial/trial_measurement.hpp"
#include "swimbench/vision/cycle_analysis.hpp"

namespace swimbench::bench {
namespace {

// The longest gap between two of the plant's poses that is bridged (its truth comes at the
// physics or the status rate, far more often).
constexpr double kTruthGap = 0.1;

// The plan's phases, in cycles from the start.
struct Schedule {
  double before, measured_end, tracked_end, total;
  explicit Schedule(const TrialSpec& s)
      : before(s.ramp_cycles + s.settle_cycles),
        measured_end(before + s.measure_cycles),
        // Frames a little past the last measured cycle, so that its end is tracked, not
        // extrapolated; then the amplitude ramps out, as the robot must not stop mid-stroke.
        tracked_end(measured_end + 0.1),
        total(measured_end + s.ramp_out_cycles) {}
  double amplitude(const TrialSpec& s, double cycles) const {
    double a = s.ramp_cycles > 0 ? std::min(1.0, cycles / s.ramp_cycles) : 1.0;
    if (cycles > measured_end && s.ramp_out_cycles > 0)
      a *= std::max(0.0, 1.0 - (cycles - measured_end) / s.ramp_out_cycles);
    return a;
  }
};

// The sequence's running state and its supervisor's rules.
class Sequence {
 public:
  Sequence(TrialRig& rig, const TrialSpec& spec, const TrialHost& host,
           const optimizer::FluidModel& model_fluid)
      : rig_(rig),
        spec_(spec),
        host_(host),
        model_fluid_(model_fluid),
        plan_(spec),
        t0_(plan_.before * spec.period_s) {}

  // One pass of the loop; false once the plan has ended or the trial was aborted.
  bool step(TrialResult& r) {
    const double t = rig_.clock(), cycles = t / spec_.period_s;
    if (cycles >= plan_.total) return false;
    if (spec_.abort_requested) {
      const std::string why = spec_.abort_requested();
      if (!why.empty()) return abort(r, why, true);
    }
    if (t >= next_command_) {
      next_command_ += rig_.command_period();
      const double a = plan_.amplitude(spec_, cycles);
      rig_.send(host_.map.setpoints(spec_.modes, a * spec_.gait.shape(std::fmod(cycles, 1.0))));
    }
    wanted_ = cycles >= plan_.before && cycles < plan_.tracked_end;
    if (wanted_ && !heard_) heard_ = t;
    rig_.want_frames(wanted_);
    rig_.run_until(std::min(next_command_, t + 1e-3));
    // Safe setpoints, no latched e-stop: the controller has vented itself (its watchdog, its
    // fault state), and whether the node comes back is the actuate node's recovery policy's and
    // the launcher's call, not the trial's; the next trial finds out whether the rig is ready.
    const std::string problem = rig_.actuator_problem();
    if (!problem.empty()) return abort(r, problem, false);
    std::vector<double> truth_power;
    if (const auto truth = rig_.truth()) {
      truth_power = truth->actuator_power;
      keep_truth(*truth);
      if (truth->wall_clearance < 0.5 * host_.wall_margin)
        return abort(
            r, std::string(kReachedWall) + " (" + std::to_string(truth->wall_clearance) + " m)",
            false);
    }
    meter_power(t, rig_.clock(), truth_power);
    if (!take_frames(r)) return false;
    report_standing(rig_.clock() / spec_.period_s);
    return true;
  }

  void finish(TrialResult& r, const optimizer::FluidModel& model_fluid) {
    rig_.send(std::vector<double>(static_cast<std::size_t>(host_.map.actuators()), 0.0));
    // The plant's poses measured as the frames are (every start phase of the first cycle): a
    // yawing gait's displacement along the start heading depends on the start phase. No truth
    // (the tank), or too little of it: not a number rather than a wrong one.
    const vision::CycleDisplacement truth =
        vision::displacement_per_cycle_over_phases(truth_track_, spec_.period_s, t0_, kTruthGap);
    r.truth_displacement = truth.valid ? truth.x / host_.body_length : std::nan("");
    std::stable_sort(
        tracked_.begin(), tracked_.end(),
        [](const vision::TrackedFrame& a, const vision::TrackedFrame& b) { return a.t < b.t; });
    measure_trial(tracked_, t0_, spec_, 3.0 * host_.frame_interval, host_.body_length, model_fluid,
                  r);
    if (energy_known()) {
      r.energy_per_cycle = work_ / metered_ * spec_.period_s;
      if (r.valid) r.energy_efficiency = r.displacement / r.energy_per_cycle;
      for (double w : actuator_work_)
        r.actuator_energy_per_cycle.push_back(w / metered_ * spec_.period_s);
    }
    if (truth_metered_ > 0)
      r.truth_energy_per_cycle = truth_work_ / truth_metered_ * spec_.period_s;
  }

 private:
  // The actuators' positive work over the measured cycles, the reported power held between
  // reports: a board that reports none leaves it unknown, never zero.
  void meter_power(double from, double to, const std::vector<double>& truth) {
    const double a = std::max(from, t0_),
                 b = std::min(to, t0_ + spec_.measure_cycles * spec_.period_s);
    if (b <= a) return;
    double positive = 0.0;
    bool known = true;
    const std::vector<double> power = rig_.actuator_power();
    for (double p : power) {
      known = known && std::isfinite(p);
      positive += std::max(0.0, p);
    }
    (known ? metered_ : unmetered_) += b - a;
    if (known) {
      work_ += positive * (b - a);
      actuator_work_.resize(std::max(actuator_work_.size(), power.size()), 0.0);
      for (std::size_t i = 0; i < power.size(); ++i)
        actuator_work_[i] += std::max(0.0, power[i]) * (b - a);
    }
    for (double p : truth) truth_work_ += std::max(0.0, p) * (b - a);
    truth_metered_ += truth.empty() ? 0.0 : b - a;
  }

  // Where the trial stands, for the rig to show; the complete measured cycles so far measured as
  // the trial will be at its end (a cycle counts once its end is tracked).
  void report_standing(double cycles) {
    TrialStanding now;
    now.cycle = cycles;
    now.cycles = plan_.total;
    now.elapsed_s = rig_.clock();
    now.phase = cycles < spec_.ramp_cycles    ? TrialPhase::kRampIn
                : cycles < plan_.before       ? TrialPhase::kSettle
                : cycles < plan_.measured_end ? TrialPhase::kMeasure
                                              : TrialPhase::kRampOut;
    const int done = std::clamp(static_cast<int>(std::floor(cycles - plan_.before - 0.1)), 0,
                                spec_.measure_cycles);
    if (done > so_far_.measured_cycles) so_far_ = measured_so_far(done);
    now.measured_cycles = so_far_.measured_cycles;
    now.displacement = so_far_.displacement;
    now.cost = so_far_.cost;
    now.energy_per_cycle = so_far_.energy_per_cycle;
    rig_.report(spec_, now);
  }

  TrialStanding measured_so_far(int cycles) const {
    TrialStanding m;
    m.measured_cycles = cycles;
    TrialSpec part = spec_;
    part.measure_cycles = cycles;
    std::vector<vision::TrackedFrame> frames = tracked_;
    std::stable_sort(
        frames.begin(), frames.end(),
        [](const vision::TrackedFrame& a, const vision::TrackedFrame& b) { return a.t < b.t; });
    TrialResult r;
    measure_trial(frames, t0_, part, 3.0 * host_.frame_interval, host_.body_length, model_fluid_,
                  r);
    if (r.valid) m.displacement = r.displacement, m.cost = r.cost;
    if (energy_known()) m.energy_per_cycle = work_ / metered_ * spec_.period_s;
    return m;
  }

  // Energy only where at least 90 % of the measured time had a power report.
  bool energy_known() const { return metered_ > 0 && unmetered_ <= 0.1 * (metered_ + unmetered_); }

  bool abort(TrialResult& r, const std::string& why, bool estop) {
    rig_.vent(estop, why);
    r.aborted = true;
    r.reason = why;
    return false;
  }

  // The plant's pose over the tracked window, as a frame that is always valid.
  void keep_truth(const RigTruth& truth) {
    if (truth.t < t0_ || truth.t >= plan_.tracked_end * spec_.period_s) return;
    if (!truth_track_.empty() && truth.t <= truth_track_.back().t) return;
    vision::TrackedFrame f;
    f.valid = true;
    f.t = truth.t;
    f.body.centre = {truth.pose.x(), truth.pose.y()};
    f.body.heading = truth.pose.theta();
    truth_track_.push_back(std::move(f));
  }

  bool take_frames(TrialResult& r) {
    std::vector<vision::TrackedFrame> frames = rig_.take_frames();
    if (!frames.empty() && heard_) heard_ = rig_.clock();
    // No frame at all, not even an untracked one: the camera or the tracker is gone, and the
    // lost-frame count below would never start.
    const double silence = std::max(1.0, spec_.max_lost_frames * host_.frame_interval);
    if (wanted_ && heard_ && rig_.clock() - *heard_ > silence) {
      char why[96];
      std::snprintf(why, sizeof why,
                    "tracking lost: no frame for %.1f s (is the camera or the tracker running?)",
                    rig_.clock() - *heard_);
      return abort(r, why, false);
    }
    for (auto& f : frames) {
      if (f.t < t0_ || f.t >= plan_.tracked_end * spec_.period_s) continue;
      tracked_.push_back(std::move(f));
      const vision::TrackedFrame& tf = tracked_.back();
      if (tf.valid) {
        lost_in_a_row_ = 0;
        r.trajectory.push_back({tf.t - t0_, tf.body.centre.x, tf.body.centre.y});
      } else if (++lost_in_a_row_ >= spec_.max_lost_frames) {
        return abort(r,
                     "tracking lost: " + std::to_string(lost_in_a_row_) +
                         " frames in a row without the body (" + tf.detail + ")",
                     false);
      }
    }
    return true;
  }

  TrialRig& rig_;
  const TrialSpec& spec_;
  const TrialHost& host_;
  const optimizer::FluidModel& model_fluid_;
  const Schedule plan_;
  const double t0_;  // the first measured cycle's start on the rig's clock
  double next_command_ = 0.0;
  std::vector<vision::TrackedFrame> tracked_;
  std::vector<vision::TrackedFrame> truth_track_;
  int lost_in_a_row_ = 0;
  std::optional<double> heard_;  // when a frame last came, once frames were wanted
  bool wanted_ = false;
  double work_ = 0.0, metered_ = 0.0, unmetered_ = 0.0, truth_work_ = 0.0, truth_metered_ = 0.0;
  std::vector<double> actuator_work_;
  TrialStanding so_far_;
};

}  // namespace

TrialResult run_trial(TrialRig& rig, const TrialSpec& spec, const TrialHost& host,
                      const optimizer::FluidModel& model_fluid) {
  TrialResult r;
  r.reason = rig.prepare();
  r.not_started = !r.reason.empty();
  if (r.not_started) return r;
  Sequence seq(rig, spec, host, model_fluid);
  while (seq.step(r)) {
  }
  if (r.aborted) return r;
  seq.finish(r, model_fluid);
  return r;
}

bool reached_wall(const std::string& reason) {
  return reason.rfind(kReachedWall, 0) == 0;
}

}  // namespace swimbench::bench
