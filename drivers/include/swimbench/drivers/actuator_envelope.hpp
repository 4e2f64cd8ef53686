#pragma once
// The configured safety envelope every setpoint passes through on its way to the bus, whoever
// asked for it: a magnitude range per channel and a slew limit per control tick. Clamps are
// counted so that an operator sees when a gait asks for more than the robot may do.
#include <array>
#include <cstdint>
#include <string>

#include "swimbench/drivers/actuator_protocol.hpp"

namespace swimbench::drivers {

struct ChannelLimits {
  double min = -1.0;  // normalised command
  double max = 1.0;
  double max_step = 0.05;  // per control tick
};

struct EnvelopeCounters {
  std::uint64_t magnitude_clamps = 0;
  std::uint64_t slew_clamps = 0;
  std::uint64_t rejected_not_finite = 0;
};

class ActuatorEnvelope {
 public:
  ActuatorEnvelope() = default;
  explicit ActuatorEnvelope(unsigned channels, const ChannelLimits& limits = {});
  // Empty if usable, else why not (the safe value 0 must lie inside every range).
  std::string validate() const;

  unsigned channels() const { return channels_; }
  ChannelLimits& limits(unsigned channel) { return limits_[channel]; }
  const ChannelLimits& limits(unsigned channel) const { return limits_[channel]; }

  // The value to send this tick on `channel`, given the wanted value and what was sent last tick.
  double apply(unsigned channel, double wanted, double last_sent);
  const EnvelopeCounters& counters() const { return counters_; }

 private:
  unsigned channels_ = 0;
  std::array<ChannelLimits, kMaxChannels> limits_{};
  EnvelopeCounters counters_;
};

}  // namespace swimbench::drivers
