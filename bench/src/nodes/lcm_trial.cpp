#include "swimbench/bench/nodes/lcm_trial.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <lcm/lcm-cpp.hpp>
#include <optional>
#include <stdexcept>
#include <swimbench_lcm/actuator_command_t.hpp>
#include <swimbench_lcm/actuator_status_t.hpp>
#include <swimbench_lcm/body_state_t.hpp>
#include <swimbench_lcm/plant_reset_t.hpp>
#include <swimbench_lcm/plant_truth_t.hpp>
#include <swimbench_lcm/trial_progress_t.hpp>
#include <swimbench_lcm/trial_result_t.hpp>

#include "body_state_message.hpp"
#include "estop_message.hpp"
#include "lcm_states.hpp"
#include "node_support.hpp"
#include "swimbench/bench/nodes/channel_prefix.hpp"
#include "swimbench/bench/plant/actuator_map.hpp"
#include "swimbench/bench/trial/trial_sequencer.hpp"
#include "swimbench/drivers/actuator_client.hpp"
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
  std::uint64_t body_at = 0;                        // monotonic, the last BODY_STATE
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
      node::channel("ACTUATOR_STATUS").c_str(),
      [s](const swimbench_lcm::actuator_status_t& m) {
        s->status = m;
        s->status_at = drv::monotonic_now_us();
      },
      bad);
  s->subs.add<swimbench_lcm::plant_truth_t>(
      node::channel("PLANT_TRUTH").c_str(),
      [s](const swimbench_lcm::plant_truth_t& m) { s->truth = m; }, bad);
  s->subs.add<swimbench_lcm::body_state_t>(
      node::channel("BODY_STATE").c_str(),
      [s](const swimbench_lcm::body_state_t& m) {
        s->bodies.push_back(m);
        s->body_at = drv::monotonic_now_us();
      },
      bad);
}

LcmTrialRunner::~LcmTrialRunner() = default;

namespace {

// ACTUATOR_STATUS.client_state of a client that streams setpoints.
constexpr std::int8_t kStreaming = swimbench_lcm::actuator_status_t::CLIENT_STATE_STREAMING;

static_assert(
    static_cast<int>(TrialPhase::kRampIn) == swimbench_lcm::trial_progress_t::RAMP_IN &&
        static_cast<int>(TrialPhase::kSettle) == swimbench_lcm::trial_progress_t::SETTLE &&
        static_cast<int>(TrialPhase::kMeasure) == swimbench_lcm::trial_progress_t::MEASURE &&
        static_cast<int>(TrialPhase::kRampOut) == swimbench_lcm::trial_progress_t::RAMP_OUT,
    "TRIAL_PROGRESS's phase constants follow the sequence's phases");

// The adapter of the trial sequence over LCM, in real time: setpoints go out as
// ACTUATOR_COMMANDs, the body comes back as BODY_STATE, the supervisor reads ACTUATOR_STATUS and
// (simulation only) PLANT_TRUTH. Its clock is the monotonic one from the moment it was ready;
// messages carry real time, converted with the real time at that moment.
class LcmRig : public TrialRig {
 public:
  LcmRig(LcmTrialSetup& setup, LcmTrialRunner::State& s) : setup_(setup), s_(s) {}

