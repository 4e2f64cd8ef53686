// `swimbench track`: tracks the body curve from a camera, a video file or a folder of images and
// writes the swimbench.track/1 JSON Lines of formats.md; `--show` draws the curve in a window,
// `--record` writes that annotated video. `swimbench render` writes rendered frames with known
// truth (and their calibration) so the tracker can be tried without a tank. SOURCE may also be
// the LCM camera channel (`lcm:CAMERA`, a node then: BODY_STATE with --publish, NODE_STATUS at
// 1 Hz, SIGINT/SIGTERM) or a recorded session (`lcm-log:FILE`, re-tracked offline).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include <lcm/lcm-cpp.hpp>
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <swimbench_lcm/node_status_t.hpp>

#include "../nodes/body_state_message.hpp"
#include "../nodes/node_support.hpp"
#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/nodes/lcm_frame_source.hpp"
#include "swimbench/vision/body_tracker.hpp"
#include "swimbench/vision/cycle_analysis.hpp"
#include "swimbench/vision/frame_renderer.hpp"
#include "swimbench/vision/frame_source.hpp"
#include "swimbench/vision/synthetic_swimmer.hpp"
#include "swimbench/vision/track_output.hpp"

namespace swimbench::bench {
namespace {

namespace vis = swimbench::vision;
namespace fs = std::filesystem;

struct TrackOptions {
  std::string source, calib, out, record, background;
  std::string lcm_url, channel = "CAMERA", publish;
  vis::TrackerOptions tracker;
  vis::CameraSettings camera;
  double folder_fps = 60;
  int learn_background = 0;
  long max_frames = 0;
  bool show = false;
  bool bright_body = false;
  double period = 0;  // the gait period: report the displacement per cycle
};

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

int run_track(TrackOptions o) {
  const vis::CameraCalibration cal = vis::read_calibration(o.calib);
  o.tracker.dark_body = !o.bright_body;
  vis::BodyTracker tracker(cal, o.tracker);
  if (!o.background.empty()) {
    const cv::Mat bg = cv::imread(o.background, cv::IMREAD_GRAYSCALE);
    if (bg.empty() || bg.cols != cal.image_width || bg.rows != cal.image_height) {
      std::cerr << "swimbench track: " << o.background << ": not a " << cal.image_width << "x"
                << cal.image_height << " image\n";
      return 2;
    }
    tracker.set_background(bg);
  }
  const bool live = o.source.rfind("lcm:", 0) == 0;
  std::unique_ptr<lcm::LCM> lcm;
  if (live || !o.publish.empty()) {
    lcm = std::make_unique<lcm::LCM>(o.lcm_url);
    if (!lcm->good()) throw vis::FrameSourceError("LCM provider did not start (multicast route?)");
  }
  long count = 0, valid = 0;
  std::uint64_t next_status = 0;
  std::unique_ptr<vis::FrameSource> source;
  auto publish_status = [&] {
    const std::uint64_t now = drivers::monotonic_now_us();
    if (!live || now < next_status) return;
    next_status = now + 1000000;
    swimbench_lcm::node_status_t s;
    s.utime = static_cast<std::int64_t>(drivers::realtime_now_us());
    s.node = "track";
    s.state = count == 0 ? "waiting for " + o.source.substr(4) : "running";
    s.detail = std::to_string(valid) + " of " + std::to_string(count) + " frames valid";
    s.messages_in = count;
    s.messages_rejected = source ? source->lost_frames() : 0;
    lcm->publish("NODE_STATUS", &s);
  };
  if (is_lcm_frame_source(o.source)) {
    if (live) node::prepare_process();
    source = open_lcm_frame_source(
        o.source, o.lcm_url, o.channel, [] { return node::stop_flag().load(); }, publish_status);
  } else {
    source = vis::open_frame_source(o.source, o.camera, o.folder_fps);
  }
  if (o.show && std::getenv("DISPLAY") == nullptr && std::getenv("WAYLAND_DISPLAY") == nullptr) {
    std::cerr
        << "swimbench track: --show needs a display (DISPLAY is not set); use --record FILE.mp4\n";
    return 1;
  }
  std::ofstream file;
  if (!o.out.empty()) {
    file.open(o.out);
    if (!file) {
      std::cerr << "swimbench track: cannot write " << o.out << "\n";
      return 1;
    }
  }
  std::ostream& out = o.out.empty() ? std::cout : file;
  cv::VideoWriter writer;
  std::vector<vis::Frame> learning;
  std::map<std::string, long> reasons;
  std::vector<vis::TrackedFrame> window;  // kept only for --period
  const auto start = std::chrono::steady_clock::now();
  auto emit = [&](const vis::Frame& frame, const vis::TrackedFrame& t) {
    out << vis::track_json_line(t) << '\n';
    if (!o.publish.empty()) {
      // A source that does not know its capture time (a V4L2 camera, files) is stamped when the
      // frame is tracked: a trial over LCM puts BODY_STATE on its clock by this time.
      const auto m = body_state_message(
          t,
          frame.utime != 0 ? frame.utime : static_cast<std::int64_t>(drivers::realtime_now_us()));
      lcm->publish(o.publish, &m);
    }
    if (o.period > 0 && t.valid) window.push_back(t);
    ++count;
    if (t.valid)
      ++valid;
    else
      ++reasons[t.detail == "used for the background model" ? t.detail : vis::describe(t.failure)];
    if (!o.record.empty() || o.show) {
      cv::Mat shown = frame.image.empty()
                          ? cv::Mat(cal.image_height, cal.image_width, CV_8UC3, cv::Scalar(0))
                          : annotate(frame.image, t);
      if (!o.record.empty()) {
        if (!writer.isOpened()) {
          writer.open(o.record, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), o.folder_fps,
                      shown.size());
          if (!writer.isOpened()) throw std::runtime_error("cannot write video " + o.record);
        }
        writer.write(shown);
      }
      if (o.show) {
        cv::imshow("swimbench track", shown);
        cv::waitKey(1);
      }
    }
  };
  while (auto frame = source->next()) {
    if (o.max_frames > 0 && frame->index >= o.max_frames) break;
    if (static_cast<int>(learning.size()) < o.learn_background && !tracker.has_background()) {
      // The first frames (robot out of view) teach the background; they are reported, not dropped.
      learning.push_back(*frame);
      if (static_cast<int>(learning.size()) == o.learn_background) {
        std::vector<cv::Mat> imgs;
        for (const auto& f : learning) {
          if (f.image.empty()) continue;
          cv::Mat g;
          if (f.image.channels() == 3)
            cv::cvtColor(f.image, g, cv::COLOR_BGR2GRAY);
          else
            g = f.image;
          imgs.push_back(g);
        }
        tracker.learn_background(imgs);
        for (const auto& f : learning) {
          vis::TrackedFrame t;
          t.frame = f.index;
          t.t = f.t;
          t.failure = vis::TrackFailure::kNoBody;
          t.detail = "used for the background model";
          emit(f, t);
        }
      }
      continue;
    }
    emit(*frame, tracker.track(frame->image, frame->index, frame->t));
    publish_status();
  }
  out.flush();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "swimbench track: " << count << " frames from " << source->describe() << ", "
            << valid << " valid";
  for (const auto& [why, n] : reasons) std::cerr << ", " << n << " " << why;
  if (source->lost_frames() > 0) std::cerr << ", " << source->lost_frames() << " unreadable";
  std::cerr << " (" << static_cast<int>(static_cast<double>(count) / std::max(seconds, 1e-9))
            << " frames/s)\n";
  if (o.period > 0) {
    const double t0 = window.empty() ? 0.0 : window.front().t;
    const vis::CycleDisplacement d =
        vis::displacement_per_cycle(window, o.period, t0, 3.0 / o.folder_fps);
    if (d.valid) {
      std::cerr << "displacement per cycle over " << d.cycles << " cycles (reported frame): x "
                << d.x << " m, y " << d.y << " m, theta " << d.theta << " rad\n";
    } else {
      std::cerr << "displacement per cycle: " << d.reason << "\n";
    }
  }
  return count > 0 ? 0 : 1;
}

struct RenderOptions {
  std::string out;
  int frames = 120;
  std::string size = "640x480";
  double fps = 60;
  unsigned seed = 1;
};

int run_render(const RenderOptions& o) {
  int w = 0, h = 0;
  if (std::sscanf(o.size.c_str(), "%dx%d", &w, &h) != 2 || w < 64 || h < 64) {
    std::cerr << "swimbench render: --size must be WIDTHxHEIGHT\n";
    return 2;
  }
  fs::create_directories(fs::path(o.out) / "frames");
  const vis::CameraCalibration cal = vis::ideal_camera(w, h, w / 0.64, {w / 2.0, h / 2.0});
  vis::write_calibration((fs::path(o.out) / "calibration.yaml").string(), cal);
  vis::SyntheticSwimmer swimmer;
  swimmer.speed = 0.03;
  swimmer.turn_rate = 0.2;
  swimmer.start = {{0.0, -0.15}, 0.0};
  vis::BodyAppearance body;
  vis::SceneEffects scene;
  cv::imwrite((fs::path(o.out) / "background.png").string(),
              vis::render_background(cal, body, scene));
  std::mt19937 rng(o.seed);
  std::ofstream truth(fs::path(o.out) / "truth.jsonl");
  for (int f = 0; f < o.frames; ++f) {
    const double t = f / o.fps;
    const auto backbone = swimmer.backbone(t);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", f);
    cv::imwrite((fs::path(o.out) / "frames" / name).string(),
                vis::render_frame(cal, backbone, body, scene, rng));
    vis::TrackedFrame tf;
    tf.frame = f;
    tf.t = t;
    tf.valid = true;
    tf.backbone = vis::resample_by_arclength(backbone, 50);
    tf.curvature = swimmer.curvature(t, 50);
    tf.body = vis::body_frame(tf.backbone);
    truth << vis::track_json_line(tf) << '\n';
  }
  std::cout << "wrote " << o.frames
            << " frames, calibration.yaml, background.png and truth.jsonl to " << o.out << "\n"
            << "try: swimbench track " << (fs::path(o.out) / "frames").string() << " --calib "
            << (fs::path(o.out) / "calibration.yaml").string() << " --fps " << o.fps << "\n";
  return 0;
}

}  // namespace

