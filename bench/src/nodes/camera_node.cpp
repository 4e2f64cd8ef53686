#include "swimbench/bench/nodes/camera_node.hpp"

#include <algorithm>
#include <cmath>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <string>
#include <swimbench_lcm/camera_image_t.hpp>
#include <swimbench_lcm/node_status_t.hpp>
#include <thread>

#include "node_support.hpp"
#include "swimbench/bench/nodes/channel_prefix.hpp"
#include "swimbench/bench/nodes/node_log.hpp"
#include "swimbench/vision/image_codec.hpp"

namespace swimbench::bench {
namespace {

namespace vis = swimbench::vision;
namespace drv = swimbench::drivers;

class CameraNode {
 public:
  CameraNode(const CameraNodeOptions& o, std::unique_ptr<vis::FrameSource> source)
      : o_(o), source_(std::move(source)), lcm_(o.lcm_url) {
    if (!lcm_.good()) throw vis::FrameSourceError("LCM provider did not start (multicast route?)");
  }

  int run() {
    node::info() << "swimbench camera: " << source_->describe() << " -> "
                 << node::channel(o_.publish)
                 << (o_.jpeg_quality > 0 ? " (JPEG " + std::to_string(o_.jpeg_quality) + ")"
                                         : " (raw)");
    const std::uint64_t start = drv::monotonic_now_us();
    while (!node::stop_flag() && (o_.max_frames <= 0 || published_ < o_.max_frames)) {
      auto f = source_->next();
      if (!f) break;
      if (!source_->live())  // a file or folder: at its own frame rate, as a camera would
        std::this_thread::sleep_until(std::chrono::steady_clock::time_point(
            std::chrono::microseconds(start + static_cast<std::uint64_t>(f->t * 1e6))));
      if (!f->image.empty()) publish(*f);
      publish_status(false);
    }
    const bool vanished =
        source_->live() && !node::stop_flag() && (o_.max_frames <= 0 || published_ < o_.max_frames);
    publish_status(true, vanished);
    if (vanished) {
      node::error() << "swimbench camera: " << source_->describe()
                    << " stopped delivering frames after " << published_ << "; exiting";
      return 1;
    }
    node::info() << "swimbench camera: " << summary();
    return 0;
  }

 private:
  // Gaps in the driver's time stamps are frames the camera dropped; their numbers are skipped,
  // so that every receiver sees them as missing. The frame period is the shortest interval
  // seen (a camera may not give the rate asked for: vivid gives 25 fps for 30; a driver's
  // stamps jitter far less than a period), so a gap before the first regular interval is not
  // counted.
  long count_dropped(const vis::Frame& f) {
    const double last = last_t_;
    last_t_ = f.driver_time ? f.t : -1;
    if (!f.driver_time || last < 0) return 0;
    const double dt = f.t - last;
    const bool first = period_ <= 0;
    if (dt > 0 && (first || dt < period_)) period_ = dt;
    return first || period_ <= 0 ? 0 : std::max(0L, std::lround(dt / period_) - 1);
  }

  void publish(const vis::Frame& frame) {
    dropped_ += count_dropped(frame);
    vis::Frame f = frame;
    if (o_.gray && f.image.channels() == 3) cv::cvtColor(frame.image, f.image, cv::COLOR_BGR2GRAY);
    swimbench_lcm::camera_image_t m;
    m.utime = f.utime > 0 ? f.utime : static_cast<std::int64_t>(drv::realtime_now_us());
    m.frame = published_ + dropped_;
    m.width = f.image.cols;
    m.height = f.image.rows;
    if (o_.jpeg_quality > 0) {
      m.data = vis::encode_jpeg(f.image, o_.jpeg_quality);
      m.stride = 0;
      m.pixel_format = "JPEG";
    } else {
      const cv::Mat img = f.image.isContinuous() ? f.image : f.image.clone();
      m.stride = static_cast<std::int32_t>(img.step[0]);
      m.pixel_format = img.channels() == 1 ? "GRAY8" : "BGR8";
      m.data.assign(img.data, img.data + img.step[0] * static_cast<std::size_t>(img.rows));
    }
    m.size = static_cast<std::int32_t>(m.data.size());
    bytes_ += m.data.size();
    driver_time_ = f.driver_time;
    lcm_.publish(node::channel(o_.publish), &m);
    ++published_;
  }

  std::string summary() const {
    return std::to_string(published_) + " frames published, " + std::to_string(dropped_) +
           " dropped by the camera, " + std::to_string(source_->lost_frames()) +
           " unreadable, mean " +
           std::to_string(published_ > 0 ? bytes_ / static_cast<std::size_t>(published_) : 0) +
           " bytes a frame" + (driver_time_ ? ", driver time stamps" : "");
  }

  void publish_status(bool last, bool vanished = false) {
    const std::uint64_t now = drv::monotonic_now_us();
    if (!last && now < next_status_) return;
    next_status_ = now + 1000000;
    swimbench_lcm::node_status_t s;
    s.utime = static_cast<std::int64_t>(drv::realtime_now_us());
    s.node = "camera";
    s.state = vanished ? "camera lost" : last ? "ended" : "running";
    s.detail = summary();
    s.messages_in = published_;
    s.messages_rejected = source_->lost_frames() + dropped_;
    s.resident_bytes = node::resident_bytes();
    lcm_.publish(node::channel("NODE_STATUS"), &s);
  }

  CameraNodeOptions o_;
  std::unique_ptr<vis::FrameSource> source_;
  lcm::LCM lcm_;
  double period_ = 0, last_t_ = -1;
  long published_ = 0, dropped_ = 0;
  std::size_t bytes_ = 0;
  bool driver_time_ = false;
  std::uint64_t next_status_ = 0;
};

}  // namespace

int run_camera(const CameraNodeOptions& o) {
  auto source = vis::open_frame_source(o.source, o.camera, o.folder_fps);
  node::prepare_process();
  CameraNode node(o, std::move(source));
  return node.run();
}

}  // namespace swimbench::bench
