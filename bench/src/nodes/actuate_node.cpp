// `swimbench actuate --can URL --config FILE`: runs gait plans on the robot. It turns the plan's
// curvature field into actuator setpoints through the robot's actuator map, streams them with the
// CAN driver's ActuatorClient (heartbeat, supervision, envelope, recovery), takes direct
// ACTUATOR_COMMANDs that expire, and publishes ACTUATOR_STATUS (20 Hz) and NODE_STATUS (1 Hz).
// Without a live plan or command it sends the safe value; SIGINT/SIGTERM disable the node and stop.

#include <atomic>
#include <cmath>
#include <csignal>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <optional>
#include <swimbench_lcm/actuator_command_t.hpp>
#include <swimbench_lcm/actuator_status_t.hpp>
#include <swimbench_lcm/estop_t.hpp>
#include <swimbench_lcm/node_status_t.hpp>

#include <unistd.h>
#include "../plant/yaml_reader.hpp"
#include "actuator_command_message.hpp"
#include "gait_plan_message.hpp"
#include "lcm_states.hpp"
#include "node_support.hpp"
#include "realtime_scheduling.hpp"
#include "swimbench/bench/nodes/actuate_node.hpp"
#include "swimbench/bench/nodes/channel_prefix.hpp"
#include "swimbench/bench/nodes/node_log.hpp"
#include "swimbench/bench/plant/actuate_config.hpp"
#include "swimbench/bench/plant/actuator_map.hpp"
#include "swimbench/drivers/actuator_client.hpp"
#include "swimbench/drivers/can_transport.hpp"
#include "swimbench/drivers/control_loops.hpp"
#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::bench {
namespace {

namespace drv = swimbench::drivers;

class Actuate {
 public:
  Actuate(const ActuateConfig& c) : config_(c), client_(c.client), map_(c.shapes, c.gains) {}

  // One commander at a time: a source holds the node while its plan runs or its direct command
  // is live, and for one second after its last message; meanwhile others are refused, counted.
  bool admit(const std::string& given, const char* channel) {
    const std::string source = given.empty() ? "(unnamed)" : given;
    const std::uint64_t now = drv::monotonic_now_us();
    if (!commander_.empty() && source != commander_ && now < held_until_us_) {
      ++refused_other_source_;
      last_rejection_ = std::string(channel) + " refused: the node follows " + commander_;
      return false;
    }
    commander_ = source;
    held_until_us_ = now + 1000000;
    return true;
  }
  void hold_until(std::uint64_t t) { held_until_us_ = std::max(held_until_us_, t); }

  void on_plan(const swimbench_lcm::gait_plan_t& message) {
    const swimbench_lcm::gait_plan_t* m = &message;
    ++messages_in_;
    GaitPlan p;
    const std::string why = from_message(*m, p);
    if (!why.empty()) {
      ++rejected_;
      last_rejection_ = "GAIT_PLAN refused: " + why;
      return;
    }
    if (!admit(m->source, "GAIT_PLAN")) return;
    node::info() << "swimbench actuate: GAIT_PLAN " << p.id << " from " << commander_ << ": period "
                 << p.period_s << " s, "
                 << (p.cycles > 0 ? std::to_string(p.cycles) + " cycles" : "until replaced");
    plan_ = std::move(p);
    plan_start_us_ = drv::monotonic_now_us();
    if (plan_->cycles > 0)
      hold_until(plan_start_us_ +
                 static_cast<std::uint64_t>(plan_->cycles * plan_->period_s * 1e6));
    else
      hold_until(~std::uint64_t{0} / 2);  // until replaced: the plan's source keeps the node
  }

  void on_command(const swimbench_lcm::actuator_command_t& message) {
    const swimbench_lcm::actuator_command_t* m = &message;
    ++messages_in_;
    const std::int64_t now = static_cast<std::int64_t>(drv::realtime_now_us());
    const std::string why = command_refusal(*m, config_.client.protocol.channels, now);
    if (!why.empty()) {
      ++rejected_;
      last_rejection_ = "ACTUATOR_COMMAND refused: " + why;
      return;
    }
    if (!admit(m->source, "ACTUATOR_COMMAND")) return;
    direct_ = m->setpoint;
    direct_until_us_ = drv::monotonic_now_us() +
                       std::min<std::uint64_t>(config_.command_timeout_us,
                                               static_cast<std::uint64_t>(m->expires_utime - now));
    hold_until(direct_until_us_ + 1000000);
  }

  // The client's state and fault as they change (streaming, a bus-off, a lost node, vented),
  // so that the log says when, not only the status messages. At most 10 changes a second: a
  // flapping bus must not fill the disk; the state it settles in is logged within a second.
  void log_state_change(std::uint64_t now) {
    const drv::ClientState state = client_.state();
    const drv::FaultCause fault = client_.health(now).fault;
    if (logged_ && state == logged_state_ && fault == logged_fault_) return;
    if (now / 1000000 != log_second_) {
      log_second_ = now / 1000000;
      logged_this_second_ = 0;
    }
    if (logged_this_second_ >= 10) {
      ++unlogged_changes_;
      return;
    }
    ++logged_this_second_;
    logged_ = true;
    logged_state_ = state;
    logged_fault_ = fault;
    const bool faulted = fault != drv::FaultCause::kNone;
    node::LogLine line(faulted ? node::LogLevel::warn : node::LogLevel::info);
    line << "swimbench actuate: client " << drv::describe(state);
    if (faulted) line << " (" << drv::describe(fault) << ")";
    if (unlogged_changes_ > 0) line << "; " << unlogged_changes_ << " changes before it not logged";
    unlogged_changes_ = 0;
  }

