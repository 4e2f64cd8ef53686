// The elastic plant as a whole: its YAML (every new key checked by name, the step rule), the
// actuators' dead time and backlash against their closed forms, the vent and fault when the body
// stops being finite, and the soft body's lag at the example's sperm number.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "swimbench/bench/plant/actuate_config.hpp"
#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/bench/plant/simulated_plant.hpp"

namespace swimbench::bench {
namespace {

std::string example_path(const char* name) {
  return std::string(SWIMBENCH_EXAMPLES_DIR) + "/" + name;
}

std::string text_of(const std::string& path) {
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  return text.str();
}

// The closed loop's low-Re CI plants span what they are meant to: 2 to 4 actuators, dead time 0 to
// 30 ms, backlash, sperm numbers 3 to 8 at 1 Hz (Sp = L (zeta_n omega / B)^(1/4), by hand from
// the drag and the stiffness profile's ends), and each a lab model (its -actuate.yaml) with the
// robot's actuator count.
TEST(ElasticPlant, TheClosedLoopsPlantsSpanTheRangeTheyStandFor) {
  double min_sp = 1e9, max_sp = 0, max_dead = 0, min_dead = 1;
  std::size_t min_m = 99, max_m = 0;
  for (const char* name : {"elastic-plant", "elastic-four-segments", "elastic-tapered",
                           "elastic-stiff-pair", "elastic-soft-triple"}) {
    const PlantSetup p = read_plant_config(example_path((std::string(name) + ".yaml").c_str()));
    ASSERT_EQ(p.plant.body_model, BodyModel::Elastic) << name;
    for (double b : p.plant.elastic.stiffness) {
      const double sp =
          p.plant.body_length * std::pow(p.plant.elastic.water.normal_drag * 2 * M_PI / b, 0.25);
      min_sp = std::min(min_sp, sp), max_sp = std::max(max_sp, sp);
      EXPECT_GE(sp, 3.0) << name;
      EXPECT_LE(sp, 8.5) << name;
    }
    const std::size_t m = p.plant.actuators.size();
    min_m = std::min(min_m, m), max_m = std::max(max_m, m);
    EXPECT_GT(p.plant.actuators[0].hysteresis, 0.0) << name;
    min_dead = std::min(min_dead, p.plant.actuators[0].dead_time);
    max_dead = std::max(max_dead, p.plant.actuators[0].dead_time);
    const ActuateConfig lab =
        read_actuate_config(example_path((std::string(name) + "-actuate.yaml").c_str()));
    EXPECT_EQ(lab.shapes.size(), m) << name;
  }
  EXPECT_LT(min_sp, 4.0);
  EXPECT_GT(max_sp, 7.0);
  EXPECT_EQ(min_m, 2u);
  EXPECT_EQ(max_m, 4u);
  EXPECT_EQ(min_dead, 0.0);
  EXPECT_DOUBLE_EQ(max_dead, 0.030);
}

TEST(ElasticPlant, ExamplesReadAsDocumented) {
  const PlantSetup low = read_plant_config(example_path("elastic-plant.yaml"));
  EXPECT_EQ(low.plant.body_model, BodyModel::Elastic);
  EXPECT_FALSE(low.plant.elastic.water.high_re);
  // zeta_n = 4 pi mu / (ln(L/a) + 1/2), by hand for mu = 97 Pa s, L/a = 25: 327.8 N s/m^2.
  EXPECT_NEAR(low.plant.elastic.water.normal_drag, 327.77, 0.01);
  EXPECT_NEAR(low.plant.elastic.water.tangential_drag, 224.16, 0.01);
  const double sp = 0.3 * std::pow(low.plant.elastic.water.normal_drag * 2 * M_PI /
                                       low.plant.elastic.stiffness[0],
                                   0.25);
  EXPECT_GT(sp, 4);
  EXPECT_LT(sp, 8);
  EXPECT_DOUBLE_EQ(low.plant.actuators[0].dead_time, 0.012);
  const PlantSetup high = read_plant_config(example_path("elastic-plant-high-re.yaml"));
  EXPECT_TRUE(high.plant.elastic.water.high_re);
  EXPECT_NEAR(high.plant.elastic.water.added_mass, 1000 * M_PI * 0.012 * 0.012, 1e-9);
  EXPECT_TRUE(high.plant.elastic.water.trailing_edge);
}

TEST(ElasticPlant, BadKeysAreRefusedByName) {
  const std::string text = text_of(example_path("elastic-plant.yaml"));
  struct Case {
    const char* from;
    const char* to;
    const char* key;
  };
  const Case cases[] = {
      {"stiffness: 0.0133", "stiffness: -0.0133", "body.stiffness"},
      {"stiffness: 0.0133", "stiffness: 0", "body.stiffness"},
      {"stiffness: 0.0133", "stiffness: .nan", "body.stiffness"},
      {"stiffness: 0.0133", "stiffness: [0.01, inf]", "body.stiffness[1]"},
      {"stiffness: 0.0133", "stiffnes: 0.0133", "body.stiffnes"},
      {"damping: 2.1e-4", "damping: 1.0e-6", "body.time_step"},  // 2 eta / B = 0.15 ms < 1 ms
      {"time_step: 0.001", "time_step: 0.05", "body.time_step"},
      {"model: elastic", "model: rubber", "body.model"},
      {"segments: 60", "segments: 20", "body.segments"},
      {"viscosity: 97", "drag_ratio: 2", "fluid.drag_ratio"},
      {"viscosity: 97", "viscosity: -1", "fluid.viscosity"},
      {"dead_time: 0.012", "dead_time: 0.2", "actuators.dead_time"},  // the watchdog is 150 ms
      {"hysteresis: 0.03", "hysteresis: [0.03]", "actuators.hysteresis"},
      {"fd: false", "fd: nope", "controller.fd"},
      {"shapes: serpenoid", "shapes: serpenoid\n  footprints: [[0, 0.5], [0.5, 1]]",
       "actuators.footprints"},
      {"shapes: serpenoid", "shapes: serpenoid\n  profile: flat", "actuators.profile"},
  };
  const auto path = std::filesystem::temp_directory_path() /
                    ("sb-elastic-config-" + std::to_string(::getpid()) + ".yaml");
  for (const auto& c : cases) {
    const std::string changed =
        std::regex_replace(text, std::regex(c.from), c.to, std::regex_constants::format_first_only);
    ASSERT_NE(changed, text) << c.from;
    std::ofstream(path) << changed;
    try {
      read_plant_config(path.string());
      ADD_FAILURE() << "accepted " << c.to;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
    }
  }
  // Segment footprints outside the body.
  std::string four =
      std::regex_replace(text, std::regex("count: 2\n  shapes: serpenoid"),
                         "count: 2\n  shapes: segments\n  footprints: [[0, 0.5], [0.6, 1.2]]");
  std::ofstream(path) << four;
  try {
    read_plant_config(path.string());
    ADD_FAILURE() << "accepted a footprint past the head";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "actuators.footprints[1][1]") << e.what();
  }
  std::ofstream(path) << std::regex_replace(
      text, std::regex("count: 2\n  shapes: serpenoid"),
      "count: 2\n  shapes: segments\n  footprints: [[0, 0.5], [0.5, 1]]\n  profile: square");
  try {
    read_plant_config(path.string());
    ADD_FAILURE() << "accepted profile: square";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "actuators.profile") << e.what();
  }
  std::filesystem::remove(path);
}

