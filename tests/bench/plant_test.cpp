// The simulated plant: its physics against the model (open loop, no mismatch, ideal actuators:
// the displacement per cycle equals the model's exact displacement), its actuator dynamics
// against their closed forms, and the robot-side controller inside it driven over the protocol.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "../drivers/sim_bus.hpp"
#include "swimbench/bench/plant/actuate_config.hpp"
#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/bench/plant/simulated_plant.hpp"
#include "swimbench/optimizer/evaluation.hpp"
#include "swimbench/vision/body_tracker.hpp"

namespace swimbench::bench {
namespace {

using optimizer::FluidModel;
using optimizer::Gait;
using optimizer::Regime;
using optimizer::SE2;
using optimizer::ShapeMode;

Gait circle(double a) {
  std::vector<std::vector<double>> rows(2);
  for (int j = 0; j < 10; ++j) {
    rows[0].push_back(a * std::cos(2 * M_PI * j / 10));
    rows[1].push_back(a * std::sin(2 * M_PI * j / 10));
  }
  return Gait(rows);
}

optimizer::Design serpenoid() {
  return {ShapeMode::fourier(1, optimizer::FourierPhase::Cos),
          ShapeMode::fourier(1, optimizer::FourierPhase::Sin)};
}

// One period of T seconds at `rate` Hz, the shape following the gait exactly.
SE2 swim_one_cycle(const FluidModel& fluid, const Gait& gait, double length, double period,
                   int rate) {
  SwimmingBody body(serpenoid(), fluid, length);
  body.place(gait.shape(0.0), SE2());
  const int steps = static_cast<int>(period * rate);
  for (int k = 1; k <= steps; ++k)
    body.advance(gait.shape(static_cast<double>(k) / steps), period / steps);
  return body.pose();
}

TEST(Plant, OpenLoopIdealPlantSwimsAsTheModelSays) {
  for (Regime re : {Regime::Low, Regime::High}) {
    const FluidModel fluid{re, 2.0, 100.0};
    const Gait gait = circle(6.5);
    const optimizer::SwimmerModel model(serpenoid(), fluid, 100);
    const SE2 d = optimizer::exact_displacement(model, gait).displacement;
    const double length = 0.3, period = 2.0;
    const SE2 plant = swim_one_cycle(fluid, gait, length, period, 500);
    const double scale = std::hypot(d.x(), d.y()) * length;
    EXPECT_NEAR(plant.x(), d.x() * length, 0.01 * scale) << (re == Regime::Low ? "low" : "high");
    EXPECT_NEAR(plant.y(), d.y() * length, 0.01 * scale);
    EXPECT_NEAR(plant.theta(), d.theta(), 0.01 * std::max(std::abs(d.theta()), 1e-3));
  }
  // The conventions.md anchor itself: 0.1747 L forward per cycle at low Re.
  EXPECT_NEAR(std::abs(swim_one_cycle({Regime::Low, 2.0, 100.0}, circle(6.5), 0.3, 1.0, 1000).x()),
              0.1747 * 0.3, 0.005 * 0.1747 * 0.3);
}

TEST(Plant, PlantWaterDiffersFromTheOptimisersAndTheDisplacementShows) {
  const SE2 assumed = swim_one_cycle({Regime::Low, 2.0, 100.0}, circle(6.5), 0.3, 1.0, 500);
  const SE2 real = swim_one_cycle({Regime::Low, 3.0, 100.0}, circle(6.5), 0.3, 1.0, 500);
  // A larger drag ratio gives more thrust per stroke; isotropic drag (k = 1) gives none (the
  // centroid cannot move), up to the time step's error.
  EXPECT_GT(std::abs(real.x()), 1.2 * std::abs(assumed.x()));
  const SE2 isotropic = swim_one_cycle({Regime::Low, 1.0, 100.0}, circle(6.5), 0.3, 1.0, 500);
  EXPECT_LT(std::hypot(isotropic.x(), isotropic.y()), 0.005 * std::abs(assumed.x()));
}

TEST(Plant, ActuatorDynamicsFollowTheirClosedForms) {
  ActuatorDynamics lag({0.1, 1.0, 10.0, 0.0});
  for (int i = 0; i < 100; ++i) lag.step(1.0, 0.001);  // one time constant
  EXPECT_NEAR(lag.state(), 1.0 - std::exp(-1.0), 1e-12);
  ActuatorDynamics shaped({0.0, 0.8, 0.5, 0.1});
  EXPECT_DOUBLE_EQ(shaped.step(0.05, 0.001), 0.0);       // inside the dead band
  EXPECT_DOUBLE_EQ(shaped.step(0.4, 0.001), 0.8 * 0.3);  // gain after the dead band
  EXPECT_DOUBLE_EQ(shaped.step(2.0, 0.001), 0.5);        // saturated
  EXPECT_DOUBLE_EQ(shaped.step(-2.0, 0.001), -0.5);
}

PlantConfig two_actuator_plant() {
  PlantConfig c;
  c.controller.protocol = {1, 127, 2, false};
  // Each actuator bends the body like one serpenoid mode with amplitude 6.5 (1/L per unit state).
  std::vector<double> cosine, sine;
  for (int j = 0; j < 10; ++j) {
    cosine.push_back(6.5 * std::cos(2 * M_PI * j / 9.0));
    sine.push_back(6.5 * std::sin(2 * M_PI * j / 9.0));
  }
  c.actuator_shapes = {ShapeMode::spline(cosine), ShapeMode::spline(sine)};
  c.actuators = {ActuatorModel{0.05, 0.9, 1.2, 0.02}, ActuatorModel{0.05, 1.1, 1.2, 0.02}};
  c.segments = 60;
  return c;
}

TEST(Plant, DrivenOverTheProtocolItSwimsAndVentsWhenTheHostGoes) {
  SimulatedPlant plant(two_actuator_plant());
  drivers::ActuatorClientConfig hc;
  hc.protocol = {1, 127, 2, false};
  hc.rate_hz = 200;
  hc.envelope = drivers::ActuatorEnvelope(2, {-1.0, 1.0, 0.1});
  drivers::ActuatorClient host(hc);
  std::uint64_t now = 1000;
  plant.boot(now);
  host.enable(now);
  bool host_alive = true;
  double vented_states = 1.0;
  for (int k = 0; k < 5000; ++k) {  // 5 s at 1 kHz
    now += 1000;
    const double t = static_cast<double>(now) * 1e-6;
    drivers::test::RecordingSink out;
    if (host_alive) {
      const double u[2] = {std::cos(2 * M_PI * t), std::sin(2 * M_PI * t)};
      host.set_targets(u, 2, now);
      host.tick(now, out);
    }
    for (const auto& f : out.frames) plant.on_frame(f, now);
    plant.step(now);
    drivers::CanFrame f;
    while (plant.pop_frame(f)) host.on_frame(f, now);
    if (k == 4000) host_alive = false;  // the host process dies
    if (k == 4999)
      vented_states =
          std::abs(plant.truth().actuator_states[0]) + std::abs(plant.truth().actuator_states[1]);
  }
  EXPECT_EQ(plant.controller().state(), drivers::NodeState::kStopped);
  EXPECT_EQ(plant.controller().vent_reason(), drivers::VentReason::kHostHeartbeatLost);
  EXPECT_LT(vented_states, 1e-3);
  // About three cycles of swimming at 0.9 and 1.1 of the serpenoid's stroke: several cm.
  const PlantTruth truth = plant.truth();
  EXPECT_GT(std::hypot(truth.pose.x(), truth.pose.y()), 0.05);
  EXPECT_GT(truth.wall_clearance, 0.0);
}

TEST(Plant, ItsCameraFramesTrackToItsTruth) {
  SimulatedPlant plant(two_actuator_plant());
  const vision::CameraCalibration cal = vision::ideal_camera(640, 480, 640 / 1.2, {320, 240});
  vision::BodyAppearance look;
  look.max_half_width = 0.012;
  const vision::SceneEffects effects;
  vision::TrackerOptions options;
  options.body_length = 0.3;
  vision::BodyTracker tracker(cal, options);
  tracker.set_background(vision::render_background(cal, look, effects));
  vision::FrameRenderer renderer(cal, look, effects, 2);
  Eigen::VectorXd bent(2);
  bent << 0.7, -0.4;
  plant.place(bent, SE2(0.1, -0.05, 0.6));
  const PlantBody& body = plant.body();
  const vision::TrackedFrame seen = tracker.track(plant.camera_frame(renderer), 0, 0);
  ASSERT_TRUE(seen.valid) << vision::describe(seen.failure) << " " << seen.detail;
  EXPECT_NEAR(seen.body.centre.x, 0.1, 0.002);
  EXPECT_NEAR(seen.body.centre.y, -0.05, 0.002);
  EXPECT_NEAR(seen.body.heading, 0.6, 0.03);
  // The realised curvature the camera measures is the plant's, in 1/m.
  const std::vector<double> truth = body.curvature(50);
  double se = 0, peak = 0;
  for (int i = 3; i <= 46; ++i) {
    se += std::pow(seen.curvature[i] - truth[i], 2);
    peak = std::max(peak, std::abs(truth[i]));
  }
  EXPECT_LT(std::sqrt(se / 44), 0.08 * peak);
}

TEST(Plant, ConfigurationMustAgreeAndWallsAreMeasured) {
  PlantConfig bad = two_actuator_plant();
  bad.actuators.pop_back();
  EXPECT_THROW(SimulatedPlant{bad}, std::invalid_argument);
  SimulatedPlant plant(two_actuator_plant());
  plant.reposition(SE2(0.5, 0.0, 0.0));  // a 0.3 m body centred 0.1 m from the x = 0.6 wall
  EXPECT_NEAR(plant.truth().wall_clearance, 0.6 - 0.5 - 0.15, 1e-9);
}

// The documented example reads as documented, and a changed key is refused by name.
TEST(Plant, ExampleConfigurationAndBadKeysNamed) {
  const std::string example = std::string(SWIMBENCH_EXAMPLES_DIR) + "/plant.yaml";
  const PlantSetup s = read_plant_config(example);
  EXPECT_EQ(s.camera.width, 640);
  EXPECT_EQ(s.camera.lens.distortion, (std::vector<double>{-0.1, 0.03, 0.0, 0.0, 0.0}));
  EXPECT_DOUBLE_EQ(s.camera.lens.keystone, 0.03);
  ASSERT_EQ(s.plant.actuators.size(), 2U);
  EXPECT_DOUBLE_EQ(s.plant.actuators[1].gain, 1.05);
  std::stringstream text;
  text << std::ifstream(example).rdbuf();
  struct Case {
    const char* from;
    const char* to;
    const char* key;
  };
  const Case cases[] = {
      {"distortion: \\[[^\\]]*\\]", "distortion: [-0.1, 0.03]", "camera.distortion"},
      {"distortion: \\[-0.1", "distortion: [-3.0", "camera.distortion[0]"},
      {"keystone: 0.03", "keystone: 0.5", "camera.keystone"},
      {"keystone: 0.03", "keystone_deg: 2", "camera.keystone_deg"},
      {"gain: \\[0.92, 1.05\\]", "gain: [0.92, 1.05, 1.0]", "actuators.gain"},
      {"fps: 60", "fps: sixty", "camera.fps"},
  };
  const auto path = std::filesystem::temp_directory_path() /
                    ("sb-plant-config-" + std::to_string(::getpid()) + ".yaml");
  for (const auto& c : cases) {
    const std::string changed = std::regex_replace(text.str(), std::regex(c.from), c.to);
    ASSERT_NE(changed, text.str()) << c.from;
    std::ofstream(path) << changed;
    try {
      read_plant_config(path.string());
      ADD_FAILURE() << "accepted " << c.to;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
    }
  }
  std::filesystem::remove(path);
}

// Every section is optional (formats.md): an absent one takes its defaults, and a section or a
// key that is not what the reader expects is a ConfigError naming it, never yaml-cpp's own
// exception (found by tests/bench/fuzz: an absent `body:` or `controller:` threw InvalidNode).
TEST(Plant, AbsentSectionsTakeTheirDefaultsAndOddShapesAreNamed) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("sb-plant-sections-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const PlantSetup s = read_plant_config(write("seed.yaml", "seed: 3\n"));
  EXPECT_EQ(s.seed, 3u);
  EXPECT_DOUBLE_EQ(s.plant.body_length, 0.3);  // body.length's default
  EXPECT_EQ(s.plant.actuators.size(), 2u);
  EXPECT_EQ(s.camera.width, 640);
  const ActuateConfig a = read_actuate_config(write("actuate.yaml", "rate_hz: 100\n"));
  EXPECT_EQ(a.client.protocol.node_id, 1);
  EXPECT_EQ(a.shapes.size(), 2u);
  struct Case {
    const char* text;
    const char* key;
  };
  for (const Case& c : {Case{"body: 3\n", "body"}, Case{"? [a, b]\n: 1\n", "(top)"},
                        Case{"tank:\n  ? {x: 1}\n  : 2\n", "tank"}}) {
    const std::string path = write("odd.yaml", c.text);
    try {
      read_plant_config(path);
      ADD_FAILURE() << "accepted " << c.text;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(Plant, TheTankArtefactsAreReadAndTheirKeysNamed) {
  const std::string example = std::string(SWIMBENCH_EXAMPLES_DIR) + "/elastic-plant-tank.yaml";
  const PlantSetup s = read_plant_config(example);
  const vision::TankArtefacts& a = s.camera.artefacts;
  EXPECT_DOUBLE_EQ(a.caustics, 20);
  ASSERT_EQ(a.glare.size(), 1U);
  EXPECT_DOUBLE_EQ(a.glare[0].sweep.y, 0.1);
  EXPECT_EQ(a.bubbles, 10);
  EXPECT_TRUE(a.tether);
  EXPECT_DOUBLE_EQ(a.tether_anchor.y, 2.0);
  EXPECT_DOUBLE_EQ(a.contrast, 0.7);
  const vision::SceneEffects scene = camera_scene(s);
  EXPECT_DOUBLE_EQ(scene.tank.frame_interval_s, 1.0 / 60);  // the camera's own clock
  EXPECT_DOUBLE_EQ(scene.noise_sigma, 6);
  std::stringstream text;
  text << std::ifstream(example).rdbuf();
  const std::pair<const char*, const char*> cases[][2] = {
      {{"level: 80", "level: 300"}, {"camera.glare[0].level", ""}},
      {{"period: 7", "periodic: 7"}, {"camera.glare[0].periodic", ""}},
      {{"tether: true", "tether: maybe"}, {"camera.tether", ""}},
      {{"tether_anchor: \\[0.0, 2.0\\]", "tether_anchor: [0.0]"}, {"camera.tether_anchor", ""}},
      {{"contrast: 0.7", "contrast: 0"}, {"camera.contrast", ""}},
      {{"bubbles: 10", "bubbles: -1"}, {"camera.bubbles", ""}},
  };
  const auto path = std::filesystem::temp_directory_path() /
                    ("sb-plant-tank-" + std::to_string(::getpid()) + ".yaml");
  for (const auto& c : cases) {
    const std::string changed = std::regex_replace(text.str(), std::regex(c[0].first), c[0].second);
    ASSERT_NE(changed, text.str()) << c[0].first;
    std::ofstream(path) << changed;
    try {
      read_plant_config(path.string());
      ADD_FAILURE() << "accepted " << c[0].second;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), c[1].first) << e.what();
    }
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace swimbench::bench
