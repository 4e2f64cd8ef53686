// The closed loop end to end on the simulated plant with a known mismatch (examples/
// mismatch-plant.yaml: segment actuators, gains off by up to 20 %, a 50 ms lag, drag ratio 1.6
// where the model assumes 2): better than the open-loop model optimum within a few trials, the
// bench's measured displacement against the plant's truth, what identification recovers against
// the plant's configured parameters, invalid trials kept out, and the e-stop.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "swimbench/bench/trial/experiment.hpp"
#include "swimbench/bench/trial/experiment_lock.hpp"
#include "swimbench/bench/trial/frequency_response.hpp"
#include "swimbench/bench/trial/trial_spec.hpp"
#include "swimbench/bench/trial/trial_store.hpp"
#include "temp_dir.hpp"

namespace swimbench::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string write_config(const fs::path& dir, int trials, bool grade) {
  const std::string ex = SWIMBENCH_EXAMPLES_DIR;
  const fs::path p = dir / "experiment.yaml";
  std::ofstream(p) << "plant: " << ex << "/mismatch-plant.yaml\n"
                   << "actuate: " << ex << "/mismatch-actuate.yaml\n"
                   << "gait: " << ex << "/two_mode_low_re.json\n"
                   << "period_s: 1.0\ntrials: " << trials << "\nmeasure_cycles: 3\n"
                   << "identify: true\ngrade: " << (grade ? "true" : "false") << "\n";
  return p.string();
}

// An experiment on the elastic plant with the lab's model of it, from the two-mode optimum.
fs::path write_elastic_config(const fs::path& dir, const std::string& name,
                              const std::string& rest) {
  const std::string ex = SWIMBENCH_EXAMPLES_DIR;
  const fs::path p = dir / name;
  std::ofstream(p) << "plant: " << ex << "/elastic-plant.yaml\nactuate: " << ex
                   << "/elastic-plant-actuate.yaml\ngait: " << ex << "/two_mode_low_re.json\n"
                   << rest;
  return p;
}

TEST(Experiment, ClosesTheGapToTheMismatchedPlantWithinAFewTrials) {
  TempDir tmp("experiment");
  const std::string cfg = write_config(tmp.path, 8, false);
  ExperimentHooks hooks;
  // Trial 8 loses its camera: it must be recorded invalid and never be the best.
  hooks.faults = [](int index) {
    SimulatedFaults f;
    if (index == 7) f.camera_dark_at_s = 2.5;
    return f;
  };
  const ExperimentSummary s = run_experiment(cfg, tmp.path / "run", false, hooks);
  ASSERT_TRUE(s.open_loop_efficiency.has_value());
  ASSERT_TRUE(s.best_efficiency.has_value());
  EXPECT_EQ(s.trials, 8);
  EXPECT_EQ(s.valid_trials, 7);
  EXPECT_NE(s.best_trial, 8);
  EXPECT_GE(*s.best_efficiency / *s.open_loop_efficiency, 1.15)
      << "open loop " << *s.open_loop_efficiency << ", best " << *s.best_efficiency;

  const TrialStore store((tmp.path / "run/trials.sqlite").string());
  const auto trials = store.trials();
  ASSERT_EQ(trials.size(), 8u);
  EXPECT_EQ(trials[0].kind, TrialKind::kOpenLoop);
  for (int i = 1; i <= 4; ++i) EXPECT_EQ(trials[i].kind, TrialKind::kIdentify);  // one per actuator
  EXPECT_EQ(trials[5].kind, TrialKind::kModelRefit);
  EXPECT_FALSE(trials[7].valid);
  EXPECT_NE(trials[7].reason.find("tracking lost"), std::string::npos) << trials[7].reason;
  EXPECT_TRUE(std::isnan(trials[7].efficiency));
  int compared = 0;
  // Within 2 % and one camera pixel (533 px/m): on the refit gaits' 0.11 m the tracked
  // displacement falls short of the truth by 1.6 to 2.2 mm (about a pixel), whatever frames the
  // tracker keeps, a bias of the silhouette at this resolution rather than of the scale.
  const double pixel = 1.0 / 533;
  for (const auto& t : trials) {
    if (!t.valid || std::abs(t.truth_displacement) < 0.02) continue;
    EXPECT_NEAR(t.displacement, t.truth_displacement, 0.02 * std::abs(t.truth_displacement) + pixel)
        << "trial " << t.index + 1;
    ++compared;
  }
  EXPECT_GE(compared, 3);
  // What identification found, against what the plant was configured with.
  // The plant's actuators are first-order lags of 50 ms without dead time: the lag-and-dead-time
  // reading of the identified response must say so for each.
  const json d = json::parse(trials[5].details);
  for (double tau : d["identified"]["time_constant_s"].get<std::vector<double>>())
    EXPECT_NEAR(tau, 0.05, 0.015);
  for (double dead : d["identified"]["dead_time_s"].get<std::vector<double>>())
    EXPECT_LT(dead, 0.012);
  EXPECT_NEAR(d["identified"]["drag_ratio"].get<double>(), 1.6, 0.08);

  const json summary = json::parse(std::ifstream(tmp.path / "run/summary.json"));
  for (const char* k :
       {"open_loop_efficiency", "best_efficiency", "trials", "valid_trials", "best_gait"})
    EXPECT_TRUE(summary.contains(k)) << k;
  EXPECT_TRUE(fs::exists(summary["best_gait"].get<std::string>()));
}

