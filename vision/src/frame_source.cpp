#include "swimbench/vision/frame_source.hpp"

#include <stdlib.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

namespace swimbench::vision {
namespace {

namespace fs = std::filesystem;

class FolderSource final : public FrameSource {
 public:
  FolderSource(const fs::path& dir, double fps) : fps_(fps) {
    for (const auto& e : fs::directory_iterator(dir)) {
      std::string ext = e.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
      if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" ||
          ext == ".tiff" || ext == ".pgm") {
        files_.push_back(e.path());
      }
    }
    std::sort(files_.begin(), files_.end());
    if (files_.empty())
      throw FrameSourceError(dir.string() + ": no images (png, jpg, bmp, tif, pgm) in the folder");
    name_ = dir.string() + " (" + std::to_string(files_.size()) + " images at " +
            std::to_string(fps) + " frames/s)";
  }
  std::optional<Frame> next() override {
    if (at_ >= files_.size()) return std::nullopt;
    Frame f;
    f.index = static_cast<long>(at_);
    f.t = static_cast<double>(at_) / fps_;
    f.image = cv::imread(files_[at_].string(), cv::IMREAD_GRAYSCALE);
    if (f.image.empty()) ++lost_;
    ++at_;
    return f;
  }
  std::string describe() const override { return name_; }

 private:
  std::vector<fs::path> files_;
  std::size_t at_ = 0;
  double fps_;
  std::string name_;
};

// A camera that has streamed and then gives nothing for this long is lost; one that has not
// yet given its first frame gets longer (USB cameras take a second or two to start).
constexpr double kLostAfterSeconds = 3.0;
constexpr double kFirstFrameWithinSeconds = 10.0;
// OpenCV's V4L2 backend waits this long for each frame (its default is 10 s), read once at its
// first wait; an operator's own OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT stands.
constexpr const char* kSelectTimeoutSeconds = "1";

class CaptureSource final : public FrameSource {
 public:
  CaptureSource(cv::VideoCapture capture, std::string name, bool live)
      : capture_(std::move(capture)),
        name_(std::move(name)),
        live_(live),
        last_grab_(std::chrono::steady_clock::now()) {
    fps_ = capture_.get(cv::CAP_PROP_FPS);
    if (!(fps_ > 0)) fps_ = 30;
  }
  std::optional<Frame> next() override {
    Frame f;
    f.index = index_++;
    if (!capture_.grab()) {
      // A file ends; a camera that stops delivering is a lost frame, counted, until it recovers
      // or the caller gives up.
      if (!live_) return std::nullopt;
      ++lost_;
      if (++consecutive_lost_ > 30 || silent_too_long()) return std::nullopt;
      return f;
    }
    consecutive_lost_ = 0;
    delivered_ = true;
    last_grab_ = std::chrono::steady_clock::now();
    cv::Mat img;
    if (!capture_.retrieve(img) || img.empty()) {
      ++lost_;
      return f;
    }
    const double ms = capture_.get(cv::CAP_PROP_POS_MSEC);
    f.t = live_ || !(ms > 0) ? static_cast<double>(f.index) / fps_ : ms / 1000.0;
    if (live_) stamp_live(f, ms);
    f.image = img;
    return f;
  }
  std::string describe() const override { return name_; }
  bool live() const override { return live_; }

 private:
  // For a V4L2 camera OpenCV's POS_MSEC is the driver's buffer time stamp (CLOCK_MONOTONIC):
  // the moment of capture, not of this read. Used where it is a plausible age (under 2 s; a
  // driver that stamps a frame's nominal time, as vivid does, may be up to a frame ahead),
  // else the read's time.
  void stamp_live(Frame& f, double driver_ms) {
    timespec mono{}, real{};
    clock_gettime(CLOCK_MONOTONIC, &mono);
    clock_gettime(CLOCK_REALTIME, &real);
    const double mono_s =
        static_cast<double>(mono.tv_sec) + 1e-9 * static_cast<double>(mono.tv_nsec);
    const double real_s =
        static_cast<double>(real.tv_sec) + 1e-9 * static_cast<double>(real.tv_nsec);
    const double age = mono_s - driver_ms / 1000.0;
    f.driver_time = driver_ms > 0 && age > -0.25 && age < 2.0;
    const double captured = f.driver_time ? driver_ms / 1000.0 : mono_s;
    if (start_ < 0) start_ = captured;
    f.t = captured - start_;
    f.utime = static_cast<std::int64_t>(std::llround((real_s - (mono_s - captured)) * 1e6));
  }

