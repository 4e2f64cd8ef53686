#pragma once
// Grading on the experiment's own objective: the best command the simulated plant itself admits,
// found by many simulated trials (simulated time, the camera replaced by the plant's true
// backbone, the objective measured exactly as a trial measures it) from several starts, so that
// a closed loop's best is a fraction of an optimum it cannot beat by more than the measurement's
// spread. Each start is tried as it is; then each actuator's setpoint is searched as a short
// Fourier series (BOBYQA), first its fundamental, then its first harmonics; last each actuator's
// amplitude and time shift around the best. Cached by a hash of the plant file's content and
// everything else the search depends on.
#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/bench/trial/objective.hpp"
#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::bench {

struct GradeRequest {
  std::string plant_text;  // the plant file's content
  Objective objective = Objective::Geometric;
  double period_s = 1.0;
  int measure_cycles = 3;
  int settle_cycles = 1;
  optimizer::FluidModel model_fluid;    // the geometric cost's water (the model's)
  std::vector<Eigen::MatrixXd> starts;  // setpoints (samples over a cycle x actuators)
  double sign = 1.0;                    // the direction of travel improved
  double min_displacement = 0.0;        // L per cycle to count in full (floored_efficiency)
  int evaluations_per_start = 50;       // simulated trials per local search
  int harmonics = 3;                    // of each setpoint, in the harmonic search
  int subspace_evaluations = 40;        // then each actuator's amplitude and time shift
  optimizer::Design host_shapes;        // the host's actuator shapes (empty: the plant's)
};

struct PlantGrade {
  optimizer::GaitFile command;
  double efficiency = std::nan("");  // on the plant's truth
  int evaluations = 0;
  bool cached = false;
};

// Throws std::runtime_error when no start gives a valid trial.
PlantGrade grade_plant(const PlantSetup& plant, const GradeRequest& request,
                       const std::filesystem::path& cache_dir);

// $SWIMBENCH_CACHE_DIR, else $XDG_CACHE_HOME/swimbench, else $HOME/.cache/swimbench.
std::filesystem::path default_cache_dir();

}  // namespace swimbench::bench
