#include "swimbench/bench/trial/simulated_trial.hpp"

#include <algorithm>
#include <cmath>

#include "swimbench/bench/nodes/actuator_map.hpp"
#include "swimbench/drivers/actuator_client.hpp"
#include "swimbench/optimizer/measured_cost.hpp"
#include "swimbench/vision/body_tracker.hpp"
#include "swimbench/vision/cycle_analysis.hpp"
#include "swimbench/vision/frame_renderer.hpp"

namespace swimbench::bench {
namespace {

namespace drv = swimbench::drivers;
namespace vis = swimbench::vision;

// Frames between host and robot, delivered at the next millisecond as a bus would.
class FrameQueue : public drv::FrameSink {
 public:
  bool send(const drv::CanFrame& frame) override {
    frames.push_back(frame);
    return true;
  }
  std::vector<drv::CanFrame> frames;
};

// The phase-averaged field (bins x tracker points, 1/m) at `points` evenly spaced points, in 1/L.
Eigen::MatrixXd resample_field(const vis::MeasuredCurvatureField& f, int points, double length) {
  Eigen::MatrixXd out(f.phase_bins, points);
  for (int k = 0; k < f.phase_bins; ++k)
    for (int j = 0; j < points; ++j) {
      const double u = static_cast<double>(j) / (points - 1) * (f.s_points - 1);
      const int i = std::min(static_cast<int>(u), f.s_points - 2);
      const double w = u - i;
      out(k, j) = length * ((1 - w) * f.at(k, i) + w * f.at(k, i + 1));
    }
  return out;
}

}  // namespace

TrialResult run_simulated_trial(const PlantSetup& setup, const TrialSpec& spec,
                                const optimizer::FluidModel& model_fluid) {
  SimulatedPlant plant(setup.plant);
  const int channels = static_cast<int>(setup.plant.actuators.size());
  drv::ActuatorClientConfig cc;
  cc.protocol = setup.plant.controller.protocol;
  cc.envelope = drv::ActuatorEnvelope(static_cast<unsigned>(channels), {-1.0, 1.0, 0.05});
  drv::ActuatorClient client(cc);
  // What the host believes the actuators do: their nominal shapes at unit gain.
  const ActuatorMap map(setup.plant.actuator_shapes, std::vector<double>(channels, 1.0));

  const CameraConfig& cam = setup.camera;
  const vis::CameraCalibration cal =
      vis::lens_camera(cam.width, cam.height, cam.pixels_per_metre, cam.lens);
  vis::BodyAppearance look;
  look.length = setup.plant.body_length;
  look.max_half_width = setup.max_half_width;
  vis::SceneEffects effects;
  effects.noise_sigma = cam.noise;
  vis::FrameRenderer renderer(cal, look, effects, setup.seed);
  vis::TrackerOptions to;
  to.body_length = setup.plant.body_length;
  to.max_half_width = setup.max_half_width;
  vis::BodyTracker tracker(cal, to);

  TrialResult r;
  const double period = spec.period_s;
  const std::uint64_t frame_us = static_cast<std::uint64_t>(std::llround(1e6 / cam.fps));
  std::uint64_t now = 0, next_frame = 0, plan_start = 0;
  bool started = false;
  const double before = spec.ramp_cycles + spec.settle_cycles;
  const double total = before + spec.measure_cycles;
  plant.boot(now);
  client.enable(now);
  FrameQueue to_robot;
  std::vector<vis::TrackedFrame> tracked;
  optimizer::SE2 pose_start, pose_end;
  bool measuring = false;
  const std::uint64_t give_up = 5000000;  // the controller must be streaming within 5 s
  for (;;) {
    now += 1000;
    drv::CanFrame f;
    while (plant.pop_frame(f)) client.on_frame(f, now);
    if (!started && client.state() == drv::ClientState::kStreaming) {
      started = true;
      plan_start = now;
    }
    if (!started && now > give_up) {
      r.reason = std::string("the controller never streamed: ") + drv::describe(client.state());
      return r;
    }
    std::vector<double> targets(channels, 0.0);
    double cycles = 0.0;
    if (started) {
      cycles = static_cast<double>(now - plan_start) * 1e-6 / period;
      if (cycles >= total) break;
      const double ramp = spec.ramp_cycles > 0 ? std::min(1.0, cycles / spec.ramp_cycles) : 1.0;
      targets = map.setpoints(spec.modes, ramp * spec.gait.shape(std::fmod(cycles, 1.0)));
      if (client.state() != drv::ClientState::kStreaming) {
        r.reason = std::string("actuator client left streaming: ") + drv::describe(client.state());
        return r;
      }
    }
    client.set_targets(targets.data(), static_cast<unsigned>(channels), now);
    to_robot.frames.clear();
    client.tick(now, to_robot);
    for (const auto& frame : to_robot.frames) plant.on_frame(frame, now);
    plant.step(now);
    if (started && cycles >= before && !measuring) {
      measuring = true;
      pose_start = plant.body().pose();
    }
    if (now >= next_frame) {
      next_frame += frame_us;
      if (measuring) {
        const cv::Mat img = plant.camera_frame(renderer);
        const double t = static_cast<double>(now) * 1e-6;
        tracked.push_back(tracker.track(img, r.frames++, t));
        if (tracked.back().valid) ++r.valid_frames;
      }
    }
  }
  pose_end = plant.body().pose();
  const double length = setup.plant.body_length;
  const optimizer::SE2 net = pose_start.inverse() * pose_end;
  r.truth_displacement = net.x() / length / spec.measure_cycles;  // reported frame, per cycle

  std::vector<vis::TrackedFrame> valid;
  for (const auto& t : tracked)
    if (t.valid) valid.push_back(t);
  if (r.frames == 0 || r.valid_frames < 0.9 * r.frames) {
    r.reason = "tracking lost: " + std::to_string(r.valid_frames) + " of " +
               std::to_string(r.frames) + " frames valid";
    return r;
  }
  const double t0 = valid.front().t;
  const vis::CycleDisplacement d = vis::displacement_per_cycle(valid, period, t0, 3.0 / cam.fps);
  if (!d.valid) {
    r.reason = "displacement per cycle: " + d.reason;
    return r;
  }
  r.displacement = d.x / length;
  const vis::MeasuredCurvatureField field =
      vis::phase_averaged_curvature(valid, period, t0, spec.phase_bins);
  r.measured_field = resample_field(field, spec.field_points, length);
  if (!r.measured_field.allFinite()) {
    r.reason = "a phase of the cycle has no valid frame";
    return r;
  }
  r.cost = optimizer::measured_cost(r.measured_field, model_fluid);
  r.efficiency = r.displacement / r.cost;
  r.valid = true;
  return r;
}

}  // namespace swimbench::bench
