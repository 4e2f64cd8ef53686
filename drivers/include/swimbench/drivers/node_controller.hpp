#pragma once
// The soft-actuator controller board's logic (robot side), in portable C++: no heap, no OS calls,
// time passed in by the caller. The simulated plant runs exactly this; a lab compiles the same
// files for its board and feeds it frames from its CAN peripheral.
//
// States (CANopen NMT codes in the heartbeat):
//   boot -> pre-operational: waits for the host heartbeat and an NMT start (enable)
//   operational: applies setpoints from command frames that pass CRC and counter checks
//   stopped (fault): every channel at its safe value (vented), the reason in heartbeat and EMCY;
//                    only an NMT reset brings it back to pre-operational
// Watchdog: in operational, no valid command or no host heartbeat for longer than the timeout
// (default 150 ms) vents everything and reports why.
#include <array>
#include <cstdint>

#include "swimbench/drivers/actuator_protocol.hpp"

namespace swimbench::drivers {

struct NodeControllerConfig {
  ProtocolConfig protocol;
  std::uint32_t watchdog_timeout_us = 150000;
  std::uint32_t heartbeat_period_us = 100000;
  std::uint32_t status_period_us = 10000;
  std::int16_t max_raw = 10000;  // the board's own limit on |setpoint| (1.0 normalised)
  std::array<std::int16_t, kMaxChannels> safe_raw{};  // vent values
  std::uint8_t crc_error_limit = 5;    // consecutive bad frames that count as a fault
  std::uint8_t max_counter_delta = 3;  // counter jumps above this are out of sequence
  bool report_power = false;           // the board measures its actuators' power: power frames too
};

struct NodeCounters {
  std::uint32_t accepted = 0;  // command frames applied
  std::uint32_t rejected_checksum = 0;
  std::uint32_t rejected_repeated = 0;  // same counter as the last accepted frame: stale
  std::uint32_t rejected_sequence = 0;  // counter jumped too far: out of sequence
  std::uint32_t rejected_format = 0;    // wrong length, format or range
  std::uint32_t rejected_not_operational = 0;
  std::uint32_t lost = 0;            // frames missing between accepted ones
  std::uint32_t clamped = 0;         // setpoints beyond max_raw
  std::uint32_t enable_refused = 0;  // NMT start without a live host heartbeat, or in fault
  std::uint32_t vents = 0;
  std::uint32_t outbox_overflow = 0;
};

class NodeController {
 public:
  static constexpr unsigned kOutboxSize = 32;

  explicit NodeController(const NodeControllerConfig& config);

  void boot(std::uint64_t now_us);
  void on_frame(const CanFrame& frame, std::uint64_t now_us);
  // Runs the watchdog and the periodic heartbeat and status frames.
  void tick(std::uint64_t now_us);
  // The measured value of a channel (the actuator's sensor), reported in status frames.
  void set_measured(unsigned channel, std::int16_t raw);
  // A channel's measured power (mW), sent in power frames when report_power is set.
  void set_power(unsigned channel, std::int16_t milliwatts);
  // The board's sensing failed: vent everything and stop, as any fault does (once).
  void report_sensor_fault(std::uint64_t now_us);

  NodeState state() const { return state_; }
  VentReason vent_reason() const { return reason_; }
  std::int16_t setpoint_raw(unsigned channel) const { return setpoint_[channel]; }
  double setpoint(unsigned channel) const { return from_raw(setpoint_[channel]); }
  const NodeCounters& counters() const { return counters_; }
  const ActuatorProtocol& protocol() const { return protocol_; }
  // Time of the last vent, so a test can measure how fast the watchdog acted.
  std::uint64_t vented_at_us() const { return vented_at_us_; }

  // Frames the controller wants to send, oldest first.
  unsigned outbox_size() const { return outbox_count_; }
  bool pop_outbox(CanFrame& frame);

 private:
  void emit(const CanFrame& frame);
  void vent(VentReason reason, std::uint64_t now_us, bool fault);
  void on_command(const DecodedFrame& d, std::uint64_t now_us);
  void on_nmt(const DecodedFrame& d, std::uint64_t now_us);
  void send_status();

  NodeControllerConfig config_;
  ActuatorProtocol protocol_;
  NodeState state_ = NodeState::kBoot;
  VentReason reason_ = VentReason::kNone;
  std::array<std::int16_t, kMaxChannels> setpoint_{};
  std::array<std::int16_t, kMaxChannels> measured_{};
  std::array<std::int16_t, kMaxChannels> power_{};
  std::array<ChannelState, kMaxChannels> channel_state_{};
  std::array<std::uint8_t, kMaxChannels> last_counter_{};  // per classic group (or index 0 for FD)
  std::array<bool, kMaxChannels> counter_seen_{};
  bool host_seen_ = false;
  std::uint64_t last_host_heartbeat_us_ = 0;
  std::uint64_t last_command_us_ = 0;
  std::uint64_t next_heartbeat_us_ = 0;
  std::uint64_t next_status_us_ = 0;
  std::uint64_t vented_at_us_ = 0;
  std::uint8_t status_counter_ = 0;
  std::uint8_t consecutive_crc_errors_ = 0;
  NodeCounters counters_;
  std::array<CanFrame, kOutboxSize> outbox_{};
  unsigned outbox_head_ = 0;
  unsigned outbox_count_ = 0;
};

}  // namespace swimbench::drivers
