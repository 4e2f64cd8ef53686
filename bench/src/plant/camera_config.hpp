#pragma once
// The plant file's `camera:` section (README, "The tank's artefacts";
// examples/elastic-plant-tank.yaml): size, rate, noise, lens and the tank's artefacts.
#include <yaml-cpp/node/node.h>

#include "swimbench/bench/plant/plant_config.hpp"
#include "yaml_reader.hpp"

namespace swimbench::bench {

void read_camera(const YamlReader& r, const YAML::Node& cam, CameraConfig& c);

}  // namespace swimbench::bench
