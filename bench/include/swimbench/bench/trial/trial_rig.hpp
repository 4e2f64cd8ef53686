#pragma once
// What a trial needs of the robot, whichever way it is reached: the in-process simulated plant
// (simulated time), the simulated set's processes over LCM, or the tank's nodes over LCM (real
// time). The trial sequence (trial_sequencer.hpp) is written once against this; each way of
// running a trial is a thin adapter below it, as a simulated driver mimics a real one's command
// and status fields.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "swimbench/bench/trial/trial_spec.hpp"
#include "swimbench/optimizer/se2.hpp"
#include "swimbench/vision/body_tracker.hpp"

namespace swimbench::bench {

// The plant's own state where there is one (simulation only): never used to measure.
struct RigTruth {
  double t = 0;         // on the rig's clock
  optimizer::SE2 pose;  // reported frame in the tank, metres
  double wall_clearance = 0;
  std::vector<double> actuator_power;  // W, as the body delivered it (elastic body)
};

// Where a running trial stands, for an operator's view: nothing is decided on it.
// A trial's phases, in their order.
enum class TrialPhase { kRampIn, kSettle, kMeasure, kRampOut };

struct TrialStanding {
  TrialPhase phase = TrialPhase::kRampIn;
  double cycle = 0, cycles = 0;  // since the start; the plan's total
  double elapsed_s = 0;
  int measured_cycles = 0;  // complete so far
  // Over the complete measured cycles so far (NaN before the first, or where they do not
  // measure): body lengths per cycle, geometric cost per cycle, the actuators' positive work per
  // cycle (J).
  double displacement = std::nan(""), cost = std::nan(""), energy_per_cycle = std::nan("");
};

class TrialRig {
 public:
  virtual ~TrialRig() = default;
  // Gets the robot ready: put back where it can swim, its actuators streaming. Returns "" when
  // ready (the rig's clock then reads 0), else why not.
  virtual std::string prepare() = 0;
  // Seconds since the robot was ready.
  virtual double clock() const = 0;
  // Lets time run to `t`: simulated in process, waited for (handling messages) over LCM.
  virtual void run_until(double t) = 0;
  // How often setpoints go out (seconds).
  virtual double command_period() const = 0;
  virtual void send(const std::vector<double>& setpoints) = 0;
  // "" while the actuators stream, else what stopped them (a fault, a lost heartbeat).
  virtual std::string actuator_problem() = 0;
  // Whether the sequence needs camera frames now (a simulated camera renders only then).
  virtual void want_frames(bool wanted) = 0;
  // The tracked frames since the last call, oldest first, times on the rig's clock.
  virtual std::vector<vision::TrackedFrame> take_frames() = 0;
  virtual std::optional<RigTruth> truth() = 0;
  // Each actuator's power as the robot's board last reported it (W; NaN where it reports none).
  virtual std::vector<double> actuator_power() = 0;
  // Vents: with an e-stop (the supervisor's outside inputs, actuator faults) or by safe
  // setpoints (the wall, lost tracking: nothing is wrong with the robot).
  virtual void vent(bool estop, const std::string& why) = 0;
  // Where the trial stands, every pass of the sequence (a rig that shows it throttles it).
  virtual void report(const TrialSpec& /*spec*/, const TrialStanding& /*now*/) {}
};

}  // namespace swimbench::bench
