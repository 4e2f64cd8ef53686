#include "swimbench/drivers/actuator_protocol.hpp"

#include <cmath>

namespace swimbench::drivers {
namespace {

void put_i16(std::uint8_t* p, std::int16_t v) {
  const auto u = static_cast<std::uint16_t>(v);
  p[0] = static_cast<std::uint8_t>(u & 0xFF);
  p[1] = static_cast<std::uint8_t>(u >> 8);
}
std::int16_t get_i16(const std::uint8_t* p) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(p[0] | (p[1] << 8)));
}
std::uint16_t get_u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

bool known_nmt(std::uint8_t c) {
  return c == 0x01 || c == 0x02 || c == 0x80 || c == 0x81;
}
bool known_state(std::uint8_t s) {
  return s == 0x00 || s == 0x04 || s == 0x05 || s == 0x7F;
}

// The common head of a 48-byte CAN FD command or status frame: counter and channel count.
CanFrame fd_frame(std::uint32_t id, std::uint8_t counter, std::uint8_t channels) {
  CanFrame f;
  f.id = id;
  f.fd = true;
  f.flags = kCanFdBrs;
  f.len = kFdPayloadLength;
  f.data[0] = counter;
  f.data[1] = channels;
  return f;
}

DecodedFrame with_error(FrameKind kind, DecodeError error) {
  DecodedFrame d;
  d.kind = kind;
  d.error = error;
  return d;
}

}  // namespace

const char* describe(NodeState state) {
  switch (state) {
    case NodeState::kBoot:
      return "boot";
    case NodeState::kPreOperational:
      return "pre-operational";
    case NodeState::kOperational:
      return "operational";
    case NodeState::kStopped:
      return "stopped";
  }
  return "unknown";
}

const char* describe(VentReason reason) {
  switch (reason) {
    case VentReason::kNone:
      return "none";
    case VentReason::kHostHeartbeatLost:
      return "host heartbeat lost";
    case VentReason::kCommandTimeout:
      return "command timeout";
    case VentReason::kEstop:
      return "e-stop";
    case VentReason::kCommandIntegrity:
      return "command integrity (CRC)";
    case VentReason::kHostStop:
      return "host NMT stop";
    case VentReason::kDisabled:
      return "disabled by host";
    case VentReason::kSensorFault:
      return "sensor fault";
  }
  return "unknown";
}

const char* describe(DecodeError error) {
  switch (error) {
    case DecodeError::kNone:
      return "ok";
    case DecodeError::kLength:
      return "wrong length";
    case DecodeError::kChecksum:
      return "CRC mismatch";
    case DecodeError::kFormat:
      return "wrong frame format";
    case DecodeError::kRange:
      return "field out of range";
  }
  return "unknown";
}

const char* validate(const ProtocolConfig& c) {
  if (c.node_id < 1 || c.node_id > 127) return "node id must be 1..127";
  if (c.host_id < 1 || c.host_id > 127) return "host id must be 1..127";
  if (c.host_id == c.node_id) return "host id must differ from the node id";
  if (c.channels < 1 || c.channels > kMaxChannels) return "channels must be 1..16";
  return "";
}

namespace {
// Byte-at-a-time table for polynomial 0x1D, built at compile time (256 bytes of flash on a board).
constexpr std::array<std::uint8_t, 256> make_crc8_table() {
  std::array<std::uint8_t, 256> t{};
  for (unsigned i = 0; i < 256; ++i) {
    auto c = static_cast<std::uint8_t>(i);
    for (int b = 0; b < 8; ++b) {
      c = (c & 0x80) ? static_cast<std::uint8_t>((c << 1) ^ 0x1D)
                     : static_cast<std::uint8_t>(c << 1);
    }
    t[i] = c;
  }
  return t;
}
constexpr std::array<std::uint8_t, 256> kCrc8Table = make_crc8_table();
}  // namespace

std::uint8_t crc8_j1850(const std::uint8_t* data, unsigned len, std::uint8_t crc) {
  for (unsigned i = 0; i < len; ++i) crc = kCrc8Table[crc ^ data[i]];
  return crc;
}

