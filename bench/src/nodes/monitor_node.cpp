#include "swimbench/bench/nodes/monitor_node.hpp"

#include <strings.h>
#include <unistd.h>

#include <httplib.h>
#include <chrono>
#include <cmath>
#include <csignal>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <thread>

#include "monitor_listener.hpp"
#include "node_support.hpp"
#include "swimbench/bench/nodes/node_log.hpp"
#include "swimbench/bench/plant/actuate_config.hpp"
#include "swimbench/vision/camera_calibration.hpp"
#include "swimbench/vision/image_codec.hpp"

namespace swimbench::bench {

namespace monitor {
const char* page_html();
}

namespace {

namespace vis = swimbench::vision;
using monitor::FrameCache;
using monitor::RigState;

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

// The newest frame as JPEG, with the tracked midline (green, head dot) when the calibration is
// known and the body state is of a frame at most a few frames older; its frame number.
std::pair<std::int64_t, std::vector<unsigned char>> draw_frame(RigState& s,
                                                               const vis::CameraCalibration* cal) {
  cv::Mat img;
  std::int64_t number = -1;
  std::vector<cv::Point2d> midline;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    if (s.frame.empty()) return {-1, {}};
    img = s.frame.clone();
    number = s.frame_number;
    // Only points in the tank's plane (a forged BODY_STATE may carry NaN or 1e300).
    if (cal != nullptr && s.body.valid && s.body.frame >= s.frame_number - 5)
      for (std::size_t i = 0; i < s.body.x.size() && i < s.body.y.size(); ++i)
        if (std::isfinite(s.body.x[i]) && std::isfinite(s.body.y[i]) &&
            std::abs(s.body.x[i]) < 100 && std::abs(s.body.y[i]) < 100)
          midline.emplace_back(s.body.x[i], s.body.y[i]);
  }
  if (img.channels() == 1) cv::cvtColor(img, img, cv::COLOR_GRAY2BGR);
  if (midline.size() >= 2 && cal->image_width == img.cols && cal->image_height == img.rows) {
    const auto px = cal->tank_to_pixels(midline);
    std::vector<cv::Point> poly(px.begin(), px.end());
    cv::polylines(img, poly, false, cv::Scalar(40, 220, 40), 2, cv::LINE_AA);
    cv::circle(img, poly.back(), 5, cv::Scalar(40, 40, 230), -1, cv::LINE_AA);
  }
  return {number, vis::encode_jpeg(img, 75)};
}

// A frame newer than `after`: waited for up to a second (so that a page asks again as soon as
// it has shown one, at the camera's rate), then drawn once for every page that asks. With a
// `min_interval`, a new drawing waits until that long after the last one: every page then gets at
// most 1/min_interval frames a second, and the server encodes no more than that.
std::pair<std::int64_t, std::vector<unsigned char>> next_frame(
    RigState& s, FrameCache& cache, std::int64_t after, const vis::CameraCalibration* cal,
    std::chrono::nanoseconds min_interval) {
  {
    std::unique_lock<std::mutex> lock(s.mutex);
    s.frame_arrived.wait_for(lock, std::chrono::seconds(1),
                             [&] { return s.frame_number > after && !s.frame.empty(); });
    if (s.frame.empty() || s.frame_number <= after) return {-1, {}};
  }
  std::lock_guard<std::mutex> lock(cache.mutex);
  const auto due = cache.drawn_at + min_interval;
  if (cache.frame > after && std::chrono::steady_clock::now() < due)
    return {cache.frame, cache.jpeg};  // this page has not seen the last drawing yet
  {
    std::lock_guard<std::mutex> state_lock(s.mutex);
    if (cache.frame == s.frame_number) return {cache.frame, cache.jpeg};
  }
  std::this_thread::sleep_until(due);
  auto [number, jpeg] = draw_frame(s, cal);
  cache.frame = number;
  cache.jpeg = jpeg;
  cache.drawn_at = std::chrono::steady_clock::now();
  return {number, std::move(jpeg)};
}

void add_routes(httplib::Server& http, RigState& s, monitor::FrameCache& cache,
                monitor::RigListener& ears, const vis::CameraCalibration* cal,
                std::chrono::nanoseconds min_interval) {
  http.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(monitor::page_html(), "text/html; charset=utf-8");
  });
  http.Get("/state.json", [&s](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(monitor::state_json(s, static_cast<std::int64_t>(drivers::realtime_now_us())),
                    "application/json");
  });
  http.Get("/frame.jpg", [&s, &cache, cal, min_interval](const httplib::Request& req,
                                                         httplib::Response& res) {
    std::int64_t after = -1;
    if (req.has_param("after")) {
      const std::string v = req.get_param_value("after");
      if (v.empty() || v.size() > 18 || v.find_first_not_of("0123456789") != std::string::npos) {
        res.status = 400;
        return;
      }
      after = std::stoll(v);
    }
    const auto [number, jpeg] = next_frame(s, cache, after, cal, min_interval);
    res.set_header("Cache-Control", "no-store");
    if (jpeg.empty()) {
      res.status = 204;  // no newer frame within a second: ask again
      return;
    }
    res.set_header("X-Frame", std::to_string(number));
    res.set_content(reinterpret_cast<const char*>(jpeg.data()), jpeg.size(), "image/jpeg");
  });
  http.Post("/estop", [&ears](const httplib::Request& req, httplib::Response& res) {
    const std::string source =
        "monitor (pid " + std::to_string(::getpid()) + "), operator at " + req.remote_addr;
    const bool sent = ears.publish_estop(source, "e-stop pressed on the operator page");
    node::warn() << "swimbench monitor: e-stop pressed by " << req.remote_addr
                 << (sent ? "; ESTOP published" : "; ESTOP could not be published");
    res.status = sent ? 200 : 500;
    res.set_content(sent ? "{\"published\": true}" : "{\"published\": false}", "application/json");
  });
}