TEST(Experiment, AnEstopStopsTheExperimentAndResumeFinishesIt) {
  TempDir tmp("experiment");
  const std::string cfg = write_config(tmp.path, 5, false);
  ExperimentHooks hooks;
  int polls = 0;
  // Pressed in the third trial (6 s each and a few ms to start, polled every millisecond).
  hooks.abort_requested = [&polls]() -> std::string {
    ++polls;
    return polls > 2 * 6000 + 2500 ? "e-stop (test)" : "";
  };
  const ExperimentSummary a = run_experiment(cfg, tmp.path / "run", false, hooks);
  EXPECT_TRUE(a.stopped);
  EXPECT_EQ(a.stop_reason, "e-stop (test)");
  EXPECT_EQ(a.trials, 3);
  {
    const TrialStore store((tmp.path / "run/trials.sqlite").string());
    const auto trials = store.trials();
    ASSERT_EQ(trials.size(), 3u);
    EXPECT_FALSE(trials[2].valid);
    EXPECT_EQ(trials[2].reason, "e-stop (test)");
    EXPECT_TRUE(json::parse(trials[2].details)["aborted"].get<bool>());
  }
  const ExperimentSummary b = run_experiment(cfg, tmp.path / "run", true);
  EXPECT_FALSE(b.stopped);
  EXPECT_EQ(b.trials, 5);
  EXPECT_EQ(b.valid_trials, 4);
  EXPECT_NE(b.best_trial, 3);
  // A second start in the same directory is refused: nothing recorded is overwritten.
  EXPECT_THROW(run_experiment(cfg, tmp.path / "run", false), ExperimentError);
}

