// `swimbench render`: rendered frames of a swimming body with known truth (and their
// calibration and background), so the tracker can be tried without a tank.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>

#include <opencv2/imgcodecs.hpp>

#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/imaging_commands.hpp"
#include "swimbench/vision/body_curve.hpp"
#include "swimbench/vision/camera_calibration.hpp"
#include "swimbench/vision/frame_renderer.hpp"
#include "swimbench/vision/synthetic_swimmer.hpp"
#include "swimbench/vision/track_output.hpp"

namespace swimbench::bench {
namespace {

namespace vis = swimbench::vision;
namespace fs = std::filesystem;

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

void add_render_command(CLI::App& app, int& status) {
  auto r = std::make_shared<RenderOptions>();
  CLI::App* rc = app.add_subcommand("render", imaging_description("render"));
  rc->add_option("--out", r->out, "output folder")->required();
  rc->add_option("--frames", r->frames, "number of frames")->check(CLI::Range(1, 100000));
  rc->add_option("--size", r->size, "WIDTHxHEIGHT");
  rc->add_option("--fps", r->fps, "frame rate")->check(CLI::PositiveNumber);
  rc->add_option("--seed", r->seed, "noise seed");
  rc->callback([r, &status] { status = run_render(*r); });
}

}  // namespace swimbench::bench
