// A trial on the simulated plant, in one process: what the bench measures through the camera
// against the plant's own truth, and against the model where the plant has no mismatch.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include <cmath>
#include <cstdio>

#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/bench/trial/plant_grader.hpp"
#include "swimbench/bench/trial/simulated_trial.hpp"
#include "swimbench/optimizer/evaluation.hpp"
#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::bench {
namespace {

// The example plant with no mismatch: ideal actuators (no lag, gain 1, no dead band), the model's
// water, and an ideal camera lens.
PlantSetup ideal_plant() {
  PlantSetup s = read_plant_config(std::string(SWIMBENCH_EXAMPLES_DIR) + "/plant.yaml");
  for (auto& a : s.plant.actuators) {
    a.time_constant = 0.0;
    a.gain = 1.0;
    a.dead_band = 0.0;
  }
  s.plant.fluid = {optimizer::Regime::Low, 2.0, 100.0};
  return s;
}

TrialSpec serpenoid_trial() {
  const auto f = optimizer::read_gait_file(std::string(SWIMBENCH_EXAMPLES_DIR) +
                                           "/serpenoid_low_re_a6.5.json");
  TrialSpec t;
  t.modes = f.modes;
  t.gait = f.make_gait();
  t.period_s = 1.0;
  return t;
}

TEST(SimulatedTrial, MeasuredDisplacementAgreesWithThePlantsTruth) {
  // The example plant as configured: lag, gain errors, dead band, lens distortion and keystone.
  const PlantSetup plant = read_plant_config(std::string(SWIMBENCH_EXAMPLES_DIR) + "/plant.yaml");
  const TrialResult r =
      run_simulated_trial(plant, serpenoid_trial(), {optimizer::Regime::Low, 2.0, 100.0});
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_EQ(r.valid_frames, r.frames);
  EXPECT_GT(std::abs(r.truth_displacement), 0.1);
  EXPECT_NEAR(r.displacement, r.truth_displacement, 0.02 * std::abs(r.truth_displacement));
}

TEST(SimulatedTrial, WithoutMismatchTheMeasuredEfficiencyIsTheModels) {
  const TrialSpec t = serpenoid_trial();
  const TrialResult r = run_simulated_trial(ideal_plant(), t, {optimizer::Regime::Low, 2.0, 100.0});
  ASSERT_TRUE(r.valid) << r.reason;
  // The physics notes' anchor for this gait: abs(x) = 0.1747 L per cycle, S = 0.690,
  // eta = 0.253 (the example's wave sends it towards -x). The anchor is the cycle from phase 0;
  // a trial averages over every start phase, and the body's heading swings through the cycle,
  // so the chord along the start heading is up to 2 % shorter away from phase 0.
  EXPECT_NEAR(std::abs(r.truth_displacement), 0.1747, 0.03 * 0.1747);
  EXPECT_LE(std::abs(r.truth_displacement), 0.1747 * 1.002);
  // Truth and camera measured the same way: what is left is the camera's and tracker's error.
  EXPECT_NEAR(r.displacement, r.truth_displacement, 0.01 * std::abs(r.truth_displacement));
  EXPECT_NEAR(std::abs(r.displacement), 0.1747, 0.03 * 0.1747);
  EXPECT_NEAR(r.cost, 0.690, 0.03 * 0.690);
  EXPECT_NEAR(std::abs(r.efficiency), 0.253, 0.04 * 0.253);
  // A steady gait: each measured cycle on its own is the anchor too (the trial's spread).
  ASSERT_EQ(r.cycle_displacement.size(), static_cast<std::size_t>(t.measure_cycles));
  for (std::size_t k = 0; k < r.cycle_displacement.size(); ++k) {
    EXPECT_NEAR(std::abs(r.cycle_displacement[k]), 0.1747, 0.03 * 0.1747) << k;
    EXPECT_NEAR(std::abs(r.cycle_efficiency[k]), 0.253, 0.05 * 0.253) << k;
  }
}

TEST(SimulatedTrial, ALostBodyMakesTheTrialInvalidWithItsReason) {
  PlantSetup plant = ideal_plant();
  plant.camera.pixels_per_metre = 4000;  // a 0.16 m view of a 0.3 m body: never whole in frame
  const TrialResult r =
      run_simulated_trial(plant, serpenoid_trial(), {optimizer::Regime::Low, 2.0, 100.0});
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.reason.find("tracking lost"), std::string::npos) << r.reason;
  EXPECT_EQ(r.efficiency, 0.0);
}

TEST(SimulatedTrial, ACameraThatGoesDarkAbortsTheTrialAtOnce) {
  SimulatedFaults f;
  f.camera_dark_at_s = 3.0;  // in the first measured cycle
  const TrialResult r = run_simulated_trial(ideal_plant(), serpenoid_trial(),
                                            {optimizer::Regime::Low, 2.0, 100.0}, f);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(r.aborted);
  EXPECT_NE(r.reason.find("tracking lost: 30 frames in a row"), std::string::npos) << r.reason;
  // Aborted half a second after the camera lost the body, not at the end of the trial.
  EXPECT_LT(r.frames, 60 + 35);
}

