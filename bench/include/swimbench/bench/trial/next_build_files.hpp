#pragma once
// `swimbench design`: a finished experiment's directory in, the next robot's files out. Reads the
// experiment's own copies of its inputs and its trial store (read only), designs K actuators on
// what the trials identified (next_build.hpp) and writes OUT/design.json (the proposal, its
// predicted efficiency and spread, the body model), OUT/plant.yaml (the proposed robot for the
// simulated plant: the same body, water and camera, the new actuators), OUT/actuate.yaml (the
// lab's model of it), OUT/gait.json (the gait to start its closed loop from) and
// OUT/experiment.yaml (that closed loop, ready for `swimbench run`).
#include <filesystem>
#include <optional>

#include "swimbench/bench/trial/next_build.hpp"

namespace swimbench::bench {

struct NextBuildReport {
  NextBuildDesign design;
  std::filesystem::path out;
  int evidence_trials = 0;
  std::optional<double> measured_best;  // the built robot's best trial, the same objective
  std::string objective;
  double period_s = 1.0;  // the gait's, for the sperm number at its frequency
};

// NextBuildError (exit 2) when the experiment cannot support a design (too few trials with a
// measured field, an identification that fails or fits poorly) or the request is impossible.
// `request`: the actuators, the shortest footprint and the profile; the rest (the lab's nominal
// amplitude, the body's width) comes from the experiment's files.
NextBuildReport design_from_experiment(const std::filesystem::path& dir,
                                       const NextBuildRequest& request,
                                       const std::filesystem::path& out);

}  // namespace swimbench::bench