std::uint8_t frame_crc(std::uint32_t id, const std::uint8_t* payload, unsigned len) {
  const std::uint8_t data_id[2] = {static_cast<std::uint8_t>(id & 0xFF),
                                   static_cast<std::uint8_t>((id >> 8) & 0xFF)};
  const std::uint8_t crc = crc8_j1850(data_id, 2);
  return static_cast<std::uint8_t>(crc8_j1850(payload, len, crc) ^ 0xFF);
}

std::int16_t to_raw(double value) {
  if (!(value == value)) return 0;  // NaN never reaches an actuator as a number
  const double counts = std::round(value / kSetpointScale);
  if (counts >= 32767.0) return 32767;
  if (counts <= -32768.0) return -32768;
  return static_cast<std::int16_t>(counts);
}

std::uint32_t ActuatorProtocol::command_id() const {
  return (config_.fd ? kCommandFdBase : kCommandBase) + config_.node_id;
}
std::uint32_t ActuatorProtocol::status_id() const {
  return (config_.fd ? kStatusFdBase : kStatusBase) + config_.node_id;
}
std::uint32_t ActuatorProtocol::power_id() const {
  return (config_.fd ? kPowerFdBase : kPowerBase) + config_.node_id;
}

// The status frame's layout with every state bit clear: an older host ignores the identifier.
CanFrame ActuatorProtocol::encode_power(unsigned index, std::uint8_t counter,
                                        const std::array<std::int16_t, kMaxChannels>& mw) const {
  CanFrame f = encode_status(index, counter, mw, {});
  f.id = power_id();
  return f;
}

CanFrame ActuatorProtocol::encode_command(unsigned index, std::uint8_t counter,
                                          const std::array<std::int16_t, kMaxChannels>& raw) const {
  if (config_.fd) {
    CanFrame f = fd_frame(command_id(), counter, config_.channels);
    for (unsigned c = 0; c < config_.channels; ++c) put_i16(&f.data[2 + 2 * c], raw[c]);
    f.data[kFdPayloadLength - 1] = frame_crc(f.id, f.data.data(), kFdPayloadLength - 1);
    return f;
  }
  CanFrame f;
  f.id = command_id();
  f.len = 8;
  f.data[0] = static_cast<std::uint8_t>(((index & 0xF) << 4) | (counter & 0xF));
  for (unsigned k = 0; k < kChannelsPerClassicFrame; ++k) {
    const unsigned c = index * kChannelsPerClassicFrame + k;
    put_i16(&f.data[1 + 2 * k], c < config_.channels ? raw[c] : std::int16_t{0});
  }
  f.data[7] = frame_crc(f.id, f.data.data(), 7);
  return f;
}

CanFrame ActuatorProtocol::encode_status(
    unsigned index, std::uint8_t counter, const std::array<std::int16_t, kMaxChannels>& raw,
    const std::array<ChannelState, kMaxChannels>& state) const {
  if (config_.fd) {
    CanFrame f = fd_frame(status_id(), counter, config_.channels);
    std::uint32_t bits = 0;
    for (unsigned c = 0; c < config_.channels; ++c) {
      put_i16(&f.data[2 + 2 * c], raw[c]);
      bits |= static_cast<std::uint32_t>(state[c]) << (2 * c);
    }
    for (unsigned b = 0; b < 4; ++b) f.data[34 + b] = static_cast<std::uint8_t>(bits >> (8 * b));
    return f;
  }
  CanFrame f;
  f.id = status_id();
  f.len = 8;
  f.data[0] = static_cast<std::uint8_t>(((index & 0xF) << 4) | (counter & 0xF));
  std::uint8_t bits = 0;
  for (unsigned k = 0; k < kChannelsPerClassicFrame; ++k) {
    const unsigned c = index * kChannelsPerClassicFrame + k;
    if (c >= config_.channels) continue;
    put_i16(&f.data[1 + 2 * k], raw[c]);
    bits = static_cast<std::uint8_t>(bits | (static_cast<unsigned>(state[c]) << (2 * k)));
  }
  f.data[7] = bits;
  return f;
}

CanFrame ActuatorProtocol::encode_node_heartbeat(NodeState state, VentReason reason) const {
  CanFrame f;
  f.id = node_heartbeat_id();
  f.len = 2;
  f.data[0] = static_cast<std::uint8_t>(state);
  f.data[1] = static_cast<std::uint8_t>(reason);
  return f;
}

