// `swimbench plant --can URL --config FILE`: the simulated robot as a node. The robot-side
// controller answers on the CAN transport (UDP here, as the real board would on SocketCAN); the
// actuators and the body run at 1 kHz; at the camera rate it publishes the rendered frame
// (CAMERA) and the ground truth (PLANT_TRUTH); NODE_STATUS once a second. SIGINT/SIGTERM stop it
// cleanly. The camera's calibration is written next to the run so the tracker can use it.
// PLANT_RESET puts the robot back in the tank (what an operator does by hand). On exit it prints
// how evenly the host's command frames arrived: the end-to-end command stream jitter.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <mutex>
#include <optional>
#include <swimbench_lcm/camera_image_t.hpp>
#include <swimbench_lcm/node_status_t.hpp>
#include <swimbench_lcm/plant_reset_t.hpp>
#include <swimbench_lcm/plant_truth_t.hpp>
#include <thread>

#include "lcm_states.hpp"
#include "node_support.hpp"
#include "swimbench/bench/nodes/channel_prefix.hpp"
#include "swimbench/bench/nodes/node_log.hpp"
#include "swimbench/bench/nodes/plant_node.hpp"
#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/drivers/actuator_protocol.hpp"
#include "swimbench/drivers/can_transport.hpp"
#include "swimbench/drivers/control_loops.hpp"
#include "swimbench/drivers/frame_description.hpp"

namespace swimbench::bench {
namespace {

namespace drv = swimbench::drivers;

// Arrival times (the kernel's receive stamps) of the first command frame of each host tick: how
// evenly the command stream reaches the robot, the host's loop and the transport in all. The
// plant's own loop is left out: on the robot the controller is a separate device. The last
// kKept intervals (five minutes at 200 Hz), in memory taken once at the start, so that a node
// running for days does not grow.
class CommandArrivals {
 public:
  explicit CommandArrivals(const drv::ProtocolConfig& p)
      : id_((p.fd ? drv::kCommandFdBase : drv::kCommandBase) + p.node_id), intervals_(kKept, 0) {}
  void on_frame(const drv::CanFrame& f, std::uint64_t t_us) {
    if (f.id != id_ || f.len == 0 || (f.data[0] >> 4) != 0) return;
    if (last_ != 0)
      intervals_[seen_++ % kKept] =
          static_cast<std::uint32_t>(std::min<std::uint64_t>(t_us - last_, UINT32_MAX));
    last_ = t_us;
  }
  void report(std::ostream& out) const {
    const std::size_t n = std::min(seen_, kKept);
    if (n < 10) return;
    std::vector<double> v(intervals_.begin(), intervals_.begin() + static_cast<std::ptrdiff_t>(n));
    std::sort(v.begin(), v.end());
    const double median = v[v.size() / 2];
    std::vector<double> dev;
    for (double x : v) dev.push_back(std::abs(x - median));
    std::sort(dev.begin(), dev.end());
    char line[200];
    std::snprintf(line, sizeof line,
                  "command stream: %zu intervals, median %.3f ms; |interval - median| p50 %.0f us, "
                  "p99 %.0f us, max %.0f us\n",
                  v.size(), median / 1000.0, dev[dev.size() / 2], dev[dev.size() * 99 / 100],
                  dev.back());
    out << line;
  }

