#pragma once
// Renders what the overhead camera sees of the robot, with known truth: a dark body with a width
// profile and a bright head marker on a lighter background, a lighting gradient, sensor noise,
// blur, and the camera's perspective and lens distortion (through the calibration). The simulated
// plant's camera and the tracking benchmarks use it; the extras are the failure cases.
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "swimbench/vision/camera_calibration.hpp"
#include "swimbench/vision/tank_artefacts.hpp"

namespace swimbench::vision {

struct BodyAppearance {
  double length = 0.3;            // metres (the backbone's length)
  double max_half_width = 0.012;  // metres, at the widest point
  double body_level = 50;         // grey level of the body
  double background_level = 190;
  double marker_level = 250;     // the head marker (a bright disk on the body)
  double marker_radius = 0.005;  // metres
  double marker_offset = 0.02;   // metres from the head end along the body
  bool dark_body = true;         // false: a bright body on a dark background (levels swapped)
};

struct SceneEffects {
  double gradient = 40;     // grey levels of lighting change across the image (left to right)
  double vignette = 15;     // grey levels darker in the corners
  double noise_sigma = 4;   // Gaussian sensor noise, grey levels
  double blur_sigma = 0.8;  // optics, pixels
  bool show_marker = true;  // false: the marker is hidden (glare, occlusion)
  // Failure cases:
  std::vector<cv::Point2d> bright_spots;  // reflections in the water (tank metres)
  double bright_spot_radius = 0.01;
  std::vector<cv::Rect2d> occluders;  // regions hidden by a background-coloured object (metres)
  std::vector<std::vector<cv::Point2d>> other_bodies;  // a second body-like object
  TankArtefacts tank;                                  // what a real tank adds (tank_artefacts.hpp)
};

// Half-width at arclength fraction u in [0, 1] (tail 0): tapered at both ends, widest near the
// head third, like the fish-like soft robots the lab builds.
double half_width_fraction(double u);

// A renderer for a stream of frames (the plant's camera): the background and a bank of noise
// images are made once, and each frame draws and blurs only around the body.
class FrameRenderer {
 public:
  FrameRenderer(const CameraCalibration& calibration, const BodyAppearance& body,
                const SceneEffects& scene, std::uint32_t seed, int noise_images = 8);
  // The frame at time t (seconds; moving artefacts and motion blur need it); without t, the
  // renderer's own clock advances by tank.frame_interval_s per frame.
  cv::Mat render(const std::vector<cv::Point2d>& backbone, double t);
  cv::Mat render(const std::vector<cv::Point2d>& backbone);
  // As if `frames` frames had been rendered (the clock and the camera's noise move on), without
  // drawing them: a test can look at one stretch of a long rendered video as it was. Motion blur,
  // which spreads the body from the last frame's place, starts with the second frame drawn.
  void skip(long frames);

 private:
  static constexpr int kNoisePad = 17;
  struct Shape {
    std::vector<cv::Point2f> px;
    int kind;  // 0 body-coloured, 1 marker, 2 bright spot, 3 occluder, 4 bubble
  };
  std::vector<Shape> moving_shapes(const std::vector<cv::Point2d>& backbone) const;
  void draw(cv::Mat& layer, const std::vector<Shape>& shapes, cv::Point origin, double weight,
            bool moving) const;
  cv::Mat background_levels_roi(const cv::Rect& roi);
  CameraCalibration cal_;
  BodyAppearance body_;
  SceneEffects scene_;
  std::mt19937 rng_;
  cv::Mat background_;  // lit and blurred
  cv::Mat unblurred_background_;
  std::vector<cv::Mat> noise_;
  std::optional<TankArtefactField> field_;
  long frames_ = 0;
  std::vector<cv::Point2d> last_backbone_;  // for motion blur
};

// Renders a grayscale 8-bit frame of calibration.image_width x image_height.
cv::Mat render_frame(const CameraCalibration& calibration, const std::vector<cv::Point2d>& backbone,
                     const BodyAppearance& body, const SceneEffects& scene, std::mt19937& rng);
// The background alone (same lighting, no noise): what a learned background model converges to.
cv::Mat render_background(const CameraCalibration& calibration, const BodyAppearance& body,
                          const SceneEffects& scene);

}  // namespace swimbench::vision
