#include "swimbench/drivers/actuator_envelope.hpp"

#include <cmath>

namespace swimbench::drivers {

ActuatorEnvelope::ActuatorEnvelope(unsigned channels, const ChannelLimits& limits)
    : channels_(channels) {
  limits_.fill(limits);
}

std::string ActuatorEnvelope::validate() const {
  if (channels_ < 1 || channels_ > kMaxChannels) return "envelope needs 1..16 channels";
  for (unsigned c = 0; c < channels_; ++c) {
    const ChannelLimits& l = limits_[c];
    const std::string at = "channel " + std::to_string(c) + ": ";
    if (!std::isfinite(l.min) || !std::isfinite(l.max) || !std::isfinite(l.max_step)) {
      return at + "limits must be finite";
    }
    if (!(l.min <= 0.0 && 0.0 <= l.max)) return at + "range must contain the safe value 0";
    if (!(l.max_step > 0.0)) return at + "max_step must be positive";
    if (std::abs(l.min) > from_raw(32767) || std::abs(l.max) > from_raw(32767)) {
      return at + "range beyond what a setpoint can encode (+-3.2767)";
    }
  }
  return "";
}

double ActuatorEnvelope::apply(unsigned channel, double wanted, double last_sent) {
  const ChannelLimits& l = limits_[channel];
  if (!std::isfinite(wanted)) {
    ++counters_.rejected_not_finite;
    wanted = last_sent;
  }
  double v = wanted;
  if (v > l.max || v < l.min) {
    v = v > l.max ? l.max : l.min;
    ++counters_.magnitude_clamps;
  }
  const double step = v - last_sent;
  if (std::abs(step) > l.max_step) {
    v = last_sent + (step > 0 ? l.max_step : -l.max_step);
    ++counters_.slew_clamps;
  }
  // last_sent may itself be outside after a limit change; the range wins over the slew.
  if (v > l.max) v = l.max;
  if (v < l.min) v = l.min;
  return v;
}

}  // namespace swimbench::drivers
