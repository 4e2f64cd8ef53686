#include "swimbench/bench/plant/actuator_dynamics.hpp"

#include <algorithm>
#include <cmath>

namespace swimbench::bench {

double ActuatorDynamics::settled(double u) const {
  double v = 0.0;
  if (std::abs(u) > model_.dead_band) v = u > 0 ? u - model_.dead_band : u + model_.dead_band;
  return std::clamp(model_.gain * v, -model_.saturation, model_.saturation);
}

double ActuatorDynamics::step(double setpoint, double dt) {
  const double target = settled(setpoint);
  if (model_.time_constant <= 0) {
    state_ = target;
  } else {
    state_ += (target - state_) * (1.0 - std::exp(-dt / model_.time_constant));
  }
  return state_;
}

}  // namespace swimbench::bench
