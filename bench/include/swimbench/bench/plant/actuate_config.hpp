#pragma once
// The actuate node's configuration (examples/actuate.yaml): how the lab models its robot's
// actuators (count, nominal bending shapes and amplitude, footprints), the safety envelope and
// the client's policies. The experiment reads the same file for its model of the robot.
#include <cstdint>
#include <string>
#include <vector>

#include "swimbench/bench/plant/config_error.hpp"
#include "swimbench/drivers/actuator_client.hpp"
#include "swimbench/optimizer/shape_mode.hpp"

namespace swimbench::bench {

struct ActuateConfig {
  drivers::ActuatorClientConfig client;
  optimizer::Design shapes;
  std::vector<double> gains;
  std::uint64_t command_timeout_us = 500000;
};

// Every key checked; ConfigError names a bad one.
ActuateConfig read_actuate_config(const std::string& path);

}  // namespace swimbench::bench