CanFrame ActuatorProtocol::encode_host_heartbeat() const {
  CanFrame f;
  f.id = host_heartbeat_id();
  f.len = 1;
  f.data[0] = static_cast<std::uint8_t>(NodeState::kOperational);
  return f;
}

CanFrame ActuatorProtocol::encode_emcy(const EmcyMessage& m) const {
  CanFrame f;
  f.id = emcy_id();
  f.len = 8;
  f.data[0] = static_cast<std::uint8_t>(m.code & 0xFF);
  f.data[1] = static_cast<std::uint8_t>(m.code >> 8);
  f.data[2] = m.error_register;
  f.data[3] = m.channel;
  f.data[4] = static_cast<std::uint8_t>(m.reason);
  f.data[5] = static_cast<std::uint8_t>(m.detail & 0xFF);
  f.data[6] = static_cast<std::uint8_t>(m.detail >> 8);
  return f;
}

CanFrame ActuatorProtocol::encode_nmt(NmtCommand command, std::uint8_t node) {
  CanFrame f;
  f.id = kNmtId;
  f.len = 2;
  f.data[0] = static_cast<std::uint8_t>(command);
  f.data[1] = node;
  return f;
}

CanFrame ActuatorProtocol::encode_estop(std::uint8_t node, std::uint8_t counter) {
  CanFrame f;
  f.id = kEstopId;
  f.len = 4;
  f.data[0] = kEstopMagic;
  f.data[1] = node;
  f.data[2] = counter;
  f.data[3] = frame_crc(f.id, f.data.data(), 3);
  return f;
}

