#include "monitor_listener.hpp"

#include <swimbench_lcm/actuator_status_t.hpp>
#include <swimbench_lcm/body_state_t.hpp>
#include <swimbench_lcm/estop_t.hpp>
#include <swimbench_lcm/gait_plan_t.hpp>
#include <swimbench_lcm/node_status_t.hpp>
#include <swimbench_lcm/trial_progress_t.hpp>
#include <swimbench_lcm/trial_result_t.hpp>

#include <cmath>
#include <cstdio>

#include "estop_message.hpp"
#include "lcm_states.hpp"
#include "node_support.hpp"
#include "swimbench/bench/nodes/channel_prefix.hpp"
#include "swimbench/bench/nodes/lcm_frame_source.hpp"

namespace swimbench::bench::monitor {
namespace {

namespace lt = swimbench_lcm;

void take(RigState& s, const lt::node_status_t& m) {
  NodeSeen& n = s.nodes[m.node.empty() ? "(unnamed)" : m.node];
  n = {m.state, m.detail, m.utime, m.messages_in, m.messages_rejected, m.resident_bytes};
}

void take(RigState& s, const lt::actuator_status_t& m) {
  ActuatorsSeen& a = s.actuators;
  a = {m.utime,
       m.plan_id,
       m.magnitude_clamps,
       m.slew_clamps,
       client_state_name(m.client_state),
       fault_name(m.fault),
       node_state_name(m.node_state),
       vent_reason_name(m.vent_reason),
       m.commander,
       m.sent,
       m.measured};
}

void take(RigState& s, const lt::body_state_t& m) {
  s.body = {m.utime, m.frame, m.valid != 0, m.reason, m.backbone_x, m.backbone_y, m.curvature};
  if (!s.body.valid || m.backbone_x.size() != m.backbone_y.size()) return;
  double length = 0.0;
  for (std::size_t k = 1; k < m.backbone_x.size(); ++k)
    length +=
        std::hypot(m.backbone_x[k] - m.backbone_x[k - 1], m.backbone_y[k] - m.backbone_y[k - 1]);
  // A forged midline's length is no body's: kept only when it is a plausible one.
  if (std::isfinite(length) && length > 1e-3 && length < 100.0) s.body_length_m = length;
}

std::string describe(const lt::gait_plan_t& m) {
  return "plan " + std::to_string(m.plan_id) + " from " + m.source + ": period " +
         std::to_string(m.period_s) + " s, " +
         (m.cycles > 0 ? std::to_string(m.cycles) + " cycles" : "until replaced");
}

// The operator's line of a trial's outcome; the numbers as sent (a forged message's NaN or
// huge value shows as such, it is never acted on).
std::string describe(const lt::trial_result_t& m) {
  char b[160];
  if (m.valid)
    std::snprintf(b, sizeof b, ": efficiency %.4g, best %.4g, %.0f s left", m.efficiency, m.best,
                  m.seconds_left);
  else
    std::snprintf(b, sizeof b, ": invalid, best %.4g, %.0f s left", m.best, m.seconds_left);
  return "trial " + std::to_string(m.trial) + " of " + std::to_string(m.budget) + " (" +
         m.kind.substr(0, 40) + ")" + b + (m.valid ? "" : " (" + m.reason.substr(0, 200) + ")") +
         (m.stored ? ", from the store" : "");
}

// The running trial's line: where it stands and what its complete measured cycles measure.
std::string describe(const lt::trial_progress_t& m) {
  char b[240];
  static const char* const phases[] = {"ramp-in", "settle", "measure", "ramp-out"};
  const bool known =
      m.phase >= lt::trial_progress_t::RAMP_IN && m.phase <= lt::trial_progress_t::RAMP_OUT;
  std::snprintf(b, sizeof b, "): %s, cycle %.1f of %.0f, %.1f s",
                known ? phases[m.phase] : "phase unknown", m.cycle, m.cycles, m.elapsed_s);
  std::string line = "trial " + std::to_string(m.trial) + " of " + std::to_string(m.budget) + " (" +
                     m.kind.substr(0, 40) + b;
  if (m.measured_cycles > 0 && std::isfinite(m.displacement)) {
    std::snprintf(b, sizeof b, "; %d measured cycle%s so far: %.4g L/cycle, efficiency %.4g",
                  m.measured_cycles, m.measured_cycles == 1 ? "" : "s", m.displacement,
                  m.displacement / m.cost);
    line += b;
    if (std::isfinite(m.energy_per_cycle)) {
      std::snprintf(b, sizeof b, " (geometric), %.4g L/J", m.displacement / m.energy_per_cycle);
      line += b;
    }
  }
  return line;
}

}  // namespace

RigListener::RigListener(const std::string& url, RigState& state) : state_(state) {
  lcm_ = lcm_create(url.empty() ? nullptr : url.c_str());
  if (lcm_ == nullptr)
    throw vision::FrameSourceError("LCM provider did not start (is there a multicast route?)");
  camera_ = open_lcm_frame_source(
      "lcm:CAMERA", url, "CAMERA", [this] { return quit_.load(); }, nullptr);
  status_thread_ = std::thread([this] { status_loop(); });
  camera_thread_ = std::thread([this] { camera_loop(); });
}

RigListener::~RigListener() {
  quit_ = true;
  status_thread_.join();
  camera_thread_.join();
  camera_.reset();
  lcm_destroy(lcm_);
}

bool RigListener::publish_estop(const std::string& source, const std::string& reason) {
  return node::publish_estop(lcm_, source, reason);
}

void RigListener::status_loop() {
  node::Subscriptions subs(lcm_);
  const auto undecodable = [this] {
    std::lock_guard<std::mutex> lock(state_.mutex);
    ++state_.undecodable;
  };
  const auto keep = [this](const auto& m) {
    std::lock_guard<std::mutex> lock(state_.mutex);
    take(state_, m);
  };
  const std::string nodes = node::channel("NODE_STATUS"), act = node::channel("ACTUATOR_STATUS"),
                    body = node::channel("BODY_STATE"), plan = node::channel("GAIT_PLAN"),
                    trial = node::channel("TRIAL_RESULT"), estop = node::channel("ESTOP"),
                    running = node::channel("TRIAL_PROGRESS");
  subs.add<lt::node_status_t>(nodes.c_str(), keep, undecodable);
  subs.add<lt::actuator_status_t>(act.c_str(), keep, undecodable);
  subs.add<lt::body_state_t>(body.c_str(), keep, undecodable);
  subs.add<lt::gait_plan_t>(
      plan.c_str(),
      [this](const lt::gait_plan_t& m) {
        std::lock_guard<std::mutex> lock(state_.mutex);
        state_.plan = describe(m);
      },
      undecodable);
  subs.add<lt::trial_result_t>(
      trial.c_str(),
      [this](const lt::trial_result_t& m) {
        std::lock_guard<std::mutex> lock(state_.mutex);
        state_.last_trial = describe(m);
      },
      undecodable);
  subs.add<lt::trial_progress_t>(
      running.c_str(),
      [this](const lt::trial_progress_t& m) {
        std::lock_guard<std::mutex> lock(state_.mutex);
        state_.running_trial = describe(m);
        state_.running_utime = m.utime;
      },
      undecodable);
  subs.add<lt::estop_t>(
      estop.c_str(),
      [this](const lt::estop_t& m) {
        std::lock_guard<std::mutex> lock(state_.mutex);
        state_.last_estop = "from " + m.source + ": " + m.reason;
      },
      [this] {
        std::lock_guard<std::mutex> lock(state_.mutex);
        state_.last_estop = "an undecodable ESTOP (taken as an e-stop by the nodes)";
      });
  while (!quit_) lcm_handle_timeout(lcm_, 100);
}

void RigListener::camera_loop() {
  while (auto f = camera_->next()) {
    std::lock_guard<std::mutex> lock(state_.mutex);
    ++state_.frames;
    state_.frames_lost = camera_->lost_frames();
    if (f->image.empty()) continue;
    state_.frame = f->image;
    state_.frame_number = f->index;
    state_.frame_utime = f->utime;
    state_.frame_arrived.notify_all();
  }
}

}  // namespace swimbench::bench::monitor
