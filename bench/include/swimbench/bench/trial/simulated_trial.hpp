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
#include "swimbench/bench/trial/trial_spec.hpp"
#include "swimbench/optimizer/fluid.hpp"
#include "swimbench/optimizer/gait.hpp"
#include "swimbench/optimizer/gait_file.hpp"
#include "swimbench/optimizer/shape_mode.hpp"

namespace swimbench::bench {

// Faults a test injects into the simulated plant (seconds from the start of the plan; < 0: none).
struct SimulatedFaults {
  double bus_cut_at_s = -1;        // no host frame reaches the robot from then on
  double camera_dark_at_s = -1;    // the camera sees an empty tank from then on
  double camera_silent_at_s = -1;  // no frame reaches the host from then on (a dead tracker)
  bool robot_unpowered = false;    // the robot's board never boots: no controller answers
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
