#pragma once
// Where frames come from, behind one interface: a V4L2 camera (resolution, frame rate, exposure
// settable), a video file, or a folder of images here; the LCM camera channel, live or from a
// log, in bench/ (which owns the message types).
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

namespace swimbench::vision {

class FrameSourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Frame {
  cv::Mat image;
  long index = 0;
  double t = 0;            // seconds from the first frame
  std::int64_t utime = 0;  // capture time, microseconds since the epoch, where the source knows it
  bool driver_time = false;  // utime is the driver's capture time (V4L2 buffer), not the read's
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The next frame, or nothing at the end. A frame the source could not read is returned with an
  // empty image (the tracker reports it invalid; the stream goes on).
  virtual std::optional<Frame> next() = 0;
  virtual std::string describe() const = 0;
  // A camera (frames come when they are taken), not a file or folder read as fast as asked.
  virtual bool live() const { return false; }
  long lost_frames() const { return lost_; }

 protected:
  long lost_ = 0;
};

struct CameraSettings {
  int width = 0, height = 0;  // 0: leave as the device has it
  double fps = 0;
  double exposure = 0;  // 0: automatic; else the driver's exposure units
  double gain = -1;     // negative: leave as the device has it; else the driver's gain units
};

// SOURCE: /dev/videoN or an integer (camera), a directory (images in name order, at `fps`), or a
// video file. Throws FrameSourceError saying why it cannot open.
std::unique_ptr<FrameSource> open_frame_source(const std::string& source,
                                               const CameraSettings& camera, double folder_fps);

}  // namespace swimbench::vision
