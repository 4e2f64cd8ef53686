// Arbitrary bytes as what a browser sends the operator page's server (`swimbench monitor`): the
// monitor's own routes and refusal rules on Debian's cpp-httplib, fed from memory instead of a
// socket, up to 8 requests on one connection as keep-alive allows. The rig it shows has a small
// camera frame and a tracked body; the e-stop goes to an in-process LCM (memq), never a network.
// Every answer must be a status the server means to give (200 or 204 served, 4xx refused, never
// a 5xx: that is a handler that threw or an e-stop that was not published), every answer must be
// counted, served or refused, and a request must never leave the rig's state unreadable. A crash,
// a sanitizer report or a broken rule stops the fuzzer.
//
// Debian builds cpp-httplib as a library without coverage instrumentation: the fuzzer is guided
// by the monitor's code (the routes, the frame drawing, the state JSON) and mutates blind inside
// the parser; the seeds (seeds/http-*.txt) give it the requests a page makes.
#include <httplib.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "nodes/monitor_listener.hpp"
#include "nodes/monitor_routes.hpp"

namespace mon = swimbench::bench::monitor;

namespace {

// A connection's bytes from memory; what the server writes back, kept.
class MemoryStream : public httplib::Stream {
 public:
  MemoryStream(const char* data, std::size_t size) : data_(data), size_(size) {}
  bool is_readable() const override { return at_ < size_; }
  bool is_writable() const override { return true; }
  ssize_t read(char* ptr, std::size_t size) override {
    const std::size_t n = std::min(size, size_ - at_);
    std::memcpy(ptr, data_ + at_, n);
    at_ += n;
    return static_cast<ssize_t>(n);
  }
  ssize_t write(const char* ptr, std::size_t size) override {
    written.append(ptr, size);
    return static_cast<ssize_t>(size);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = 40000;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = 8080;
  }
  socket_t socket() const override { return INVALID_SOCKET; }
  bool exhausted() const { return at_ >= size_; }

  std::string written;

 private:
  const char* data_;
  std::size_t size_, at_ = 0;
};

class FuzzedServer : public httplib::Server {
 public:
  // The requests of one connection, as the server's own connection loop takes them.
  void serve(MemoryStream& connection) {
    bool closed = false;
    for (int i = 0; i < 8 && !closed && !connection.exhausted(); ++i)
      if (!process_request(connection, false, closed, nullptr)) break;
  }
};

struct Rig {
  // The camera's calibration, so that a frame is drawn with the tracked midline over it.
  swimbench::vision::CameraCalibration calibration =
      swimbench::vision::lens_camera(64, 48, 400, swimbench::vision::LensModel{});
  mon::RigState state;
  mon::FrameCache cache;
  mon::RigListener ears{"memq://", state};
  FuzzedServer http;

  Rig() {
    state.frame = cv::Mat(48, 64, CV_8UC1, cv::Scalar(90));
    state.frame_number = 5;
    state.frames = 6;
    state.body.valid = true;
    state.body.frame = 5;
    state.body.x = {0.0, 0.05, 0.1};
    state.body.y = {0.0, 0.01, 0.0};
    state.body.curvature = {0.0, 1.0, 0.0};
    mon::RouteOptions o;
    o.calibration = &calibration;
    o.frame_wait = std::chrono::milliseconds(0);  // a page's wait for the next frame: none here
    mon::add_routes(http, state, cache, ears, o);
    mon::count_requests(http, state);
  }

  std::int64_t answers_counted() {
    std::lock_guard<std::mutex> lock(state.mutex);
    std::int64_t n = state.served;
    for (const auto& [status, count] : state.refused) n += count;
    return n;
  }
};

// The status of each answer written (a status line starts every answer; a body is a frame, a
// page or a short text, none of which holds one).
int check_answers(const std::string& out) {
  int answers = 0;
  for (std::size_t at = out.find("HTTP/1.1 "); at != std::string::npos;
       at = out.find("HTTP/1.1 ", at + 9)) {
    if (at + 12 > out.size()) std::abort();
    const int status = std::atoi(out.substr(at + 9, 3).c_str());
    const bool served = status == 200 || status == 204;
    if (!served && !(status >= 400 && status < 500)) std::abort();
    ++answers;
  }
  return answers;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Rig* rig = new Rig;  // one server for the run, as one monitor serves every page
  const std::int64_t before = rig->answers_counted();
  MemoryStream connection(reinterpret_cast<const char*>(data), size);
  rig->http.serve(connection);
  const int answers = check_answers(connection.written);
  if (rig->answers_counted() - before != answers) std::abort();
  // The state stays readable whatever was asked: its JSON is what every page polls.
  if (mon::state_json(rig->state, 1700000000000000).empty()) std::abort();
  return 0;
}
