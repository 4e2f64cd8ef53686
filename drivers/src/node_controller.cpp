#include "swimbench/drivers/node_controller.hpp"

namespace swimbench::drivers {
namespace {

std::uint16_t emcy_code(VentReason reason) {
  switch (reason) {
    case VentReason::kHostHeartbeatLost:
      return kEmcyHeartbeat;
    case VentReason::kCommandTimeout:
      return kEmcyCommandTimeout;
    case VentReason::kEstop:
      return kEmcyEstop;
    case VentReason::kCommandIntegrity:
      return kEmcyCommandIntegrity;
    case VentReason::kHostStop:
      return kEmcyHostStop;
    case VentReason::kSensorFault:
      return kEmcySensor;
    default:
      return kEmcyErrorReset;
  }
}

}  // namespace

NodeController::NodeController(const NodeControllerConfig& config)
    : config_(config), protocol_(config.protocol) {
  setpoint_ = config_.safe_raw;
}

void NodeController::emit(const CanFrame& frame) {
  if (outbox_count_ == kOutboxSize) {
    // Keep the newest: drop the oldest, which is the most stale.
    outbox_head_ = (outbox_head_ + 1) % kOutboxSize;
    --outbox_count_;
    ++counters_.outbox_overflow;
  }
  outbox_[(outbox_head_ + outbox_count_) % kOutboxSize] = frame;
  ++outbox_count_;
}

bool NodeController::pop_outbox(CanFrame& frame) {
  if (outbox_count_ == 0) return false;
  frame = outbox_[outbox_head_];
  outbox_head_ = (outbox_head_ + 1) % kOutboxSize;
  --outbox_count_;
  return true;
}

void NodeController::boot(std::uint64_t now_us) {
  state_ = NodeState::kBoot;
  setpoint_ = config_.safe_raw;
  channel_state_.fill(ChannelState::kVented);
  // CANopen boot-up message: a heartbeat with state 0.
  CanFrame bootup = protocol_.encode_node_heartbeat(NodeState::kBoot, VentReason::kNone);
  bootup.len = 1;
  emit(bootup);
  state_ = NodeState::kPreOperational;
  next_heartbeat_us_ = now_us + config_.heartbeat_period_us;
  next_status_us_ = now_us + config_.status_period_us;
}

void NodeController::vent(VentReason reason, std::uint64_t now_us, bool fault) {
  setpoint_ = config_.safe_raw;
  reason_ = reason;
  vented_at_us_ = now_us;
  ++counters_.vents;
  const ChannelState s = fault ? ChannelState::kFault : ChannelState::kVented;
  channel_state_.fill(s);
  counter_seen_.fill(false);
  if (fault) {
    state_ = NodeState::kStopped;
    EmcyMessage m;
    m.code = emcy_code(reason);
    m.error_register = 0x01;  // generic error
    m.reason = reason;
    emit(protocol_.encode_emcy(m));
  } else {
    state_ = NodeState::kPreOperational;
  }
  // Say it at once rather than at the next heartbeat period.
  emit(protocol_.encode_node_heartbeat(state_, reason_));
}

void NodeController::on_nmt(const DecodedFrame& d, std::uint64_t now_us) {
  if (d.target_node != 0 && d.target_node != config_.protocol.node_id) return;
  switch (d.nmt) {
    case NmtCommand::kStart: {
      const bool host_alive =
          host_seen_ && now_us - last_host_heartbeat_us_ <= config_.watchdog_timeout_us;
      if (state_ != NodeState::kPreOperational || !host_alive) {
        if (state_ != NodeState::kOperational) ++counters_.enable_refused;
        return;
      }
      state_ = NodeState::kOperational;
      reason_ = VentReason::kNone;
      last_command_us_ = now_us;  // the watchdog counts from the enable
      counter_seen_.fill(false);
      channel_state_.fill(ChannelState::kActive);
      emit(protocol_.encode_node_heartbeat(state_, reason_));
      return;
    }
    case NmtCommand::kStop:
      vent(VentReason::kHostStop, now_us, true);
      return;
    case NmtCommand::kEnterPreOperational:
      if (state_ == NodeState::kOperational) vent(VentReason::kDisabled, now_us, false);
      return;
    case NmtCommand::kResetNode: {
      const bool was_fault = state_ == NodeState::kStopped;
      setpoint_ = config_.safe_raw;
      channel_state_.fill(ChannelState::kVented);
      counter_seen_.fill(false);
      consecutive_crc_errors_ = 0;
      reason_ = VentReason::kNone;
      state_ = NodeState::kPreOperational;
      if (was_fault) {
        EmcyMessage m;
        m.code = kEmcyErrorReset;
        emit(protocol_.encode_emcy(m));
      }
      emit(protocol_.encode_node_heartbeat(state_, reason_));
      return;
    }
  }
}

void NodeController::on_command(const DecodedFrame& d, std::uint64_t now_us) {
  if (d.error == DecodeError::kChecksum) {
    ++counters_.rejected_checksum;
    if (state_ == NodeState::kOperational && ++consecutive_crc_errors_ >= config_.crc_error_limit) {
      vent(VentReason::kCommandIntegrity, now_us, true);
    }
    return;
  }
  if (d.error != DecodeError::kNone) {
    ++counters_.rejected_format;
    return;
  }
  if (state_ != NodeState::kOperational) {
    ++counters_.rejected_not_operational;
    return;
  }
  consecutive_crc_errors_ = 0;
  const bool fd = config_.protocol.fd;
  const unsigned slot = fd ? 0U : d.block.first_channel / kChannelsPerClassicFrame;
  const unsigned modulus = fd ? 256U : 16U;
  if (counter_seen_[slot]) {
    const unsigned delta = (d.block.counter + modulus - last_counter_[slot]) % modulus;
    if (delta == 0) {
      ++counters_.rejected_repeated;
      return;
    }
    if (delta > config_.max_counter_delta) {
      // Out of sequence: refuse this one, resynchronise on it so the stream goes on next tick.
      ++counters_.rejected_sequence;
      last_counter_[slot] = d.block.counter;
      return;
    }
    counters_.lost += delta - 1;
  }
  counter_seen_[slot] = true;
  last_counter_[slot] = d.block.counter;
  for (unsigned k = 0; k < d.block.count; ++k) {
    const unsigned c = d.block.first_channel + k;
    std::int16_t v = d.block.raw[k];
    ChannelState s = ChannelState::kActive;
    if (v > config_.max_raw || v < -config_.max_raw) {
      v = v > 0 ? config_.max_raw : static_cast<std::int16_t>(-config_.max_raw);
      s = ChannelState::kSaturated;
      ++counters_.clamped;
    }
    setpoint_[c] = v;
    channel_state_[c] = s;
  }
  ++counters_.accepted;
  last_command_us_ = now_us;
}

void NodeController::on_frame(const CanFrame& frame, std::uint64_t now_us) {
  const DecodedFrame d = protocol_.decode(frame);
  switch (d.kind) {
    case FrameKind::kHostHeartbeat:
      if (d.error == DecodeError::kNone) {
        host_seen_ = true;
        last_host_heartbeat_us_ = now_us;
      }
      return;
    case FrameKind::kNmt:
      if (d.error == DecodeError::kNone) on_nmt(d, now_us);
      return;
    case FrameKind::kEstop:
      if (d.error == DecodeError::kNone &&
          (d.target_node == 0 || d.target_node == config_.protocol.node_id)) {
        vent(VentReason::kEstop, now_us, true);
      }
      return;
    case FrameKind::kCommand:
      on_command(d, now_us);
      return;
    default:
      return;  // our own status/heartbeat/EMCY echoed back, or other traffic
  }
}

void NodeController::send_status() {
  const unsigned n = frames_per_tick(config_.protocol);
  for (unsigned i = 0; i < n; ++i) {
    std::array<std::int16_t, kMaxChannels> raw{};
    std::array<ChannelState, kMaxChannels> st{};
    raw = measured_;
    st = channel_state_;
    emit(protocol_.encode_status(i, status_counter_, raw, st));
  }
  for (unsigned i = 0; config_.report_power && i < n; ++i)
    emit(protocol_.encode_power(i, status_counter_, power_));
  status_counter_ = static_cast<std::uint8_t>(status_counter_ + 1);
  if (!config_.protocol.fd) status_counter_ &= 0xF;
}

void NodeController::tick(std::uint64_t now_us) {
  if (state_ == NodeState::kBoot) return;
  if (state_ == NodeState::kOperational) {
    if (now_us - last_host_heartbeat_us_ > config_.watchdog_timeout_us) {
      vent(VentReason::kHostHeartbeatLost, now_us, true);
    } else if (now_us - last_command_us_ > config_.watchdog_timeout_us) {
      vent(VentReason::kCommandTimeout, now_us, true);
    }
  }
  if (now_us >= next_heartbeat_us_) {
    emit(protocol_.encode_node_heartbeat(state_, reason_));
    next_heartbeat_us_ = now_us + config_.heartbeat_period_us;
  }
  if (now_us >= next_status_us_) {
    send_status();
    next_status_us_ = now_us + config_.status_period_us;
  }
}

void NodeController::report_sensor_fault(std::uint64_t now_us) {
  if (state_ != NodeState::kStopped || reason_ != VentReason::kSensorFault)
    vent(VentReason::kSensorFault, now_us, true);
}

void NodeController::set_measured(unsigned channel, std::int16_t raw) {
  if (channel < kMaxChannels) measured_[channel] = raw;
}

void NodeController::set_power(unsigned channel, std::int16_t milliwatts) {
  if (channel < kMaxChannels) power_[channel] = milliwatts;
}

}  // namespace swimbench::drivers
