// The in-process adapter of the trial sequence: the simulated plant in simulated time, the host's
// actuator client talking to the plant's own controller frame by frame (delivered at the next
// millisecond as a bus would), the plant's camera rendered and tracked as on the bench.
#include "swimbench/bench/trial/simulated_trial.hpp"

#include <cmath>

#include "swimbench/bench/plant/actuator_map.hpp"
#include "swimbench/bench/trial/trial_sequencer.hpp"
#include "swimbench/drivers/actuator_client.hpp"
#include "swimbench/vision/frame_renderer.hpp"

namespace swimbench::bench {
namespace {

namespace drv = swimbench::drivers;
namespace vis = swimbench::vision;

class FrameQueue : public drv::FrameSink {
 public:
  bool send(const drv::CanFrame& frame) override {
    frames.push_back(frame);
    return true;
  }
  std::vector<drv::CanFrame> frames;
};

drv::ActuatorClientConfig client_config(const PlantSetup& s) {
  drv::ActuatorClientConfig cc;
  cc.protocol = s.plant.controller.protocol;
  cc.envelope =
      drv::ActuatorEnvelope(static_cast<unsigned>(s.plant.actuators.size()), {-1.0, 1.0, 0.05});
  return cc;
}

vis::BodyAppearance appearance(const PlantSetup& s) {
  vis::BodyAppearance look;
  look.length = s.plant.body_length;
  look.max_half_width = s.max_half_width;
  return look;
}

vis::TrackerOptions tracker_options(const PlantSetup& s) {
  vis::TrackerOptions to;
  to.body_length = s.plant.body_length;
  to.max_half_width = s.max_half_width;
  return to;
}

class SimulatedRig : public TrialRig {
 public:
  // `tracking`: the calibration the host tracks with (null: the lens that draws the frames).
  SimulatedRig(const PlantSetup& s, const SimulatedFaults& faults, SimulatedCamera camera,
               const vis::CameraCalibration* tracking)
      : setup_(s),
        faults_(faults),
        camera_(camera),
        plant_(s.plant),
        client_(client_config(s)),
        cal_(vis::lens_camera(s.camera.width, s.camera.height, s.camera.pixels_per_metre,
                              s.camera.lens)),
        effects_(camera_scene(s)),
        renderer_(cal_, appearance(s), effects_, s.seed),
        tracker_(tracking ? *tracking : cal_, tracker_options(s)),
        frame_us_(static_cast<std::uint64_t>(std::llround(1e6 / s.camera.fps))),
        targets_(s.plant.actuators.size(), 0.0) {
    if (faults.camera_dark_at_s >= 0)
      empty_tank_ = vis::render_background(cal_, appearance(s), effects_);
  }

  std::string prepare() override {
    if (!faults_.robot_unpowered) plant_.boot(now_);
    client_.enable(now_);
    while (start_ == kNotStarted) {
      if (now_ > 5000000)  // the controller must be streaming within 5 s
        return std::string("the controller never streamed: ") + drv::describe(client_.state());
      tick();
    }
    return "";
  }
  // The time the next tick applies what is sent now: the host computes each setpoint for the
  // millisecond it takes effect (as a bus delivers it at the next millisecond).
  double clock() const override { return since_start(now_ + 1000); }
  void run_until(double t) override {
    do tick();
    while (clock() < t - 1e-9);
  }
  double command_period() const override { return 1e-3; }
  void send(const std::vector<double>& setpoints) override { targets_ = setpoints; }
  std::string actuator_problem() override {
    if (client_.state() == drv::ClientState::kStreaming) return "";
    return std::string("actuator fault or lost heartbeat: the client left streaming (") +
           drv::describe(client_.state()) + ")";
  }
  void want_frames(bool wanted) override { frames_wanted_ = wanted; }
  std::vector<vis::TrackedFrame> take_frames() override { return std::move(frames_); }
  std::optional<RigTruth> truth() override {
    return RigTruth{since_start(now_), plant_.body().pose(),
                    plant_.body().wall_clearance(setup_.plant.tank), plant_.truth().actuator_power};
  }
  std::vector<double> actuator_power() override {
    std::vector<double> p(targets_.size());
    for (std::size_t c = 0; c < p.size(); ++c) p[c] = client_.power(static_cast<unsigned>(c));
    return p;
  }
  void vent(bool, const std::string&) override {
    // Either way the simulated host e-stops: the plant is thrown away after the trial.
    FrameQueue out;
    client_.estop(now_, out);
    for (const auto& f : out.frames) plant_.on_frame(f, now_);
    plant_.step(now_ + 1000);
  }

