#include "swimbench/bench/trial/simulated_trial.hpp"

#include <algorithm>
#include <cmath>

#include "swimbench/bench/nodes/actuator_map.hpp"
#include "swimbench/bench/trial/trial_measurement.hpp"
#include "swimbench/drivers/actuator_client.hpp"
#include "swimbench/vision/body_tracker.hpp"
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

}  // namespace

TrialResult run_simulated_trial(const PlantSetup& setup, const TrialSpec& spec,
                                const optimizer::FluidModel& model_fluid,
                                const SimulatedFaults& faults) {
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
  const cv::Mat empty_tank =
      faults.camera_dark_at_s >= 0 ? vis::render_background(cal, look, effects) : cv::Mat();

  TrialResult r;
  const double period = spec.period_s;
  const std::uint64_t frame_us = static_cast<std::uint64_t>(std::llround(1e6 / cam.fps));
  std::uint64_t now = 0, next_frame = 0, plan_start = 0;
  bool started = false;
  const double before = spec.ramp_cycles + spec.settle_cycles;
  const double measured_end = before + spec.measure_cycles;
  // Frames a little past the last measured cycle, so that its end is tracked, not extrapolated;
  // then the amplitude ramps out, as the robot must not stop mid-stroke.
  const double tracked_end = measured_end + 0.1;
  const double total = measured_end + spec.ramp_out_cycles;
  plant.boot(now);
  client.enable(now);
  FrameQueue to_robot;
  std::vector<vis::TrackedFrame> tracked;
  std::vector<optimizer::SE2> boundaries;
  double measure_t0 = 0.0;
  bool measuring = false;
  int lost_in_a_row = 0;
  const std::uint64_t give_up = 5000000;  // the controller must be streaming within 5 s
  auto abort = [&](const std::string& why) {
    to_robot.frames.clear();
    client.estop(now, to_robot);
    for (const auto& frame : to_robot.frames) plant.on_frame(frame, now);
    plant.step(now + 1000);
    r.aborted = true;
    r.reason = why;
    return r;
  };
  auto since_start = [&] { return started ? static_cast<double>(now - plan_start) * 1e-6 : 0.0; };
  for (;;) {
    now += 1000;
    if (spec.abort_requested) {
      const std::string why = spec.abort_requested();
      if (!why.empty()) return abort(why);
    }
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
      double ramp = spec.ramp_cycles > 0 ? std::min(1.0, cycles / spec.ramp_cycles) : 1.0;
      if (cycles > measured_end && spec.ramp_out_cycles > 0)
        ramp *= std::max(0.0, 1.0 - (cycles - measured_end) / spec.ramp_out_cycles);
      targets = map.setpoints(spec.modes, ramp * spec.gait.shape(std::fmod(cycles, 1.0)));
      if (client.state() != drv::ClientState::kStreaming)
        return abort(std::string("actuator fault or lost heartbeat: the client left streaming (") +
                     drv::describe(client.state()) + ")");
    }
    client.set_targets(targets.data(), static_cast<unsigned>(channels), now);
    to_robot.frames.clear();
    client.tick(now, to_robot);
    const bool bus_cut =
        faults.bus_cut_at_s >= 0 && started && since_start() >= faults.bus_cut_at_s;
    if (!bus_cut)
      for (const auto& frame : to_robot.frames) plant.on_frame(frame, now);
    plant.step(now);
    // The plant's pose at each measured cycle's boundary: its displacement per cycle is the
    // mean of g_k^-1 g_k+1, each cycle in its own starting frame, as the camera's is.
    if (started && cycles >= before + static_cast<double>(boundaries.size()) &&
        static_cast<int>(boundaries.size()) <= spec.measure_cycles)
      boundaries.push_back(plant.body().pose());
    if (started && cycles >= before && !measuring) {
      measuring = true;
      measure_t0 = static_cast<double>(plan_start) * 1e-6 + before * period;
    }
    if (started && plant.body().wall_clearance(setup.plant.tank) < 0.5 * setup.wall_margin)
      return abort("the body reached the wall (" +
                   std::to_string(plant.body().wall_clearance(setup.plant.tank)) + " m)");
    if (now >= next_frame) {
      next_frame += frame_us;
      if (measuring && cycles < tracked_end) {
        const bool dark = faults.camera_dark_at_s >= 0 && since_start() >= faults.camera_dark_at_s;
        const cv::Mat img = dark ? empty_tank : plant.camera_frame(renderer);
        const double t = static_cast<double>(now) * 1e-6;
        tracked.push_back(tracker.track(img, r.frames++, t));
        const vis::TrackedFrame& tf = tracked.back();
        if (tf.valid) {
          ++r.valid_frames;
          lost_in_a_row = 0;
          r.trajectory.push_back({t - measure_t0, tf.body.centre.x, tf.body.centre.y});
        } else if (++lost_in_a_row >= spec.max_lost_frames) {
          return abort("tracking lost: " + std::to_string(lost_in_a_row) +
                       " frames in a row without the body (" + vis::describe(tf.failure) + ")");
        }
      }
    }
  }
  const double length = setup.plant.body_length;
  double truth = 0.0;
  for (std::size_t k = 1; k < boundaries.size(); ++k)
    truth += (boundaries[k - 1].inverse() * boundaries[k]).x();
  r.truth_displacement =
      boundaries.size() > 1 ? truth / length / static_cast<double>(boundaries.size() - 1) : 0.0;

  measure_trial(tracked, measure_t0, spec, 3.0 / cam.fps, length, model_fluid, r);
  return r;
}

}  // namespace swimbench::bench
