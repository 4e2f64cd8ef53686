#pragma once
// The next robot's actuators from what the tank measured: the body's bending fitted as a linear
// elastic beam in water to the response an experiment identified (body_response_model.hpp), then
// the footprints of K segment actuators co-optimised with the gait that drives them, as the paper
// co-optimises shape modes and shape variables, under fabrication rules: footprints in order
// along the body, none overlapping, each at least `footprint_min` long, each bending the body
// with the lab's nominal amplitude at most (the actuators' curvature limit within the envelope)
// in the chosen profile, and no stroke that bends the body into itself.
#include <Eigen/Core>
#include <array>
#include <functional>
#include <optional>
#include <stdexcept>
#include <vector>

#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/bench/trial/body_response_model.hpp"
#include "swimbench/bench/trial/response_planner.hpp"

namespace swimbench::bench {

// What makes a design impossible or unsupported: the command exits 2 with it.
class NextBuildError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NextBuildRequest {
  int actuators = 2;
  double footprint_min = 0.15;  // body lengths
  double amplitude = 9.0;       // 1/L per unit setpoint, the lab's nominal
  double limit = 1.0;           // the envelope's |setpoint|
  double half_width = 0.04;     // the body's largest half width over its length (self-contact)
  FootprintProfile profile = FootprintProfile::kFlat;
};

// The body model's fit may leave at most this fraction of the identified response unexplained.
constexpr double kPoorBodyFit = 0.45;

// NextBuildError naming what is impossible: no actuator, footprints shorter than a plant file
// can build (0.1), or K footprints longer than the body.
void check_next_build_request(const NextBuildRequest& request);

struct NextBuildDesign {
  std::vector<std::array<double, 2>> footprints;  // [start, end], tail 0, head 1
  Eigen::MatrixXd setpoints;                      // one cycle x actuators, within the envelope
  ResponsePrediction predicted;                   // under the experiment's objective
  double efficiency_spread = 0.0;  // the prediction's jackknife standard error over trials
  int jackknife_fits = 0;
  ResponsePrediction original;  // the built robot's actuators planned on the same body model
  Eigen::MatrixXd original_setpoints;
  double best_trial_predicted = 0.0;  // the body model's efficiency of the built robot's best
  double joules_per_work = 1.0;       // the energy scale on the beam's response
  BodyResponseFit body;
  double gain = 1.0;  // the new actuators' (the built ones' mean)
  bool self_contact = false;
  int evaluations = 0;  // of the planner, over the whole search
};

// The model that predicts the built robot's trials with trial `i` left out (nothing when the rest
// cannot identify it), for the prediction's spread; called for i = 0 .. trials - 1.
using LeaveOneOut = std::function<std::optional<ResponseModel>(int i)>;

// What the built robot's experiment says: its identified model (its response, water, objective
// and scales), the lab's shapes of its actuators, the direction it swam, its best trial.
struct BuiltRobot {
  ResponseModel identified;
  optimizer::Design shapes;
  double sign = 1.0;
  Eigen::MatrixXd best_setpoints;  // one cycle x actuators, as sent
  double best_measured = 0.0;      // that trial's efficiency (floored), the objective's
  // The model's optimum the experiment started from (the paper's two-mode result): its
  // curvature over one cycle (samples x the response's points, 1/L), the design's seed.
  Eigen::MatrixXd seed_field;
  // Each valid trial's setpoints as sent and its measured energy per cycle (J; NaN where the
  // robot reported no power): the energy scale refitted to the beam's response.
  std::vector<std::pair<Eigen::MatrixXd, double>> energies;
  LeaveOneOut leave_one_out;
  int trials = 0;
};

// The body model must predict the built robot's best trial within this fraction of what it
// measured, or it is no ground for a design.
constexpr double kPoorPrediction = 0.35;

// NextBuildError when the body model fits the response too poorly or mispredicts the best trial.
NextBuildDesign design_next_build(const BuiltRobot& built, const NextBuildRequest& request);

// The identified model's scales and water with the actuators' response predicted by `body` for
// these footprints (each of `gain`): what the design plans on.
ResponseModel model_of_build(const ResponseModel& identified, const BodyResponseParameters& body,
                             double gain, const std::vector<std::array<double, 2>>& footprints,
                             double amplitude, FootprintProfile profile);

// True when the body, bent as the field says at any of its phase bins (bins x points, 1/L),
// would touch itself: two points more than a body width apart along it closer than one width.
bool field_self_contact(const Eigen::MatrixXd& field, double half_width);

}  // namespace swimbench::bench
