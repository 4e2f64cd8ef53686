#pragma once
#include <cmath>

namespace swimbench::bench {

// What a trial's efficiency is (docs/physics.md): `geometric`, the paper's (displacement per
// cycle over the geometric cost of the measured shape trajectory, with the model's water), or
// `energy`, displacement per cycle over the actuators' measured positive work per cycle (L / J,
// from the power the robot's board reports: the inverse of a cost of transport).
enum class Objective { Geometric, Energy };
const char* describe(Objective o);

// What the search makes of a trial's efficiency when it must swim at least `floor` body lengths
// per cycle: below the floor the efficiency counts scaled by (|displacement| / floor)^2, so that
// a stroke too small to be of use (or to be measured: under `energy` at low Re displacement and
// work both shrink as the amplitude squared) is never the best, yet the search still sees which
// way is up. A floor of 0 leaves every efficiency as it is.
inline double floored_efficiency(double efficiency, double displacement, double floor) {
  if (!(floor > 0) || std::abs(displacement) >= floor) return efficiency;
  const double r = std::abs(displacement) / floor;
  return efficiency * r * r;
}

// The closed loop's targets: at least this much better than the open loop and this close to the
// plant's own optimum (the grade), both on the floored efficiency.
constexpr double kTargetOverOpenLoop = 1.15;
constexpr double kTargetOfPlantOptimum = 0.95;

// The best trial, by the one rule every reader of an experiment uses: only valid trials that are
// not the grade are offered; the direction the robot swims (the efficiency's sign) is the first
// such trial's; the best has the largest signed score (the floored efficiency).
class BestTrial {
 public:
  // A counting trial, in order; true when it is the new best.
  bool offer(double efficiency, double score) {
    if (sign_ == 0.0) sign_ = efficiency < 0 ? -1.0 : 1.0;
    if (have_ && !(sign_ * score > sign_ * best_)) return false;
    have_ = true;
    best_ = score;
    return true;
  }
  bool have() const { return have_; }
  double score() const { return best_; }
  double sign() const { return sign_ == 0.0 ? 1.0 : sign_; }

 private:
  double sign_ = 0.0, best_ = 0.0;
  bool have_ = false;
};

}  // namespace swimbench::bench
