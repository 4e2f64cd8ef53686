#pragma once
namespace swimbench::bench {

// What a trial's efficiency is (docs/physics.md): `geometric`, the paper's (displacement per
// cycle over the geometric cost of the measured shape trajectory, with the model's water), or
// `energy`, displacement per cycle over the actuators' measured positive work per cycle (L / J,
// from the power the robot's board reports: the inverse of a cost of transport).
enum class Objective { Geometric, Energy };
const char* describe(Objective o);

}  // namespace swimbench::bench