void add_track_command(CLI::App& app, int& status) {
  auto o = std::make_shared<TrackOptions>();
  CLI::App* c =
      app.add_subcommand("track", "Track the body curve from a camera, video file or image folder");
  c->add_option("source", o->source,
                "/dev/videoN or N (camera), a video file, a folder of images, lcm:CHANNEL (live) "
                "or lcm-log:FILE (a recorded session)")
      ->required();
  c->add_option("--lcm-url", o->lcm_url, "LCM provider (default: LCM_DEFAULT_URL)");
  c->add_option("--channel", o->channel, "camera channel in an lcm-log: source (default CAMERA)");
  c->add_option("--publish", o->publish, "publish each result on this LCM channel (BODY_STATE)");
  c->add_option("--calib", o->calib, "calibration file (formats.md)")->required();
  c->add_option("--body-length", o->tracker.body_length, "body length in metres")
      ->check(CLI::PositiveNumber);
  c->add_option("--max-half-width", o->tracker.max_half_width,
                "widest half-width of the body, metres")
      ->check(CLI::PositiveNumber);
  c->add_option("--marker-radius", o->tracker.marker_radius, "head marker radius, metres")
      ->check(CLI::PositiveNumber);
  c->add_option("--points", o->tracker.points, "backbone points, tail to head")
      ->check(CLI::Range(5, 1000));
  c->add_flag("--bright-body", o->bright_body, "a bright body on a dark background");
  c->add_option("--background", o->background, "an image of the tank without the robot");
  c->add_option("--learn-background", o->learn_background,
                "learn the background from the first N frames (robot out of view)")
      ->check(CLI::Range(1, 1000));
  c->add_option("--fps", o->folder_fps, "frame rate of an image folder (and of --record)")
      ->check(CLI::PositiveNumber);
  c->add_option("--width", o->camera.width, "camera: frame width");
  c->add_option("--height", o->camera.height, "camera: frame height");
  c->add_option("--camera-fps", o->camera.fps, "camera: frame rate");
  c->add_option("--exposure", o->camera.exposure, "camera: manual exposure (driver units)");
  c->add_option("--period", o->period,
                "gait period in seconds: also report the displacement per cycle")
      ->check(CLI::PositiveNumber);
  c->add_option("--max-frames", o->max_frames, "stop after N frames")->check(CLI::PositiveNumber);
  c->add_option("--out", o->out, "write the JSON Lines here (default: standard output)");
  c->add_flag("--show", o->show, "show the tracked curve in a window");
  c->add_option("--record", o->record, "write the annotated video (mp4)");
  c->callback([o, &status] {
    try {
      status = run_track(*o);
    } catch (const vis::CalibrationError& e) {
      std::cerr << "swimbench track: " << e.what() << "\n";
      status = 2;
    } catch (const vis::FrameSourceError& e) {
      std::cerr << "swimbench track: " << e.what() << "\n";
      status = 2;
    }
  });

  auto r = std::make_shared<RenderOptions>();
  CLI::App* rc = app.add_subcommand(
      "render", "Write rendered camera frames of a swimming body with known truth");
  rc->add_option("--out", r->out, "output folder")->required();
  rc->add_option("--frames", r->frames, "number of frames")->check(CLI::Range(1, 100000));
  rc->add_option("--size", r->size, "WIDTHxHEIGHT");
  rc->add_option("--fps", r->fps, "frame rate")->check(CLI::PositiveNumber);
  rc->add_option("--seed", r->seed, "noise seed");
  rc->callback([r, &status] { status = run_render(*r); });
}

}  // namespace swimbench::bench
