#pragma once
// The experiment report's figures (PNG): learning curve, measured against predicted efficiency,
// commanded and measured curvature fields, the swimmer's tracked trajectory in the tank.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "swimbench/bench/plant/swimming_body.hpp"
#include "swimbench/bench/trial/trial_store.hpp"

namespace swimbench::bench {

// Best so far against trial, every trial's measured efficiency by kind, invalid trials marked;
// the open-loop and plant-optimum levels as lines. `sign`: the direction improved (+1 or -1).
void learning_curve(const std::string& path, const std::vector<StoredTrial>& trials, double sign,
                    double plant_optimum);
void measured_against_predicted(const std::string& path, const std::vector<StoredTrial>& trials);

struct FieldPanel {
  std::string title;
  Eigen::MatrixXd field;  // phase x s, 1/L
};
// Heat maps in rows of two, one colour scale for all.
void field_panels(const std::string& path, const std::vector<FieldPanel>& panels);

struct TrajectoryTrace {
  std::string label;
  std::vector<std::array<double, 3>> points;  // (t, x, y), metres
};
void trajectories(const std::string& path, const Tank& tank,
                  const std::vector<TrajectoryTrace>& traces);

}  // namespace swimbench::bench
