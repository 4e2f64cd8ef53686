#pragma once
// What every way of running a trial shares (in process, over LCM against the simulated nodes, at
// the tank): the trial asked for (the gait, its timing, the safety supervisor's outside inputs)
// and what it measured.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "swimbench/optimizer/gait.hpp"
#include "swimbench/optimizer/gait_file.hpp"
#include "swimbench/optimizer/shape_mode.hpp"

namespace swimbench::bench {

struct TrialSpec {
  optimizer::Design modes;  // the design and gait to run (curvature in 1/L)
  optimizer::Gait gait{std::vector<std::vector<double>>{{0.0, 0.0, 0.0}}};
  double period_s = 1.0;
  int ramp_cycles = 1;      // amplitude from 0 to 1 over these
  int settle_cycles = 1;    // then at full amplitude before measuring
  int measure_cycles = 3;   // measured
  int ramp_out_cycles = 1;  // amplitude back to 0 over these (not measured)
  int phase_bins = 20;      // measured curvature field: phases
  int field_points = 20;    // and points along the body, for the cost
  // The safety supervisor's outside inputs: polled every millisecond; a non-empty answer (an
  // e-stop from the keyboard or LCM, say) vents the actuators and aborts the trial with it.
  std::function<std::string()> abort_requested;
  int max_lost_frames = 30;  // consecutive untracked frames that abort the trial (0.5 s at 60)
  // Which trial of which experiment this is, for the operator's view (trial 0: of none).
  int trial = 0, budget = 0;
  std::string kind;
};

// The reason a trial aborted because the body came within half the wall margin of a wall (a
// prefix: the clearance follows), and whether a reason is it.
inline constexpr const char* kReachedWall = "the body reached the wall";
bool reached_wall(const std::string& reason);

// A trial of a command file with the experiment's timing.
TrialSpec trial_spec(const optimizer::GaitFile& command, double period_s, int measure_cycles,
                     int settle_cycles);

struct TrialResult {
  bool valid = false;
  std::string reason;               // why not valid
  double displacement = 0.0;        // measured, body lengths per cycle, forward (x)
  double cost = 0.0;                // from the measured curvature field
  double efficiency = 0.0;          // displacement / cost
  double truth_displacement = 0.0;  // the plant's own, same window (simulation only)
  int frames = 0, valid_frames = 0;
  Eigen::MatrixXd measured_field;  // phase x s, 1/L
  // Each measured cycle on its own (its displacement, the cost of its own field): the spread.
  std::vector<double> cycle_displacement, cycle_cost, cycle_efficiency;
  // The tracked centre over the measured cycles: (t from the start of measuring, x, y), metres.
  std::vector<std::array<double, 3>> trajectory;
  bool aborted = false;  // by the safety supervisor (the reason says why)
  // The rig was not ready (no robot streaming, a node missing): the trial never started.
  bool not_started = false;
  // The actuators' positive work per measured cycle (J), from the power the robot reports (NaN
  // where it reports none), and the energy objective: displacement per joule (L / J).
  double energy_per_cycle = std::nan("");
  double energy_efficiency = std::nan("");
  double truth_energy_per_cycle = std::nan("");  // the plant's own, same window (simulation)
  // energy_per_cycle actuator by actuator (empty where it is unknown): the board reports each
  // actuator's power, and each works against the stiffness under its own footprint.
  std::vector<double> actuator_energy_per_cycle;
};

}  // namespace swimbench::bench
