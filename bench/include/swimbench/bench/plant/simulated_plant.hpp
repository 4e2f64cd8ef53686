#pragma once
// The simulated robot behind the robot's own CAN protocol: the robot-side controller logic of
// drivers/ (unchanged: the same NodeController a board runs), per-channel actuator dynamics, and
// the swimming body in a tank with walls. A loop feeds it the bus's frames and time; it answers
// with the controller's frames. The body is either model (plant YAML `body.model`).
#include <memory>
#include <vector>

#include "swimbench/bench/plant/actuator_dynamics.hpp"
#include "swimbench/bench/plant/elastic_body.hpp"
#include "swimbench/bench/plant/swimming_body.hpp"
#include "swimbench/drivers/node_controller.hpp"
#include "swimbench/vision/frame_renderer.hpp"

namespace swimbench::bench {

enum class BodyModel { Kinematic, Elastic };

struct PlantConfig {
  BodyModel body_model = BodyModel::Kinematic;
  ElasticBodyParams elastic;  // body_model Elastic: stiffness, damping, water (its own length and
                              // segments are body_length and segments below)
  drivers::NodeControllerConfig controller;  // protocol.channels = the actuator count
  optimizer::Design actuator_shapes;         // one bending shape per actuator (1/L per unit state)
  std::vector<ActuatorModel> actuators;      // one per actuator
  optimizer::FluidModel fluid;               // the plant's own water, not the optimiser's
  double body_length = 0.3;
  int segments = 100;
  Tank tank;
};

struct PlantTruth {
  double t = 0;         // seconds
  optimizer::SE2 pose;  // reported frame in the tank, metres
  std::vector<double> actuator_states;
  std::vector<double> setpoints;        // what the controller applies (normalised)
  double wall_clearance = 0;            // metres from the nearest wall
  std::vector<double> actuator_moment;  // N m (elastic body; 0 for the kinematic one)
  std::vector<double> actuator_power;   // W, mean over the last step (elastic body)
  bool body_finite = true;              // false: the body's state stopped being finite
};

class SimulatedPlant {
 public:
  explicit SimulatedPlant(const PlantConfig& config);

  void boot(std::uint64_t now_us);
  void on_frame(const drivers::CanFrame& frame, std::uint64_t now_us);
  // Runs the controller's tick, the actuators and the body up to now.
  void step(std::uint64_t now_us);
  bool pop_frame(drivers::CanFrame& frame) { return controller_.pop_outbox(frame); }

  PlantTruth truth() const;
  const PlantBody& body() const { return *body_; }
  const drivers::NodeController& controller() const { return controller_; }
  void reposition(const optimizer::SE2& pose) { body_->reposition(pose); }
  // A simulation reset: shape and pose at once (the actuators are set to those states).
  void place(const Eigen::VectorXd& states, const optimizer::SE2& pose);
  // What the overhead camera sees now (the renderer of vision/, so the tracker's tests and the
  // plant's camera are the same images).
  cv::Mat camera_frame(vision::FrameRenderer& renderer) const;

 private:
  PlantConfig config_;
  drivers::NodeController controller_;
  std::vector<ActuatorDynamics> actuators_;
  std::unique_ptr<PlantBody> body_;
  std::uint64_t last_us_ = 0;
  std::uint64_t start_us_ = 0;
};

}  // namespace swimbench::bench
