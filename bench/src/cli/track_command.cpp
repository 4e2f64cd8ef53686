// `swimbench track`: the track node (nodes/track_node.cpp) from the command line: SOURCE is
// /dev/videoN or N (a camera), a video file, a folder of images, `lcm:CHANNEL` (the camera over
// LCM, live) or `lcm-log:FILE` (a recorded session, re-tracked offline).
#include <iostream>
#include <memory>

#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/imaging_commands.hpp"
#include "swimbench/bench/nodes/node_log.hpp"
#include "swimbench/bench/nodes/track_node.hpp"
#include "swimbench/vision/camera_calibration.hpp"

namespace swimbench::bench {

namespace vis = swimbench::vision;

void add_track_command(CLI::App& app, int& status) {
  auto o = std::make_shared<TrackOptions>();
  CLI::App* c = app.add_subcommand("track", imaging_description("track"));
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
  c->add_option("--marker-offset", o->tracker.marker_offset,
                "head marker's centre from the head end along the body, metres")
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
  add_node_log_options(c);
  add_channel_prefix_option(c);
  c->callback([o, &status] {
    try {
      status = run_track(*o);
    } catch (const vis::CalibrationError& e) {
      node::error() << "swimbench track: " << e.what();
      status = 2;
    } catch (const vis::FrameSourceError& e) {
      node::error() << "swimbench track: " << e.what();
      status = 2;
    }
  });
}

}  // namespace swimbench::bench
