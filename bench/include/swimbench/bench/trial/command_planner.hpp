#pragma once
// From a model of the robot's actuators (their realised shapes per unit setpoint, their lag) and
// of the fluid to the setpoints that swim it best: the gait of the realised actuator states is
// optimised (optimizer::co_optimize, the design fixed: it is what the actuators are), the lag is
// undone (u = x + tau dx/dt) and the whole plan scaled, if need be, into the envelope. Used on
// the identified model in closed loop and on the simulated plant's true one to grade it.
#include <Eigen/Core>
#include <string>

#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::bench {

struct ActuatorFluidModel {
  optimizer::Design realised;  // curvature per unit setpoint, 1/L, one mode per actuator
  double time_constant = 0.0;  // seconds
  optimizer::FluidModel fluid;
};

struct CommandPlan {
  // What the host sends: its own (believed) actuator shapes as modes, the setpoints as the gait,
  // so the actuator map turns it into exactly these setpoints.
  optimizer::GaitFile command;
  optimizer::GaitFile realised;  // the model's view: realised shapes, actuator states
  double predicted_efficiency = 0.0;
  double envelope_scale = 1.0;  // < 1: the optimum asked for more than the envelope allows
  int evaluations = 0;
  std::string termination;
};

struct PlannerOptions {
  double period_s = 1.0;
  double limit = 0.95;      // |setpoint| at most this
  int control_points = 12;  // of each actuator state's gait in the optimisation
  int command_points = 24;  // of each setpoint's gait in the command
  int max_evaluations = 150;
  int segments = 60;
};

// `start`: the setpoints to begin from (samples over one cycle x actuators).
CommandPlan plan_commands(const ActuatorFluidModel& model, const optimizer::Design& command_shapes,
                          const Eigen::MatrixXd& start, const PlannerOptions& options);

// What `model` predicts these setpoints (samples over one cycle x actuators) achieve: the
// efficiency of the lagged states on the realised shapes in the model's fluid.
double predicted_efficiency(const ActuatorFluidModel& model, const Eigen::MatrixXd& setpoints,
                            const PlannerOptions& options);

// The setpoints the actuator map makes of a gait file over one cycle (samples x actuators).
Eigen::MatrixXd command_setpoints(const PlantSetup& plant, const optimizer::GaitFile& gait,
                                  int samples);

// A command file that asks for exactly these setpoints (samples x actuators) of the plant.
optimizer::GaitFile setpoint_gait(const PlantSetup& plant, const Eigen::MatrixXd& setpoints,
                                  int points, const optimizer::FluidModel& fluid);

// The plant's optimum on its own truth, the best of several starts (the search is local): the
// given setpoints (the open-loop model optimum's, say) and a travelling wave along the actuators
// each way. Compared by efficiency in the direction `sign` (+1 forward, -1 backward).
CommandPlan plant_optimum(const PlantSetup& plant, const Eigen::MatrixXd& start, double sign,
                          const PlannerOptions& options);

// The simulated plant's own truth as an ActuatorFluidModel (its shapes times its gains, its lag,
// its fluid): what `optimize --plant-config` optimises against.
ActuatorFluidModel plant_truth(const PlantSetup& plant);

}  // namespace swimbench::bench
