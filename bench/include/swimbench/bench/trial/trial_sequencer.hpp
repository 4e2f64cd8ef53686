#pragma once
// The one trial sequence for every way of running a trial: ramp the gait in, let it settle,
// measure, ramp out; the safety supervisor (outside aborts, actuator faults and lost heartbeats,
// the wall, lost tracking) and the measurement (trial_measurement.hpp). The rig is the adapter.
#include "swimbench/bench/plant/actuator_map.hpp"
#include "swimbench/bench/trial/trial_rig.hpp"
#include "swimbench/bench/trial/trial_spec.hpp"

namespace swimbench::bench {

// The host's view of the robot: how its setpoints bend it, its length, the wall margin, the
// camera's frame interval.
struct TrialHost {
  const ActuatorMap& map;
  double body_length = 0.3;
  double wall_margin = 0.05;
  double frame_interval = 1.0 / 60;
};

TrialResult run_trial(TrialRig& rig, const TrialSpec& spec, const TrialHost& host,
                      const optimizer::FluidModel& model_fluid);

}  // namespace swimbench::bench
