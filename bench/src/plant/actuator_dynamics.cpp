#include "swimbench/bench/plant/actuator_dynamics.hpp"

#include <algorithm>
#include <cmath>

namespace swimbench::bench {

double ActuatorDynamics::settled(double u) const {
  double v = 0.0;
  if (std::abs(u) > model_.dead_band) v = u > 0 ? u - model_.dead_band : u + model_.dead_band;
  return std::clamp(model_.gain * v, -model_.saturation, model_.saturation);
}

void ActuatorDynamics::reset(double state) {
  state_ = backlash_ = state;
  pending_.clear();
  applied_ = 0.0;
}

// The setpoint as it was dead_time ago (held at the last one through the delay). A setpoint
// holds from the start of its step, so it is stamped with that time.
double ActuatorDynamics::delayed(double setpoint, double dt) {
  const double since = clock_;
  clock_ += dt;
  if (model_.dead_time <= 0) return setpoint;
  pending_.emplace_back(since, setpoint);
  while (!pending_.empty() && pending_.front().first <= clock_ - model_.dead_time + 1e-12) {
    applied_ = pending_.front().second;
    pending_.pop_front();
  }
  return applied_;
}

double ActuatorDynamics::step(double setpoint, double dt) {
  const double target = settled(delayed(setpoint, dt));
  const double half = 0.5 * model_.hysteresis;
  if (target > backlash_ + half) backlash_ = target - half;
  if (target < backlash_ - half) backlash_ = target + half;
  if (model_.time_constant <= 0) {
    state_ = backlash_;
  } else {
    state_ += (backlash_ - state_) * (1.0 - std::exp(-dt / model_.time_constant));
  }
  return state_;
}

}  // namespace swimbench::bench