 private:
  static constexpr std::size_t kKept = 60000;
  std::uint32_t id_;
  std::uint64_t last_ = 0;
  std::size_t seen_ = 0;
  std::vector<std::uint32_t> intervals_;
};

// One camera frame to render and publish, with the truth of the same instant.
struct CameraJob {
  std::int64_t utime = 0;
  long frame = 0;
  std::vector<cv::Point2d> backbone;
  swimbench_lcm::plant_truth_t truth;
};

// Renders and publishes CAMERA and PLANT_TRUTH off the 1 kHz loop: rendering a distorted frame
// takes milliseconds, and the robot's controller must not see its commands late because the
// simulated camera was busy (on the robot they are separate devices). If rendering falls behind,
// the newest frame wins and the skipped frame numbers show the gap.
class CameraThread {
 public:
  CameraThread(vision::FrameRenderer renderer, lcm::LCM& lcm)
      : renderer_(std::move(renderer)), lcm_(lcm), worker_([this] { run(); }) {}
  ~CameraThread() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_one();
    worker_.join();
  }
  CameraThread(const CameraThread&) = delete;
  CameraThread& operator=(const CameraThread&) = delete;

  void submit(CameraJob job) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (pending_) ++skipped_;
      pending_ = std::move(job);
    }
    wake_.notify_one();
  }
  long skipped() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return skipped_;
  }

 private:
  void run() {
    for (;;) {
      CameraJob job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return done_ || pending_.has_value(); });
        if (!pending_) return;
        job = std::move(*pending_);
        pending_.reset();
      }
      const cv::Mat img = renderer_.render(job.backbone);
      swimbench_lcm::camera_image_t m;
      m.utime = job.utime;
      m.frame = job.frame;
      m.width = img.cols;
      m.height = img.rows;
      m.stride = static_cast<std::int32_t>(img.step[0]);
      m.pixel_format = "GRAY8";
      m.size = static_cast<std::int32_t>(img.total());
      m.data.assign(img.data, img.data + img.total());
      lcm_.publish(node::channel("CAMERA"), &m);
      lcm_.publish(node::channel("PLANT_TRUTH"), &job.truth);
    }
  }
  vision::FrameRenderer renderer_;
  lcm::LCM& lcm_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<CameraJob> pending_;
  bool done_ = false;
  long skipped_ = 0;
  std::thread worker_;
};

bool inside(const Tank& t, double x, double y) {
  return x > t.x_min && x < t.x_max && y > t.y_min && y < t.y_max;
}

struct ResetCounts {
  std::int64_t done = 0, rejected = 0;
};

// PLANT_RESET: the body put back by hand, at the pose asked for or the tank's centre; a pose
// outside the tank or not finite is refused and counted.
void on_reset(const swimbench_lcm::plant_reset_t& m, const PlantSetup& setup, SimulatedPlant& plant,
              ResetCounts& counts) {
  const Tank& tank = setup.plant.tank;
  double x = m.pose[0], y = m.pose[1];
  if (m.to_centre) {
    x = 0.5 * (tank.x_min + tank.x_max);
    y = 0.5 * (tank.y_min + tank.y_max);
  }
  if (!std::isfinite(m.pose[2]) || !std::isfinite(x) || !std::isfinite(y) || !inside(tank, x, y)) {
    ++counts.rejected;
    node::warn() << "swimbench plant: PLANT_RESET refused: pose outside the tank or not finite\n";
    return;
  }
  plant.reposition(optimizer::SE2(x, y, m.pose[2]));
  ++counts.done;
}

// PLANT_TRUTH of the plant now, stamped `utime` as the camera frame it goes with.
swimbench_lcm::plant_truth_t truth_message(const SimulatedPlant& plant, const PlantSetup& setup,
                                           std::int64_t utime) {
  const PlantTruth t = plant.truth();
  swimbench_lcm::plant_truth_t tm;
  tm.utime = utime;
  tm.t = t.t;
  tm.pose[0] = t.pose.x();
  tm.pose[1] = t.pose.y();
  tm.pose[2] = t.pose.theta();
  tm.wall_clearance = t.wall_clearance;
  tm.near_wall = t.wall_clearance < setup.wall_margin;
  tm.count = static_cast<std::int16_t>(t.actuator_states.size());
  tm.actuator_state = t.actuator_states;
  tm.setpoint = t.setpoints;
  tm.actuator_moment = t.actuator_moment;
  tm.actuator_power = t.actuator_power;
  tm.body_finite = t.body_finite;
  tm.controller_state = lcm_node_state(plant.controller().state());
  tm.vent_reason = lcm_vent_reason(plant.controller().vent_reason());
  const auto backbone = plant.body().backbone(50);
  tm.points = 50;
  for (const auto& p : backbone) {
    tm.backbone_x.push_back(p.x);
    tm.backbone_y.push_back(p.y);
  }
  tm.curvature = plant.body().curvature(50);
  return tm;
}

