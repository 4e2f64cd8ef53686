#include "monitor_routes.hpp"

#include <strings.h>
#include <unistd.h>

#include <cmath>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <string>
#include <thread>

#include "swimbench/bench/nodes/node_log.hpp"
#include "swimbench/drivers/can_transport.hpp"
#include "swimbench/vision/image_codec.hpp"

namespace swimbench::bench::monitor {

const char* page_html();

namespace {

namespace vis = swimbench::vision;

constexpr const char* kLiveViewBoundary = "swimbench-frame";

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

// A frame newer than `after`: waited for up to `frame_wait` (so that a page asks again as soon as
// it has shown one, at the camera's rate), then drawn once for every page that asks. With a
// `min_interval`, a new drawing waits until that long after the last one: every page then gets at
// most 1/min_interval frames a second, and the server encodes no more than that.
std::pair<std::int64_t, std::vector<unsigned char>> next_frame(RigState& s, FrameCache& cache,
                                                               std::int64_t after,
                                                               const RouteOptions& o) {
  {
    std::unique_lock<std::mutex> lock(s.mutex);
    s.frame_arrived.wait_for(lock, o.frame_wait,
                             [&] { return s.frame_number > after && !s.frame.empty(); });
    if (s.frame.empty() || s.frame_number <= after) return {-1, {}};
  }
  std::lock_guard<std::mutex> lock(cache.mutex);
  const auto due = cache.drawn_at + o.min_interval;
  if (cache.frame > after && std::chrono::steady_clock::now() < due)
    return {cache.frame, cache.jpeg};  // this page has not seen the last drawing yet
  {
    std::lock_guard<std::mutex> state_lock(s.mutex);
    if (cache.frame == s.frame_number) return {cache.frame, cache.jpeg};
  }
  std::this_thread::sleep_until(due);
  auto [number, jpeg] = draw_frame(s, o.calibration);
  cache.frame = number;
  cache.jpeg = jpeg;
  cache.drawn_at = std::chrono::steady_clock::now();
  return {number, std::move(jpeg)};
}

// One part of the live view: a frame as multipart/x-mixed-replace carries it, with its number.
std::string live_view_part(std::int64_t number, const std::vector<unsigned char>& jpeg) {
  std::string part =
      "--" + std::string(kLiveViewBoundary) +
      "\r\nContent-Type: image/jpeg\r\nContent-Length: " + std::to_string(jpeg.size()) +
      "\r\nX-Frame: " + std::to_string(number) + "\r\n\r\n";
  part.append(jpeg.begin(), jpeg.end());
  part += "\r\n";
  return part;
}

// The live view: every next frame on one answer, for as long as the page reads it and frames
// come (without a newer frame within `frame_wait` it ends, and the page asks again). A page that
// reads slowly blocks its own writes, and each write is of the newest frame, so it sees fewer
// frames, never a growing delay beyond what the socket holds.
void serve_live_view(RigState& s, FrameCache& cache, const RouteOptions& o,
                     httplib::Response& res) {
  {
    std::lock_guard<std::mutex> lock(cache.mutex);
    if (cache.live_views >= o.max_live_views) {
      res.status = 503;
      res.set_content(
          "refused: " + std::to_string(o.max_live_views) + " pages follow the live view already\n",
          "text/plain");
      return;
    }
    ++cache.live_views;
  }
  auto after = std::make_shared<std::int64_t>(-1);
  res.set_header("Cache-Control", "no-store");
  res.set_chunked_content_provider(
      std::string("multipart/x-mixed-replace; boundary=") + kLiveViewBoundary,
      [&s, &cache, o, after](std::size_t, httplib::DataSink& sink) {
        const auto [number, jpeg] = next_frame(s, cache, *after, o);
        if (jpeg.empty()) {
          sink.done();
          return true;
        }
        *after = number;
        const std::string part = live_view_part(number, jpeg);
        return sink.write(part.data(), part.size());
      },
      [&cache](bool) {
        std::lock_guard<std::mutex> lock(cache.mutex);
        --cache.live_views;
      });
}

}  // namespace

void add_routes(httplib::Server& http, RigState& s, FrameCache& cache, RigListener& ears,
                const RouteOptions& o) {
  http.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(page_html(), "text/html; charset=utf-8");
  });
  http.Get("/state.json", [&s](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(state_json(s, static_cast<std::int64_t>(drivers::realtime_now_us())),
                    "application/json");
  });
  http.Get("/frame.jpg", [&s, &cache, o](const httplib::Request& req, httplib::Response& res) {
    std::int64_t after = -1;
    if (req.has_param("after")) {
      const std::string v = req.get_param_value("after");
      if (v.empty() || v.size() > 18 || v.find_first_not_of("0123456789") != std::string::npos) {
        res.status = 400;
        return;
      }
      after = std::stoll(v);
    }
    const auto [number, jpeg] = next_frame(s, cache, after, o);
    res.set_header("Cache-Control", "no-store");
    if (jpeg.empty()) {
      res.status = 204;  // no newer frame within the wait: ask again
      return;
    }
    res.set_header("X-Frame", std::to_string(number));
    res.set_content(reinterpret_cast<const char*>(jpeg.data()), jpeg.size(), "image/jpeg");
  });
  http.Get("/frames.mjpg", [&s, &cache, o](const httplib::Request&, httplib::Response& res) {
    serve_live_view(s, cache, o, res);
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
    if (res.status >= 400)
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

}  // namespace swimbench::bench::monitor
