#pragma once
// One trial on the simulated plant, in one process and in simulated time (faster than real
// time): the host's actuator client streams the plan through the actuator map to the plant's own
// controller frame by frame, the plant's camera renders every frame and the tracker measures it,
// as on the bench. The trial ramps the gait in over its first cycles, lets it settle, then
// measures: displacement per cycle from the tracked body, cost from the measured curvature field
// with the model's reduced metric, their ratio the measured efficiency. The plant's own pose is
// kept beside it, to grade the measurement (never used by it).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/optimizer/fluid.hpp"
#include "swimbench/optimizer/gait.hpp"
#include "swimbench/optimizer/gait_file.hpp"
#include "swimbench/optimizer/shape_mode.hpp"

namespace swimbench::bench {

struct TrialSpec {
  optimizer::Design modes;  // the design and gait to run (curvature in 1/L)
  optimizer::Gait gait{std::vector<std::vector<double>>{{0.0, 0.0, 0.0}}};
  double period_s = 1.0;
  int ramp_cycles = 1;      // amplitude from 0 to 1 over these
  int settle_cycles = 1;    // then at full amplitude before measuring
  int measure_cycles = 3;   // measured
  int ramp_out_cycles = 1;  // amplitude back to 0 over these (not measured)
  int phase_bins = 20;      // measured curvature field: phases
  int field_points = 20;    // and points along the body, for the cost
  // The safety supervisor's outside inputs: polled every millisecond; a non-empty answer (an
  // e-stop from the keyboard or LCM, say) vents the actuators and aborts the trial with it.
  std::function<std::string()> abort_requested;
  int max_lost_frames = 30;  // consecutive untracked frames that abort the trial (0.5 s at 60)
};

// A trial of a command file with the experiment's timing.
TrialSpec trial_spec(const optimizer::GaitFile& command, double period_s, int measure_cycles,
                     int settle_cycles);

// Faults a test injects into the simulated plant (seconds from the start of the plan; < 0: none).
struct SimulatedFaults {
  double bus_cut_at_s = -1;      // no host frame reaches the robot from then on
  double camera_dark_at_s = -1;  // the camera sees an empty tank from then on
  bool robot_unpowered = false;  // the robot's board never boots: no controller answers
};

struct TrialResult {
  bool valid = false;
  std::string reason;               // why not valid
  double displacement = 0.0;        // measured, body lengths per cycle, forward (x)
  double cost = 0.0;                // from the measured curvature field
  double efficiency = 0.0;          // displacement / cost
  double truth_displacement = 0.0;  // the plant's own, same window (simulation only)
  int frames = 0, valid_frames = 0;
  Eigen::MatrixXd measured_field;  // phase x s, 1/L
  // Each measured cycle on its own (its displacement, the cost of its own field): the spread.
  std::vector<double> cycle_displacement, cycle_cost, cycle_efficiency;
  // The tracked centre over the measured cycles: (t from the start of measuring, x, y), metres.
  std::vector<std::array<double, 3>> trajectory;
  bool aborted = false;  // by the safety supervisor (the reason says why)
  // The rig was not ready (no robot streaming, a node missing): the trial never started.
  bool not_started = false;
  // The actuators' positive work per measured cycle (J), from the power the robot reports (NaN
  // where it reports none), and the energy objective: displacement per joule (L / J).
  double energy_per_cycle = std::nan("");
  double energy_efficiency = std::nan("");
  double truth_energy_per_cycle = std::nan("");  // the plant's own, same window (simulation)
};

// How the simulated camera sees the body: rendered and tracked as on the bench, or (for the
// grader's many trials) the plant's true backbone and curvature at the camera's rate.
enum class SimulatedCamera { Rendered, Truth };

// `model_fluid`: the fluid the cost is computed with (the model's, not the plant's).
TrialResult run_simulated_trial(const PlantSetup& plant, const TrialSpec& spec,
                                const optimizer::FluidModel& model_fluid,
                                const SimulatedFaults& faults = {},
                                SimulatedCamera camera = SimulatedCamera::Rendered,
                                const optimizer::Design* host_shapes = nullptr,
                                const vision::CameraCalibration* tracking = nullptr);
// `host_shapes`: the actuator shapes the host's actuator map believes (the lab's model); null:
// the plant's own nominal shapes. `tracking`: the calibration the host tracks the frames with
// (the lab's, from `swimbench calibrate`); null: the exact lens that drew them.
// std::invalid_argument when its image size is not the camera's.

}  // namespace swimbench::bench