// A flat profile bends the body evenly over the middle three fifths of its footprint, rises over
// a fifth at each end and is nothing outside it; a cosine one peaks at the middle only.
TEST(ElasticPlant, AFlatFootprintBendsEvenlyWhereItSits) {
  const optimizer::Design flat = footprint_bumps({{0.2, 0.6}}, 9.0, FootprintProfile::kFlat);
  const optimizer::Design cosine = footprint_bumps({{0.2, 0.6}}, 9.0, FootprintProfile::kCosine);
  for (double s = 0.29; s <= 0.51; s += 0.01) EXPECT_NEAR(flat[0].curvature(s), 9.0, 0.05) << s;
  // (The cosine bump's ten control points let its spline ring outside it by 5 % of its peak;
  // the flat profile's hundred keep it to a few thousandths.)
  for (double s : {0.0, 0.1, 0.18, 0.62, 0.8, 1.0})
    EXPECT_NEAR(flat[0].curvature(s), 0.0, 0.05) << s;
  EXPECT_NEAR(flat[0].curvature(0.24), 4.5, 0.3);  // half way up the ramp
  EXPECT_NEAR(cosine[0].curvature(0.4), 9.0, 0.3);
  EXPECT_LT(cosine[0].curvature(0.3), 6.0);
}

// The lab's actuate file is read with the same care as the plant's: a mistyped value names its
// key (before, a flag that was not a boolean ended in the catch-all with status 1).
TEST(ElasticPlant, TheLabsActuateFileNamesAMistypedKey) {
  std::stringstream text;
  text << std::ifstream(example_path("elastic-plant-actuate.yaml")).rdbuf();
  const struct {
    const char *from, *to, *key;
  } cases[] = {
      {"fd: false", "fd: yes please", "controller.fd"},
      {"fd: false", "fd: [false]", "controller.fd"},
      {"node_id: 1", "node_id: one", "controller.node_id"},
      {"count: 2", "count: 2.5e9", "actuators.count"},
  };
  const auto path = std::filesystem::temp_directory_path() /
                    ("sb-actuate-config-" + std::to_string(::getpid()) + ".yaml");
  for (const auto& c : cases) {
    const std::string changed = std::regex_replace(text.str(), std::regex(c.from), c.to,
                                                   std::regex_constants::format_first_only);
    ASSERT_NE(changed, text.str()) << c.from;
    std::ofstream(path) << changed;
    try {
      read_actuate_config(path.string());
      ADD_FAILURE() << "accepted " << c.to;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
    }
  }
  std::filesystem::remove(path);
}

