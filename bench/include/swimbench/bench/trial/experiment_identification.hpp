#pragma once
// What an experiment's trials say about the robot: each valid trial's measured field against the
// setpoints the robot got, its energy and the drag it implies, and the response model they
// support. Shared by the closed loop (which plans on it) and the next build's design (which
// reads a finished experiment's store).
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/bench/trial/actuator_identification.hpp"
#include "swimbench/bench/trial/experiment_config.hpp"
#include "swimbench/bench/trial/response_planner.hpp"
#include "swimbench/bench/trial/trial_store.hpp"
#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::bench {

constexpr int kSetpointSamples = 1000;   // one cycle of commanded setpoints, for identification
constexpr int kIdentifiedHarmonics = 3;  // of the gait frequency, identified and planned

// A command's setpoints over one cycle, clamped as the client's envelope clamps them (what the
// robot really got).
Eigen::MatrixXd sent_setpoints(const PlantSetup& plant, const optimizer::GaitFile& command);

struct ExperimentEvidence {
  std::vector<ActuatorEvidence> actuators;
  std::vector<double> energies;  // J per cycle, with the actuators' (NaN: not measured)
  std::vector<std::vector<double>> actuator_energies;  // the same, each actuator's (or empty)
  std::vector<double> displacements;                   // L per cycle, measured
  std::vector<double> drag_ratios;

  // One valid trial's: its field against the setpoints sent, its energy, and (low Re) the drag
  // ratio its displacement implies.
  void add(const Eigen::MatrixXd& field, Eigen::MatrixXd setpoints, double joules,
           double displacement, const optimizer::FluidModel& model_fluid,
           std::vector<double> actuator_joules = {});
};

// Every valid trial's evidence but the grading trial's.
ExperimentEvidence gather_evidence(const std::vector<StoredTrial>& trials, const PlantSetup& host,
                                   const optimizer::FluidModel& model_fluid);

// Believed curvature per unit setpoint of each actuator at `points` evenly spaced points.
Eigen::MatrixXd footprint_matrix(const optimizer::Design& shapes, int points);

// The model of the robot the evidence supports, or nothing (and why) when the response cannot
// be identified or fits too poorly to plan on (its residual above kPoorResponseFit).
constexpr double kPoorResponseFit = 0.35;
std::optional<ResponseModel> identified_model(const ExperimentConfig& cfg, const PlantSetup& host,
                                              const ExperimentEvidence& e,
                                              const optimizer::FluidModel& fluid, double floor,
                                              std::string& why);

// The least displacement per cycle a trial must swim to count in full: the configuration's, or
// under `energy` half the open loop's (at least 0.01 L, below which strokes drown in the camera's
// noise); 0 otherwise.
double experiment_floor(const ExperimentConfig& cfg, double open_loop_displacement);

// A finished (or stopped) experiment read back from its directory, read only: its own copies of
// the inputs, its trials, the direction it swam and its floor.
struct StoredExperiment {
  ExperimentConfig config;
  PlantSetup plant, host;  // host: the lab's view (DIR/actuate.yaml)
  optimizer::GaitFile start;
  std::vector<StoredTrial> trials;
  double sign = 1.0, floor = 0.0;
  std::optional<double> best_efficiency;  // floored, over the counting trials
  int best_trial = -1;                    // its index
};
// ExperimentError (experiment.hpp) when DIR holds no experiment; ConfigError, TrialStoreError
// when its files do not read.
StoredExperiment read_stored_experiment(const std::filesystem::path& dir);

// identified_model from every valid trial a stored experiment holds.
std::optional<ResponseModel> identified_model(const StoredExperiment& e, std::string& why);

}  // namespace swimbench::bench
