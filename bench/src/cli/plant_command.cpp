// `swimbench plant` and `swimbench plant-reset`: the plant node (nodes/plant_node.cpp) from the
// command line.
#include <iostream>
#include <memory>
#include <vector>

#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/nodes/node_log.hpp"
#include "swimbench/bench/nodes/plant_node.hpp"
#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/drivers/can_transport.hpp"

namespace swimbench::bench {

namespace drv = swimbench::drivers;

void add_plant_command(CLI::App& app, int& status) {
  auto o = std::make_shared<PlantNodeOptions>();
  CLI::App* c =
      app.add_subcommand("plant", "Run the simulated robot (controller, actuators, body, camera)");
  c->add_option("--can", o->can,
                "CAN transport the host reaches the robot on (udp:HOST:PORT@LOCALPORT)")
      ->required();
  c->add_option("--config", o->config, "plant configuration (examples/plant.yaml)")->required();
  c->add_option("--lcm-url", o->lcm_url, "LCM provider (default: LCM_DEFAULT_URL)");
  c->add_option("--write-calibration", o->calib_out, "write the camera's calibration file here");
  c->add_option("--seconds", o->seconds, "stop after S seconds")->check(CLI::PositiveNumber);
  auto pose = std::make_shared<std::vector<double>>();
  auto reset_url = std::make_shared<std::string>();
  CLI::App* rc = app.add_subcommand(
      "plant-reset",
      "Put the simulated robot back in the tank (PLANT_RESET), at the centre or a pose");
  rc->add_option("--pose", *pose, "X Y THETA: metres and radians, the body's reported frame")
      ->expected(3);
  rc->add_option("--lcm-url", *reset_url, "LCM provider (default: LCM_DEFAULT_URL)");
  add_channel_prefix_option(rc);
  rc->callback([pose, reset_url, &status] { status = run_reset(*pose, *reset_url); });

  add_node_log_options(c);
  add_channel_prefix_option(c);
  c->callback([o, &status] {
    try {
      status = run_plant(*o);
    } catch (const ConfigError& e) {
      node::error() << "swimbench plant: " << e.what();
      status = 2;
    } catch (const drv::TransportError& e) {
      node::error() << "swimbench plant: " << e.what();
      status = 2;
    }
  });
}

}  // namespace swimbench::bench
