#pragma once
// The host side of the actuator protocol: streams setpoints at the control rate, sends the host
// heartbeat, watches the node (heartbeat lost after three periods, status stale after 100 ms,
// EMCY faults), sends the e-stop, and recovers from bus faults by the configured policy.
//
// Safety rules it keeps, whoever calls it:
// - every setpoint goes through the ActuatorEnvelope (magnitude and slew), counted;
// - a fault (bus-off, error-passive, node fault, lost node) discards the targets held at that
//   moment: after recovery it sends the safe value until a target set after the recovery arrives,
//   so a setpoint queued before the fault is never sent;
// - the e-stop and its zero setpoints go out before anything else, and only reset() clears it.
// It does no I/O itself: frames go to a FrameSink, time comes in, so it runs the same over
// SocketCAN, UDP, or in a test.
#include <array>
#include <cstdint>
#include <limits>

#include "swimbench/drivers/actuator_envelope.hpp"
#include "swimbench/drivers/actuator_protocol.hpp"
#include "swimbench/drivers/bus_error.hpp"

namespace swimbench::drivers {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // False when the frame could not be queued (transmit queue full): it is dropped, not retried,
  // because the next tick carries newer values.
  virtual bool send(const CanFrame& frame) = 0;
};

enum class RecoveryPolicy { kManual, kRestart };

struct ActuatorClientConfig {
  ProtocolConfig protocol;
  double rate_hz = 200.0;
  std::uint32_t host_heartbeat_period_us = 50000;
  std::uint32_t node_heartbeat_period_us = 100000;  // lost after three of these
  std::uint32_t status_stale_us = 100000;
  RecoveryPolicy recovery = RecoveryPolicy::kRestart;
  std::uint32_t recovery_holdoff_us = 200000;  // quiet bus needed before a restart
  std::uint32_t enable_retry_us = 100000;
  ActuatorEnvelope envelope{6};
};

enum class ClientState {
  kWaitingForNode,  // no node heartbeat yet (or lost)
  kEnabling,        // NMT start sent, waiting for operational
  kStreaming,
  kDisabled,  // the user has not asked to enable
  kFault,     // bus or node fault; recovers by policy
  kEstopped,  // only reset() leaves it
};
const char* describe(ClientState state);

enum class FaultCause { kNone, kBusOff, kErrorPassive, kNodeFault, kNodeLost };
const char* describe(FaultCause cause);

struct ClientCounters {
  std::uint64_t ticks = 0;
  std::uint64_t tick_overruns = 0;  // a tick started more than one period late
  std::uint64_t command_frames_sent = 0;
  std::uint64_t tx_dropped = 0;
  std::uint64_t heartbeats_sent = 0;
  std::uint64_t nmt_sent = 0;
  std::uint64_t status_received = 0;
  std::uint64_t status_rejected = 0;
  std::uint64_t emcy_received = 0;
  std::uint64_t bus_error_frames = 0;
  std::uint64_t faults = 0;
  std::uint64_t recoveries = 0;
  std::uint64_t targets_discarded = 0;  // targets dropped by a fault, never sent
  std::uint64_t targets_rejected = 0;   // wrong channel count
};

struct ClientHealth {
  bool node_seen = false;
  bool node_heartbeat_lost = false;
  bool status_stale = true;
  NodeState node_state = NodeState::kBoot;
  VentReason node_reason = VentReason::kNone;
  FaultCause fault = FaultCause::kNone;
  EmcyMessage last_emcy;
  BusErrorEvent last_bus_error;
};

class ActuatorClient {
 public:
  explicit ActuatorClient(const ActuatorClientConfig& config);

  // Wanted setpoints (normalised), one per channel. Takes effect at the next tick.
  bool set_targets(const double* values, unsigned count, std::uint64_t now_us);
  void enable(std::uint64_t now_us);
  void disable(std::uint64_t now_us, FrameSink& sink);
  void estop(std::uint64_t now_us, FrameSink& sink);
  // Operator acknowledges a fault or an e-stop: reset the node, then enable again if enabled.
  void reset(std::uint64_t now_us);

  void on_frame(const CanFrame& frame, std::uint64_t now_us);
  // Call often (at least at the control rate); it sends when a tick is due.
  void tick(std::uint64_t now_us, FrameSink& sink);
  std::uint64_t next_tick_us() const { return next_tick_us_; }
  std::uint64_t period_us() const { return period_us_; }

  ClientState state() const { return state_; }
  ClientHealth health(std::uint64_t now_us) const;
  const ClientCounters& counters() const { return counters_; }
  const EnvelopeCounters& envelope_counters() const { return envelope_.counters(); }
  double last_sent(unsigned channel) const { return last_sent_[channel]; }
  double measured(unsigned channel) const { return measured_[channel]; }
  // Watts, from the board's power frames (NaN until one arrives: not every board sends them).
  double power(unsigned channel) const { return power_[channel]; }
  std::uint8_t tick_counter() const { return counter_; }
  const ActuatorProtocol& protocol() const { return protocol_; }

 private:
  void fault(FaultCause cause, std::uint64_t now_us);
  void send_commands(FrameSink& sink, bool zeros);
  bool send(FrameSink& sink, const CanFrame& frame);
  void drive_state(std::uint64_t now_us, FrameSink& sink);

  ActuatorClientConfig config_;
  ActuatorProtocol protocol_;
  ActuatorEnvelope envelope_;
  ClientState state_ = ClientState::kDisabled;
  bool enabled_ = false;
  bool estop_pending_ = false;
  bool reset_pending_ = false;
  FaultCause fault_ = FaultCause::kNone;
  std::uint64_t period_us_;
  std::uint64_t next_tick_us_ = 0;
  std::uint64_t next_host_heartbeat_us_ = 0;
  std::uint64_t last_nmt_us_ = 0;
  std::uint64_t last_node_heartbeat_us_ = 0;
  std::uint64_t last_status_us_ = 0;
  std::uint64_t last_bus_error_us_ = 0;
  std::uint64_t fault_at_us_ = 0;
  bool node_seen_ = false;
  bool bus_recovered_ = true;
  NodeState node_state_ = NodeState::kBoot;
  VentReason node_reason_ = VentReason::kNone;
  std::uint8_t counter_ = 0;
  std::uint8_t estop_counter_ = 0;
  std::uint64_t epoch_ = 0;              // bumped by every fault
  std::uint64_t targets_epoch_ = ~0ULL;  // epoch the held targets belong to
  std::array<double, kMaxChannels> targets_{};
  std::array<double, kMaxChannels> last_sent_{};
  std::array<double, kMaxChannels> measured_{};
  std::array<double, kMaxChannels> power_ = nan_channels();
  static std::array<double, kMaxChannels> nan_channels() {
    std::array<double, kMaxChannels> a{};
    a.fill(std::numeric_limits<double>::quiet_NaN());
    return a;
  }
  EmcyMessage last_emcy_;
  BusErrorEvent last_bus_error_;
  ClientCounters counters_;
};

}  // namespace swimbench::drivers
