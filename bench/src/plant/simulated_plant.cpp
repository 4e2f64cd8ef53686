#include "swimbench/bench/plant/simulated_plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swimbench::bench {

namespace {

std::unique_ptr<PlantBody> make_body(const PlantConfig& c) {
  if (c.body_model == BodyModel::Kinematic)
    return std::make_unique<SwimmingBody>(c.actuator_shapes, c.fluid, c.body_length, c.segments);
  ElasticBodyParams p = c.elastic;
  p.length = c.body_length;
  p.segments = c.segments;
  return std::make_unique<ElasticBody>(c.actuator_shapes, p);
}

// The simulated board measures its actuators' power when the body can tell it (elastic).
drivers::NodeControllerConfig board(const PlantConfig& c) {
  drivers::NodeControllerConfig b = c.controller;
  b.report_power = b.report_power || c.body_model == BodyModel::Elastic;
  return b;
}

}  // namespace

SimulatedPlant::SimulatedPlant(const PlantConfig& config)
    : config_(config), controller_(board(config)), body_(make_body(config)) {
  const std::size_t n = config.actuator_shapes.size();
  if (n != config.actuators.size() || n != config.controller.protocol.channels) {
    throw std::invalid_argument(
        "plant: actuator shapes, actuator models and controller channels must agree (" +
        std::to_string(n) + ", " + std::to_string(config.actuators.size()) + ", " +
        std::to_string(config.controller.protocol.channels) + ")");
  }
  for (const auto& m : config.actuators) actuators_.emplace_back(m);
}

void SimulatedPlant::boot(std::uint64_t now_us) {
  controller_.boot(now_us);
  last_us_ = start_us_ = now_us;
}

void SimulatedPlant::on_frame(const drivers::CanFrame& frame, std::uint64_t now_us) {
  controller_.on_frame(frame, now_us);
}

void SimulatedPlant::step(std::uint64_t now_us) {
  controller_.tick(now_us);
  if (now_us <= last_us_) return;
  const double dt = static_cast<double>(now_us - last_us_) * 1e-6;
  last_us_ = now_us;
  Eigen::VectorXd states(static_cast<Eigen::Index>(actuators_.size()));
  for (std::size_t c = 0; c < actuators_.size(); ++c) {
    states[static_cast<Eigen::Index>(c)] =
        actuators_[c].step(controller_.setpoint(static_cast<unsigned>(c)), dt);
    controller_.set_measured(static_cast<unsigned>(c),
                             drivers::to_raw(states[static_cast<Eigen::Index>(c)]));
  }
  body_->advance(states, dt);
  const BodyLoads loads = body_->loads();
  for (std::size_t c = 0; c < loads.power.size() && c < actuators_.size(); ++c) {
    const double mw = std::clamp(loads.power[c] / drivers::kPowerScale, -32768.0, 32767.0);
    controller_.set_power(static_cast<unsigned>(c), static_cast<std::int16_t>(std::lround(mw)));
  }
  // A body that stopped being finite is a broken sensor to the board: vent and stop.
  if (!body_->finite()) controller_.report_sensor_fault(now_us);
}

void SimulatedPlant::place(const Eigen::VectorXd& states, const optimizer::SE2& pose) {
  for (std::size_t c = 0; c < actuators_.size(); ++c)
    actuators_[c].reset(states[static_cast<Eigen::Index>(c)]);
  body_->place(states, pose);
}

cv::Mat SimulatedPlant::camera_frame(vision::FrameRenderer& renderer) const {
  return renderer.render(body_->backbone(201));
}

PlantTruth SimulatedPlant::truth() const {
  PlantTruth t;
  t.t = static_cast<double>(last_us_ - start_us_) * 1e-6;
  t.pose = body_->pose();
  for (std::size_t c = 0; c < actuators_.size(); ++c) {
    t.actuator_states.push_back(actuators_[c].state());
    t.setpoints.push_back(controller_.setpoint(static_cast<unsigned>(c)));
  }
  t.wall_clearance = body_->wall_clearance(config_.tank);
  const BodyLoads loads = body_->loads();
  t.actuator_moment = loads.moment;
  t.actuator_power = loads.power;
  t.actuator_moment.resize(actuators_.size(), 0.0);
  t.actuator_power.resize(actuators_.size(), 0.0);
  t.body_finite = body_->finite();
  return t;
}

}  // namespace swimbench::bench