// A tank whose wall is 6 cm behind the body's tail: the fourth identification trial, which swims
// tail first, reaches it at full amplitude. It must be run once more at half the amplitude (at
// low Re a quarter of the distance), and the model identified from the four that were valid.
TEST(Experiment, AnIdentificationTrialThatReachedTheWallIsRunAgainSmaller) {
  TempDir tmp("experiment");
  const std::string ex = SWIMBENCH_EXAMPLES_DIR;
  std::ifstream in(ex + "/mismatch-plant.yaml");
  std::string plant((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string wall = "x_min: -0.6";
  ASSERT_NE(plant.find(wall), std::string::npos);
  plant.replace(plant.find(wall), wall.size(), "x_min: -0.21");
  std::ofstream(tmp.path / "plant.yaml") << plant;
  const fs::path cfg = tmp.path / "experiment.yaml";
  std::ofstream(cfg)
      << "plant: " << (tmp.path / "plant.yaml").string() << "\n"
      << "actuate: " << ex << "/mismatch-actuate.yaml\n"
      << "gait: " << ex << "/two_mode_low_re.json\n"
      << "period_s: 1.0\ntrials: 7\nmeasure_cycles: 3\nidentify: true\ngrade: false\n";
  run_experiment(cfg.string(), tmp.path / "run", false);
  const auto trials = TrialStore((tmp.path / "run/trials.sqlite").string()).trials();
  ASSERT_EQ(trials.size(), 7u);
  int walls = 0, valid_identifications = 0;
  for (std::size_t i = 1; i + 1 < trials.size(); ++i) {
    if (trials[i].kind != TrialKind::kIdentify) continue;
    const json id = json::parse(trials[i].details)["identification"];
    if (trials[i].valid) {
      ++valid_identifications;
      continue;
    }
    ASSERT_TRUE(reached_wall(trials[i].reason)) << trials[i].reason;
    ++walls;
    EXPECT_DOUBLE_EQ(id["amplitude"].get<double>(), 0.9);
    const json again = json::parse(trials[i + 1].details)["identification"];
    EXPECT_EQ(again["trial"], id["trial"]) << "the same identification trial next";
    EXPECT_DOUBLE_EQ(again["amplitude"].get<double>(), 0.45);
    EXPECT_TRUE(trials[i + 1].valid) << trials[i + 1].reason;
  }
  EXPECT_EQ(walls, 1);
  EXPECT_EQ(valid_identifications, 4);
  EXPECT_EQ(trials[6].kind, TrialKind::kModelRefit);
  EXPECT_TRUE(json::parse(trials[6].details).contains("identified"));
}

// `refiner: cobyla` keeps the displacement floor as a constraint; like every search of the loop
// it must be a function of the stored trials, so that a run stopped in a refinement trial and
// resumed asks for the same trials as one that lost that trial another way and went straight on.
// Without the key, the refiner is the table's choice for the objective.
TEST(Experiment, TheConstrainedStepsResumeWhereTheyStopped) {
  TempDir tmp("experiment");
  const fs::path cfg = write_elastic_config(tmp.path, "energy.yaml",
                                            "trials: 10\nobjective: energy\ngrade: false\n");
  EXPECT_EQ(read_experiment_config(cfg.string()).refiner, Refiner::kBayes);
  std::ofstream(cfg, std::ios::app) << "refiner: cobyla\n";
  ASSERT_EQ(read_experiment_config(cfg.string()).refiner, Refiner::kCobyla);
  EXPECT_EQ(read_experiment_config(write_config(tmp.path, 3, false)).refiner, Refiner::kBobyqa);
  constexpr int kLost = 7;
  // Straight on: trial 8 loses its camera (invalid).
  ExperimentHooks dark;
  dark.faults = [](int index) {
    SimulatedFaults f;
    if (index == kLost) f.camera_dark_at_s = 0.0;
    return f;
  };
  run_experiment(cfg.string(), tmp.path / "straight", false, dark);
  // Stopped: an e-stop in trial 8, then --resume.
  ExperimentHooks stop;
  int done = 0;
  stop.progress = [&done](const TrialProgress& p) { done = p.index + 1; };
  stop.abort_requested = [&done]() -> std::string { return done == kLost ? "e-stop (test)" : ""; };
  EXPECT_TRUE(run_experiment(cfg.string(), tmp.path / "stopped", false, stop).stopped);
  EXPECT_FALSE(run_experiment(cfg.string(), tmp.path / "stopped", true).stopped);
  const auto a = TrialStore((tmp.path / "straight/trials.sqlite").string()).trials();
  const auto b = TrialStore((tmp.path / "stopped/trials.sqlite").string()).trials();
  ASSERT_EQ(a.size(), 10u);
  ASSERT_EQ(b.size(), 10u);
  EXPECT_FALSE(a[kLost].valid || b[kLost].valid);
  EXPECT_EQ(b[kLost].reason, "e-stop (test)");
  for (std::size_t i = kLost + 1; i < a.size(); ++i) {
    EXPECT_EQ(a[i].kind, TrialKind::kRefine) << i;
    EXPECT_EQ(a[i].parameters, b[i].parameters) << "trial " << i + 1;
    EXPECT_TRUE(a[i].valid && b[i].valid) << i;
  }
}

// The robot gone (its board never boots, as after a power cut or a killed plant): two trials in
// a row cannot start, and the experiment stops there, recorded, failed and resumable, instead of
// spending its budget; once the robot is back, --resume finishes with no trial lost or repeated.
TEST(Experiment, ARigThatStaysUnreadyStopsTheExperimentAndResumeFinishesIt) {
  TempDir tmp("experiment");
  const std::string cfg = write_config(tmp.path, 6, false);
  ExperimentHooks hooks;
  hooks.faults = [](int index) {
    SimulatedFaults f;
    f.robot_unpowered = index >= 2;
    return f;
  };
  const ExperimentSummary a = run_experiment(cfg, tmp.path / "run", false, hooks);
  EXPECT_TRUE(a.stopped);
  EXPECT_TRUE(a.rig_lost);
  EXPECT_EQ(a.trials, 4);
  EXPECT_NE(a.stop_reason.find("not ready for 2 trials in a row"), std::string::npos)
      << a.stop_reason;
  EXPECT_NE(a.stop_reason.find("never streamed"), std::string::npos) << a.stop_reason;
  const json summary = json::parse(std::ifstream(tmp.path / "run/summary.json"));
  EXPECT_TRUE(summary["rig_lost"].get<bool>());
  {
    const TrialStore store((tmp.path / "run/trials.sqlite").string());
    const auto trials = store.trials();
    ASSERT_EQ(trials.size(), 4u);
    EXPECT_TRUE(trials[0].valid && trials[1].valid);
    EXPECT_FALSE(trials[2].valid || trials[3].valid);
  }
  const ExperimentSummary b = run_experiment(cfg, tmp.path / "run", true);
  EXPECT_FALSE(b.stopped);
  EXPECT_FALSE(b.rig_lost);
  EXPECT_EQ(b.trials, 6);
  EXPECT_EQ(b.valid_trials, 4);
  const TrialStore store((tmp.path / "run/trials.sqlite").string());
  const auto trials = store.trials();
  ASSERT_EQ(trials.size(), 6u);
  for (std::size_t i = 0; i < trials.size(); ++i) EXPECT_EQ(trials[i].index, static_cast<int>(i));
}

// One commander at a time: while the directory is locked (here by this process, as a second
// `run` would find it), run and resume are refused, naming the holder, and nothing is written.
TEST(Experiment, ALockedExperimentIsRefusedWithItsHoldersPid) {
  TempDir tmp("experiment");
  const std::string cfg = write_config(tmp.path, 3, false);
  {
    const ExperimentLock held(tmp.path / "run");
    for (bool resume : {false, true}) {
      try {
        run_experiment(cfg, tmp.path / "run", resume);
        ADD_FAILURE() << "ran beside the lock's holder";
      } catch (const ExperimentError& e) {
        EXPECT_NE(std::string(e.what()).find("process " + std::to_string(::getpid())),
                  std::string::npos)
            << e.what();
      }
    }
    EXPECT_FALSE(fs::exists(tmp.path / "run/trials.sqlite"));
  }
  // Released: the experiment runs.
  EXPECT_EQ(run_experiment(cfg, tmp.path / "run", false).trials, 3);
}

// An operator's `sqlite3` probe of the store before the run created it leaves an empty file (it
// once raced a starting run under load): that file is no experiment to refuse or to resume.
TEST(Experiment, AnEmptyStoreFileIsNoExperiment) {
  TempDir tmp("experiment");
  const std::string cfg = write_config(tmp.path, 2, false);
  fs::create_directories(tmp.path / "run");
  std::ofstream(tmp.path / "run/trials.sqlite").flush();
  ASSERT_EQ(fs::file_size(tmp.path / "run/trials.sqlite"), 0u);
  try {
    run_experiment(cfg, tmp.path / "run", true);
    ADD_FAILURE() << "resumed an empty file";
  } catch (const ExperimentError& e) {
    EXPECT_NE(std::string(e.what()).find("nothing to resume"), std::string::npos) << e.what();
  }
  EXPECT_EQ(run_experiment(cfg, tmp.path / "run", false).trials, 2);
  EXPECT_EQ(TrialStore::read_only((tmp.path / "run/trials.sqlite").string()).trials().size(), 2u);
  EXPECT_THROW(run_experiment(cfg, tmp.path / "run", false), ExperimentError);
}

// The experiment's own keys: an unknown objective, a missing actuate file, an actuate
// configuration whose actuator count is not the robot's, and the energy objective on a plant
// whose board reports no power are refused naming the key; the lab's model comes from the
// actuate file when there is one.
TEST(Experiment, BadObjectiveAndActuateKeysAreRefusedByName) {
  TempDir tmp("experiment");
  const std::string ex = SWIMBENCH_EXAMPLES_DIR;
  // Every case names its actuate file (or none, the first case): the lab's model is required.
  auto write = [&](const std::string& extra, const std::string& plant,
                   const std::string& actuate = "") {
    const fs::path p = tmp.path / "e.yaml";
    std::ofstream(p) << "plant: " << ex << "/" << plant << "\ngait: " << ex
                     << "/two_mode_low_re.json\ntrials: 2\n"
                     << (actuate.empty() ? "" : "actuate: " + ex + "/" + actuate + "\n") << extra;
    return p.string();
  };
  struct Case {
    std::string extra, plant, actuate, key;
  };
  const Case cases[] = {
      {"", "elastic-plant.yaml", "", "actuate"},
      {"objective: speed\n", "elastic-plant.yaml", "elastic-plant-actuate.yaml", "objective"},
      {"actuate: no-such-file.yaml\n", "elastic-plant.yaml", "", "actuate"},
      {"", "elastic-four-segments.yaml", "actuate.yaml", "actuators.count"},
      {"objective: energy\n", "mismatch-plant.yaml", "mismatch-actuate.yaml", "objective"},
  };
  for (const auto& c : cases) {
    try {
      run_experiment(write(c.extra, c.plant, c.actuate), tmp.path / ("run-" + c.key), false);
      ADD_FAILURE() << "accepted " << c.extra;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
    }
  }
  const ExperimentConfig cfg = read_experiment_config(
      write("", "elastic-four-segments.yaml", "elastic-four-segments-actuate.yaml"));
  const PlantSetup plant = read_plant_config(cfg.plant.string());
  const PlantSetup host = host_view(cfg, plant);
  ASSERT_EQ(host.plant.actuator_shapes.size(), 4u);
  // The lab's shapes, not the plant's footprints: the first actuator's reaches past s = 0.3.
  EXPECT_GT(std::abs(host.plant.actuator_shapes[0].curvature(0.3)), 0.1);
  EXPECT_NEAR(plant.plant.actuator_shapes[0].curvature(0.3), 0.0, 0.5);
}

// `refine_harmonics` lists the harmonic orders the measured steps search; anything but a list of
// distinct whole orders 2 to 9 is refused by that key's name.
TEST(Experiment, RefineHarmonicsAreReadAndBadOnesRefusedByName) {
  TempDir tmp("experiment");
  auto write = [&](const std::string& extra) {
    return write_elastic_config(tmp.path, "h.yaml", extra).string();
  };
  EXPECT_TRUE(read_experiment_config(write("")).refine_harmonics.empty());
  EXPECT_EQ(read_experiment_config(write("refine_harmonics: [3, 5]\n")).refine_harmonics,
            (std::vector<int>{3, 5}));
  for (const char* bad : {"3", "[1]", "[10]", "[3, 3]", "[2.5]", "[three]", "{h: 3}"}) {
    try {
      read_experiment_config(write("refine_harmonics: " + std::string(bad) + "\n"));
      ADD_FAILURE() << "accepted " << bad;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "refine_harmonics") << bad << ": " << e.what();
    }
  }
}

// Actuator j's complex Fourier coefficient of harmonic h in a stored trial's command.
std::complex<double> command_harmonic(const StoredTrial& t, std::size_t j, int h) {
  const std::vector<double> w = json::parse(t.details)["command"]["gait"][j];
  const Eigen::Map<const Eigen::VectorXd> u(w.data(), static_cast<Eigen::Index>(w.size()));
  return setpoint_harmonics(u, h)(h - 1, 0);
}

// With `refine_harmonics: [3]` the robot's commands carry what the steps ask for: a step in the
// first actuator's in-phase coefficient c alone adds c times its fundamental's amplitude at
// three times its frequency to that actuator's setpoints, measured against a step in its
// amplitude alone (both as stored, the robot's commands).
TEST(Experiment, TheMeasuredStepsBendTheWaveformByTheHarmonicsAsked) {
  TempDir tmp("experiment");
  const fs::path cfg = write_elastic_config(
      tmp.path, "h.yaml",
      "trials: 5\nidentify: false\ngrade: false\nrefiner: bobyqa\nrefine_harmonics: [3]\n");
  run_experiment(cfg.string(), tmp.path / "run", false);
  const auto trials = TrialStore((tmp.path / "run/trials.sqlite").string()).trials();
  ASSERT_EQ(trials.size(), 5u);
  const StoredTrial *scaled = nullptr, *bent = nullptr;
  double s = 0.0, c = 0.0;
  for (const auto& t : trials) {
    if (t.kind != TrialKind::kRefine) continue;
    const std::vector<double> p = json::parse(t.details)["subspace"];
    ASSERT_EQ(p.size(), 7u) << "2 scales, 1 shift, 2 x 2 harmonic coefficients";
    std::vector<double> rest = p;
    rest[0] = rest[3] = 0.0;
    if (rest != std::vector<double>{0, 1, 0, 0, 0, 0, 0}) continue;
    if (p[3] == 0.0 && p[0] != 1.0) scaled = &t, s = p[0];
    if (p[3] != 0.0 && p[0] == 1.0) bent = &t, c = p[3];
  }
  ASSERT_TRUE(scaled && bent) << "BOBYQA's first steps are one number at a time";
  ASSERT_TRUE(scaled->valid && bent->valid);
  const std::complex<double> fund = command_harmonic(*bent, 0, 1);
  EXPECT_NEAR(std::abs(command_harmonic(*scaled, 0, 1) / s - fund), 0.0, 1e-3 * std::abs(fund));
  const std::complex<double> added =
      command_harmonic(*bent, 0, 3) - command_harmonic(*scaled, 0, 3) / s;
  EXPECT_NEAR(std::abs(added), std::abs(c) * std::abs(fund), 2e-3 * std::abs(fund));
  // In phase with the fundamental's third harmonic: arg(added) = 3 arg(fund) (+ pi if c < 0).
  const std::complex<double> lock =
      added / std::pow(fund / std::abs(fund), 3) * (c < 0 ? -1.0 : 1.0);
  EXPECT_NEAR(std::arg(lock), 0.0, 0.05);
}

}  // namespace
}  // namespace swimbench::bench
