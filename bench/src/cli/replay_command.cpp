// `swimbench replay LOG`: the log replay (nodes/log_replay.cpp) from the command line.
#include <iostream>
#include <memory>

#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/nodes/lcm_log.hpp"
#include "swimbench/bench/nodes/log_replay.hpp"
#include "swimbench/bench/nodes/node_log.hpp"

namespace swimbench::bench {

void add_replay_command(CLI::App& app, int& status) {
  auto o = std::make_shared<ReplayOptions>();
  CLI::App* c = app.add_subcommand("replay", "Publish a recorded LCM session again");
  c->add_option("log", o->log, "an lcm-logger log")->required()->check(CLI::ExistingFile);
  c->add_option("--channel", o->channels, "only these channels (repeat for several)");
  c->add_option("--speed", o->speed, "time scale: 1 as recorded, 2 twice as fast, 0 no waiting")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--skip", o->skip, "skip the first S seconds of the log")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--lcm-url", o->lcm_url, "LCM provider (default: LCM_DEFAULT_URL)");
  add_node_log_options(c);
  c->callback([o, &status] {
    try {
      status = run_replay(*o);
    } catch (const LcmLogError& e) {
      node::error() << "swimbench replay: " << e.what();
      status = 2;
    }
  });
}

}  // namespace swimbench::bench