TEST(ElasticPlant, DeadTimeAndBacklashFollowTheirClosedForms) {
  ActuatorModel m;
  m.time_constant = 0, m.gain = 1, m.saturation = 2, m.dead_band = 0;
  m.dead_time = 0.020;
  ActuatorDynamics delayed(m);
  for (int k = 1; k <= 40; ++k) {
    const double out = delayed.step(1.0, 0.001);
    EXPECT_DOUBLE_EQ(out, k < 20 ? 0.0 : 1.0) << k;  // the step arrives 20 ms late
  }
  m.dead_time = 0, m.hysteresis = 0.2;
  ActuatorDynamics backlash(m);
  EXPECT_DOUBLE_EQ(backlash.step(0.5, 0.001), 0.4);   // pushed up: lags by half the width
  EXPECT_DOUBLE_EQ(backlash.step(0.45, 0.001), 0.4);  // reversed within the band: holds
  EXPECT_DOUBLE_EQ(backlash.step(0.2, 0.001), 0.3);   // through the band: follows from above
}

// A plant reset to a non-finite shape: the body refuses to integrate it, the board vents and
// stops with a sensor fault (heartbeat and EMCY), and the truth never carries NaN.
TEST(ElasticPlant, NonFiniteBodyVentsAndFaults) {
  PlantSetup s = read_plant_config(example_path("elastic-plant.yaml"));
  SimulatedPlant plant(s.plant);
  plant.boot(0);
  Eigen::VectorXd bad(2);
  bad << std::nan(""), 0.0;
  plant.place(bad, optimizer::SE2(0.1, 0.0, 0.0));
  for (std::uint64_t t = 1000; t <= 20000; t += 1000) plant.step(t);
  EXPECT_EQ(plant.controller().state(), drivers::NodeState::kStopped);
  EXPECT_EQ(plant.controller().vent_reason(), drivers::VentReason::kSensorFault);
  const PlantTruth truth = plant.truth();
  EXPECT_FALSE(truth.body_finite);
  EXPECT_TRUE(std::isfinite(truth.pose.x()) && std::isfinite(truth.pose.theta()));
  for (const auto& p : plant.body().backbone(20))
    EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
  bool emcy = false;
  drivers::CanFrame f;
  while (plant.pop_frame(f)) {
    const auto d = plant.controller().protocol().decode(f);
    if (d.kind == drivers::FrameKind::kEmcy && d.emcy.reason == drivers::VentReason::kSensorFault)
      emcy = d.emcy.code == drivers::kEmcySensor;
  }
  EXPECT_TRUE(emcy);
}