swimbench_lcm::node_status_t status_message(const SimulatedPlant& plant, std::int64_t rx,
                                            const ResetCounts& resets) {
  swimbench_lcm::node_status_t s;
  s.utime = static_cast<std::int64_t>(drv::realtime_now_us());
  s.node = "plant";
  s.state = drv::describe(plant.controller().state());
  s.detail = std::string("vent reason: ") + drv::describe(plant.controller().vent_reason()) +
             "; resets " + std::to_string(resets.done) + ", refused " +
             std::to_string(resets.rejected);
  s.messages_in = rx + resets.done;
  const auto& c = plant.controller().counters();
  s.messages_rejected = c.rejected_checksum + c.rejected_format + c.rejected_repeated +
                        c.rejected_sequence + resets.rejected;
  s.resident_bytes = node::resident_bytes();
  return s;
}

// The plant's camera: its exact lens (also written to `calib_out` when asked), the body's look and
// the sensor noise.
vision::FrameRenderer plant_camera(const PlantSetup& setup, const std::string& calib_out) {
  const CameraConfig& cam = setup.camera;
  const vision::CameraCalibration cal =
      vision::lens_camera(cam.width, cam.height, cam.pixels_per_metre, cam.lens);
  if (!calib_out.empty()) vision::write_calibration(calib_out, cal);
  vision::BodyAppearance look;
  look.max_half_width = setup.max_half_width;
  return vision::FrameRenderer(cal, look, camera_scene(setup), setup.seed);
}

// The schedule's next tick after the one due at `due`; after a stall longer than `stall`, one
// period from now, so that the loop does not race to catch up.
std::uint64_t next_tick(std::uint64_t due, std::uint64_t now, std::uint64_t period,
                        std::uint64_t stall) {
  const std::uint64_t next = due + period;
  return now > next + stall ? now + period : next;
}

// The robot's controller as its state changes (operational, stopped and why), for the log.
class ControllerLog {
 public:
  void update(const SimulatedPlant& plant) {
    const auto state = plant.controller().state();
    const auto reason = plant.controller().vent_reason();
    if (logged_ && state == state_ && reason == reason_) return;
    logged_ = true;
    state_ = state;
    reason_ = reason;
    node::info() << "swimbench plant: controller " << drv::describe(state) << " ("
                 << drv::describe(reason) << ")";
  }

 private:
  bool logged_ = false;
  drv::NodeState state_{};
  drv::VentReason reason_{};
};

}  // namespace

