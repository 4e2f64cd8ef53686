#pragma once
// One soft actuator as the plant sees it: what it is told (a normalised setpoint from the
// controller) is not what it does. In order: a dead time (valve and tubing), a dead band, a gain
// error and saturation, backlash (hysteresis: a reversal must first cross the band's width),
// and a first-order lag.
#include <deque>
#include <utility>

namespace swimbench::bench {

struct ActuatorModel {
  double time_constant = 0.08;  // seconds (0: follows at once)
  double gain = 1.0;            // realised state per unit setpoint
  double saturation = 1.2;      // |state| never exceeds this
  double dead_band = 0.0;       // |setpoint| below this does nothing; above it, offset by it
  double dead_time = 0.0;       // seconds between a setpoint and its first effect
  double hysteresis = 0.0;      // backlash width, in state units
};

class ActuatorDynamics {
 public:
  explicit ActuatorDynamics(const ActuatorModel& model) : model_(model) {}
  // Advances by dt seconds towards the state the setpoint asks for; exact for a held setpoint
  // (without dead time and backlash).
  double step(double setpoint, double dt);
  double state() const { return state_; }
  void reset(double state = 0.0);
  // The state a held setpoint settles to, approached from zero (backlash left out).
  double settled(double setpoint) const;

 private:
  double delayed(double setpoint, double dt);
  ActuatorModel model_;
  double state_ = 0.0;
  double backlash_ = 0.0;  // the backlash element's output
  double clock_ = 0.0;
  std::deque<std::pair<double, double>> pending_;  // (time, setpoint) not yet through the delay
  double applied_ = 0.0;                           // the setpoint now out of the delay
};

}  // namespace swimbench::bench
