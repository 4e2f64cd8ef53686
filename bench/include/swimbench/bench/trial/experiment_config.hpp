#pragma once
// An experiment's YAML (formats.md): the plant, the gait, the lab's model of the robot, the
// objective, the budget and the measured steps.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "swimbench/bench/plant/config_error.hpp"
#include "swimbench/bench/trial/objective.hpp"

namespace swimbench::bench {

// The measured steps of an experiment (`refiner:`), by their text form in the file.
enum class Refiner { kBobyqa, kBayes, kCobyla };
const char* describe(Refiner r);  // "bobyqa", "bayes", "cobyla"

struct ExperimentConfig {
  Objective objective = Objective::Geometric;
  std::filesystem::path plant, gait;  // the plant's YAML; the open-loop gait (a model optimum)
  // The lab's model of the robot (the actuate node's configuration: actuator count, shapes,
  // amplitude, footprints); absent: the plant file's nominal shapes stand in for it.
  std::optional<std::filesystem::path> actuate;
  // The camera calibration the host tracks with (`swimbench calibrate`, as at the tank; for a
  // simulated plant from `swimbench calibrate views`); absent: the plant camera's exact lens.
  std::optional<std::filesystem::path> calibration;
  double period_s = 1.0;
  int trials = 20;  // the budget, open-loop and identification trials included
  int measure_cycles = 3;
  // Cycles at full amplitude before measuring: long enough for the body to reach its periodic
  // swimming (at high Re a body coasts for seconds; the measurement's spread says if it did not).
  int settle_cycles = 1;
  // The least displacement per cycle (body lengths) a trial must swim to count in full
  // (floored_efficiency); absent: under `energy` half the open-loop trial's and at least 0.01,
  // under `geometric` none.
  std::optional<double> min_displacement;
  // The measured steps: `bobyqa` (NLopt's, trusting each measurement, the score floored),
  // `bayes` (a Gaussian process surrogate with each trial's measured spread as its noise) or
  // `cobyla` (NLopt's, the displacement floor a constraint). The reader's default, by the
  // closed-loop table: `bayes` under `energy`, `bobyqa` under `geometric`.
  Refiner refiner = Refiner::kBobyqa;
  // Harmonic orders (2 to 9) whose coefficients the measured steps search besides each
  // actuator's amplitude and phase (`refine_harmonics: [3]`), so that a waveform's shape can
  // change; each adds two numbers per actuator to the search. Absent: none.
  std::vector<int> refine_harmonics;
  bool identify = true;  // identification and re-optimisation before the measured steps
  bool grade = true;     // also measure the plant's own optimum (simulation only, not counted)
};

// Reads the YAML; paths in it are relative to the file. ConfigError names a bad key.
// `copies`: an experiment's directory, whose own copies of the inputs (plant.yaml,
// open_loop_gait.json, actuate.yaml, calibration.yaml) stand for the files the config names.
ExperimentConfig read_experiment_config(const std::string& path,
                                        const std::filesystem::path& copies = {});

}  // namespace swimbench::bench
