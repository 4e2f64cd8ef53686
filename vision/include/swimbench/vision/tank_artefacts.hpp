#pragma once
// What a real tank adds to the overhead camera's picture, for the renderer (and so for the
// plant's camera, the tests and the benchmarks): moving caustic ripples on the floor, uneven
// lighting, glare patches sweeping over the water, rising bubbles, a tether from the body out of
// the view, a lower body contrast and motion blur. All are off by default. Units: tank metres,
// seconds, grey levels.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "swimbench/vision/camera_calibration.hpp"

namespace swimbench::vision {

// A reflection of a lamp on the water surface: a bright flat-topped patch that sweeps to and fro
// (centre + sweep * sin(2 pi t / period)), over the body at times.
struct Glare {
  cv::Point2d centre{0.0, 0.0};
  cv::Point2d sweep{0.15, 0.0};
  double period_s = 6;
  double radius = 0.04;
  double level = 90;
};

struct TankArtefacts {
  double caustics = 0;          // peak grey levels of the caustic network (light on everything)
  double caustic_cell = 0.03;   // metres, the network's cell size
  double caustic_speed = 0.02;  // m/s, how fast its two ripple layers drift (in two directions)
  double uneven_lighting = 0;   // grey levels of a slow lighting field (still)
  std::vector<Glare> glare;
  int bubbles = 0;               // small bright disks rising through the view
  double bubble_radius = 0.002;  // metres
  double bubble_level = 70;      // grey levels brighter than what is behind them
  double bubble_rise = 0.03;     // m/s, along the tank's +y
  bool tether = false;           // a thin dark line from the body to a point outside the view
  double tether_width = 0.0015;  // metres
  double tether_attach = 0.85;   // arclength fraction, tail 0 to head 1
  cv::Point2d tether_anchor{0.0, 2.0};  // tank metres, the far end (outside the view)
  double contrast = 1.0;   // the body's (and marker's) contrast, as a fraction of the look's
  double motion_blur = 0;  // exposure as a fraction of the frame interval
  double frame_interval_s = 1.0 / 60;  // the clock of a renderer given no time stamps
  std::uint32_t seed = 7;              // where the bubbles, ripples and lighting blobs fall

  bool any() const;
};

// The artefacts' fields for one camera, made once: the caustic layers are periodic textures the
// size of the frame, shifted each frame; the lighting field is added to the background.
class TankArtefactField {
 public:
  TankArtefactField(const CameraCalibration& calibration, const TankArtefacts& artefacts);
  // Adds the still lighting field to background levels (float, frame-sized).
  void add_lighting(cv::Mat& levels) const;
  // Adds what moves over everything (caustics, glare) at time t (float, frame-sized).
  void add_moving_light(cv::Mat& levels, double t) const;
  // The bubbles' centres at time t, tank metres.
  std::vector<cv::Point2d> bubbles(double t) const;
  // The tether as a polygon (tank metres) from `attach` to the anchor.
  std::vector<cv::Point2d> tether(const std::vector<cv::Point2d>& backbone) const;

 private:
  CameraCalibration cal_;
  TankArtefacts a_;
  cv::Mat caustic_[2];  // periodic, twice the frame in each direction (a shifted window is read)
  cv::Mat lighting_;
  std::vector<cv::Point2d> bubble_start_;
  cv::Rect2d view_;  // the tank region the camera sees, metres
};

}  // namespace swimbench::vision
