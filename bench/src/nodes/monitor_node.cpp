#include "swimbench/bench/nodes/monitor_node.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <optional>
#include <thread>

#include "monitor_listener.hpp"
#include "monitor_routes.hpp"
#include "node_support.hpp"
#include "swimbench/bench/nodes/node_log.hpp"
#include "swimbench/bench/plant/actuate_config.hpp"
#include "swimbench/vision/camera_calibration.hpp"

namespace swimbench::bench {

namespace {

namespace vis = swimbench::vision;

// HOST:PORT with a port in 1..65535; nothing if it is not that.
std::optional<std::pair<std::string, int>> parse_bind(const std::string& bind) {
  const auto colon = bind.rfind(':');
  if (colon == std::string::npos || colon == 0) return std::nullopt;
  const std::string port = bind.substr(colon + 1);
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  const int p = std::stoi(port);
  if (p < 1 || p > 65535) return std::nullopt;
  return std::make_pair(bind.substr(0, colon), p);
}

// Each actuator's believed curvature per unit setpoint (1/L), its gain included, at 101 points.
std::vector<std::vector<double>> lab_footprints(const ActuateConfig& a) {
  std::vector<std::vector<double>> f;
  for (std::size_t i = 0; i < a.shapes.size(); ++i) {
    const double gain = i < a.gains.size() ? a.gains[i] : 1.0;
    std::vector<double> k(101);
    for (std::size_t j = 0; j < k.size(); ++j)
      k[j] = gain * a.shapes[i].curvature(static_cast<double>(j) / 100.0);
    f.push_back(std::move(k));
  }
  return f;
}

}  // namespace

int run_monitor(const MonitorOptions& o) {
  const auto bind = parse_bind(o.bind);
  if (!bind) {
    node::error() << "swimbench monitor: --bind '" << o.bind << "': expected HOST:PORT";
    return 2;
  }
  std::optional<vis::CameraCalibration> cal;
  if (!o.calib.empty()) cal = vis::read_calibration(o.calib);
  node::prepare_process();
  std::signal(SIGPIPE, SIG_IGN);  // a browser that goes away mid-answer must not end the node
  monitor::RigState state;
  if (!o.actuate.empty()) state.footprints = lab_footprints(read_actuate_config(o.actuate));
  monitor::RigListener ears(o.lcm_url, state);
  httplib::Server http;
  // The live views hold a thread each (at most RouteOptions::max_live_views): with the library's
  // 8, four pages and their state polls would leave none for an e-stop.
  http.new_task_queue = [] { return new httplib::ThreadPool(16); };
  monitor::FrameCache cache;
  const auto min_interval = o.max_fps > 0 ? std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                std::chrono::duration<double>(1.0 / o.max_fps))
                                          : std::chrono::nanoseconds(0);
  monitor::add_routes(http, state, cache, ears, {cal ? &*cal : nullptr, min_interval});
  monitor::count_requests(http, state);
  if (!http.bind_to_port(bind->first, bind->second)) {
    node::error() << "swimbench monitor: cannot listen on " << o.bind;
    return 2;
  }
  node::info() << "swimbench monitor: http://" << o.bind << "/";
  std::thread server([&http] { http.listen_after_bind(); });
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.seconds);
  while (!node::stop_flag() && (o.seconds <= 0 || std::chrono::steady_clock::now() < end))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  http.stop();
  server.join();
  std::lock_guard<std::mutex> lock(state.mutex);
  std::int64_t refused = 0;
  for (const auto& [status, n] : state.refused) refused += n;
  node::info() << "swimbench monitor: " << state.served << " requests served, " << refused
               << " refused";
  return 0;
}

}  // namespace swimbench::bench