 private:
  double since_start(std::uint64_t t) const { return static_cast<double>(t - start_) * 1e-6; }

  // One millisecond of the bus, the controller, the plant and (when due) the camera.
  void tick() {
    now_ += 1000;
    drv::CanFrame f;
    while (plant_.pop_frame(f)) client_.on_frame(f, now_);
    // The plan starts at the millisecond the host first finds the client streaming.
    if (start_ == kNotStarted && client_.state() == drv::ClientState::kStreaming) start_ = now_;
    client_.set_targets(targets_.data(), static_cast<unsigned>(targets_.size()), now_);
    FrameQueue out;
    client_.tick(now_, out);
    const bool streaming = start_ != kNotStarted;
    const bool bus_cut =
        faults_.bus_cut_at_s >= 0 && streaming && since_start(now_) >= faults_.bus_cut_at_s;
    if (!bus_cut)
      for (const auto& frame : out.frames) plant_.on_frame(frame, now_);
    plant_.step(now_);
    if (now_ < next_frame_) return;
    next_frame_ += frame_us_;
    if (!frames_wanted_ || !streaming) return;
    if (faults_.camera_silent_at_s >= 0 && since_start(now_) >= faults_.camera_silent_at_s) return;
    if (camera_ == SimulatedCamera::Truth) return frames_.push_back(true_frame());
    const bool dark =
        faults_.camera_dark_at_s >= 0 && since_start(now_) >= faults_.camera_dark_at_s;
    vis::TrackedFrame tf = tracker_.track(dark ? empty_tank_ : plant_.camera_frame(renderer_),
                                          frame_no_++, since_start(now_));
    if (!tf.valid) tf.detail = vis::describe(tf.failure);
    frames_.push_back(std::move(tf));
  }

  // What a perfect tracker would report: the true backbone, its curvature and frame.
  vis::TrackedFrame true_frame() {
    vis::TrackedFrame f;
    f.frame = frame_no_++;
    f.t = since_start(now_);
    f.valid = true;
    f.backbone = plant_.body().backbone(50);
    f.curvature = plant_.body().curvature(50);
    f.body = vis::body_frame(f.backbone);
    f.length = setup_.plant.body_length;
    return f;
  }

  static constexpr std::uint64_t kNotStarted = ~std::uint64_t{0};
  const PlantSetup& setup_;
  SimulatedFaults faults_;
  SimulatedCamera camera_;
  SimulatedPlant plant_;
  drv::ActuatorClient client_;
  vis::CameraCalibration cal_;
  vis::SceneEffects effects_;
  vis::FrameRenderer renderer_;
  vis::BodyTracker tracker_;
  cv::Mat empty_tank_;
  std::uint64_t frame_us_;
  std::uint64_t now_ = 0, start_ = kNotStarted, next_frame_ = 0;
  int frame_no_ = 0;
  bool frames_wanted_ = false;
  std::vector<double> targets_;
  std::vector<vis::TrackedFrame> frames_;
};

}  // namespace

TrialSpec trial_spec(const optimizer::GaitFile& command, double period_s, int measure_cycles,
                     int settle_cycles) {
  TrialSpec spec;
  spec.modes = command.modes;
  spec.gait = command.make_gait();
  spec.period_s = period_s;
  spec.measure_cycles = measure_cycles;
  spec.settle_cycles = settle_cycles;
  return spec;
}

TrialResult run_simulated_trial(const PlantSetup& setup, const TrialSpec& spec,
                                const optimizer::FluidModel& model_fluid,
                                const SimulatedFaults& faults, SimulatedCamera camera,
                                const optimizer::Design* host_shapes,
                                const vision::CameraCalibration* tracking) {
  if (tracking && (tracking->image_width != setup.camera.width ||
                   tracking->image_height != setup.camera.height))
    throw std::invalid_argument(
        "the tracking calibration is for another image size than the "
        "plant's camera");
  SimulatedRig rig(setup, faults, camera, tracking);
  // What the host believes the actuators do: their nominal shapes at unit gain.
  const ActuatorMap map(host_shapes ? *host_shapes : setup.plant.actuator_shapes,
                        std::vector<double>(setup.plant.actuators.size(), 1.0));
  const TrialHost host{map, setup.plant.body_length, setup.wall_margin, 1.0 / setup.camera.fps};
  TrialResult r = run_trial(rig, spec, host, model_fluid);
  return r;
}

}  // namespace swimbench::bench
