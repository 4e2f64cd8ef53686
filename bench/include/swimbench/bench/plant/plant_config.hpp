#pragma once
// The simulated plant's YAML configuration (README, examples/plant.yaml).
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <yaml-cpp/node/node.h>

#include "swimbench/bench/plant/config_error.hpp"
#include "swimbench/bench/plant/simulated_plant.hpp"
#include "swimbench/vision/frame_renderer.hpp"

namespace swimbench::bench {

struct CameraConfig {
  int width = 640, height = 480;
  double fps = 60;
  double noise = 4;
  double pixels_per_metre = 533;    // the 1.2 m tank across 640 pixels
  vision::LensModel lens;           // distortion and keystone; none by default
  vision::TankArtefacts artefacts;  // what a real tank adds (caustics, glare, ...); none by default
};

struct PlantSetup {
  PlantConfig plant;
  CameraConfig camera;
  double max_half_width = 0.012;
  double wall_margin = 0.05;
  std::uint32_t seed = 1;
};

// What the plant's camera adds to the picture of the body: its sensor noise and the tank's
// artefacts, on the camera's own clock. Every simulated camera (node and in process) uses this.
vision::SceneEffects camera_scene(const PlantSetup& setup);

// The actuators' bending shapes as the lab models them: "serpenoid" (two: cos and sin of one
// wave) or "segments" (count smooth bumps along the body), `amplitude` in 1/L per unit state.
optimizer::Design nominal_actuator_shapes(int count, const std::string& kind, double amplitude);

// How a segment actuator's preferred curvature rises over its footprint: a raised-cosine bump
// over the whole of it, or flat with raised-cosine ramps over a fifth of it at each end (a
// chamber that bends the body evenly where it sits).
enum class FootprintProfile { kCosine, kFlat };

// Segment actuators over footprints [start, end] (fractions of the length, tail 0), each of
// `amplitude` at its peak: the shapes a plant's `footprints` key makes.
optimizer::Design footprint_bumps(const std::vector<std::array<double, 2>>& footprints,
                                  double amplitude,
                                  FootprintProfile profile = FootprintProfile::kCosine);

struct YamlReader;
// Segment actuators over `act`'s footprints [start, end] (fractions of the length, tail 0), with
// its `profile` (cosine, the default, or flat). Errors name the key.
optimizer::Design footprint_shapes(const YamlReader& r, const YAML::Node& act, int count,
                                   double amplitude);

// Reads and checks every key; unknown keys are refused (a typo must not silently use a default).
PlantSetup read_plant_config(const std::string& path);

}  // namespace swimbench::bench