  std::string prepare() override {
    if (setup_.simulation) {
      swimbench_lcm::plant_reset_t m;
      m.utime = static_cast<std::int64_t>(drv::realtime_now_us());
      m.to_centre = true;
      m.pose[0] = m.pose[1] = m.pose[2] = 0.0;
      s_.lcm.publish(node::channel("PLANT_RESET"), &m);
      const std::uint64_t until = drv::monotonic_now_us() + 300000;
      while (drv::monotonic_now_us() < until) s_.pump(10);
    } else if (setup_.reposition && !s_.bodies.empty()) {
      reposition_if_near_a_wall(s_.bodies.back());
    }
    const std::uint64_t wait_until = drv::monotonic_now_us() + 5000000;
    while (!(s_.status && s_.status->client_state == kStreaming &&
             drv::monotonic_now_us() - s_.status_at < 200000)) {
      if (drv::monotonic_now_us() > wait_until) {
        // A status that says streaming but is old is a node that went silent.
        const bool silent = !s_.status || s_.status->client_state == kStreaming;
        return "the actuate node is not streaming to the robot (" +
               (silent ? std::string("no recent ACTUATOR_STATUS")
                       : client_state_name(s_.status->client_state)) +
               ")";
      }
      s_.pump(20);
    }
    start_rt_ = drv::realtime_now_us();
    start_mono_ = drv::monotonic_now_us();
    if (const std::string who = other_commander(); !who.empty())
      return "another commander holds the robot (" + who + "); the trial did not start";
    // A tracker that is gone would leave the trial blind; one that publishes untracked frames
    // is there (the trial's lost-frame rule judges those).
    const std::uint64_t tracker_until = drv::monotonic_now_us() + 5000000;
    while (drv::monotonic_now_us() - s_.body_at > 500000) {
      if (drv::monotonic_now_us() > tracker_until)
        return "the tracker is silent: no BODY_STATE for 0.5 s (is the camera or the tracker "
               "running?)";
      s_.pump(20);
    }
    refused_at_start_ = s_.status ? s_.status->commands_refused_other_source : 0;
    start_rt_ = drv::realtime_now_us();
    start_mono_ = drv::monotonic_now_us();
    s_.bodies.clear();
    s_.truth.reset();
    return "";
  }
  double clock() const override {
    return static_cast<double>(drv::monotonic_now_us() - start_mono_) * 1e-6;
  }
  void run_until(double t) override {
    do s_.pump(1);
    while (clock() < t);
  }
  double command_period() const override { return 1.0 / setup_.command_rate_hz; }
  void send(const std::vector<double>& u) override {
    const std::uint64_t now_rt = start_rt_ + static_cast<std::uint64_t>(clock() * 1e6);
    swimbench_lcm::actuator_command_t c;
    c.utime = static_cast<std::int64_t>(now_rt);
    // Held for three command periods at most: a host that stops leaves the robot safe.
    c.expires_utime = static_cast<std::int64_t>(
        now_rt + static_cast<std::uint64_t>(3e6 / setup_.command_rate_hz));
    c.count = static_cast<std::int16_t>(u.size());
    c.source = source_;
    c.setpoint = u;
    s_.lcm.publish(node::channel("ACTUATOR_COMMAND"), &c);
  }
  std::string actuator_problem() override {
    // Another program holds the robot (a plan still running, say): not this trial's motion.
    if (s_.status && !s_.status->commander.empty() && s_.status->commander != source_ &&
        s_.status->commands_refused_other_source > refused_at_start_)
      return "another commander holds the robot (" + s_.status->commander + ")";
    if (!s_.status || drv::monotonic_now_us() - s_.status_at > 500000)
      return "lost heartbeat: no ACTUATOR_STATUS from the actuate node for 0.5 s";
    if (s_.status->client_state != kStreaming)
      return "actuator fault or lost heartbeat: the client left streaming (" +
             client_state_name(s_.status->client_state) + ", " + fault_name(s_.status->fault) + ")";
    return "";
  }
  void want_frames(bool) override {}
  std::vector<vis::TrackedFrame> take_frames() override {
    std::vector<vis::TrackedFrame> out;
    for (const auto& b : s_.bodies) out.push_back(tracked_frame(b, since_start(b.utime)));
    s_.bodies.clear();
    return out;
  }
  std::optional<RigTruth> truth() override {
    if (!setup_.simulation || !s_.truth) return std::nullopt;
    const auto& m = *s_.truth;
    return RigTruth{since_start(m.utime), optimizer::SE2(m.pose[0], m.pose[1], m.pose[2]),
                    m.wall_clearance, m.actuator_power};
  }
  std::vector<double> actuator_power() override {
    const std::size_t n = setup_.plant.plant.actuator_shapes.size();
    if (!s_.status || s_.status->power.size() != n) return std::vector<double>(n, std::nan(""));
    return s_.status->power;
  }
  void vent(bool estop, const std::string& why) override {
    if (!estop) {
      send(std::vector<double>(static_cast<std::size_t>(setup_.plant.plant.actuator_shapes.size()),
                               0.0));
      return;
    }
    node::publish_estop(s_.lcm.getUnderlyingLCM(), "swimbench run", why);
  }
  // TRIAL_PROGRESS four times a second, and at once when a measured cycle completes.
  void report(const TrialSpec& spec, const TrialStanding& now) override {
    const std::uint64_t t = drv::monotonic_now_us();
    if (t < next_progress_ && now.measured_cycles == progress_cycles_) return;
    next_progress_ = t + 250000;
    progress_cycles_ = now.measured_cycles;
    swimbench_lcm::trial_progress_t m;
    m.utime = static_cast<std::int64_t>(drv::realtime_now_us());
    m.source = source_;
    m.trial = spec.trial;
    m.budget = spec.budget;
    m.kind = spec.kind;
    m.phase = static_cast<std::int8_t>(now.phase);  // the type's constants, in the same order
    m.cycle = now.cycle;
    m.cycles = now.cycles;
    m.elapsed_s = now.elapsed_s;
    m.measured_cycles = now.measured_cycles;
    m.displacement = now.displacement;
    m.cost = now.cost;
    m.energy_per_cycle = now.energy_per_cycle;
    s_.lcm.publish(node::channel("TRIAL_PROGRESS"), &m);
  }

