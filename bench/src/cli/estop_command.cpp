// `swimbench estop [--lcm-url URL] [--reason TEXT]`: the e-stop over LCM (ESTOP). The actuate node
// vents its actuators and a running experiment (`swimbench run --lcm-url`) aborts its trial and
// stops. On the bus itself, `swimbench can estop` does the same without LCM.
#include <unistd.h>

#include <iostream>

#include "lcm_estop.hpp"
#include "swimbench/bench/commands.hpp"

namespace swimbench::bench {

void add_estop_command(CLI::App& app, int& status) {
  auto url = std::make_shared<std::string>();
  auto reason = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("estop", "E-stop over LCM: every node and experiment stops");
  c->add_option("--lcm-url", *url, "LCM provider (default: LCM_DEFAULT_URL)");
  c->add_option("--reason", *reason, "recorded with the aborted trial");
  add_channel_prefix_option(c);
  c->callback([url, reason, &status] {
    char host[64] = "?";
    ::gethostname(host, sizeof host - 1);
    status = publish_estop(*url, std::string("swimbench estop on ") + host, *reason);
    if (status != 0)
      std::cerr << "swimbench estop: could not publish ESTOP (is there a multicast route?)\n";
  });
}

}  // namespace swimbench::bench
