#include "swimbench/bench/nodes/lcm_trial.hpp"

#include <algorithm>
#include <cmath>
#include <lcm/lcm-cpp.hpp>
#include <optional>
#include <stdexcept>
#include <swimbench_lcm/actuator_command_t.hpp>
#include <swimbench_lcm/actuator_status_t.hpp>
#include <swimbench_lcm/body_state_t.hpp>
#include <swimbench_lcm/estop_t.hpp>
#include <swimbench_lcm/plant_reset_t.hpp>
#include <swimbench_lcm/plant_truth_t.hpp>

#include "node_support.hpp"
#include "swimbench/bench/nodes/actuator_map.hpp"
#include "swimbench/bench/trial/trial_measurement.hpp"
#include "swimbench/drivers/can_transport.hpp"

namespace swimbench::bench {

namespace drv = swimbench::drivers;
namespace vis = swimbench::vision;

struct LcmTrialRunner::State {
  lcm::LCM lcm;
  node::Subscriptions subs;
  // What the nodes said last.
  std::optional<swimbench_lcm::actuator_status_t> status;
  std::uint64_t status_at = 0;  // monotonic
  std::optional<swimbench_lcm::plant_truth_t> truth;
  std::vector<swimbench_lcm::body_state_t> bodies;  // since the last clear
  int undecodable = 0;
  explicit State(const std::string& url) : lcm(url), subs(lcm.getUnderlyingLCM()) {}
  void pump(int timeout_ms) {
    lcm_handle_timeout(lcm.getUnderlyingLCM(), timeout_ms);
    while (lcm_handle_timeout(lcm.getUnderlyingLCM(), 0) > 0) {
    }
  }
};

LcmTrialRunner::LcmTrialRunner(LcmTrialSetup setup) : setup_(std::move(setup)) {
  state_ = std::make_unique<State>(setup_.lcm_url);
  if (!state_->lcm.good())
    throw std::runtime_error("LCM provider did not start (is there a multicast route?)");
  State* s = state_.get();
  auto bad = [s] { ++s->undecodable; };
  s->subs.add<swimbench_lcm::actuator_status_t>(
      "ACTUATOR_STATUS",
      [s](const swimbench_lcm::actuator_status_t& m) {
        s->status = m;
        s->status_at = drv::monotonic_now_us();
      },
      bad);
  s->subs.add<swimbench_lcm::plant_truth_t>(
      "PLANT_TRUTH", [s](const swimbench_lcm::plant_truth_t& m) { s->truth = m; }, bad);
  s->subs.add<swimbench_lcm::body_state_t>(
      "BODY_STATE", [s](const swimbench_lcm::body_state_t& m) { s->bodies.push_back(m); }, bad);
}

LcmTrialRunner::~LcmTrialRunner() = default;

namespace {

vis::TrackedFrame tracked_from(const swimbench_lcm::body_state_t& m, double t) {
  vis::TrackedFrame f;
  f.frame = m.frame;
  f.t = t;
  // A message whose arrays disagree with its count is not a frame to measure with.
  const bool consistent = m.points >= 3 && static_cast<int>(m.curvature.size()) == m.points &&
                          static_cast<int>(m.backbone_x.size()) == m.points &&
                          static_cast<int>(m.backbone_y.size()) == m.points &&
                          std::isfinite(m.centroid[0]) && std::isfinite(m.centroid[1]) &&
                          std::isfinite(m.heading);
  f.valid = m.valid && consistent;
  f.detail = m.valid && !consistent ? "BODY_STATE out of range" : m.reason;
  if (!f.valid) return f;
  f.body.centre = {m.centroid[0], m.centroid[1]};
  f.body.heading = m.heading;
  f.curvature = m.curvature;
  for (int i = 0; i < m.points; ++i) f.backbone.push_back({m.backbone_x[i], m.backbone_y[i]});
  return f;
}

}  // namespace

TrialResult LcmTrialRunner::run(const TrialSpec& spec, const optimizer::FluidModel& model_fluid) {
  State& s = *state_;
  TrialResult r;
  const int channels = static_cast<int>(setup_.plant.plant.actuator_shapes.size());
  const ActuatorMap map(setup_.plant.plant.actuator_shapes, std::vector<double>(channels, 1.0));
  const double period = spec.period_s, length = setup_.plant.plant.body_length;
  auto send = [&](const std::vector<double>& u, std::uint64_t now_rt) {
    swimbench_lcm::actuator_command_t c;
    c.utime = static_cast<std::int64_t>(now_rt);
    // Held for three command periods at most: a host that stops leaves the robot safe.
    c.expires_utime = static_cast<std::int64_t>(
        now_rt + static_cast<std::uint64_t>(3e6 / setup_.command_rate_hz));
    c.count = static_cast<std::int16_t>(channels);
    c.setpoint = u;
    s.lcm.publish("ACTUATOR_COMMAND", &c);
  };
  const std::vector<double> zero(static_cast<std::size_t>(channels), 0.0);

  // Put the robot back where it can swim.
  if (setup_.simulation) {
    swimbench_lcm::plant_reset_t m;
    m.utime = static_cast<std::int64_t>(drv::realtime_now_us());
    m.to_centre = true;
    m.pose[0] = m.pose[1] = m.pose[2] = 0.0;
    s.lcm.publish("PLANT_RESET", &m);
    const std::uint64_t until = drv::monotonic_now_us() + 300000;
    while (drv::monotonic_now_us() < until) s.pump(10);
  } else if (setup_.reposition && !s.bodies.empty()) {
    const auto& b = s.bodies.back();
    const Tank& k = setup_.plant.plant.tank;
    const double margin = setup_.plant.wall_margin + 0.5 * length;
    if (b.valid && (b.centroid[0] < k.x_min + margin || b.centroid[0] > k.x_max - margin ||
                    b.centroid[1] < k.y_min + margin || b.centroid[1] > k.y_max - margin))
      setup_.reposition("the robot is near a wall");
  }
  // The actuate node must be streaming to the robot.
  const std::uint64_t wait_until = drv::monotonic_now_us() + 5000000;
  while (!(s.status && s.status->client_state == "streaming" &&
           drv::monotonic_now_us() - s.status_at < 200000)) {
    if (drv::monotonic_now_us() > wait_until) {
      r.reason = "the actuate node is not streaming to the robot (" +
                 (s.status ? s.status->client_state : std::string("no ACTUATOR_STATUS")) + ")";
      return r;
    }
    s.pump(20);
  }

  const double before = spec.ramp_cycles + spec.settle_cycles;
  const double measured_end = before + spec.measure_cycles, tracked_end = measured_end + 0.1;
  const double total = measured_end + spec.ramp_out_cycles;
  const std::uint64_t start_rt = drv::realtime_now_us();
  const std::uint64_t start_mono = drv::monotonic_now_us();
  const double measure_t0 = before * period;  // on the plan's clock: seconds since start_rt
  s.bodies.clear();
  std::vector<vis::TrackedFrame> tracked;
  std::vector<optimizer::SE2> boundaries;
  int lost_in_a_row = 0;
  std::uint64_t next_command = start_mono;
  const std::uint64_t step_us = static_cast<std::uint64_t>(1e6 / setup_.command_rate_hz);
  auto abort = [&](const std::string& why, bool estop) {
    if (estop) {
      swimbench_lcm::estop_t e;
      e.utime = static_cast<std::int64_t>(drv::realtime_now_us());
      e.source = "swimbench run";
      e.reason = why;
      s.lcm.publish("ESTOP", &e);
    } else {
      send(zero, drv::realtime_now_us());
    }
    r.aborted = true;
    r.reason = why;
    return r;
  };
  for (;;) {
    const std::uint64_t now_mono = drv::monotonic_now_us();
    const double t = static_cast<double>(now_mono - start_mono) * 1e-6;
    const double cycles = t / period;
    if (cycles >= total) break;
    if (spec.abort_requested) {
      const std::string why = spec.abort_requested();
      if (!why.empty()) return abort(why, true);
    }
    if (now_mono >= next_command) {
      next_command += step_us;
      double ramp = spec.ramp_cycles > 0 ? std::min(1.0, cycles / spec.ramp_cycles) : 1.0;
      if (cycles > measured_end && spec.ramp_out_cycles > 0)
        ramp *= std::max(0.0, 1.0 - (cycles - measured_end) / spec.ramp_out_cycles);
      send(map.setpoints(spec.modes, ramp * spec.gait.shape(std::fmod(cycles, 1.0))),
           start_rt + static_cast<std::uint64_t>(t * 1e6));
    }
    s.pump(1);
    if (!s.status || drv::monotonic_now_us() - s.status_at > 500000)
      return abort("lost heartbeat: no ACTUATOR_STATUS from the actuate node for 0.5 s", true);
    if (s.status->client_state != "streaming")
      return abort("actuator fault or lost heartbeat: the client left streaming (" +
                       s.status->client_state + ", " + s.status->fault + ")",
                   true);
    if (setup_.simulation && s.truth) {
      const double tt =
          static_cast<double>(s.truth->utime - static_cast<std::int64_t>(start_rt)) * 1e-6;
      if (tt >= measure_t0 + static_cast<double>(boundaries.size()) * period &&
          static_cast<int>(boundaries.size()) <= spec.measure_cycles)
        boundaries.push_back({s.truth->pose[0], s.truth->pose[1], s.truth->pose[2]});
      if (s.truth->wall_clearance < 0.5 * setup_.plant.wall_margin)
        return abort("the body reached the wall", false);
    }
    for (const auto& b : s.bodies) {
      const double tf = static_cast<double>(b.utime - static_cast<std::int64_t>(start_rt)) * 1e-6;
      if (tf < measure_t0 || tf >= tracked_end * period) continue;
      tracked.push_back(tracked_from(b, tf));
      if (tracked.back().valid) {
        lost_in_a_row = 0;
        r.trajectory.push_back({tf - measure_t0, b.centroid[0], b.centroid[1]});
      } else if (++lost_in_a_row >= spec.max_lost_frames) {
        return abort("tracking lost: " + std::to_string(lost_in_a_row) +
                         " frames in a row without the body (" + tracked.back().detail + ")",
                     false);
      }
    }
    s.bodies.clear();
  }
  send(zero, drv::realtime_now_us());
  double truth = 0.0;
  for (std::size_t k = 1; k < boundaries.size(); ++k)
    truth += (boundaries[k - 1].inverse() * boundaries[k]).x();
  r.truth_displacement = boundaries.size() > 1
                             ? truth / length / static_cast<double>(boundaries.size() - 1)
                             : std::nan("");
  std::sort(tracked.begin(), tracked.end(),
            [](const vis::TrackedFrame& a, const vis::TrackedFrame& b) { return a.t < b.t; });
  measure_trial(tracked, measure_t0, spec, 3.0 / setup_.plant.camera.fps, length, model_fluid, r);
  return r;
}

}  // namespace swimbench::bench