  void on_undecodable(const char* channel) {
    ++messages_in_;
    ++rejected_;
    last_rejection_ = std::string(channel) + " refused: not decodable as its type";
  }

  swimbench_lcm::actuator_status_t actuator_status(std::uint64_t now) const {
    const drv::ClientHealth h = client_.health(now);
    swimbench_lcm::actuator_status_t s;
    s.utime = static_cast<std::int64_t>(drv::realtime_now_us());
    s.plan_id = plan_ ? plan_->id : -1;
    s.client_state = lcm_client_state(client_.state());
    s.fault = lcm_fault(h.fault);
    s.node_state = lcm_node_state(h.node_state);
    s.vent_reason = lcm_vent_reason(h.node_reason);
    s.node_heartbeat_lost = h.node_heartbeat_lost;
    s.status_stale = h.status_stale;
    s.count = static_cast<std::int16_t>(config_.client.protocol.channels);
    for (int c = 0; c < s.count; ++c) {
      s.sent.push_back(client_.last_sent(static_cast<unsigned>(c)));
      s.measured.push_back(client_.measured(static_cast<unsigned>(c)));
      s.power.push_back(client_.power(static_cast<unsigned>(c)));
    }
    s.magnitude_clamps = static_cast<std::int64_t>(client_.envelope_counters().magnitude_clamps);
    s.slew_clamps = static_cast<std::int64_t>(client_.envelope_counters().slew_clamps);
    s.tx_dropped = static_cast<std::int64_t>(client_.counters().tx_dropped);
    s.commands_rejected = rejected_;
    s.commander = commander_;
    s.commands_refused_other_source = refused_other_source_;
    return s;
  }

  swimbench_lcm::node_status_t node_status() const {
    swimbench_lcm::node_status_t s;
    s.utime = static_cast<std::int64_t>(drv::realtime_now_us());
    s.node = "actuate";
    s.state = drv::describe(client_.state());
    s.detail = last_rejection_;
    s.messages_in = messages_in_;
    s.messages_rejected = rejected_;
    s.resident_bytes = node::resident_bytes();
    return s;
  }

  // What to ask for now: a live direct command, else the plan at its phase, else the safe value.
  std::vector<double> targets(std::uint64_t now) {
    const unsigned n = config_.client.protocol.channels;
    if (!direct_.empty() && now < direct_until_us_) return direct_;
    direct_.clear();
    if (plan_) {
      const double elapsed = static_cast<double>(now - plan_start_us_) * 1e-6;
      if (plan_->cycles > 0 && elapsed >= plan_->cycles * plan_->period_s) {
        plan_.reset();
      } else {
        const double phase = std::fmod(elapsed / plan_->period_s, 1.0);
        return map_.setpoints(plan_->modes, plan_->gait.shape(phase));
      }
    }
    return std::vector<double>(n, 0.0);
  }

  ActuateConfig config_;
  drv::ActuatorClient client_;
  ActuatorMap map_;
  std::optional<GaitPlan> plan_;
  std::uint64_t plan_start_us_ = 0;
  std::vector<double> direct_;
  std::uint64_t direct_until_us_ = 0;
  std::int64_t messages_in_ = 0, rejected_ = 0, refused_other_source_ = 0;
  std::string commander_;
  std::uint64_t held_until_us_ = 0;
  std::string last_rejection_;
  bool logged_ = false;
  drv::ClientState logged_state_ = drv::ClientState::kWaitingForNode;
  drv::FaultCause logged_fault_ = drv::FaultCause::kNone;
  std::uint64_t log_second_ = 0;
  int logged_this_second_ = 0;
  long unlogged_changes_ = 0;
};

// Asked for and refused, the node does not start: a loop the lab believes real-time is not
// quietly left to the normal scheduler.
bool control_loop_in_realtime(int priority) {
  const node::RealtimeResult rt = node::enter_realtime(priority);
  if (!rt.scheduled) {
    node::error() << "swimbench actuate: " << rt.problem << "\n";
    return false;
  }
  if (!rt.problem.empty()) node::warn() << "swimbench actuate: " << rt.problem << "\n";
  node::info() << "swimbench actuate: control loop under SCHED_FIFO at priority " << priority
               << "\n";
  return true;
}

}  // namespace

