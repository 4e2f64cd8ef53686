// The tank's artefacts in the renderer: each does what it says, against the frame without it.
// (How the tracker fares under them: benchmarks/bench_track --artefacts.)
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "swimbench/vision/frame_renderer.hpp"
#include "swimbench/vision/synthetic_swimmer.hpp"
#include "test_camera.hpp"

namespace swimbench::vision {
namespace {

SyntheticSwimmer circling() {
  SyntheticSwimmer s;
  s.speed = 0.03;
  s.turn_rate = 0.2;
  s.start = {{0.0, -0.12}, 0.0};
  return s;
}

cv::Mat frame(const SceneEffects& e, double t, const std::vector<cv::Point2d>& backbone) {
  FrameRenderer r(test::distorted_camera(), BodyAppearance{}, e, 5);
  return r.render(backbone, t);
}

double mean_abs_difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  return cv::mean(d)[0];
}

TEST(TankArtefacts, CausticsBrightenTheFloorByAtMostTheirLevelAndMove) {
  SceneEffects plain;
  plain.noise_sigma = 0;
  SceneEffects c = plain;
  c.tank.caustics = 30;
  const auto body = circling().backbone(0);
  const cv::Mat without = frame(plain, 0, body), with = frame(c, 0, body),
                later = frame(c, 2, body);
  cv::Mat diff;
  cv::subtract(with, without, diff, cv::noArray(), CV_32F);
  double lo = 0, hi = 0;
  cv::minMaxLoc(diff, &lo, &hi);
  EXPECT_GE(lo, -1.0);  // light only adds
  EXPECT_LE(hi, 31.0);
  EXPECT_GT(cv::mean(diff)[0], 1.0);
  EXPECT_GT(mean_abs_difference(with, later), 2.0) << "the ripples do not move";
}

TEST(TankArtefacts, AGlarePatchSweepsAndSaturatesWhereItIs) {
  SceneEffects e;
  e.noise_sigma = 0;
  e.tank.glare = {Glare{{0.1, 0.1}, {0.1, 0.0}, 4.0, 0.03, 120}};
  const CameraCalibration cal = test::distorted_camera();
  const cv::Point2f at0 = cal.tank_to_pixels({{0.1, 0.1}})[0];  // t = 0: at the centre
  const cv::Point2f at1 = cal.tank_to_pixels({{0.2, 0.1}})[0];  // t = 1 s: a quarter period on
  const cv::Mat f0 = frame(e, 0, {}), f1 = frame(e, 1, {});
  EXPECT_EQ(f0.at<std::uint8_t>(at0), 255);
  EXPECT_EQ(f1.at<std::uint8_t>(at1), 255);
  EXPECT_LT(f1.at<std::uint8_t>(at0), 250);
}

TEST(TankArtefacts, ATetherRunsFromTheBodyOutOfTheView) {
  SceneEffects e;
  e.noise_sigma = 0;
  e.tank.tether = true;
  e.tank.tether_attach = 0.85;
  e.tank.tether_anchor = {0.0, 2.0};
  const auto body = circling().backbone(0);
  const cv::Mat img = frame(e, 0, body), plain = frame(SceneEffects{}, 0, body);
  // Half-way from the attachment to the top of the view the line is darker than the floor.
  const cv::Point2d a = body[static_cast<std::size_t>(0.85 * static_cast<double>(body.size() - 1))];
  const cv::Point2d anchor(0.0, 2.0);
  const cv::Point2d mid = a + (anchor - a) * ((0.15 - a.y) / (anchor.y - a.y));  // at y = 0.15
  const cv::Point2f px = test::distorted_camera().tank_to_pixels({mid})[0];
  int darkest = 255;
  for (int dx = -3; dx <= 3; ++dx)
    darkest = std::min<int>(darkest, img.at<std::uint8_t>(cv::Point(static_cast<int>(px.x) + dx,
                                                                    static_cast<int>(px.y))));
  EXPECT_LT(darkest, 150);
  EXPECT_GT(mean_abs_difference(img, plain), 0.05);
}

TEST(TankArtefacts, BubblesRiseAndContrastAndBlurChangeTheBody) {
  const CameraCalibration cal = test::distorted_camera();
  TankArtefacts a;
  a.bubbles = 5;
  a.bubble_rise = 0.02;
  const TankArtefactField field(cal, a);
  const auto b0 = field.bubbles(0), b1 = field.bubbles(1);
  ASSERT_EQ(b0.size(), 5u);
  for (std::size_t i = 0; i < b0.size(); ++i) {
    const double dy = b1[i].y - b0[i].y;
    if (dy > 0) {
      EXPECT_NEAR(dy, 0.02, 1e-9);  // else it wrapped round the view
    }
    EXPECT_LT(std::abs(b1[i].x - b0[i].x), 0.011);
  }
  SceneEffects plain;
  plain.noise_sigma = 0;
  SceneEffects dull = plain;
  dull.tank.contrast = 0.5;
  const auto body = circling().backbone(0);
  const cv::Point2d on = body[body.size() / 3], along = body[body.size() / 3 + 1] - on;
  const cv::Point2f c = cal.tank_to_pixels({on})[0];
  const cv::Point2f off =
      cal.tank_to_pixels({on + cv::Point2d(-along.y, along.x) * (0.05 / cv::norm(along))})[0];
  auto contrast = [&](const cv::Mat& m) {
    return static_cast<double>(m.at<std::uint8_t>(off)) - m.at<std::uint8_t>(c);
  };
  const double full = contrast(frame(plain, 0, body));
  ASSERT_GT(full, 50);
  EXPECT_NEAR(contrast(frame(dull, 0, body)), 0.5 * full, 0.1 * full);
  // Motion blur: a body moving fast between two frames smears (more intermediate grey).
  SceneEffects blurred = plain;
  blurred.tank.motion_blur = 1.0;
  FrameRenderer r(cal, BodyAppearance{}, blurred, 5), sharp(cal, BodyAppearance{}, plain, 5);
  auto moved = body;
  for (auto& p : moved) p += cv::Point2d(0.02, 0.0);
  r.render(body, 0);
  sharp.render(body, 0);
  auto greys = [](const cv::Mat& m) {
    cv::Mat mid = (m > 80) & (m < 160);
    return cv::countNonZero(mid);
  };
  EXPECT_GT(greys(r.render(moved, 1.0 / 60)), 1.5 * greys(sharp.render(moved, 1.0 / 60)));
}

}  // namespace
}  // namespace swimbench::vision
