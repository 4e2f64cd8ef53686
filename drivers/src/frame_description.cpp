#include "swimbench/drivers/frame_description.hpp"

#include <cstdio>

#include "swimbench/drivers/bus_error.hpp"

namespace swimbench::drivers {
namespace {

const char* nmt_name(NmtCommand c) {
  switch (c) {
    case NmtCommand::kStart:
      return "start";
    case NmtCommand::kStop:
      return "stop";
    case NmtCommand::kEnterPreOperational:
      return "enter pre-operational";
    case NmtCommand::kResetNode:
      return "reset node";
  }
  return "?";
}

const char* channel_state_name(ChannelState s) {
  switch (s) {
    case ChannelState::kVented:
      return "vented";
    case ChannelState::kActive:
      return "active";
    case ChannelState::kSaturated:
      return "saturated";
    case ChannelState::kFault:
      return "fault";
  }
  return "?";
}

std::string channels(const ChannelBlock& b, bool with_state) {
  std::string s;
  char buf[64];
  for (unsigned k = 0; k < b.count; ++k) {
    std::snprintf(buf, sizeof buf, " ch%u=%+.4f", b.first_channel + k, from_raw(b.raw[k]));
    s += buf;
    if (with_state) {
      s += "(";
      s += channel_state_name(b.state[k]);
      s += ")";
    }
  }
  return s;
}

}  // namespace

std::string describe_frame(const ActuatorProtocol& protocol, const CanFrame& frame) {
  if (frame.error()) return "error frame: " + describe(decode_error_frame(frame));
  const DecodedFrame d = protocol.decode(frame);
  const std::string node = "node " + std::to_string(protocol.config().node_id);
  std::string what;
  switch (d.kind) {
    case FrameKind::kOther:
      return "not this node's protocol";
    case FrameKind::kNmt:
      what = "NMT";
      break;
    case FrameKind::kEstop:
      what = "E-STOP";
      break;
    case FrameKind::kEmcy:
      what = "EMCY " + node;
      break;
    case FrameKind::kStatus:
      what = "status " + node;
      break;
    case FrameKind::kPower:
      what = "power (mW) " + node;
      break;
    case FrameKind::kCommand:
      what = "command " + node;
      break;
    case FrameKind::kNodeHeartbeat:
      what = "heartbeat " + node;
      break;
    case FrameKind::kHostHeartbeat:
      what = "host heartbeat";
      break;
  }
  if (d.error != DecodeError::kNone) return what + ": REJECTED (" + describe(d.error) + ")";
  char buf[96];
  switch (d.kind) {
    case FrameKind::kNmt:
      return what + " " + nmt_name(d.nmt) + " -> " +
             (d.target_node == 0 ? std::string("all nodes")
                                 : "node " + std::to_string(d.target_node));
    case FrameKind::kEstop:
      return what + " -> " +
             (d.target_node == 0 ? std::string("all nodes")
                                 : "node " + std::to_string(d.target_node)) +
             " counter " + std::to_string(d.counter);
    case FrameKind::kEmcy:
      std::snprintf(buf, sizeof buf, " code 0x%04X register 0x%02X channel %u", d.emcy.code,
                    d.emcy.error_register, d.emcy.channel);
      return what + buf + " reason " + describe(d.emcy.reason);
    case FrameKind::kStatus:
      return what + " counter " + std::to_string(d.block.counter) + channels(d.block, true);
    case FrameKind::kPower:
      return what + " counter " + std::to_string(d.block.counter) + channels(d.block, false);
    case FrameKind::kCommand:
      return what + " counter " + std::to_string(d.block.counter) + channels(d.block, false) +
             " crc ok";
    case FrameKind::kNodeHeartbeat:
      return what + " " + (d.state == NodeState::kBoot ? "boot-up" : describe(d.state)) +
             (d.reason != VentReason::kNone ? std::string(" vented: ") + describe(d.reason) : "");
    case FrameKind::kHostHeartbeat:
      return what + " " + (d.state == NodeState::kBoot ? "boot-up" : describe(d.state));
    default:
      return what;
  }
}

}  // namespace swimbench::drivers