int run_plant(const PlantNodeOptions& o) {
  const PlantSetup setup = read_plant_config(o.config);
  SimulatedPlant plant(setup.plant);
  auto transport = drv::open_transport(o.can);
  lcm::LCM lcm(o.lcm_url);
  if (!lcm.good()) {
    node::error() << "swimbench plant: LCM provider '"
                  << (o.lcm_url.empty() ? "(LCM_DEFAULT_URL)" : o.lcm_url)
                  << "' did not start (is there a multicast route?)\n";
    return 1;
  }
  const CameraConfig& cam = setup.camera;
  CameraThread camera(plant_camera(setup, o.calib_out), lcm);
  node::prepare_process();

  ResetCounts resets;
  node::Subscriptions subs(lcm.getUnderlyingLCM());
  subs.add<swimbench_lcm::plant_reset_t>(
      node::channel("PLANT_RESET").c_str(),
      [&](const swimbench_lcm::plant_reset_t& m) { on_reset(m, setup, plant, resets); },
      [&] { ++resets.rejected; });
  CommandArrivals arrivals(setup.plant.controller.protocol);

  const std::uint64_t start = drv::monotonic_now_us();
  const std::uint64_t frame_us = static_cast<std::uint64_t>(1e6 / cam.fps);
  std::uint64_t next_physics = start, next_frame = start, next_status = start;
  long frames = 0;
  std::int64_t rx = 0;
  plant.boot(start);
  std::vector<drv::ReceivedFrame> in;
  drv::LatenessStats physics_lateness;  // each 1 kHz physics tick's start minus its schedule
  ControllerLog controller_log;
  while (!node::stop_flag()) {
    std::uint64_t now = drv::monotonic_now_us();
    if (o.seconds > 0 && now - start >= static_cast<std::uint64_t>(o.seconds * 1e6)) break;
    const std::uint64_t deadline = std::min(next_physics, next_frame);
    if (now < deadline) {
      node::wait_until({transport->fd(), lcm.getFileno()}, deadline);
      now = drv::monotonic_now_us();
    }
    while (lcm_handle_timeout(lcm.getUnderlyingLCM(), 0) > 0) {
    }
    in.clear();
    if (!transport->receive(in, 0)) break;
    for (const auto& r : in) {
      plant.on_frame(r.frame, now);
      arrivals.on_frame(r.frame, r.timestamp_us);
    }
    rx += static_cast<std::int64_t>(in.size());
    if (now >= next_physics) {
      physics_lateness.record(now - next_physics);
      plant.step(now);
      controller_log.update(plant);
      next_physics = next_tick(next_physics, now, 1000, 20000);  // after a stall, do not race
    }
    drv::CanFrame f;
    while (plant.pop_frame(f)) transport->send(f);
    if (now >= next_frame) {
      // A camera exposes at its own rate whatever the host does: the frame is numbered by its
      // slot since the start, so a slot the loop reached late or not at all is a missing number
      // to every receiver, as with the tank camera, and the loop never races to catch up.
      const std::uint64_t slot = (now - start) / frame_us;
      next_frame = start + (slot + 1) * frame_us;
      CameraJob job;
      job.utime = static_cast<std::int64_t>(drv::realtime_now_us());
      job.frame = static_cast<long>(slot);
      ++frames;
      job.backbone = plant.body().backbone(201);
      job.truth = truth_message(plant, setup, job.utime);
      camera.submit(std::move(job));
    }
    if (now >= next_status) {
      next_status += 1000000;
      const auto s = status_message(plant, rx, resets);
      lcm.publish(node::channel("NODE_STATUS"), &s);
    }
  }
  node::info() << "swimbench plant: stopped after " << frames << " camera frames ("
               << camera.skipped() << " not rendered in time), controller "
               << drv::describe(plant.controller().state()) << " ("
               << drv::describe(plant.controller().vent_reason()) << ")\n";
  arrivals.report(node::info().stream());
  if (physics_lateness.ticks() > 0)
    node::info() << "physics tick lateness: " << physics_lateness.summary() << "\n";
  return 0;
}

int run_reset(const std::vector<double>& pose, const std::string& lcm_url) {
  lcm::LCM lcm(lcm_url);
  if (!lcm.good()) {
    node::error()
        << "swimbench plant-reset: LCM provider did not start (is there a multicast route?)\n";
    return 1;
  }
  swimbench_lcm::plant_reset_t m;
  m.utime = static_cast<std::int64_t>(drv::realtime_now_us());
  m.to_centre = pose.empty();
  for (std::size_t i = 0; i < 3; ++i) m.pose[i] = pose.empty() ? 0.0 : pose[i];
  return lcm.publish(node::channel("PLANT_RESET"), &m) == 0 ? 0 : 1;
}

}  // namespace swimbench::bench
