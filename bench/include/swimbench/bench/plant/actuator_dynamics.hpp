#pragma once
// One soft actuator as the plant sees it: what it is told (a normalised setpoint from the
// controller) is not what it does. A dead band, a gain error, saturation, and a first-order lag.
namespace swimbench::bench {

struct ActuatorModel {
  double time_constant = 0.08;  // seconds (0: follows at once)
  double gain = 1.0;            // realised state per unit setpoint
  double saturation = 1.2;      // |state| never exceeds this
  double dead_band = 0.0;       // |setpoint| below this does nothing; above it, offset by it
};

class ActuatorDynamics {
 public:
  explicit ActuatorDynamics(const ActuatorModel& model) : model_(model) {}
  // Advances by dt seconds towards the state the setpoint asks for; exact for a held setpoint.
  double step(double setpoint, double dt);
  double state() const { return state_; }
  void reset(double state = 0.0) { state_ = state; }
  // The state a held setpoint settles to.
  double settled(double setpoint) const;

 private:
  ActuatorModel model_;
  double state_ = 0.0;
};

}  // namespace swimbench::bench
