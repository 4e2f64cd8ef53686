#pragma once
// The soft-actuator controller's CAN protocol (docs/can-protocol.md, docs/swimbench.dbc).
// CANopen-style identifiers so that bus monitors read it, without a CANopen stack:
//   0x000        NMT command           [command, node (0 = all)]
//   0x001        e-stop                [0xE5, node (0 = all), counter, CRC-8]
//   0x080 + N    EMCY                  [code u16, register, channel, reason, detail u16, 0]
//   0x180 + N    status (CAN 2.0)      [group<<4 | counter, 3 x int16 measured, 3 x 2-bit state]
//   0x200 + N    command (CAN 2.0)     [group<<4 | counter, 3 x int16 setpoint, CRC-8]
//   0x280 + N    status (CAN FD, 48 B) [counter, channels, 16 x int16 measured, 16 x 2-bit state]
//   0x300 + N    command (CAN FD, 48 B)[counter, channels, 16 x int16 setpoint, ..., CRC-8]
//   0x380 + N    power (CAN 2.0)       [group<<4 | counter, 3 x int16 power in mW, 0]
//   0x480 + N    power (CAN FD, 48 B)  [counter, channels, 16 x int16 power in mW, ...]
//                (optional: boards that measure their actuators' power send it after status)
//   0x700 + N    node heartbeat        [NMT state, vent reason]
//   0x700 + H    host heartbeat        [NMT state]
// Multi-byte signals are little-endian. Setpoints and measured values are normalised bending
// commands scaled by 1e-4 (int16). The CRC is SAE J1850 CRC-8 over the identifier's two low bytes
// and the payload, as AUTOSAR E2E profile 1 protects a data ID together with its data.
// No heap and no OS calls: the robot-side controller uses this on a microcontroller.
#include <array>
#include <cstdint>

#include "swimbench/drivers/can_frame.hpp"

