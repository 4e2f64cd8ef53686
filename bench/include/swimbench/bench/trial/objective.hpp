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

}  // namespace swimbench::bench
