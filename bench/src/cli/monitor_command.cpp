// `swimbench monitor [--bind 127.0.0.1:8080]`: the operator's live page (nodes/monitor_node.cpp).
#include <memory>

#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/imaging_commands.hpp"
#include "swimbench/bench/nodes/monitor_node.hpp"
#include "swimbench/bench/nodes/node_log.hpp"
#include "swimbench/bench/plant/config_error.hpp"
#include "swimbench/vision/camera_calibration.hpp"
#include "swimbench/vision/frame_source.hpp"

namespace swimbench::bench {

void add_monitor_command(CLI::App& app, int& status) {
  auto o = std::make_shared<MonitorOptions>();
  CLI::App* c = app.add_subcommand("monitor", imaging_description("monitor"));
  c->add_option("--bind", o->bind,
                "HOST:PORT to serve on (default 127.0.0.1:8080: this machine only; 0.0.0.0:8080 "
                "for every network the machine is on)");
  c->add_option("--calib", o->calib, "the camera's calibration, to draw the tracked midline");
  c->add_option("--actuate", o->actuate,
                "the lab's actuate configuration (the actuate node's), to draw the curvature the "
                "setpoints sent ask for beside the measured one");
  c->add_option("--lcm-url", o->lcm_url, "LCM provider (default: LCM_DEFAULT_URL)");
  c->add_option("--seconds", o->seconds, "stop after S seconds")->check(CLI::PositiveNumber);
  c->add_option("--max-fps", o->max_fps,
                "send each page at most F camera frames a second (default: every frame, at the "
                "camera's rate); for a page over a slow link, or a rig short of CPU")
      ->check(CLI::Range(0.1, 1000.0));
  add_node_log_options(c);
  add_channel_prefix_option(c);
  c->callback([o, &status] {
    try {
      status = run_monitor(*o);
    } catch (const vision::CalibrationError& e) {
      node::error() << "swimbench monitor: " << e.what();
      status = 2;
    } catch (const ConfigError& e) {
      node::error() << "swimbench monitor: " << e.what();
      status = 2;
    } catch (const vision::FrameSourceError& e) {
      node::error() << "swimbench monitor: " << e.what();
      status = 1;
    }
  });
}

}  // namespace swimbench::bench