int run_actuate(const ActuateOptions& o) {
  Actuate a(read_actuate_config(o.config));
  if (const std::string bad = a.config_.client.envelope.validate(); !bad.empty()) {
    node::error() << "swimbench actuate: " << o.config << ": envelope: " << bad << "\n";
    return 2;
  }
  auto transport = drv::open_transport(o.can);
  transport->set_filters(drv::node_filters(a.config_.client.protocol.node_id));
  lcm::LCM lcm(o.lcm_url);
  if (!lcm.good()) {
    node::error()
        << "swimbench actuate: LCM provider did not start (is there a multicast route?)\n";
    return 1;
  }
  node::Subscriptions subscriptions(lcm.getUnderlyingLCM());
  subscriptions.add<swimbench_lcm::gait_plan_t>(
      node::channel("GAIT_PLAN").c_str(),
      [&a](const swimbench_lcm::gait_plan_t& m) { a.on_plan(m); },
      [&a] { a.on_undecodable("GAIT_PLAN"); });
  subscriptions.add<swimbench_lcm::actuator_command_t>(
      node::channel("ACTUATOR_COMMAND").c_str(),
      [&a](const swimbench_lcm::actuator_command_t& m) { a.on_command(m); },
      [&a] { a.on_undecodable("ACTUATOR_COMMAND"); });
  // ESTOP vents at once, before anything else this loop does; only a restart of the node (and
  // of the robot's controller, by NMT reset) brings the actuators back.
  bool estop_asked = false;
  std::string estop_why;
  subscriptions.add<swimbench_lcm::estop_t>(
      node::channel("ESTOP").c_str(),
      [&](const swimbench_lcm::estop_t& m) {
        estop_asked = true;
        estop_why = "e-stop from " + m.source + (m.reason.empty() ? "" : ": " + m.reason);
      },
      [&] {
        estop_asked = true;
        estop_why = "e-stop (an undecodable message on ESTOP)";
      });
  bool estopped = false;
  node::prepare_process();
  if (o.realtime_priority > 0 && !control_loop_in_realtime(o.realtime_priority)) return 1;
  const std::uint64_t start = drv::monotonic_now_us();
  std::uint64_t next_status = start, next_node_status = start;
  a.client_.enable(start);
  std::vector<drv::ReceivedFrame> rx;
  drv::LatenessStats lateness;  // each tick's start minus its schedule, printed at the end
  while (!node::stop_flag()) {
    std::uint64_t now = drv::monotonic_now_us();
    if (o.seconds > 0 && now - start >= static_cast<std::uint64_t>(o.seconds * 1e6)) break;
    const std::uint64_t deadline = std::min(a.client_.next_tick_us(), next_status);
    if (now < deadline) {
      if (node::wait_until({transport->fd(), lcm.getFileno()}, deadline)[1]) lcm.handleTimeout(0);
      now = drv::monotonic_now_us();
    }
    if (estop_asked && !estopped) {
      estopped = true;
      a.client_.estop(now, *transport);
      a.last_rejection_ = estop_why;
      node::warn() << "swimbench actuate: " << estop_why << "; actuators vented\n";
    }
    rx.clear();
    if (!transport->receive(rx, 0)) break;
    for (const auto& r : rx) a.client_.on_frame(r.frame, now);
    if (now >= a.client_.next_tick_us()) {
      if (a.client_.next_tick_us() != 0) lateness.record(now - a.client_.next_tick_us());
      const std::vector<double> t = a.targets(now);
      a.client_.set_targets(t.data(), static_cast<unsigned>(t.size()), now);
      a.client_.tick(now, *transport);
    }
    a.log_state_change(now);
    if (now >= next_status) {
      next_status += 50000;
      const auto s = a.actuator_status(now);
      lcm.publish(node::channel("ACTUATOR_STATUS"), &s);
    }
    if (now >= next_node_status) {
      next_node_status += 1000000;
      const auto s = a.node_status();
      lcm.publish(node::channel("NODE_STATUS"), &s);
    }
  }
  a.client_.disable(drv::monotonic_now_us(), *transport);  // leave the robot vented
  node::info() << "swimbench actuate: stopped (" << a.rejected_ << " messages refused)\n";
  if (lateness.ticks() > 0) node::info() << "tick lateness: " << lateness.summary() << "\n";
  return 0;
}

int run_plan(const PlanOptions& o) {
  const optimizer::GaitFile f = optimizer::read_gait_file(o.file);
  GaitPlan p;
  p.id = o.id;
  p.period_s = o.period;
  p.cycles = o.cycles;
  p.modes = f.modes;
  p.gait = f.make_gait();
  lcm::LCM lcm(o.lcm_url);
  if (!lcm.good()) {
    std::cerr << "swimbench plan: LCM provider did not start\n";
    return 1;
  }
  swimbench_lcm::gait_plan_t m = to_message(p, static_cast<std::int64_t>(drv::realtime_now_us()));
  m.source = "swimbench plan " + std::to_string(::getpid());
  lcm.publish(node::channel("GAIT_PLAN"), &m);
  std::cout << "GAIT_PLAN " << o.id << " published: " << f.modes.size() << " modes, period "
            << o.period << " s, "
            << (o.cycles == 0 ? std::string("until replaced")
                              : std::to_string(o.cycles) + " cycles")
            << "\n";
  return 0;
}

}  // namespace swimbench::bench