namespace {

DecodedFrame decode_nmt(const CanFrame& f) {
  if (f.fd || f.remote() || f.len != 2) return with_error(FrameKind::kNmt, DecodeError::kLength);
  if (!known_nmt(f.data[0]) || f.data[1] > 127)
    return with_error(FrameKind::kNmt, DecodeError::kRange);
  DecodedFrame d;
  d.kind = FrameKind::kNmt;
  d.nmt = static_cast<NmtCommand>(f.data[0]);
  d.target_node = f.data[1];
  return d;
}

DecodedFrame decode_estop(const CanFrame& f) {
  if (f.fd || f.remote() || f.len != 4) return with_error(FrameKind::kEstop, DecodeError::kLength);
  if (f.data[0] != kEstopMagic) return with_error(FrameKind::kEstop, DecodeError::kFormat);
  if (f.data[3] != frame_crc(f.id, f.data.data(), 3))
    return with_error(FrameKind::kEstop, DecodeError::kChecksum);
  DecodedFrame d;
  d.kind = FrameKind::kEstop;
  d.target_node = f.data[1];
  d.counter = f.data[2];
  return d;
}

DecodedFrame decode_emcy(const CanFrame& f) {
  if (f.fd || f.remote() || f.len != 8) return with_error(FrameKind::kEmcy, DecodeError::kLength);
  DecodedFrame d;
  d.kind = FrameKind::kEmcy;
  d.emcy.code = get_u16(&f.data[0]);
  d.emcy.error_register = f.data[2];
  d.emcy.channel = f.data[3];
  d.emcy.reason = f.data[4] <= 7 ? static_cast<VentReason>(f.data[4]) : VentReason::kNone;
  d.emcy.detail = get_u16(&f.data[5]);
  return d;
}

// The node's heartbeat (state and, optionally, its vent reason) or the host's (state only).
DecodedFrame decode_heartbeat(const CanFrame& f, bool node) {
  const FrameKind kind = node ? FrameKind::kNodeHeartbeat : FrameKind::kHostHeartbeat;
  if (f.fd || f.remote() || f.len < 1 || f.len > (node ? 2 : 1))
    return with_error(kind, DecodeError::kLength);
  if (!known_state(f.data[0])) return with_error(kind, DecodeError::kRange);
  DecodedFrame d;
  d.kind = kind;
  d.state = static_cast<NodeState>(f.data[0]);
  if (node && f.len == 2) {
    if (f.data[1] > 7) return with_error(kind, DecodeError::kRange);
    d.reason = static_cast<VentReason>(f.data[1]);
  }
  return d;
}

// A CAN FD block: every channel in one frame, the channel states packed in bytes 34..37.
DecodedFrame decode_fd_block(const CanFrame& f, FrameKind kind, const ProtocolConfig& config) {
  const bool is_command = kind == FrameKind::kCommand, is_status = kind == FrameKind::kStatus;
  if (f.len != kFdPayloadLength) return with_error(kind, DecodeError::kLength);
  if (is_command &&
      f.data[kFdPayloadLength - 1] != frame_crc(f.id, f.data.data(), kFdPayloadLength - 1))
    return with_error(kind, DecodeError::kChecksum);
  if (f.data[1] != config.channels) return with_error(kind, DecodeError::kRange);
  DecodedFrame d;
  d.kind = kind;
  d.block.counter = f.data[0];
  d.block.first_channel = 0;
  d.block.count = config.channels;
  std::uint32_t bits = 0;
  for (unsigned b = 0; b < 4; ++b) bits |= static_cast<std::uint32_t>(f.data[34 + b]) << (8 * b);
  for (unsigned c = 0; c < config.channels; ++c) {
    d.block.raw[c] = get_i16(&f.data[2 + 2 * c]);
    if (is_status) d.block.state[c] = static_cast<ChannelState>((bits >> (2 * c)) & 3U);
  }
  return d;
}

// A classic block: up to three channels of group data[0] >> 4, their states in byte 7.
DecodedFrame decode_classic_block(const CanFrame& f, FrameKind kind, const ProtocolConfig& config) {
  const bool is_command = kind == FrameKind::kCommand, is_status = kind == FrameKind::kStatus;
  if (f.len != 8) return with_error(kind, DecodeError::kLength);
  if (is_command && f.data[7] != frame_crc(f.id, f.data.data(), 7))
    return with_error(kind, DecodeError::kChecksum);
  const unsigned group = f.data[0] >> 4;
  if (group >= frames_per_tick(config)) return with_error(kind, DecodeError::kRange);
  DecodedFrame d;
  d.kind = kind;
  d.block.counter = f.data[0] & 0xF;
  d.block.first_channel = static_cast<std::uint8_t>(group * kChannelsPerClassicFrame);
  const unsigned left = config.channels - d.block.first_channel;
  d.block.count = static_cast<std::uint8_t>(left < kChannelsPerClassicFrame ? left : 3);
  for (unsigned k = 0; k < d.block.count; ++k) {
    d.block.raw[k] = get_i16(&f.data[1 + 2 * k]);
    if (is_status) d.block.state[k] = static_cast<ChannelState>((f.data[7] >> (2 * k)) & 3U);
  }
  return d;
}

}  // namespace

DecodedFrame ActuatorProtocol::decode(const CanFrame& f) const {
  if (f.extended() || f.error()) return {};
  const std::uint32_t id = f.arbitration_id();
  const std::uint8_t n = config_.node_id;
  if (id == kNmtId) return decode_nmt(f);
  if (id == kEstopId) return decode_estop(f);
  if (id == kEmcyBase + n) return decode_emcy(f);
  if (id == kHeartbeatBase + n || id == kHeartbeatBase + config_.host_id)
    return decode_heartbeat(f, id == kHeartbeatBase + n);
  const bool is_command = id == kCommandBase + n || id == kCommandFdBase + n;
  const bool is_power = id == kPowerBase + n || id == kPowerFdBase + n;
  const bool is_status = id == kStatusBase + n || id == kStatusFdBase + n;
  if (!is_command && !is_status && !is_power) return {};
  const FrameKind kind =
      is_command ? FrameKind::kCommand : (is_power ? FrameKind::kPower : FrameKind::kStatus);
  const bool fd_id = id == kCommandFdBase + n || id == kStatusFdBase + n || id == kPowerFdBase + n;
  if (f.remote() || fd_id != f.fd || fd_id != config_.fd)
    return with_error(kind, DecodeError::kFormat);
  return f.fd ? decode_fd_block(f, kind, config_) : decode_classic_block(f, kind, config_);
}

}  // namespace swimbench::drivers
