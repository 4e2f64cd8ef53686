// `swimbench camera SOURCE --publish CAMERA`: the camera node (nodes/camera_node.cpp), so that
// the tracker, recorders and the operator's tools all see the same frames.
#include <memory>

#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/imaging_commands.hpp"
#include "swimbench/bench/nodes/camera_node.hpp"
#include "swimbench/bench/nodes/node_log.hpp"

namespace swimbench::bench {

void add_camera_command(CLI::App& app, int& status) {
  auto o = std::make_shared<CameraNodeOptions>();
  CLI::App* c = app.add_subcommand("camera", imaging_description("camera"));
  c->add_option("source", o->source,
                "/dev/videoN or N (a V4L2 camera); a video file or a folder of images (paced "
                "at --folder-fps) for tests")
      ->required();
  c->add_option("--publish", o->publish, "LCM channel of the frames (default CAMERA)");
  c->add_option("--lcm-url", o->lcm_url, "LCM provider (default: LCM_DEFAULT_URL)");
  c->add_option("--fps", o->camera.fps, "camera: frame rate")->check(CLI::PositiveNumber);
  c->add_option("--width", o->camera.width, "camera: frame width")->check(CLI::Range(1, 16384));
  c->add_option("--height", o->camera.height, "camera: frame height")->check(CLI::Range(1, 16384));
  c->add_option("--exposure", o->camera.exposure, "camera: manual exposure (driver units)")
      ->check(CLI::PositiveNumber);
  c->add_option("--gain", o->camera.gain, "camera: gain (driver units)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--jpeg", o->jpeg_quality, "publish JPEG at this quality (1 to 100), not raw")
      ->check(CLI::Range(1, 100));
  c->add_flag("--gray", o->gray, "publish a colour camera's frames as grey (a third the bytes)");
  c->add_option("--folder-fps", o->folder_fps, "frame rate of a folder of images")
      ->check(CLI::PositiveNumber);
  c->add_option("--max-frames", o->max_frames, "stop after N frames")->check(CLI::PositiveNumber);
  add_node_log_options(c);
  add_channel_prefix_option(c);
  c->callback([o, &status] {
    try {
      status = run_camera(*o);
    } catch (const vision::FrameSourceError& e) {
      node::error() << "swimbench camera: " << e.what();
      status = 2;
    }
  });
}

}  // namespace swimbench::bench
