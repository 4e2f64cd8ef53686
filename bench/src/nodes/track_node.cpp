// The track node (track_node.hpp): one tracking session from a frame source to JSON Lines,
// BODY_STATE, a window or an annotated video.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>

#include <lcm/lcm-cpp.hpp>
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <swimbench_lcm/node_status_t.hpp>

#include "body_state_message.hpp"
#include "node_support.hpp"
#include "swimbench/bench/nodes/channel_prefix.hpp"
#include "swimbench/bench/nodes/lcm_frame_source.hpp"
#include "swimbench/bench/nodes/node_log.hpp"
#include "swimbench/bench/nodes/track_node.hpp"
#include "swimbench/vision/body_tracker.hpp"
#include "swimbench/vision/frame_source.hpp"
#include "swimbench/vision/track_output.hpp"
#include "swimbench/vision/track_summary.hpp"

namespace swimbench::bench {
namespace {

namespace vis = swimbench::vision;
namespace fs = std::filesystem;

cv::Mat annotate(const cv::Mat& image, const vis::TrackedFrame& f) {
  cv::Mat out;
  if (image.channels() == 1)
    cv::cvtColor(image, out, cv::COLOR_GRAY2BGR);
  else
    out = image.clone();
  if (f.valid) {
    for (std::size_t i = 1; i < f.midline_px.size(); ++i) {
      cv::line(out, f.midline_px[i - 1], f.midline_px[i], cv::Scalar(0, 200, 0), 2, cv::LINE_AA);
    }
    cv::circle(out, f.midline_px.back(), 5, cv::Scalar(0, 0, 255), 2, cv::LINE_AA);  // head
  }
  const std::string text =
      "frame " + std::to_string(f.frame) +
      (f.valid ? "  ok" : "  INVALID: " + std::string(vis::describe(f.failure)));
  cv::putText(out, text, {10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6,
              f.valid ? cv::Scalar(0, 160, 0) : cv::Scalar(0, 0, 255), 2);
  return out;
}

// One tracking run: the tracker, where the frames come from and where each tracked frame goes
// (the JSON Lines, BODY_STATE, the annotated video or window), with its counts.
class TrackSession {
 public:
  explicit TrackSession(TrackOptions o)
      : o_(std::move(o)),
        cal_(vis::read_calibration(o_.calib)),
        tracker_(cal_, tracker_options()) {}

  // Background, LCM, source and output; a nonzero exit status (and why on stderr) when one of
  // them cannot be had.
  int open() {
    if (!o_.background.empty()) {
      const cv::Mat bg = cv::imread(o_.background, cv::IMREAD_GRAYSCALE);
      if (bg.empty() || bg.cols != cal_.image_width || bg.rows != cal_.image_height) {
        node::error() << "swimbench track: " << o_.background << ": not a " << cal_.image_width
                      << "x" << cal_.image_height << " image\n";
        return 2;
      }
      tracker_.set_background(bg);
    }
    if (live_ || !o_.publish.empty()) {
      lcm_ = std::make_unique<lcm::LCM>(o_.lcm_url);
      if (!lcm_->good())
        throw vis::FrameSourceError("LCM provider did not start (multicast route?)");
    }
    if (is_lcm_frame_source(o_.source)) {
      if (live_) node::prepare_process();
      source_ = open_lcm_frame_source(
          o_.source, o_.lcm_url, o_.channel, [] { return node::stop_flag().load(); },
          [this] { publish_status(); });
    } else {
      source_ = vis::open_frame_source(o_.source, o_.camera, o_.folder_fps);
    }
    if (o_.show && std::getenv("DISPLAY") == nullptr && std::getenv("WAYLAND_DISPLAY") == nullptr) {
      node::error() << "swimbench track: --show needs a display (DISPLAY is not set); use --record "
                       "FILE.mp4\n";
      return 1;
    }
    if (!o_.out.empty()) {
      file_.open(o_.out);
      if (!file_) {
        node::error() << "swimbench track: cannot write " << o_.out << "\n";
        return 1;
      }
    }
    return 0;
  }

  void run() {
    start_ = std::chrono::steady_clock::now();
    while (auto frame = source_->next()) {
      if (o_.max_frames > 0 && frame->index >= o_.max_frames) break;
      if (static_cast<int>(learning_.size()) < o_.learn_background && !tracker_.has_background()) {
        learn_from(*frame);
        continue;
      }
      emit(*frame, tracker_.track(frame->image, frame->index, frame->t));
      publish_status();
    }
    out().flush();
  }

  // The counts on stderr, and the displacement per cycle with --period; the exit status.
  int report() const {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    {
      node::LogLine counts(node::LogLevel::info);
      counts << "swimbench track: " << count_ << " frames from " << source_->describe() << ", "
             << valid_ << " valid";
      for (const auto& [why, n] : reasons_) counts << ", " << n << " " << why;
      if (source_->lost_frames() > 0) counts << ", " << source_->lost_frames() << " unreadable";
      counts << " (" << static_cast<int>(static_cast<double>(count_) / std::max(seconds, 1e-9))
             << " frames/s)";
    }
    if (o_.period > 0) report_cycles();
    return count_ > 0 ? 0 : 1;
  }

  // The measure `swimbench measure --period` gives for the --out file (track_summary.hpp).
  void report_cycles() const {
    vis::TrackSummaryOptions so;
    so.period = o_.period;
    try {
      const vis::TrackSummary s = vis::summarise_track(window_, so);
      const vis::CycleDisplacement& d = s.per_cycle;
      if (d.valid)
        node::info() << "displacement per cycle over " << d.cycles << " cycles (reported frame): x "
                     << d.x << " m, y " << d.y << " m, theta " << d.theta << " rad\n";
      else
        node::info() << "displacement per cycle: " << d.reason << "\n";
    } catch (const std::invalid_argument& e) {
      node::warn() << "displacement per cycle: " << e.what() << "\n";
    }
  }

 private:
  TrackOptions o_;
  vis::CameraCalibration cal_;
  vis::BodyTracker tracker_;
  const bool live_ = o_.source.rfind("lcm:", 0) == 0;
  std::unique_ptr<lcm::LCM> lcm_;
  std::unique_ptr<vis::FrameSource> source_;
  std::ofstream file_;
  cv::VideoWriter writer_;
  std::vector<vis::Frame> learning_;
  std::map<std::string, long> reasons_;
  std::vector<vis::TrackedFrame> window_;  // kept only for --period
  long count_ = 0, valid_ = 0;
  std::uint64_t next_status_ = 0;
  std::chrono::steady_clock::time_point start_;

  vis::TrackerOptions tracker_options() const {
    vis::TrackerOptions t = o_.tracker;
    t.dark_body = !o_.bright_body;
    return t;
  }
  std::ostream& out() { return o_.out.empty() ? std::cout : file_; }

  void publish_status() {
    const std::uint64_t now = drivers::monotonic_now_us();
    if (!live_ || now < next_status_) return;
    next_status_ = now + 1000000;
    swimbench_lcm::node_status_t s;
    s.utime = static_cast<std::int64_t>(drivers::realtime_now_us());
    s.node = "track";
    s.state = count_ == 0 ? "waiting for " + o_.source.substr(4) : "running";
    s.detail = std::to_string(valid_) + " of " + std::to_string(count_) + " frames valid";
    s.messages_in = count_;
    s.messages_rejected = source_ ? source_->lost_frames() : 0;
    s.resident_bytes = node::resident_bytes();
    lcm_->publish(node::channel("NODE_STATUS"), &s);
  }

  // The first frames (robot out of view) teach the background; they are reported, not dropped.
  void learn_from(const vis::Frame& frame) {
    learning_.push_back(frame);
    if (static_cast<int>(learning_.size()) != o_.learn_background) return;
    std::vector<cv::Mat> imgs;
    for (const auto& f : learning_) {
      if (f.image.empty()) continue;
      cv::Mat g;
      if (f.image.channels() == 3)
        cv::cvtColor(f.image, g, cv::COLOR_BGR2GRAY);
      else
        g = f.image;
      imgs.push_back(g);
    }
    tracker_.learn_background(imgs);
    for (const auto& f : learning_) {
      vis::TrackedFrame t;
      t.frame = f.index;
      t.t = f.t;
      t.failure = vis::TrackFailure::kNoBody;
      t.detail = "used for the background model";
      emit(f, t);
    }
  }

  void emit(const vis::Frame& frame, const vis::TrackedFrame& t) {
    out() << vis::track_json_line(t) << '\n';
    if (!o_.publish.empty()) {
      // A source that does not know its capture time (a V4L2 camera, files) is stamped when the
      // frame is tracked: a trial over LCM puts BODY_STATE on its clock by this time.
      const auto m = body_state_message(
          t,
          frame.utime != 0 ? frame.utime : static_cast<std::int64_t>(drivers::realtime_now_us()));
      lcm_->publish(node::channel(o_.publish), &m);
    }
    if (o_.period > 0 && t.valid) window_.push_back(t);
    ++count_;
    if (t.valid)
      ++valid_;
    else
      ++reasons_[t.detail == "used for the background model" ? t.detail : vis::describe(t.failure)];
    if (!o_.record.empty() || o_.show) show(frame, t);
  }

  void show(const vis::Frame& frame, const vis::TrackedFrame& t) {
    const cv::Mat shown = frame.image.empty()
                              ? cv::Mat(cal_.image_height, cal_.image_width, CV_8UC3, cv::Scalar(0))
                              : annotate(frame.image, t);
    if (!o_.record.empty()) {
      if (!writer_.isOpened()) {
        writer_.open(o_.record, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), o_.folder_fps,
                     shown.size());
        if (!writer_.isOpened()) throw std::runtime_error("cannot write video " + o_.record);
      }
      writer_.write(shown);
    }
    if (o_.show) {
      cv::imshow("swimbench track", shown);
      cv::waitKey(1);
    }
  }
};

}  // namespace

int run_track(TrackOptions o) {
  TrackSession session(std::move(o));
  if (const int rc = session.open(); rc != 0) return rc;
  session.run();
  return session.report();
}

}  // namespace swimbench::bench
