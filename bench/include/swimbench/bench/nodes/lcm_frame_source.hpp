#pragma once
// Camera frames from LCM (camera_image_t) behind vision's FrameSource, so `swimbench track`
// follows the plant's or the tank's CAMERA channel live, or re-tracks a recorded session from an
// lcm-logger log offline. A message that is not a well-formed GRAY8, BGR8 or JPEG image (JPEG:
// `data` holds the file, `stride` is not used, the declared size must be the JPEG's) is returned
// as an unreadable frame (counted, reported invalid by the tracker), never dropped silently.
#include <functional>
#include <memory>
#include <string>

#include "swimbench/vision/frame_source.hpp"

struct _lcm_t;

namespace swimbench::bench {

class CameraImageDecoder {
 public:
  // The frame, or one with an empty image when the bytes are no image (lost counted by caller).
  vision::Frame decode(const unsigned char* data, std::size_t size, bool& ok);
  long gaps() const { return gaps_; }  // frame numbers skipped by the camera or the network

 private:
  std::int64_t first_utime_ = -1;
  long last_frame_ = -1;
  long gaps_ = 0;
};

// SPEC: lcm:CHANNEL (live, on `lcm_url` or LCM_DEFAULT_URL) or lcm-log:FILE (offline; frames on
// `channel`). Live, `idle` is called about every 100 ms while no frame comes, and next() ends
// when `stop` returns true. Throws vision::FrameSourceError if it cannot open.
std::unique_ptr<vision::FrameSource> open_lcm_frame_source(const std::string& spec,
                                                           const std::string& lcm_url,
                                                           const std::string& channel,
                                                           std::function<bool()> stop,
                                                           std::function<void()> idle);

bool is_lcm_frame_source(const std::string& spec);

}  // namespace swimbench::bench