namespace swimbench::drivers {

inline constexpr unsigned kMaxChannels = 16;
inline constexpr unsigned kChannelsPerClassicFrame = 3;
inline constexpr std::uint8_t kFdPayloadLength = 48;
inline constexpr double kSetpointScale = 1e-4;  // one count, normalised bending command
inline constexpr std::uint8_t kEstopMagic = 0xE5;

inline constexpr std::uint32_t kNmtId = 0x000;
inline constexpr std::uint32_t kEstopId = 0x001;
inline constexpr std::uint32_t kEmcyBase = 0x080;
inline constexpr std::uint32_t kStatusBase = 0x180;
inline constexpr std::uint32_t kCommandBase = 0x200;
inline constexpr std::uint32_t kStatusFdBase = 0x280;
inline constexpr std::uint32_t kCommandFdBase = 0x300;
inline constexpr std::uint32_t kPowerBase = 0x380;
inline constexpr std::uint32_t kPowerFdBase = 0x480;
inline constexpr double kPowerScale = 1e-3;  // one count: 1 mW
inline constexpr std::uint32_t kHeartbeatBase = 0x700;

// CANopen NMT states as they appear in a heartbeat.
enum class NodeState : std::uint8_t {
  kBoot = 0x00,
  kStopped = 0x04,  // the controller's fault state: every channel vented
  kOperational = 0x05,
  kPreOperational = 0x7F,
};

const char* describe(NodeState state);  // boot, pre-operational, operational, stopped

enum class NmtCommand : std::uint8_t {
  kStart = 0x01,                // enable: go operational (needs the host heartbeat)
  kStop = 0x02,                 // vent and stop
  kEnterPreOperational = 0x80,  // disable: vent, wait for the next enable
  kResetNode = 0x81,            // clear a fault, back to pre-operational
};

// Why the controller vented (heartbeat byte 1, EMCY reason byte).
enum class VentReason : std::uint8_t {
  kNone = 0,
  kHostHeartbeatLost = 1,
  kCommandTimeout = 2,
  kEstop = 3,
  kCommandIntegrity = 4,  // a run of frames with bad CRC
  kHostStop = 5,          // NMT stop
  kDisabled = 6,          // NMT enter pre-operational
  kSensorFault = 7,       // the actuators' own sensing failed (a reading not finite)
};
const char* describe(VentReason reason);

// CANopen-style EMCY error codes used by the controller.
inline constexpr std::uint16_t kEmcyErrorReset = 0x0000;
inline constexpr std::uint16_t kEmcyHeartbeat = 0x8130;  // host heartbeat (life guard) lost
inline constexpr std::uint16_t kEmcyCommandTimeout = 0x8250;
inline constexpr std::uint16_t kEmcyCommandIntegrity = 0x8210;
inline constexpr std::uint16_t kEmcyEstop = 0xFF01;
inline constexpr std::uint16_t kEmcyHostStop = 0xFF02;
inline constexpr std::uint16_t kEmcySensor = 0x5000;  // CANopen: device hardware

// Per-channel state in status frames (2 bits).
enum class ChannelState : std::uint8_t { kVented = 0, kActive = 1, kSaturated = 2, kFault = 3 };

struct ProtocolConfig {
  std::uint8_t node_id = 1;    // 1..127
  std::uint8_t host_id = 127;  // 1..127, not the node's
  std::uint8_t channels = 6;   // 1..16
  bool fd = false;             // CAN FD: all channels in one frame
};
// Empty string if valid, else what is wrong.
const char* validate(const ProtocolConfig& config);

// How many command (or status) frames one control tick takes.
constexpr unsigned frames_per_tick(const ProtocolConfig& c) {
  return c.fd ? 1U : (c.channels + kChannelsPerClassicFrame - 1) / kChannelsPerClassicFrame;
}

std::uint8_t crc8_j1850(const std::uint8_t* data, unsigned len, std::uint8_t crc = 0xFF);
// The CRC the protocol puts on a frame: data ID (identifier's low two bytes) then payload.
std::uint8_t frame_crc(std::uint32_t id, const std::uint8_t* payload, unsigned len);

// A block of channel values carried by one command or status frame.
struct ChannelBlock {
  std::uint8_t counter = 0;                        // 4 bits (CAN 2.0) or 8 bits (CAN FD)
  std::uint8_t first_channel = 0;                  // first channel index in this frame
  std::uint8_t count = 0;                          // channels in this frame
  std::array<std::int16_t, kMaxChannels> raw{};    // scaled values, [0, count)
  std::array<ChannelState, kMaxChannels> state{};  // status frames only
};

struct EmcyMessage {
  std::uint16_t code = 0;
  std::uint8_t error_register = 0;
  std::uint8_t channel = 0xFF;  // 0xFF: not a channel fault
  VentReason reason = VentReason::kNone;
  std::uint16_t detail = 0;
};

enum class FrameKind : std::uint8_t {
  kOther,  // not this node's protocol (other nodes, unrelated traffic)
  kNmt,
  kEstop,
  kEmcy,
  kStatus,
  kCommand,
  kPower,  // each channel's measured power (raw: mW), status layout without the state bits
  kNodeHeartbeat,
  kHostHeartbeat,
};

enum class DecodeError : std::uint8_t {
  kNone,
  kLength,    // wrong length for this frame
  kChecksum,  // CRC-8 mismatch
  kFormat,    // classic frame where FD expected (or the reverse), RTR, bad magic
  kRange,     // a field outside its range: group beyond the channels, unknown NMT command
};
const char* describe(DecodeError error);

struct DecodedFrame {
  FrameKind kind = FrameKind::kOther;
  DecodeError error = DecodeError::kNone;
  ChannelBlock block;                     // kCommand, kStatus
  EmcyMessage emcy;                       // kEmcy
  NodeState state = NodeState::kBoot;     // heartbeats
  VentReason reason = VentReason::kNone;  // node heartbeat
  NmtCommand nmt = NmtCommand::kStart;    // kNmt
  std::uint8_t target_node = 0;           // kNmt, kEstop (0 = all)
  std::uint8_t counter = 0;               // kEstop
};

// Encodes and decodes one node's frames. Never allocates.
class ActuatorProtocol {
 public:
  explicit ActuatorProtocol(const ProtocolConfig& config) : config_(config) {}
  const ProtocolConfig& config() const { return config_; }

  std::uint32_t command_id() const;
  std::uint32_t status_id() const;
  std::uint32_t power_id() const;
  std::uint32_t emcy_id() const { return kEmcyBase + config_.node_id; }
  std::uint32_t node_heartbeat_id() const { return kHeartbeatBase + config_.node_id; }
  std::uint32_t host_heartbeat_id() const { return kHeartbeatBase + config_.host_id; }

  // Command frame `index` (0 .. frames_per_tick-1) of a tick: raw setpoints for all channels.
  CanFrame encode_command(unsigned index, std::uint8_t counter,
                          const std::array<std::int16_t, kMaxChannels>& raw) const;
  CanFrame encode_status(unsigned index, std::uint8_t counter,
                         const std::array<std::int16_t, kMaxChannels>& raw,
                         const std::array<ChannelState, kMaxChannels>& state) const;
  CanFrame encode_power(unsigned index, std::uint8_t counter,
                        const std::array<std::int16_t, kMaxChannels>& milliwatts) const;
  CanFrame encode_node_heartbeat(NodeState state, VentReason reason) const;
  CanFrame encode_host_heartbeat() const;
  CanFrame encode_emcy(const EmcyMessage& message) const;
  static CanFrame encode_nmt(NmtCommand command, std::uint8_t node);
  static CanFrame encode_estop(std::uint8_t node, std::uint8_t counter);

  DecodedFrame decode(const CanFrame& frame) const;

 private:
  ProtocolConfig config_;
};

// Normalised command <-> int16 counts, saturating at the int16 range.
std::int16_t to_raw(double value);
constexpr double from_raw(std::int16_t raw) {
  return raw * kSetpointScale;
}

}  // namespace swimbench::drivers