 private:
  // Safe setpoints from this trial's source, then the node's word on whom it follows. A
  // commander that is gone (a run killed a moment ago) holds the node for at most 1.5 s after its
  // last command (expiry and the node's hold), so the trial waits that long for it to lapse; one
  // that still drives the robot (a plan running) keeps it, and the trial does not start.
  std::string other_commander() {
    const std::uint64_t first = drv::monotonic_now_us();
    for (;;) {
      send(std::vector<double>(setup_.plant.plant.actuator_shapes.size(), 0.0));
      const std::uint64_t sent = drv::monotonic_now_us();
      while (drv::monotonic_now_us() < sent + 300000 && (!s_.status || s_.status_at < sent + 60000))
        s_.pump(10);
      if (!s_.status || s_.status->commander.empty() || s_.status->commander == source_) return "";
      if (drv::monotonic_now_us() > first + 2000000) return s_.status->commander;
      s_.pump(100);
    }
  }

  double since_start(std::int64_t utime) const {
    return static_cast<double>(utime - static_cast<std::int64_t>(start_rt_)) * 1e-6;
  }
  void reposition_if_near_a_wall(const swimbench_lcm::body_state_t& b) {
    const Tank& k = setup_.plant.plant.tank;
    const double margin = setup_.plant.wall_margin + 0.5 * setup_.plant.plant.body_length;
    if (b.valid && (b.centroid[0] < k.x_min + margin || b.centroid[0] > k.x_max - margin ||
                    b.centroid[1] < k.y_min + margin || b.centroid[1] > k.y_max - margin))
      setup_.reposition("the robot is near a wall");
  }

  LcmTrialSetup& setup_;
  LcmTrialRunner::State& s_;
  std::uint64_t start_rt_ = 0, start_mono_ = 0;
  std::int64_t refused_at_start_ = 0;
  const std::string source_ = "swimbench run " + std::to_string(::getpid());
  std::uint64_t next_progress_ = 0;
  int progress_cycles_ = 0;
};

}  // namespace

void LcmTrialRunner::publish_result(const TrialProgress& p) {
  swimbench_lcm::trial_result_t m;
  m.utime = static_cast<std::int64_t>(drv::realtime_now_us());
  m.source = "swimbench run " + std::to_string(::getpid());
  m.trial = p.index + 1;
  m.budget = p.budget;
  m.kind = p.kind;
  m.valid = p.valid;
  m.reason = p.reason;
  m.stored = p.stored;
  m.displacement = p.valid ? p.displacement : std::nan("");
  m.cost = p.valid ? p.cost : std::nan("");
  m.efficiency = p.valid ? p.efficiency : std::nan("");
  m.best = p.best;
  m.seconds_left = p.seconds_left;
  state_->lcm.publish(node::channel("TRIAL_RESULT"), &m);
}

TrialResult LcmTrialRunner::run(const TrialSpec& spec, const optimizer::FluidModel& model_fluid) {
  const int channels = static_cast<int>(setup_.plant.plant.actuator_shapes.size());
  const ActuatorMap map(setup_.plant.plant.actuator_shapes, std::vector<double>(channels, 1.0));
  const TrialHost host{map, setup_.plant.plant.body_length, setup_.plant.wall_margin,
                       1.0 / setup_.plant.camera.fps};
  LcmRig rig(setup_, *state_);
  return run_trial(rig, spec, host, model_fluid);
}

}  // namespace swimbench::bench
