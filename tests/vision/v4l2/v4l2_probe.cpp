// Runs inside the camera VM (tests/vision/v4l2/run_v4l2_test.sh) against the kernel's vivid
// virtual camera, through vision's FrameSource exactly as `swimbench track /dev/videoN` opens a
// camera. Prints CHECK <name> PASS|FAIL <numbers> lines; the host script judges them, so a check
// that did not run shows as missing there.
//
// What vivid shows is known: its default test pattern is the 75 % colour bars (white, yellow,
// cyan, green, magenta, red, blue, black, left to right), so pixel values are checked against
// that, not against anything this code computed.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "swimbench/vision/frame_source.hpp"

namespace {

namespace vis = swimbench::vision;

void check(const char* name, bool ok, const std::string& detail) {
  std::printf("CHECK %s %s %s\n", name, ok ? "PASS" : "FAIL", detail.c_str());
  std::fflush(stdout);
}

// Mean BGR over the middle of bar `i` of 8, in the rows 55-85 % down (below vivid's text).
cv::Vec3d bar_colour(const cv::Mat& bgr, int i) {
  const int w = bgr.cols / 8;
  const cv::Rect r(i * w + w / 4, bgr.rows * 55 / 100, w / 2, bgr.rows * 30 / 100);
  const cv::Scalar m = cv::mean(bgr(r));
  return {m[0], m[1], m[2]};
}

std::vector<vis::Frame> grab(vis::FrameSource& s, int n) {
  std::vector<vis::Frame> out;
  for (int i = 0; i < n; ++i) {
    auto f = s.next();
    if (!f) break;
    out.push_back(*f);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string device = argc > 1 ? argv[1] : "/dev/video0";
  vis::CameraSettings cam;
  cam.width = 640;
  cam.height = 480;
  cam.fps = 30;
  std::unique_ptr<vis::FrameSource> source;
  try {
    source = vis::open_frame_source(device, cam, 0);
    check("v4l2_open", true, source->describe());
  } catch (const vis::FrameSourceError& e) {
    check("v4l2_open", false, e.what());
    return 1;
  }
  const auto frames = grab(*source, 40);
  bool sized = frames.size() == 40;
  for (const auto& f : frames) sized = sized && f.image.cols == 640 && f.image.rows == 480;
  check("v4l2_format", sized,
        std::to_string(frames.size()) + " frames, first " +
            (frames.empty() ? std::string("none")
                            : std::to_string(frames[0].image.cols) + "x" +
                                  std::to_string(frames[0].image.rows) + "x" +
                                  std::to_string(frames[0].image.channels())) +
            ", lost " + std::to_string(source->lost_frames()));
  if (frames.empty()) return 1;

  // The 75 % bars in BGR order, 0.75 x 255 = 191 (limited-range YUV conversion moves a few levels).
  const cv::Vec3d expected[8] = {{191, 191, 191}, {0, 191, 191}, {191, 191, 0}, {0, 191, 0},
                                 {191, 0, 191},   {0, 0, 191},   {191, 0, 0},   {0, 0, 0}};
  double worst = 0;
  std::string seen;
  const cv::Mat& last = frames.back().image;
  for (int i = 0; i < 8 && last.channels() == 3; ++i) {
    const cv::Vec3d c = bar_colour(last, i);
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(c[k] - expected[i][k]));
    char b[48];
    std::snprintf(b, sizeof b, " (%.0f,%.0f,%.0f)", c[0], c[1], c[2]);
    seen += b;
  }
  check("v4l2_colour_bars", last.channels() == 3 && worst < 30,
        "worst channel error " + std::to_string(static_cast<int>(worst)) + " levels; bars" + seen);

  // Frame times from the source must increase, and at about the asked rate (the VM emulates
  // the CPU, so only a generous band: 5 to 60 frames per second).
  bool increasing = true;
  for (std::size_t i = 1; i < frames.size(); ++i)
    increasing =
        increasing && frames[i].t > frames[i - 1].t && frames[i].index == frames[i - 1].index + 1;
  const double span = frames.back().t - frames.front().t;
  const double rate = span > 0 ? static_cast<double>(frames.size() - 1) / span : 0;
  check("v4l2_timing", increasing && rate > 5 && rate < 60,
        "indices consecutive and times increasing: " + std::string(increasing ? "yes" : "no") +
            "; " + std::to_string(rate) + " frames/s");
  source.reset();

  // Another of vivid's discrete webcam sizes: the request reaches the driver.
  cam.width = 1280;
  cam.height = 720;
  try {
    auto big = vis::open_frame_source(device, cam, 0);
    const auto f = grab(*big, 3);
    const bool ok = f.size() == 3 && f.back().image.cols == 1280 && f.back().image.rows == 720 &&
                    big->describe().find("1280x720") != std::string::npos;
    const std::string got =
        f.empty() ? "no frames"
                  : std::to_string(f.back().image.cols) + "x" + std::to_string(f.back().image.rows);
    check("v4l2_resize", ok, got + "; " + big->describe());
  } catch (const vis::FrameSourceError& e) {
    check("v4l2_resize", false, e.what());
  }

  // vivid has no exposure control: asking for a manual exposure must be reported, not ignored.
  cam.width = 640;
  cam.height = 480;
  cam.exposure = 100;
  try {
    auto fixed = vis::open_frame_source(device, cam, 0);
    const bool said = fixed->describe().find("exposure refused") != std::string::npos;
    const auto f = grab(*fixed, 2);
    check("v4l2_exposure_refusal_reported", said && f.size() == 2, fixed->describe());
  } catch (const vis::FrameSourceError& e) {
    check("v4l2_exposure_refusal_reported", false, e.what());
  }
  cam.exposure = 0;

  // No such device: a clear error, not a crash or an empty stream.
  try {
    vis::open_frame_source("/dev/video9", cam, 0);
    check("v4l2_missing_device", false, "opened /dev/video9");
  } catch (const vis::FrameSourceError& e) {
    check("v4l2_missing_device", std::string(e.what()).find("/dev/video9") != std::string::npos,
          e.what());
  }
  return 0;
}
