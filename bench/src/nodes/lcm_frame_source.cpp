#include "swimbench/bench/nodes/lcm_frame_source.hpp"

#include <lcm/lcm.h>
#include <cstdint>
#include <deque>
#include <swimbench_lcm/camera_image_t.hpp>

#include "message_decode.hpp"
#include "swimbench/bench/nodes/channel_prefix.hpp"
#include "swimbench/bench/nodes/lcm_log.hpp"
#include "swimbench/vision/image_codec.hpp"

namespace swimbench::bench {

vision::Frame CameraImageDecoder::decode(const unsigned char* data, std::size_t size, bool& ok) {
  vision::Frame f;
  swimbench_lcm::camera_image_t m;
  // Frame numbers and times no camera reaches (beyond 2^53, negative) are no image either, and
  // keep the arithmetic on them below exact and overflow-free.
  constexpr std::int64_t kMost = std::int64_t{1} << 53;
  ok = decode_message(m, data, size) && m.frame >= 0 && m.frame <= kMost && m.utime >= 0 &&
       m.utime <= kMost * 512;
  if (!ok) {
    f.index = last_frame_ + 1;
    return f;
  }
  const bool jpeg = m.pixel_format == "JPEG";
  const int channels = m.pixel_format == "GRAY8" ? 1 : m.pixel_format == "BGR8" ? 3 : 0;
  ok = (channels > 0 || jpeg) && m.width > 0 && m.height > 0 && m.width <= 16384 &&
       m.height <= 16384 &&
       (jpeg || (m.stride >= m.width * channels && static_cast<std::int64_t>(m.stride) * m.height <=
                                                       static_cast<std::int64_t>(m.data.size())));
  f.index = m.frame;
  f.utime = m.utime;
  if (first_utime_ < 0) first_utime_ = m.utime;
  f.t = static_cast<double>(m.utime - first_utime_) * 1e-6;
  if (last_frame_ >= 0 && m.frame > last_frame_ + 1) gaps_ += m.frame - last_frame_ - 1;
  last_frame_ = std::max<long>(last_frame_, m.frame);
  if (!ok) return f;
  if (jpeg) {
    // The size the message declares must be the size the JPEG holds: a mismatch is no frame.
    cv::Mat img = vision::decode_jpeg(m.data.data(), m.data.size());
    ok = !img.empty() && img.cols == m.width && img.rows == m.height;
    if (ok) f.image = std::move(img);
    return f;
  }
  const cv::Mat view(m.height, m.width, channels == 1 ? CV_8UC1 : CV_8UC3, m.data.data(),
                     static_cast<std::size_t>(m.stride));
  f.image = view.clone();
  return f;
}

namespace {

class LogFrameSource final : public vision::FrameSource {
 public:
  LogFrameSource(const std::string& path, std::string channel)
      : reader_(path), channel_(std::move(channel)) {}
  std::optional<vision::Frame> next() override {
    while (auto e = reader_.next()) {
      if (e->channel != channel_) continue;
      bool ok = false;
      vision::Frame f = decoder_.decode(e->data.data(), e->data.size(), ok);
      if (!ok) ++lost_;
      if (f.utime == 0) f.utime = e->utime;
      return f;
    }
    return std::nullopt;
  }
  std::string describe() const override {
    std::string s = reader_.summary() + " (" + channel_ + ")";
    if (decoder_.gaps() > 0) s += ", " + std::to_string(decoder_.gaps()) + " frame numbers missing";
    return s;
  }

 private:
  LcmLogReader reader_;
  std::string channel_;
  CameraImageDecoder decoder_;
};

class LiveFrameSource final : public vision::FrameSource {
 public:
  LiveFrameSource(const std::string& url, const std::string& channel, std::function<bool()> stop,
                  std::function<void()> idle)
      : channel_(channel), stop_(std::move(stop)), idle_(std::move(idle)) {
    lcm_ = lcm_create(url.empty() ? nullptr : url.c_str());
    if (lcm_ == nullptr) {
      throw vision::FrameSourceError("LCM provider '" + (url.empty() ? "(LCM_DEFAULT_URL)" : url) +
                                     "' did not start (is there a multicast route?)");
    }
    sub_ = lcm_subscribe(lcm_, channel.c_str(), &LiveFrameSource::on_message, this);
    // Keep only the newest frames if tracking falls behind: late frames are worth less than
    // current ones, and the gap shows in the frame numbers.
    lcm_subscription_set_queue_capacity(sub_, 4);
  }
  ~LiveFrameSource() override {
    lcm_unsubscribe(lcm_, sub_);
    lcm_destroy(lcm_);
  }
  LiveFrameSource(const LiveFrameSource&) = delete;
  LiveFrameSource& operator=(const LiveFrameSource&) = delete;

  std::optional<vision::Frame> next() override {
    while (queue_.empty()) {
      if (stop_ && stop_()) return std::nullopt;
      if (lcm_handle_timeout(lcm_, 100) == 0 && idle_) idle_();
    }
    vision::Frame f = std::move(queue_.front());
    queue_.pop_front();
    return f;
  }
  std::string describe() const override {
    std::string s = "LCM " + channel_ + ": " + std::to_string(received_) + " messages";
    if (decoder_.gaps() > 0) s += ", " + std::to_string(decoder_.gaps()) + " frame numbers missing";
    return s;
  }

 private:
  static void on_message(const lcm_recv_buf_t* rbuf, const char*, void* user) {
    auto* self = static_cast<LiveFrameSource*>(user);
    ++self->received_;
    bool ok = false;
    vision::Frame f =
        self->decoder_.decode(static_cast<const unsigned char*>(rbuf->data), rbuf->data_size, ok);
    if (!ok) ++self->lost_;
    if (f.utime == 0) f.utime = rbuf->recv_utime;
    self->queue_.push_back(std::move(f));
  }
  lcm_t* lcm_ = nullptr;
  lcm_subscription_t* sub_ = nullptr;
  std::string channel_;
  std::function<bool()> stop_;
  std::function<void()> idle_;
  CameraImageDecoder decoder_;
  std::deque<vision::Frame> queue_;
  long received_ = 0;
};

}  // namespace

bool is_lcm_frame_source(const std::string& spec) {
  return spec.rfind("lcm:", 0) == 0 || spec.rfind("lcm-log:", 0) == 0;
}

std::unique_ptr<vision::FrameSource> open_lcm_frame_source(const std::string& spec,
                                                           const std::string& lcm_url,
                                                           const std::string& channel,
                                                           std::function<bool()> stop,
                                                           std::function<void()> idle) {
  if (spec.rfind("lcm-log:", 0) == 0) {
    try {
      return std::make_unique<LogFrameSource>(spec.substr(8), channel);
    } catch (const LcmLogError& e) {
      throw vision::FrameSourceError(e.what());
    }
  }
  if (spec.rfind("lcm:", 0) == 0) {
    // Live channels are this rig's (its prefix); a log's keep the names they were recorded with.
    const std::string ch = node::channel(spec.size() > 4 ? spec.substr(4) : channel);
    return std::make_unique<LiveFrameSource>(lcm_url, ch, std::move(stop), std::move(idle));
  }
  throw vision::FrameSourceError(spec + ": not lcm:CHANNEL or lcm-log:FILE");
}

}  // namespace swimbench::bench