void count_requests(httplib::Server& http, RigState& s) {
  http.set_logger([&s](const httplib::Request&, const httplib::Response& res) {
    std::lock_guard<std::mutex> lock(s.mutex);
    if (res.status >= 400 && res.status < 500)
      ++s.refused[res.status];
    else
      ++s.served;
  });
  http.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    res.set_content("refused: " + std::to_string(res.status) + "\n", "text/plain");
  });
  // cpp-httplib reads a Content-Length that is no number as 0: refused here, so that a broken
  // request never reaches a handler (least of all the e-stop's).
  http.set_pre_routing_handler([](const httplib::Request& req, httplib::Response& res) {
    for (const auto& [name, value] : req.headers) {
      const bool length = name.size() == 14 && strcasecmp(name.c_str(), "Content-Length") == 0;
      if (length && (value.empty() || value.find_first_not_of("0123456789") != std::string::npos)) {
        res.status = 400;
        return httplib::Server::HandlerResponse::Handled;
      }
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  http.set_payload_max_length(4096);  // the page posts nothing larger than an empty e-stop
  // A page asks for each next frame as soon as it has the last one: with Nagle's algorithm the
  // answer's second write (the body after the headers) waits for the client's delayed
  // acknowledgement, 40 ms, which held every page to 22 frames a second whatever the camera's rate.
  http.set_tcp_nodelay(true);
  http.set_read_timeout(2, 0);
  http.set_keep_alive_max_count(1000);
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
  RigState state;
  if (!o.actuate.empty()) state.footprints = lab_footprints(read_actuate_config(o.actuate));
  monitor::RigListener ears(o.lcm_url, state);
  httplib::Server http;
  FrameCache cache;
  const auto min_interval = o.max_fps > 0 ? std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                std::chrono::duration<double>(1.0 / o.max_fps))
                                          : std::chrono::nanoseconds(0);
  add_routes(http, state, cache, ears, cal ? &*cal : nullptr, min_interval);
  count_requests(http, state);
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
