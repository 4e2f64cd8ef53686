#pragma once
// One trial run over LCM against the bench's nodes, in real time: the same trial as
// simulated_trial.hpp (ramp in, settle, measure, ramp out; the same measurement), but the setpoints
// go out as ACTUATOR_COMMANDs to the actuate node, the body comes back as BODY_STATE from the track
// node, and the supervisor watches ACTUATOR_STATUS. Against the simulated plant (PLANT_RESET puts
// the robot back before each trial, PLANT_TRUTH grades the measurement) or the tank (the operator
// is asked to put the robot back when it is near a wall; no truth).
#include <functional>
#include <memory>
#include <string>

#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/bench/trial/experiment.hpp"
#include "swimbench/bench/trial/trial_spec.hpp"

namespace swimbench::bench {

struct LcmTrialSetup {
  std::string lcm_url;  // empty: LCM_DEFAULT_URL
  // The host's view of the robot: the actuators' nominal shapes (unit gains) for the actuator
  // map, the body length, the tank, the wall margin, the camera rate.
  PlantSetup plant;
  bool simulation = true;
  // Tank only: blocks until the operator has put the robot back (e.g. a prompt on the terminal).
  std::function<void(const std::string& why)> reposition;
  double command_rate_hz = 100;
};

class LcmTrialRunner {
 public:
  // Throws std::runtime_error when the LCM provider does not start.
  explicit LcmTrialRunner(LcmTrialSetup setup);
  ~LcmTrialRunner();
  LcmTrialRunner(const LcmTrialRunner&) = delete;
  LcmTrialRunner& operator=(const LcmTrialRunner&) = delete;

  // The shared trial sequence (trial_sequencer.hpp) through the LCM adapter.
  TrialResult run(const TrialSpec& spec, const optimizer::FluidModel& model_fluid);
  // The trial's outcome on TRIAL_RESULT, for the operator page and recorders.
  void publish_result(const TrialProgress& progress);
  struct State;  // the LCM session and what the nodes said last (lcm_trial.cpp)

 private:
  LcmTrialSetup setup_;
  std::unique_ptr<State> state_;
};

}  // namespace swimbench::bench
