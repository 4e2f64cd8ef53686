#include "swimbench/drivers/actuator_client.hpp"

#include <cmath>

namespace swimbench::drivers {
namespace {

// Node faults the client may clear by itself; an e-stop or a deliberate stop needs an operator.
bool auto_recoverable(VentReason reason) {
  return reason == VentReason::kHostHeartbeatLost || reason == VentReason::kCommandTimeout ||
         reason == VentReason::kCommandIntegrity || reason == VentReason::kNone;
}

}  // namespace

const char* describe(ClientState state) {
  switch (state) {
    case ClientState::kWaitingForNode:
      return "waiting for node";
    case ClientState::kEnabling:
      return "enabling";
    case ClientState::kStreaming:
      return "streaming";
    case ClientState::kDisabled:
      return "disabled";
    case ClientState::kFault:
      return "fault";
    case ClientState::kEstopped:
      return "e-stopped";
  }
  return "unknown";
}

const char* describe(FaultCause cause) {
  switch (cause) {
    case FaultCause::kNone:
      return "none";
    case FaultCause::kBusOff:
      return "bus-off";
    case FaultCause::kErrorPassive:
      return "error-passive";
    case FaultCause::kNodeFault:
      return "node fault";
    case FaultCause::kNodeLost:
      return "node heartbeat lost";
  }
  return "unknown";
}

ActuatorClient::ActuatorClient(const ActuatorClientConfig& config)
    : config_(config),
      protocol_(config.protocol),
      envelope_(config.envelope),
      period_us_(static_cast<std::uint64_t>(std::llround(1e6 / config.rate_hz))) {}

bool ActuatorClient::set_targets(const double* values, unsigned count, std::uint64_t) {
  if (count != config_.protocol.channels) {
    ++counters_.targets_rejected;
    return false;
  }
  for (unsigned c = 0; c < count; ++c) targets_[c] = values[c];
  targets_epoch_ = epoch_;
  return true;
}

void ActuatorClient::enable(std::uint64_t) {
  enabled_ = true;
  if (state_ == ClientState::kDisabled) state_ = ClientState::kWaitingForNode;
}

bool ActuatorClient::send(FrameSink& sink, const CanFrame& frame) {
  if (sink.send(frame)) return true;
  ++counters_.tx_dropped;
  return false;
}

void ActuatorClient::disable(std::uint64_t, FrameSink& sink) {
  enabled_ = false;
  ++epoch_;
  if (state_ == ClientState::kEstopped) return;
  state_ = ClientState::kDisabled;
  if (send(sink, ActuatorProtocol::encode_nmt(NmtCommand::kEnterPreOperational,
                                              config_.protocol.node_id))) {
    ++counters_.nmt_sent;
  }
  last_sent_.fill(0.0);
}

void ActuatorClient::estop(std::uint64_t, FrameSink& sink) {
  if (targets_epoch_ == epoch_) ++counters_.targets_discarded;
  ++epoch_;
  state_ = ClientState::kEstopped;
  estop_pending_ =
      !send(sink, ActuatorProtocol::encode_estop(config_.protocol.node_id, estop_counter_++));
  last_sent_.fill(0.0);
  send_commands(sink, true);
}

void ActuatorClient::reset(std::uint64_t) {
  reset_pending_ = true;
}

void ActuatorClient::fault(FaultCause cause, std::uint64_t now_us) {
  fault_at_us_ = now_us;
  if (state_ == ClientState::kEstopped) return;
  if (state_ != ClientState::kFault) ++counters_.faults;
  if (targets_epoch_ == epoch_) ++counters_.targets_discarded;
  ++epoch_;
  state_ = ClientState::kFault;
  fault_ = cause;
  // The node vents when our commands stop; resume from its safe value, not from before.
  last_sent_.fill(0.0);
}

void ActuatorClient::on_frame(const CanFrame& frame, std::uint64_t now_us) {
  if (frame.error()) {
    ++counters_.bus_error_frames;
    const BusErrorEvent ev = decode_error_frame(frame);
    last_bus_error_ = ev;
    if (!ev.valid) return;
    if (ev.restarted || ev.back_to_active) {
      bus_recovered_ = true;
      return;
    }
    last_bus_error_us_ = now_us;
    if (ev.bus_off) {
      bus_recovered_ = false;
      fault(FaultCause::kBusOff, now_us);
    } else if (ev.error_passive) {
      bus_recovered_ = false;
      fault(FaultCause::kErrorPassive, now_us);
    }
    return;
  }
  const DecodedFrame d = protocol_.decode(frame);
  switch (d.kind) {
    case FrameKind::kNodeHeartbeat:
      if (d.error != DecodeError::kNone) return;
      node_seen_ = true;
      last_node_heartbeat_us_ = now_us;
      node_state_ = d.state;
      node_reason_ = d.reason;
      return;
    case FrameKind::kStatus:
      if (d.error != DecodeError::kNone) {
        ++counters_.status_rejected;
        return;
      }
      ++counters_.status_received;
      last_status_us_ = now_us;
      for (unsigned k = 0; k < d.block.count; ++k) {
        measured_[d.block.first_channel + k] = from_raw(d.block.raw[k]);
      }
      return;
    case FrameKind::kPower:
      if (d.error != DecodeError::kNone) {
        ++counters_.status_rejected;
        return;
      }
      for (unsigned k = 0; k < d.block.count; ++k)
        power_[d.block.first_channel + k] = d.block.raw[k] * kPowerScale;
      return;
    case FrameKind::kEmcy:
      if (d.error != DecodeError::kNone) return;
      ++counters_.emcy_received;
      last_emcy_ = d.emcy;
      return;
    default:
      return;
  }
}

void ActuatorClient::send_commands(FrameSink& sink, bool zeros) {
  std::array<std::int16_t, kMaxChannels> raw{};
  for (unsigned c = 0; c < config_.protocol.channels; ++c) {
    const double v = envelope_.apply(c, zeros ? 0.0 : targets_[c], last_sent_[c]);
    raw[c] = to_raw(v);
    last_sent_[c] = from_raw(raw[c]);
  }
  const unsigned n = frames_per_tick(config_.protocol);
  for (unsigned i = 0; i < n; ++i) {
    if (send(sink, protocol_.encode_command(i, counter_, raw))) ++counters_.command_frames_sent;
  }
  counter_ = static_cast<std::uint8_t>(counter_ + 1);
  if (!config_.protocol.fd) counter_ &= 0xF;
}

void ActuatorClient::drive_state(std::uint64_t now_us, FrameSink& sink) {
  const bool node_alive =
      node_seen_ && now_us - last_node_heartbeat_us_ <= 3ULL * config_.node_heartbeat_period_us;
  auto send_nmt = [&](NmtCommand command) {
    if (send(sink, ActuatorProtocol::encode_nmt(command, config_.protocol.node_id))) {
      ++counters_.nmt_sent;
    }
    last_nmt_us_ = now_us;
  };
  if (reset_pending_ && (state_ == ClientState::kFault || state_ == ClientState::kEstopped)) {
    reset_pending_ = false;
    send_nmt(NmtCommand::kResetNode);
    node_state_ = NodeState::kBoot;  // wait for the node to say where it is now
    fault_ = FaultCause::kNone;
    state_ = enabled_ ? ClientState::kWaitingForNode : ClientState::kDisabled;
    ++counters_.recoveries;
    return;
  }
  reset_pending_ = false;
  switch (state_) {
    case ClientState::kDisabled:
      if (enabled_) state_ = ClientState::kWaitingForNode;
      return;
    case ClientState::kWaitingForNode:
      if (!node_alive) return;
      if (node_state_ == NodeState::kOperational) {
        state_ = ClientState::kStreaming;
      } else if (node_state_ == NodeState::kPreOperational) {
        send_nmt(NmtCommand::kStart);
        state_ = ClientState::kEnabling;
      } else if (node_state_ == NodeState::kStopped) {
        fault(FaultCause::kNodeFault, now_us);
      }
      return;
    case ClientState::kEnabling:
      if (node_state_ == NodeState::kOperational) {
        state_ = ClientState::kStreaming;
      } else if (node_state_ == NodeState::kStopped) {
        fault(FaultCause::kNodeFault, now_us);
      } else if (now_us - last_nmt_us_ >= config_.enable_retry_us) {
        send_nmt(NmtCommand::kStart);
      }
      return;
    case ClientState::kStreaming:
      if (!node_alive) {
        fault(FaultCause::kNodeLost, now_us);
      } else if (node_state_ == NodeState::kStopped) {
        fault(FaultCause::kNodeFault, now_us);
      } else if (node_state_ != NodeState::kOperational) {
        // The node rebooted or was disabled by someone else: what we held is stale.
        fault(FaultCause::kNodeLost, now_us);
      }
      return;
    case ClientState::kFault: {
      if (config_.recovery != RecoveryPolicy::kRestart) return;
      const bool bus_quiet = now_us - last_bus_error_us_ >= config_.recovery_holdoff_us &&
                             (bus_recovered_ || last_node_heartbeat_us_ > last_bus_error_us_);
      if (!bus_quiet || !node_alive || now_us - fault_at_us_ < config_.recovery_holdoff_us) return;
      if (node_state_ == NodeState::kStopped && !auto_recoverable(node_reason_)) return;
      bus_recovered_ = true;
      if (node_state_ == NodeState::kStopped || node_state_ == NodeState::kOperational) {
        send_nmt(NmtCommand::kResetNode);
        node_state_ = NodeState::kBoot;
      }
      fault_ = FaultCause::kNone;
      state_ = enabled_ ? ClientState::kWaitingForNode : ClientState::kDisabled;
      ++counters_.recoveries;
      return;
    }
    case ClientState::kEstopped:
      return;
  }
}

void ActuatorClient::tick(std::uint64_t now_us, FrameSink& sink) {
  if (estop_pending_) {
    estop_pending_ =
        !send(sink, ActuatorProtocol::encode_estop(config_.protocol.node_id, estop_counter_++));
  }
  const bool bus_down =
      state_ == ClientState::kFault && fault_ == FaultCause::kBusOff && !bus_recovered_;
  if (now_us >= next_host_heartbeat_us_) {
    if (!bus_down && send(sink, protocol_.encode_host_heartbeat())) ++counters_.heartbeats_sent;
    next_host_heartbeat_us_ = now_us + config_.host_heartbeat_period_us;
  }
  if (now_us < next_tick_us_) return;
  ++counters_.ticks;
  if (next_tick_us_ != 0 && now_us >= next_tick_us_ + period_us_) {
    ++counters_.tick_overruns;
    next_tick_us_ = now_us + period_us_;
  } else {
    next_tick_us_ = (next_tick_us_ == 0 ? now_us : next_tick_us_) + period_us_;
  }
  drive_state(now_us, sink);
  if (state_ == ClientState::kStreaming) send_commands(sink, targets_epoch_ != epoch_);
}

ClientHealth ActuatorClient::health(std::uint64_t now_us) const {
  ClientHealth h;
  h.node_seen = node_seen_;
  h.node_heartbeat_lost =
      node_seen_ && now_us - last_node_heartbeat_us_ > 3ULL * config_.node_heartbeat_period_us;
  h.status_stale = last_status_us_ == 0 || now_us - last_status_us_ > config_.status_stale_us;
  h.node_state = node_state_;
  h.node_reason = node_reason_;
  h.fault = fault_;
  h.last_emcy = last_emcy_;
  h.last_bus_error = last_bus_error_;
  return h;
}

}  // namespace swimbench::drivers