// A dead tracker sends nothing, not even untracked frames, so the lost-frame count never runs;
// the trial must still stop within a second of the silence instead of swimming on blind.
TEST(SimulatedTrial, ATrackerThatFallsSilentAbortsTheTrialWithinASecond) {
  SimulatedFaults f;
  f.camera_silent_at_s = 2.5;  // half a cycle into the tracked window (it opens at 2 s)
  const TrialResult r = run_simulated_trial(ideal_plant(), serpenoid_trial(),
                                            {optimizer::Regime::Low, 2.0, 100.0}, f);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(r.aborted);
  EXPECT_NE(r.reason.find("tracking lost: no frame for 1.0 s"), std::string::npos) << r.reason;
  // (The reason's figure is the silence when it stopped: a second, not the rest of the trial.)
}

TEST(SimulatedTrial, ALostBusVentsAndAbortsAsALostHeartbeat) {
  SimulatedFaults f;
  f.bus_cut_at_s = 2.5;
  const TrialResult r = run_simulated_trial(ideal_plant(), serpenoid_trial(),
                                            {optimizer::Regime::Low, 2.0, 100.0}, f);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(r.aborted);
  EXPECT_NE(r.reason.find("actuator fault or lost heartbeat"), std::string::npos) << r.reason;
}

TEST(SimulatedTrial, AnEstopAbortsTheTrialWithItsSource) {
  TrialSpec t = serpenoid_trial();
  int polls = 0;
  t.abort_requested = [&polls]() -> std::string {
    return ++polls > 2500 ? "e-stop (test)" : "";  // 2.5 s into the trial
  };
  const TrialResult r = run_simulated_trial(ideal_plant(), t, {optimizer::Regime::Low, 2.0, 100.0});
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(r.aborted);
  EXPECT_EQ(r.reason, "e-stop (test)");
  EXPECT_EQ(polls, 2501);  // polled every millisecond, and nothing ran after it answered
}

// The energy objective's measurement: the actuators' positive work per cycle from the power the
// robot's board reports on CAN (mW counts, every 10 ms) agrees with what the elastic body's
// actuators delivered (the plant's truth, every millisecond); a board that reports no power (the
// kinematic plant's) leaves it unknown, not zero.
TEST(SimulatedTrial, EnergyPerCycleFromThePowerFramesMatchesTheBodys) {
  const PlantSetup elastic =
      read_plant_config(std::string(SWIMBENCH_EXAMPLES_DIR) + "/elastic-plant.yaml");
  const TrialResult r =
      run_simulated_trial(elastic, serpenoid_trial(), {optimizer::Regime::Low, 2.0, 100.0});
  ASSERT_TRUE(r.valid) << r.reason;
  ASSERT_TRUE(std::isfinite(r.truth_energy_per_cycle));
  EXPECT_GT(r.truth_energy_per_cycle, 0.01);
  EXPECT_NEAR(r.energy_per_cycle, r.truth_energy_per_cycle, 0.02 * r.truth_energy_per_cycle);
  EXPECT_NEAR(r.energy_efficiency, r.displacement / r.energy_per_cycle, 1e-12);
  const TrialResult k =
      run_simulated_trial(ideal_plant(), serpenoid_trial(), {optimizer::Regime::Low, 2.0, 100.0});
  ASSERT_TRUE(k.valid) << k.reason;
  EXPECT_TRUE(std::isnan(k.energy_per_cycle));
  EXPECT_TRUE(std::isnan(k.energy_efficiency));
}

// The grader on a plant that is the model (ideal actuators, the model's water): from a serpenoid
// at half the envelope's amplitude its search must climb to the model's own efficiency for the
// largest amplitude the envelope allows (conventions.md's anchor, 0.253 at 6.5), and never find
// more than the model admits; a second call is served from the cache.
TEST(PlantGrader, FindsTheModelsOptimumOnAPlantThatIsTheModel) {
  const PlantSetup plant = ideal_plant();
  GradeRequest q;
  q.plant_text = "ideal serpenoid plant (test)";
  q.model_fluid = {optimizer::Regime::Low, 2.0, 100.0};
  q.harmonics = 1;
  q.evaluations_per_start = 24;
  q.subspace_evaluations = 0;
  Eigen::MatrixXd half(400, 2);
  for (int j = 0; j < 400; ++j) {
    half(j, 0) = 0.5 * std::cos(2 * M_PI * j / 400.0);
    half(j, 1) = 0.5 * std::sin(2 * M_PI * j / 400.0);
  }
  q.starts = {half};
  // The wave of these setpoints swims towards -x; the grader improves that direction.
  q.sign = -1.0;
  char tmpl[] = "/tmp/swimbench-grade-XXXXXX";
  const std::filesystem::path cache = ::mkdtemp(tmpl);
  const PlantGrade g = grade_plant(plant, q, cache);
  EXPECT_FALSE(g.cached);
  EXPECT_LE(g.evaluations, 1 + 24);  // the start as it is, then the search
  EXPECT_GT(std::abs(g.efficiency), 0.97 * 0.253);
  EXPECT_LT(std::abs(g.efficiency), 1.01 * 0.2544);  // the serpenoid's optimum at any amplitude
  const PlantGrade again = grade_plant(plant, q, cache);
  EXPECT_TRUE(again.cached);
  EXPECT_DOUBLE_EQ(again.efficiency, g.efficiency);
  std::filesystem::remove_all(cache);
}

}  // namespace
}  // namespace swimbench::bench