// The board reports each actuator's power on CAN (0x380 + node, mW) as the truth has it: here
// the actuators let go of a bent body (setpoints vented), which pushes back on them.
TEST(ElasticPlant, PowerFramesCarryTheActuatorsPower) {
  PlantSetup s = read_plant_config(example_path("elastic-plant.yaml"));
  SimulatedPlant plant(s.plant);
  plant.boot(0);
  Eigen::VectorXd bent(2);
  bent << 0.8, -0.5;
  plant.place(bent, optimizer::SE2(0.0, 0.0, 0.0));
  int frames = 0;
  double worst = 0, largest = 0;
  for (std::uint64_t t = 1000; t <= 300000; t += 1000) {
    const PlantTruth truth = plant.truth();  // the board reports the step before its tick
    plant.step(t);
    drivers::CanFrame f;
    while (plant.pop_frame(f)) {
      const auto d = plant.controller().protocol().decode(f);
      if (d.kind != drivers::FrameKind::kPower) continue;
      ASSERT_EQ(d.error, drivers::DecodeError::kNone);
      ASSERT_EQ(f.id, drivers::kPowerBase + 1);
      ++frames;
      for (unsigned c = 0; c < 2; ++c) {
        worst = std::max(worst, std::abs(d.block.raw[c] * 1e-3 - truth.actuator_power[c]));
        largest = std::max(largest, std::abs(truth.actuator_power[c]));
      }
    }
  }
  EXPECT_GE(frames, 25);             // one per 10 ms status period
  EXPECT_GT(largest, 0.01);          // watts: the release does work
  EXPECT_LE(worst, 0.5e-3 + 1e-12);  // rounding to the mW only
}

// At Sp about 6 the wave the body makes is not the one its actuators ask for: towards the tail
// it flattens (the realised curvature's amplitude falls below the preferred one) and lags.
TEST(ElasticPlant, SoftBodyFlattensItsWaveAtTheExamplesSpermNumber) {
  const PlantSetup s = read_plant_config(example_path("elastic-plant.yaml"));
  ElasticBodyParams p = s.plant.elastic;
  p.length = s.plant.body_length, p.segments = s.plant.segments;
  ElasticBody soft(s.plant.actuator_shapes, p);
  p.stiffness = {p.stiffness[0] * 1e4}, p.damping = {p.damping[0] * 1e4};
  ElasticBody stiff(s.plant.actuator_shapes, p);
  double soft_amp = 0, stiff_amp = 0;
  for (int k = 0; k <= 3000; ++k) {
    Eigen::VectorXd b(2);
    b << std::cos(2 * M_PI * k / 1000.0), std::sin(2 * M_PI * k / 1000.0);
    soft.advance(b, 1e-3);
    stiff.advance(b, 1e-3);
    if (k < 2000) continue;
    soft_amp = std::max(soft_amp, std::abs(soft.curvature(21)[4]));  // s = 0.2 L
    stiff_amp = std::max(stiff_amp, std::abs(stiff.curvature(21)[4]));
  }
  EXPECT_LT(soft_amp, 0.9 * stiff_amp);
  EXPECT_GT(soft_amp, 0.1 * stiff_amp);
}

}  // namespace
}  // namespace swimbench::bench
