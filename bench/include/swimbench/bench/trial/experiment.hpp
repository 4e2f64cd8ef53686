#pragma once
// A closed-loop experiment on the simulated plant: the open-loop model optimum, an identification
// trial, re-optimisation on the identified model, then measured derivative-free steps around the
// best so far, every trial committed to the trial store as it ends. Resumable: every decision is
// a deterministic function of the stored measurements, so a resumed run replays the stored trials
// (checking each is the one it would run) and goes on with the first one missing.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "swimbench/bench/plant/config_error.hpp"
#include "swimbench/bench/trial/experiment_config.hpp"
#include "swimbench/bench/trial/objective.hpp"
#include "swimbench/bench/trial/plant_grader.hpp"
#include "swimbench/bench/trial/simulated_trial.hpp"
#include "swimbench/bench/trial/trial_store.hpp"
#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::bench {

// The host's view of the robot: the plant's setup with the actuators' shapes the lab believes
// (from cfg.actuate). ConfigError when its actuator count is not the robot's channel count.
PlantSetup host_view(const ExperimentConfig& cfg, const PlantSetup& plant);

struct TrialProgress {
  int index = 0, budget = 0;
  std::string kind;
  bool valid = false, stored = false;  // stored: replayed from the store on --resume
  std::string reason;
  double efficiency = 0.0, best = 0.0, seconds_left = 0.0;
  double displacement = 0.0, cost = 0.0;  // measured (NaN when not valid)
};

struct ExperimentHooks {
  std::function<std::string()> abort_requested;  // e-stops (keyboard, LCM)
  std::function<void(const TrialProgress&)> progress;
  std::function<SimulatedFaults(int index)> faults;  // tests inject faults into chosen trials
  std::function<void(const std::string&)> log;       // one line per planning step
  // How a trial runs; empty: in this process on the simulated plant (run_simulated_trial).
  std::function<TrialResult(const TrialSpec&, const optimizer::FluidModel& model_fluid,
                            const SimulatedFaults&)>
      run_trial;
};

struct ExperimentSummary {
  int trials = 0, valid_trials = 0;
  std::optional<double> open_loop_efficiency, best_efficiency, plant_optimum_efficiency;
  int best_trial = 0;  // its number as progress prints it (from 1); 0: none valid
  // The first trial after which the best so far reached 1.15 x open loop and 95 % of the plant's
  // optimum (-1: never).
  int trials_to_target = -1;
  // The first trial after which the best so far reached 95 % of the plant's optimum (-1: never).
  int trials_to_95_percent = -1;
  // Above the plant's optimum by more than this fraction (twice the combined standard error of
  // the two trials' per-cycle displacement) is a failed grade: the optimum was not one.
  std::optional<double> grade_tolerance;
  bool grade_failed = false;
  bool stopped = false;  // by an e-stop, or the rig lost (below): --resume continues
  std::string stop_reason;
  // Stopped because the rig stayed unready (the robot or a node gone) for kTrialsToGiveUp trials
  // in a row, rather than spending the budget on trials that cannot start: a failure (status 1).
  bool rig_lost = false;
};

class ExperimentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What the command line may change of a configuration (kept with the experiment for --resume).
struct ExperimentOverrides {
  std::optional<std::filesystem::path> gait;
  std::optional<int> trials;
};

// Runs (or resumes) the experiment in `dir`: DIR/trials.sqlite, DIR/config.yaml, DIR/plant.yaml,
// DIR/open_loop_gait.json, DIR/best_gait.json, DIR/summary.json.
ExperimentSummary run_experiment(const std::string& config_path, const std::filesystem::path& dir,
                                 bool resume, const ExperimentHooks& hooks = {},
                                 const ExperimentOverrides& overrides = {});

// The efficiency the host's model predicts for a command gait (its believed shapes and fluid).
double predicted_efficiency(const optimizer::GaitFile& command);

}  // namespace swimbench::bench
