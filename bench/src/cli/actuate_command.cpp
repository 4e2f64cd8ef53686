// `swimbench actuate` and `swimbench plan`: the actuate node and the plan publisher
// (nodes/actuate_node.cpp) from the command line.
#include <iostream>
#include <memory>
#include <stdexcept>

#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/nodes/actuate_node.hpp"
#include "swimbench/bench/nodes/node_log.hpp"
#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/drivers/can_transport.hpp"
#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::bench {

namespace drv = swimbench::drivers;

void add_actuate_command(CLI::App& app, int& status) {
  auto o = std::make_shared<ActuateOptions>();
  CLI::App* c =
      app.add_subcommand("actuate", "Run gait plans on the robot over CAN (LCM in, CAN out)");
  c->add_option("--can", o->can, "socketcan:IFACE or udp:HOST:PORT@LOCALPORT")->required();
  c->add_option("--config", o->config, "actuator map and envelope (examples/actuate.yaml)")
      ->required();
  c->add_option("--lcm-url", o->lcm_url, "LCM provider (default: LCM_DEFAULT_URL)");
  c->add_option("--seconds", o->seconds, "stop after S seconds")->check(CLI::PositiveNumber);
  c->add_option("--realtime-priority", o->realtime_priority,
                "run the control loop under SCHED_FIFO at this priority, its memory locked "
                "(1-99; needs root, CAP_SYS_NICE or ulimit -r)")
      ->check(CLI::Range(1, 99));
  add_node_log_options(c);
  add_channel_prefix_option(c);
  c->callback([o, &status] {
    try {
      status = run_actuate(*o);
    } catch (const ConfigError& e) {
      node::error() << "swimbench actuate: " << e.what();
      status = 2;
    } catch (const drv::TransportError& e) {
      node::error() << "swimbench actuate: " << e.what();
      status = 2;
    }
  });
  auto p = std::make_shared<PlanOptions>();
  CLI::App* pc = app.add_subcommand("plan", "Publish a gait file as a GAIT_PLAN");
  pc->add_option("file", p->file, "gait file (formats.md)")->required()->check(CLI::ExistingFile);
  pc->add_option("--period", p->period, "gait period, seconds")->check(CLI::Range(0.05, 600.0));
  pc->add_option("--cycles", p->cycles, "cycles to run (0: until replaced)")
      ->check(CLI::NonNegativeNumber);
  pc->add_option("--id", p->id, "plan id");
  pc->add_option("--lcm-url", p->lcm_url, "LCM provider (default: LCM_DEFAULT_URL)");
  add_channel_prefix_option(pc);
  pc->callback([p, &status] {
    try {
      status = run_plan(*p);
    } catch (const optimizer::GaitFileError& e) {
      std::cerr << "swimbench plan: " << e.what() << "\n";
      status = 2;
    } catch (const std::invalid_argument& e) {
      std::cerr << "swimbench plan: " << e.what() << "\n";
      status = 2;
    }
  });
}

}  // namespace swimbench::bench
