// Recorded sessions: logs written by LCM's own event-log writer (lcm_eventlog, so the format is
// not only checked against our reader's idea of it) are read back event for event; damage in the
// middle and a cut-off end are reported with nothing good lost; `swimbench track lcm-log:FILE`
// re-tracks recorded camera frames against the renderer's truth; `swimbench replay` refuses
// what it cannot read.
#include <gtest/gtest.h>
#include <lcm/eventlog.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <swimbench_lcm/camera_image_t.hpp>
#include <swimbench_lcm/node_status_t.hpp>

#include "run_cli.hpp"
#include "swimbench/bench/nodes/lcm_log.hpp"
#include "swimbench/vision/camera_calibration.hpp"
#include "swimbench/vision/frame_renderer.hpp"
#include "swimbench/vision/synthetic_swimmer.hpp"

namespace {

namespace fs = std::filesystem;
namespace vis = swimbench::vision;
using swimbench::bench::LcmLogReader;
using swimbench::test::run;

fs::path scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("sb-lcmlog-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

class LogFile {
 public:
  explicit LogFile(const fs::path& p) : log_(lcm_eventlog_create(p.c_str(), "w")) {}
  ~LogFile() { close(); }
  void close() {
    if (log_) lcm_eventlog_destroy(log_);
    log_ = nullptr;
  }
  template <class Message>
  void write(std::int64_t utime, const std::string& channel, const Message& m) {
    std::vector<std::uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
    m.encode(buf.data(), 0, static_cast<int>(buf.size()));
    write_bytes(utime, channel, buf);
  }
  void write_bytes(std::int64_t utime, const std::string& channel, std::vector<std::uint8_t> data) {
    lcm_eventlog_event_t e{};
    e.timestamp = utime;
    e.channellen = static_cast<std::int32_t>(channel.size());
    e.datalen = static_cast<std::int32_t>(data.size());
    e.channel = const_cast<char*>(channel.c_str());
    e.data = data.data();
    ASSERT_EQ(lcm_eventlog_write_event(log_, &e), 0);
  }
  void write_raw(const std::vector<std::uint8_t>& bytes) {
    fwrite(bytes.data(), 1, bytes.size(), log_->f);
  }

 private:
  lcm_eventlog_t* log_;
};

swimbench_lcm::node_status_t status(int i) {
  swimbench_lcm::node_status_t s;
  s.utime = i;
  s.node = "plant";
  s.state = "running";
  s.detail = "event " + std::to_string(i);
  s.messages_in = i;
  s.messages_rejected = 0;
  s.resident_bytes = 0;
  return s;
}

TEST(LcmLog, ReadsWhatLcmWroteAndSkipsDamageWithoutLosingGoodEvents) {
  const fs::path dir = scratch("damage");
  const fs::path path = dir / "session.lcm";
  {
    LogFile log(path);
    for (int i = 0; i < 5; ++i) log.write(1000 + i, "NODE_STATUS", status(i));
    // Damage: junk, then a sync word whose header claims a 2 GB channel name, then more junk.
    log.write_raw({0x12, 0x34, 0xED, 0xA1, 0xDA, 0x01, 0, 0, 0,    0,   0,
                   0,    0,    9,    0,    0,    0,    0, 0, 0,    0,   0,
                   0x7F, 0xFF, 0xFF, 0xFF, 0,    0,    0, 4, 0xAA, 0xBB});
    for (int i = 5; i < 10; ++i) log.write(1000 + i, "NODE_STATUS", status(i));
    log.write(2000, "OTHER", status(99));
  }
  // Cut the last event short, as a logger killed mid-write leaves it.
  fs::resize_file(path, fs::file_size(path) - 7);

  LcmLogReader reader(path.string());
  std::vector<int> seen;
  while (auto e = reader.next()) {
    ASSERT_EQ(e->channel, "NODE_STATUS");
    swimbench_lcm::node_status_t s;
    ASSERT_GE(s.decode(e->data.data(), 0, static_cast<int>(e->data.size())), 0);
    EXPECT_EQ(e->utime, 1000 + s.messages_in);
    seen.push_back(static_cast<int>(s.messages_in));
  }
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(reader.events(), 10);
  EXPECT_GT(reader.skipped_bytes(), 0);
  EXPECT_TRUE(reader.truncated());
  EXPECT_NE(reader.summary().find("cut off"), std::string::npos) << reader.summary();
  EXPECT_THROW(LcmLogReader((dir / "missing.lcm").string()), swimbench::bench::LcmLogError);
}

TEST(LcmLog, RecordedCameraFramesRetrackToTheirTruth) {
  const fs::path dir = scratch("retrack");
  vis::LensModel lens;
  lens.distortion = {-0.1, 0.03, 0, 0, 0};
  lens.keystone = 0.03;
  const vis::CameraCalibration cal = vis::lens_camera(640, 480, 533, lens);
  vis::write_calibration((dir / "calibration.yaml").string(), cal);
  vis::SyntheticSwimmer swimmer;
  swimmer.speed = 0.04;
  swimmer.start = {{-0.1, 0.05}, 0.3};
  const vis::BodyAppearance body;
  const vis::SceneEffects scene;
  cv::imwrite((dir / "background.png").string(), vis::render_background(cal, body, scene));
  std::mt19937 rng(3);
  const std::int64_t t0 = 1'800'000'000'000'000;
  const int frames = 30;
  {
    LogFile log(dir / "session.lcm");
    for (int f = 0; f < frames; ++f) {
      const std::int64_t utime = t0 + f * 16667;
      if (f == 12) {  // a camera message that is not an image: a lost frame, counted
        log.write_bytes(utime, "CAMERA", {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12});
        continue;
      }
      const cv::Mat img = vis::render_frame(cal, swimmer.backbone(f / 60.0), body, scene, rng);
      swimbench_lcm::camera_image_t m;
      m.utime = utime;
      m.frame = f;
      m.width = img.cols;
      m.height = img.rows;
      m.stride = static_cast<std::int32_t>(img.step[0]);
      m.pixel_format = "GRAY8";
      m.size = static_cast<std::int32_t>(img.total());
      m.data.assign(img.data, img.data + img.total());
      log.write(utime, "CAMERA", m);
      log.write(utime + 5, "NODE_STATUS", status(f));  // other channels interleaved
    }
  }
  const auto r =
      run("track lcm-log:" + (dir / "session.lcm").string() + " --calib " +
          (dir / "calibration.yaml").string() + " --background " +
          (dir / "background.png").string() + " --out " + (dir / "track.jsonl").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("30 frames"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("29 valid"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 unreadable"), std::string::npos) << r.err;
  std::ifstream in(dir / "track.jsonl");
  std::string line;
  int f = 0;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    if (f == 12) {
      EXPECT_FALSE(j["valid"].get<bool>());
    } else {
      ASSERT_TRUE(j["valid"].get<bool>()) << line;
      EXPECT_EQ(j["frame"], f);
      EXPECT_NEAR(j["t"].get<double>(), f * 0.016667, 1e-6);  // from the frames' own utime
      const vis::BodyFrame truth = vis::body_frame(swimmer.backbone(f / 60.0));
      const double err = std::hypot(j["centroid"][0].get<double>() - truth.centre.x,
                                    j["centroid"][1].get<double>() - truth.centre.y);
      EXPECT_LT(err, 0.002 * 0.3 * 3) << "frame " << f;  // 0.6 % of L through lens and keystone
    }
    ++f;
  }
  EXPECT_EQ(f, frames);
}

TEST(LcmLog, ReplayReportsDamageAndRefusesWhatItCannotRead) {
  const fs::path dir = scratch("replay");
  {
    LogFile log(dir / "good.lcm");
    for (int i = 0; i < 20; ++i) log.write(1000 + 1000 * i, "NODE_STATUS", status(i));
  }
  fs::copy_file(dir / "good.lcm", dir / "cut.lcm");
  fs::resize_file(dir / "cut.lcm", fs::file_size(dir / "cut.lcm") - 3);
  // memq:// is LCM's in-process provider: nothing leaves the process, no route is needed.
  auto r = run("replay " + (dir / "good.lcm").string() + " --lcm-url memq:// --speed 0");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("published 20, NODE_STATUS 20"), std::string::npos) << r.err;
  r = run("replay " + (dir / "cut.lcm").string() + " --lcm-url memq:// --speed 0");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("published 19"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cut off"), std::string::npos) << r.err;
  r = run("replay " + (dir / "good.lcm").string() + " --lcm-url memq:// --speed 0 --channel OTHER");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("published 0"), std::string::npos) << r.err;
  // The timing is kept, scaled: 19 ms of log at half speed take at least 38 ms.
  const auto start = std::chrono::steady_clock::now();
  r = run("replay " + (dir / "good.lcm").string() + " --lcm-url memq:// --speed 0.5");
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_GE(took, 0.038);
  r = run("replay " + (dir / "missing.lcm").string());
  EXPECT_EQ(r.status, 2);
  vis::write_calibration((dir / "cal.yaml").string(), vis::ideal_camera(640, 480, 533, {320, 240}));
  r = run("track lcm-log:" + (dir / "missing.lcm").string() + " --calib " +
          (dir / "cal.yaml").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cannot open the log"), std::string::npos) << r.err;
}

}  // namespace