  // Failed grabs that each wait (a camera streaming nothing) are bounded in time, not only in
  // count: longer before the first frame, which a camera may take a few seconds to start.
  bool silent_too_long() const {
    const double limit = delivered_ ? kLostAfterSeconds : kFirstFrameWithinSeconds;
    return std::chrono::steady_clock::now() - last_grab_ > std::chrono::duration<double>(limit);
  }

  cv::VideoCapture capture_;
  std::string name_;
  bool live_;
  bool delivered_ = false;
  std::chrono::steady_clock::time_point last_grab_;
  double fps_ = 30;
  long index_ = 0;
  int consecutive_lost_ = 0;
  double start_ = -1;
};

}  // namespace

std::unique_ptr<FrameSource> open_frame_source(const std::string& source, const CameraSettings& cam,
                                               double folder_fps) {
  const bool is_index =
      !source.empty() && source.find_first_not_of("0123456789") == std::string::npos;
  if (is_index || source.rfind("/dev/video", 0) == 0) {
    setenv("OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT", kSelectTimeoutSeconds, 0);
    cv::VideoCapture cap;
    const bool ok =
        is_index ? cap.open(std::stoi(source), cv::CAP_V4L2) : cap.open(source, cv::CAP_V4L2);
    if (!ok) throw FrameSourceError(source + ": cannot open the camera (V4L2)");
    if (cam.width > 0) cap.set(cv::CAP_PROP_FRAME_WIDTH, cam.width);
    if (cam.height > 0) cap.set(cv::CAP_PROP_FRAME_HEIGHT, cam.height);
    if (cam.fps > 0) cap.set(cv::CAP_PROP_FPS, cam.fps);
    bool exposure_refused = false;
    if (cam.exposure > 0) {
      // V4L2 through OpenCV: 1 = manual. A camera without these controls refuses them; say so
      // rather than run on automatic exposure while the operator thinks it is fixed.
      const bool manual = cap.set(cv::CAP_PROP_AUTO_EXPOSURE, 1);
      exposure_refused = !cap.set(cv::CAP_PROP_EXPOSURE, cam.exposure) || !manual;
    }
    const bool gain_refused = cam.gain >= 0 && !cap.set(cv::CAP_PROP_GAIN, cam.gain);
    // Say what the driver actually gave: a camera may round a size or rate it cannot do.
    const int w = static_cast<int>(cap.get(cv::CAP_PROP_FRAME_WIDTH));
    const int h = static_cast<int>(cap.get(cv::CAP_PROP_FRAME_HEIGHT));
    const double fps = cap.get(cv::CAP_PROP_FPS);
    std::string name = source + " (camera, " + std::to_string(w) + "x" + std::to_string(h);
    if (fps > 0) name += " at " + std::to_string(static_cast<int>(std::lround(fps))) + " fps";
    if ((cam.width > 0 && cam.width != w) || (cam.height > 0 && cam.height != h))
      name += "; asked " + std::to_string(cam.width) + "x" + std::to_string(cam.height);
    if (cam.fps > 0 && fps > 0 && std::abs(fps - cam.fps) > 0.5)
      name += "; asked " + std::to_string(static_cast<int>(std::lround(cam.fps))) + " fps";
    if (exposure_refused) name += "; manual exposure refused by the camera";
    if (gain_refused) name += "; gain refused by the camera";
    name += ")";
    return std::make_unique<CaptureSource>(std::move(cap), name, true);
  }
  const fs::path p(source);
  if (fs::is_directory(p)) return std::make_unique<FolderSource>(p, folder_fps);
  if (!fs::exists(p)) throw FrameSourceError(source + ": no such file, folder or camera");
  cv::VideoCapture cap(source);
  if (!cap.isOpened()) throw FrameSourceError(source + ": not a video OpenCV can read");
  return std::make_unique<CaptureSource>(std::move(cap), source + " (video file)", false);
}

}  // namespace swimbench::vision
