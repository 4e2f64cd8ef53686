// The tank's artefacts in the renderer (each does what it says, against the frame without it)
// and the tracker under each: a frame it keeps valid has the head at the head and the backbone
// on the body (checked against the rendered truth), and it keeps most frames.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include <opencv2/imgproc.hpp>

#include "swimbench/vision/body_tracker.hpp"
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

// A renderer told to skip frames draws the next frame as one that drew them all would (the
// camera's noise included), and not as one that did not skip.
TEST(TankArtefacts, ARendererThatSkipsFramesDrawsTheFrameItWouldHave) {
  const CameraCalibration cal = test::distorted_camera();
  const SyntheticSwimmer s = circling();
  SceneEffects e;
  e.noise_sigma = 7;
  e.tank.caustics = 25;
  FrameRenderer all(cal, BodyAppearance{}, e, 3), skipped(cal, BodyAppearance{}, e, 3),
      fresh(cal, BodyAppearance{}, e, 3);
  for (int f = 0; f < 4; ++f) all.render(s.backbone(f / 60.0), f / 60.0);
  skipped.skip(4);
  const double t = 4 / 60.0;
  const cv::Mat want = all.render(s.backbone(t), t);
  EXPECT_EQ(cv::norm(want, skipped.render(s.backbone(t), t), cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(want, fresh.render(s.backbone(t), t), cv::NORM_INF), 0);
}

struct Outcome {
  int frames = 0, valid = 0, flips = 0, off_body = 0;
};

// The circling swimmer through one scene, tracked with a background learned without the
// moving artefacts (as a median of frames would be).
Outcome swim(const SceneEffects& e, int frames, bool learned = true) {
  const CameraCalibration cal = test::distorted_camera();
  const SyntheticSwimmer s = circling();
  FrameRenderer r(cal, BodyAppearance{}, e, 9);
  BodyTracker tracker(cal, TrackerOptions{});
  if (learned) tracker.set_background(render_background(cal, BodyAppearance{}, e));
  Outcome o;
  for (int f = 0; f < frames; ++f) {
    const double t = f / 60.0;
    const auto truth = s.backbone(t);
    const TrackedFrame out = tracker.track(r.render(truth, t), f, t);
    ++o.frames;
    if (!out.valid) continue;
    ++o.valid;
    const auto tb = resample_by_arclength(truth, static_cast<int>(out.backbone.size()));
    if (cv::norm(out.backbone.back() - tb.front()) < cv::norm(out.backbone.back() - tb.back())) {
      ++o.flips;
      continue;
    }
    double off = 0;
    for (std::size_t i = 0; i < tb.size(); ++i)
      off = std::max(off, cv::norm(out.backbone[i] - tb[i]));
    if (off > 0.024) ++o.off_body;  // further than the body is wide
  }
  return o;
}

// 10 s: the glare's sweep (5 s period) passes the body twice. Under the sanitizers (a pass
// about memory, not about the tracker's figures) one sweep: they slow these tests fivefold.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kFrames = 300;
#else
constexpr int kFrames = 600;
#endif

struct Case {
  const char* name;
  std::function<void(SceneEffects&)> apply;
  double min_valid;            // fraction of frames (the benchmark's table, with a margin)
  double min_valid_estimated;  // the same with no background frame
};

// gtest names a case by this, not by its bytes.
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

class TrackerUnder : public ::testing::TestWithParam<Case> {};

TEST_P(TrackerUnder, NeverAWrongValidFrame) {
  SceneEffects e;
  GetParam().apply(e);
  const Outcome o = swim(e, kFrames);
  EXPECT_EQ(o.flips, 0) << GetParam().name;
  EXPECT_EQ(o.off_body, 0) << GetParam().name;
  EXPECT_GE(o.valid, GetParam().min_valid * o.frames) << GetParam().name;
}

// The same without a background frame (the tracker estimates one from each frame, as a trial
// started with the robot already in view does).
TEST_P(TrackerUnder, NeverAWrongValidFrameWithoutABackground) {
  SceneEffects e;
  GetParam().apply(e);
  const Outcome o = swim(e, kFrames, false);
  EXPECT_EQ(o.flips, 0) << GetParam().name;
  EXPECT_EQ(o.off_body, 0) << GetParam().name;
  EXPECT_GE(o.valid, GetParam().min_valid_estimated * o.frames) << GetParam().name;
}

INSTANTIATE_TEST_SUITE_P(
    Artefacts, TrackerUnder,
    ::testing::Values(
        Case{"caustics", [](SceneEffects& e) { e.tank.caustics = 25; }, 0.98, 0.98},
        Case{"uneven lighting", [](SceneEffects& e) { e.tank.uneven_lighting = 20; }, 0.98, 0.98},
        Case{"glare",
             [](SceneEffects& e) {
               e.tank.glare = {Glare{{0.0, -0.1}, {0.2, 0.05}, 5.0, 0.05, 90}};
             },
             // Its light carried across the body keeps the body whole under it, but a marker
             // washed out in it cuts the head's tip off ("its end hidden"): 565 of 600 frames
             // (576 before), 265 of the first 300. Without a background frame, as before.
             0.85, 0.9},
        Case{"bubbles", [](SceneEffects& e) { e.tank.bubbles = 20; }, 0.95, 0.95},
        Case{"tether", [](SceneEffects& e) { e.tank.tether = true; }, 0.9, 0.98},
        Case{"low contrast", [](SceneEffects& e) { e.tank.contrast = 0.5; }, 0.98, 0.98},
        Case{"motion blur", [](SceneEffects& e) { e.tank.motion_blur = 0.6; }, 0.98, 0.98},
        Case{"noise", [](SceneEffects& e) { e.noise_sigma = 8; }, 0.98, 0.98},
        Case{"all at once",
             [](SceneEffects& e) {
               e.tank.caustics = 25;
               e.tank.uneven_lighting = 20;
               e.tank.glare = {Glare{{0.0, -0.1}, {0.2, 0.05}, 5.0, 0.05, 90}};
               e.tank.bubbles = 12;
               e.tank.tether = true;
               e.tank.contrast = 0.6;
               e.tank.motion_blur = 0.5;
               e.noise_sigma = 7;
             },
             0.7, 0.65}),  // 497 of 600 (434 before), 234 of the first 300
    [](const ::testing::TestParamInfo<Case>& c) {
      std::string n = c.param.name;
      for (auto& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

// The RMS over valid frames of the curvature's error along the inner 90 % of the body, as a
// fraction of the wave's peak, for the circling swimmer through one scene.
double curvature_error(const SceneEffects& e, int frames, const TrackerOptions& o) {
  const CameraCalibration cal = test::distorted_camera();
  const SyntheticSwimmer s = circling();
  FrameRenderer r(cal, BodyAppearance{}, e, 9);
  BodyTracker tracker(cal, o);
  tracker.set_background(render_background(cal, BodyAppearance{}, e));
  double se = 0;
  int n = 0;
  for (int f = 0; f < frames; ++f) {
    const double t = f / 60.0;
    const TrackedFrame out = tracker.track(r.render(s.backbone(t), t), f, t);
    if (!out.valid) continue;
    const std::vector<double> truth = s.curvature(t, o.points);
    double peak = 0;
    for (double k : truth) peak = std::max(peak, std::abs(k));
    for (int i = o.points / 20; i < o.points - o.points / 20; ++i) {
      se += std::pow((out.curvature[static_cast<std::size_t>(i)] - truth[i]) / peak, 2);
      ++n;
    }
  }
  return n > 0 ? std::sqrt(se / n) : 1e9;
}

// Every artefact but the glare and the pole, at the benchmark's strengths.
SceneEffects all_but_glare_and_pole() {
  SceneEffects e;
  e.tank.caustics = 25;
  e.tank.uneven_lighting = 20;
  e.tank.bubbles = 12;
  e.tank.tether = true;
  e.tank.contrast = 0.6;
  e.tank.motion_blur = 0.5;
  e.noise_sigma = 7;
  return e;
}

// A midline made ragged by edge noise (caustics, a lower contrast, camera noise, blur) has its
// curvature smoothed more, in proportion to its residual: nearer the true wave than at the
// clean frames' smoothing, by a tenth at least; a clean midline loses at most 5 % of its accuracy
// (on this camera it is a little over 0.3 px, so it too is smoothed a little more).
TEST(TrackerUnder, ANoisyMidlineHasItsCurvatureSmoothedMore) {
  const SceneEffects noisy = all_but_glare_and_pole();
  TrackerOptions fixed;
  fixed.clean_residual_px = 0;
  const int frames = kFrames / 3;
  const double adaptive = curvature_error(noisy, frames, TrackerOptions{}),
               set = curvature_error(noisy, frames, fixed);
  EXPECT_LT(adaptive, 0.9 * set) << adaptive << " against " << set;
  const double clean_adaptive = curvature_error(SceneEffects{}, frames, TrackerOptions{}),
               clean_set = curvature_error(SceneEffects{}, frames, fixed);
  EXPECT_LT(clean_adaptive, 1.05 * clean_set) << clean_adaptive << " against " << clean_set;
  std::printf("curvature RMS (of peak): noisy %.4f (set smoothing %.4f), clean %.4f (%.4f)\n",
              adaptive, set, clean_adaptive, clean_set);
}

// The tracking benchmark's camera (`bench_track`: a slight tilt, barrel distortion, 640x480 over
// 0.64 m) and its swimmer circling the tank's centre.
CameraCalibration benchmark_camera() {
  LensModel lens;
  lens.distortion = {-0.12, 0.04, 0.0005, -0.0003, 0.0};
  lens.keystone = 0.04;
  return lens_camera(640, 480, 1000, lens);
}

SyntheticSwimmer benchmark_swimmer() {
  SyntheticSwimmer s;
  s.speed = 0.03;
  s.turn_rate = 0.2;
  s.start = {{0.0, -0.15}, 0.0};
  return s;
}

// A pole (1 cm, the background's colour) across the tail near its tip hides a gap and leaves the
// tip beyond it as a separate piece: the silhouette ends short, and the midline's zigzag along
// the cut made up the lost length, so that two frames of the tracking benchmark (`bench_track
// --artefacts`, the pole's row: its swimmer, camera and pole, frames 2229 to 2236, where the tail
// passes the pole) were valid with the tail 29 and 31 mm from the truth. Now such a frame says
// its end is hidden; any valid one lies on the body.
TEST(TrackerUnder, APoleHidingTheTailTipLeavesNoShortValidBackbone) {
  const CameraCalibration cal = benchmark_camera();
  const SyntheticSwimmer s = benchmark_swimmer();
  SceneEffects e;
  e.occluders = {cv::Rect2d(0.12, -0.25, 0.01, 0.2)};
  TrackerOptions o;
  o.body_length = s.length;
  BodyTracker tracker(cal, o);
  tracker.set_background(render_background(cal, BodyAppearance{}, e));
  FrameRenderer r(cal, BodyAppearance{}, e, 1);
  int hidden = 0;
  for (int f = 2229; f <= 2236; ++f) {
    const double t = f / 60.0;
    const auto truth = s.backbone(t);
    const TrackedFrame out = tracker.track(r.render(truth, t), f, t);
    if (!out.valid) {
      hidden += out.detail.find("end hidden") != std::string::npos;
      continue;
    }
    const auto tb = resample_by_arclength(truth, static_cast<int>(out.backbone.size()));
    double off = 0;
    for (std::size_t i = 0; i < tb.size(); ++i)
      off = std::max(off, cv::norm(out.backbone[i] - tb[i]));
    EXPECT_LE(off, 0.024) << "frame " << f
                          << ": valid, further from the truth than the body is wide";
  }
  EXPECT_GE(hidden, 2) << "the frames with the tip beyond the pole";
}

// A pale tail tip lost where a tether crosses the body, and the tether's stub beyond the crossing
// left short by the caustics (the benchmark's frame 1484 with everything on but the pole): the
// stub is too short to have an axis of its own, and it once passed as the tip, making up the
// lost length with the backbone's end in it (6 mm off the body's axis here; the backbone 28 mm
// off the truth in frame 1484). It leaves the body's end at 60 degrees: not the tip.
TEST(TrackerUnder, AShortTetherStubWhereTheTipIsLostIsNotTheTip) {
  const CameraCalibration cal = lens_camera(640, 480, 1000, LensModel{});
  SyntheticSwimmer s;
  s.amplitude = 0;  // straight along x, the tail at x = -0.15
  s.speed = 0;
  SceneEffects e;
  TrackerOptions o;
  o.body_length = s.length;
  BodyTracker tracker(cal, o);
  const auto truth = s.backbone(0);
  ASSERT_LT(truth.front().x, -0.149);
  FrameRenderer whole(cal, BodyAppearance{}, e, 1);
  tracker.set_background(render_background(cal, BodyAppearance{}, e));
  ASSERT_TRUE(tracker.track(whole.render(truth, 0), 0, 0).valid);
  // The last 16 mm of the tail hidden; the stub, 13 mm and 3 px wide, from the new end.
  e.occluders = {cv::Rect2d(-0.16, -0.02, 0.026, 0.04)};
  tracker.set_background(render_background(cal, BodyAppearance{}, e));
  FrameRenderer cut(cal, BodyAppearance{}, e, 2);
  const cv::Point2d end(-0.134, 0.0), tip = end + cv::Point2d(-0.5, 0.866) * 0.013;
  const auto px = cal.tank_to_pixels({end, tip});
  for (int f = 1; f <= 5; ++f) {
    cv::Mat img = cut.render(truth, f / 60.0);
    cv::line(img, px[0], px[1], cv::Scalar(60), 3);
    const TrackedFrame out = tracker.track(img, f, f / 60.0);
    if (!out.valid) continue;
    EXPECT_LT(std::abs(out.backbone.front().y), 0.004)
        << "frame " << f << ": valid with the tail's end in the tether's stub";
  }
}

// A marker-sized bright spot beside the tail (a bubble, a reflection) never decides the head.
TEST(TrackerUnder, ASpotBesideTheTailIsNotTheMarker) {
  const CameraCalibration cal = test::distorted_camera();
  const SyntheticSwimmer s = circling();
  SceneEffects e;
  BodyTracker tracker(cal, TrackerOptions{});
  tracker.set_background(render_background(cal, BodyAppearance{}, e));
  ASSERT_TRUE(tracker.track(frame(e, 0, s.backbone(0)), 0, 0).valid);
  const auto body = s.backbone(1.0 / 60);
  const cv::Point2d d = body[4] - body[0];
  e.bright_spots = {body[2] + cv::Point2d(-d.y, d.x) * (0.014 / cv::norm(d))};
  e.bright_spot_radius = 0.005;
  e.show_marker = false;
  const TrackedFrame out = tracker.track(frame(e, 1.0 / 60, body), 1, 1.0 / 60);
  ASSERT_TRUE(out.valid) << describe(out.failure) << " " << out.detail;
  EXPECT_FALSE(out.head_from_marker);
  EXPECT_LT(cv::norm(out.backbone.back() - body.back()), 0.01);
}

// A straight, still body along x (the head at x = +0.15) on a clean camera: one clear frame,
// then one of the scene `then` (its background frame rendered anew, as for an object placed in
// the tank), tracked by one tracker.
TrackedFrame after_a_clear_frame(const SceneEffects& then) {
  const CameraCalibration cal = lens_camera(640, 480, 1000, LensModel{});
  SyntheticSwimmer s;
  s.amplitude = 0;
  s.speed = 0;
  TrackerOptions o;
  o.body_length = s.length;
  const auto truth = s.backbone(0);
  BodyTracker tracker(cal, o);
  const SceneEffects clear;
  tracker.set_background(render_background(cal, BodyAppearance{}, clear));
  EXPECT_TRUE(
      tracker.track(FrameRenderer(cal, BodyAppearance{}, clear, 1).render(truth, 0), 0, 0).valid);
  tracker.set_background(render_background(cal, BodyAppearance{}, then));
  FrameRenderer r(cal, BodyAppearance{}, then, 2);
  return tracker.track(r.render(truth, 1.0 / 60), 1, 1.0 / 60);
}

// Glare over the head hides the marker and can hide the head's tip: the body then measures a
// few percent short, within the length tolerance, and with the head taken from the last frame
// its backbone slid along the body (the benchmark's frame 38 with everything on but the pole,
// estimated background: 3.9 % short, a point 24.4 mm from the truth). Without the marker a body
// that short is refused; a whole one stays valid.
TEST(TrackerUnder, AShortBodyWithNoMarkerSeenIsNotTakenWhole) {
  SceneEffects e;
  e.show_marker = false;
  const TrackedFrame whole = after_a_clear_frame(e);
  ASSERT_TRUE(whole.valid) << describe(whole.failure) << " " << whole.detail;
  EXPECT_FALSE(whole.head_from_marker);
  EXPECT_GT(whole.backbone.back().x, 0.144);
  e.occluders = {cv::Rect2d(0.14, -0.03, 0.04, 0.06)};  // the head's last 10 mm
  const TrackedFrame cut = after_a_clear_frame(e);
  EXPECT_FALSE(cut.valid) << "valid, " << cut.length << " m long";
  EXPECT_EQ(cut.failure, TrackFailure::kLength) << cut.detail;
}

// A glare that saturates the water round the head can wash the marker out; with the head taken
// from the last frame, a tether's stub or a pale tip could stand in for its end unseen (the
// test's own all-at-once scene, frame 23 before this rule: valid, 1.6 % long, 26 mm off). Such a
// frame says its head is unknown. The same glare over the middle of the body leaves it valid.
TEST(TrackerUnder, NoMarkerAndTheHeadInSaturatedLightIsNotTrusted) {
  SceneEffects e;
  e.tank.glare = {Glare{{0.0, 0.0}, {0.0, 0.0}, 5.0, 0.03, 90}};  // still, 3 cm
  const TrackedFrame middle = after_a_clear_frame(e);
  ASSERT_TRUE(middle.valid) << describe(middle.failure) << " " << middle.detail;
  EXPECT_TRUE(middle.head_from_marker);
  e.tank.glare[0].centre = {0.15, 0.0};
  e.show_marker = false;  // washed out at the head (this glare leaves a rim of it)
  const TrackedFrame head = after_a_clear_frame(e);
  EXPECT_FALSE(head.valid) << "valid with the head in the glare";
  EXPECT_EQ(head.failure, TrackFailure::kHeadUnknown) << head.detail;
}

// A glare patch over the middle of the body at a lower contrast: the body under it is still 50
// grey levels darker than the water beside it, but the background the tracker took there (a
// closing, which bridges the body only at the level of the dimmer of its two sides) was the
// dimmer side's, and the body came out 40 % short: "length off". The light on the floor beside
// the body, carried across it, keeps it whole. Also with the patch's edge along the body and
// caustics on top (34 % short before).
TEST(TrackerUnder, AGlareOverTheBodyAtALowerContrastDoesNotCutIt) {
  SceneEffects e;
  e.tank.contrast = 0.6;
  e.tank.glare = {Glare{{-0.05, 0.0}, {0.0, 0.0}, 5.0, 0.03, 90}};  // still, 3 cm
  const TrackedFrame over = after_a_clear_frame(e);
  ASSERT_TRUE(over.valid) << describe(over.failure) << " " << over.detail;
  EXPECT_NEAR(over.length, 0.3, 0.01);
  e.tank.caustics = 25;
  e.tank.glare[0].centre = {-0.05, 0.025};
  const TrackedFrame edge = after_a_clear_frame(e);
  ASSERT_TRUE(edge.valid) << describe(edge.failure) << " " << edge.detail;
  EXPECT_NEAR(edge.length, 0.3, 0.01);
}

// The tracking benchmark's swimmer and camera in scene `e` (by default everything on but the
// glare and the pole: `bench_track --artefacts`, the last row), tracked from frame `first` to
// `last`: how many frames are valid; every valid one must have its head at the head and lie on
// the body (within `max_off` metres of the truth everywhere: by default the body's width).
int valid_frames_of_the_benchmark(int first, int last,
                                  const SceneEffects& e = all_but_glare_and_pole(),
                                  double max_off = 0.024, unsigned seed = 1) {
  const CameraCalibration cal = benchmark_camera();
  const SyntheticSwimmer s = benchmark_swimmer();
  TrackerOptions o;
  o.body_length = s.length;
  BodyTracker tracker(cal, o);
  tracker.set_background(render_background(cal, BodyAppearance{}, e));
  FrameRenderer r(cal, BodyAppearance{}, e, seed);
  r.skip(first);  // the camera's noise as the benchmark drew it
  int valid = 0;
  for (int f = first; f <= last; ++f) {
    const double t = f / 60.0;
    const auto truth = s.backbone(t);
    const TrackedFrame out = tracker.track(r.render(truth, t), f, t);
    if (!out.valid) continue;
    ++valid;
    const auto tb = resample_by_arclength(truth, static_cast<int>(out.backbone.size()));
    EXPECT_LT(cv::norm(out.backbone.back() - tb.back()), cv::norm(out.backbone.back() - tb.front()))
        << "frame " << f << ": valid with head and tail swapped";
    double off = 0;
    for (std::size_t i = 0; i < tb.size(); ++i)
      off = std::max(off, cv::norm(out.backbone[i] - tb[i]));
    EXPECT_LE(off, max_off) << "frame " << f << ": valid, " << 1000 * off
                            << " mm from the truth at worst";
  }
  return valid;
}

// Everything on but the pole, with the benchmark's glare.
SceneEffects the_benchmark_with_glare() {
  SceneEffects e = all_but_glare_and_pole();
  e.tank.glare = {Glare{{0.0, -0.12}, {0.2, 0.05}, 5.0, 0.05, 90}};
  return e;
}

// The tether leaves the head beside the marker along the body's axis while the head's tip bends
// away, and the caustics break it a few centimetres on: its stub passes for the tip, and the
// midline ends in it ("the marker 28 mm from the head end", frames 724 to 726). Where the marker
// says the end runs on too far, the tip piece there is taken away and the frame tried again: valid
// on the body.
TEST(TrackerUnder, ATetherStubPastTheMarkerIsTakenAway) {
  EXPECT_GE(valid_frames_of_the_benchmark(720, 727), 7) << "of 8 (5 before)";
}

// A bubble on the body beside the marker, both within a fifth of the body of the head's end: the
// bubble once stood for the marker when it came second ("the marker 57 mm from the head end"),
// and the frame was lost. Of two, the marker is the one at its offset from the end.
TEST(TrackerUnder, ABubbleOnTheBodyNearTheMarkerIsNotTakenForIt) {
  EXPECT_GE(valid_frames_of_the_benchmark(498, 502), 3) << "of 5 (1 before)";
}

// A broken stretch of the tether near an end, a line thinner than the tether cut on average,
// once made the frame say "a dark piece past an end of the body" where a bit of it survived the
// erosion beside the marker. Those frames stay valid now, and the pole's hidden tip (the test
// above) is still refused.
TEST(TrackerUnder, ABrokenTetherNearAnEndIsNotAHiddenEnd) {
  EXPECT_GE(valid_frames_of_the_benchmark(2300, 2309), 7) << "of 10 (4 before)";
}

// A glare that saturates the picture over the head washes the marker out, and where the marker
// spans the head it cuts the tip off: the benchmark's frames 17 to 36 with everything on but
// the pole were all invalid ("a dark piece past an end", then "no marker seen and the head's end
// in saturated light"). Where continuity says the head is, a gap of saturated light no wider
// than the marker between the end and a tip-sized piece is taken for the marker: the frames
// after the clear ones (10 to 16) are valid where the tip can be joined, and on the body.
TEST(TrackerUnder, AMarkerWashedOutInTheGlareIsBridged) {
  EXPECT_GE(valid_frames_of_the_benchmark(10, 36, the_benchmark_with_glare()), 15)
      << "of 27 (7 before, all before 17)";
}

// Where the glare's rim lies over the head, the marker keeps its light but loses its contrast
// against the raised water: a speck of it still stands out, too small to be taken for the
// marker, and its light falls short of the sensor's top. Each of those once stopped the bridge
// to the tip beyond it ("a dark piece past an end").
TEST(TrackerUnder, AMarkerDimmedByTheGlaresRimIsBridged) {
  EXPECT_GE(valid_frames_of_the_benchmark(1425, 1436, the_benchmark_with_glare()), 6)
      << "of 12 (3 before)";
}

// A glare across the body's middle lowers its contrast there below the body's threshold: the
// silhouette falls apart in two, still darker than the water between them. Once "a dark piece
// past an end" (the other half beside the one followed), or "2 body-sized regions".
TEST(TrackerUnder, ABodyCutInTwoByTheGlareIsJoined) {
  const SceneEffects e = the_benchmark_with_glare();
  EXPECT_GE(valid_frames_of_the_benchmark(388, 401, e), 7) << "of 14 (2 before)";
  EXPECT_GE(valid_frames_of_the_benchmark(2183, 2190, e), 7) << "of 8 (4 before)";
}

// Where an end's tip is lost and a tether's stub (with a bubble on it, joined as marker-like)
// stands in its place, the midline can run up the stub while the body's real end hangs off its
// side. The length passes, a bubble at the stub can pass for the marker, and the frame was valid
// 72 mm off the body (seed 3, frame 2736); elsewhere the midline cut across the silhouette
// ("midline points off the silhouette"). A silhouette part more than a body width off the
// midline now makes the frame invalid, and it is tried once more without the tip piece at the
// nearer end. Every valid frame here lies within half the body's width of the truth.
TEST(TrackerUnder, AMidlineThatMissesPartOfTheBodyIsRefused) {
  const SceneEffects e = the_benchmark_with_glare();
  const double half_width = 0.012;
  EXPECT_GE(valid_frames_of_the_benchmark(2690, 2740, e, half_width, 3), 45) << "of 51";
  EXPECT_GE(valid_frames_of_the_benchmark(1200, 1240, e, half_width), 40) << "of 41 (38 before)";
  EXPECT_GE(valid_frames_of_the_benchmark(2100, 2135, e, half_width), 29) << "of 36 (27 before)";
}

// A tether that crosses the body just short of a faint tail tip widens the body's end where it
// crosses: the body's axis measured on the silhouette there points up the tether, so the
// tether's stub above the crossing passed for the tip (and the tip itself did not), and the frame
// was valid with the tail's end 25 mm off the body (seed 3, frame 1341). The tip's direction is
// now checked against the midline a body width or two further in, clear of the crossing; there
// the stub turns 50 degrees off it, and the frame is tried once more without it.
TEST(TrackerUnder, ATetherStubCrossingTheTailTipIsNotTheTip) {
  EXPECT_GE(valid_frames_of_the_benchmark(1325, 1345, the_benchmark_with_glare(), 0.024, 3), 17)
      << "of 21 (18 now)";
}

// Not where the end lies in saturated light: the midline crosses the washed-out marker's bridged
// gap there, whose straight fill bends it by 27 to 50 degrees, and the head's real tip beyond it
// would turn "off the body's line" (the glare alone, frames 31 to 35, 1476 and 1477, 1649 and
// 1650 were invalid so while the rule applied there).
TEST(TrackerUnder, ATipBeyondABridgedMarkerIsNotTakenForAStub) {
  SceneEffects glare;
  glare.tank.glare = {Glare{{0.0, -0.12}, {0.2, 0.05}, 5.0, 0.05, 90}};
  const int a = valid_frames_of_the_benchmark(1640, 1655, glare);
  const int b = valid_frames_of_the_benchmark(1470, 1478, glare);
  EXPECT_GE(a, 15) << "of 16";
  EXPECT_GE(b, 8) << "of 9";
}

// The marker stands a known distance from the head's end, so where the silhouette stops short of
// it the end is hidden: a glare that saturates the water over the head's last centimetres, with
// the marker still seen, once made the frame "the marker N mm from the head end". Over light
// that could hide the body the midline is carried on to where the marker puts the end; where
// the head is cut off over open floor (an object of the floor's colour across it) it is not,
// and the frame stays invalid.
TEST(TrackerUnder, AHeadTipHiddenInTheGlareIsCarriedOnFromTheMarker) {
  SceneEffects e;
  // Still, beyond the head, bright enough to saturate its last 10 mm (not the marker).
  e.tank.glare = {Glare{{0.17, 0.0}, {0.0, 0.0}, 5.0, 0.03, 250}};
  const TrackedFrame glare = after_a_clear_frame(e);
  ASSERT_TRUE(glare.valid) << describe(glare.failure) << " " << glare.detail;
  EXPECT_TRUE(glare.head_from_marker);
  EXPECT_NEAR(glare.backbone.back().x, 0.15, 0.004);
  EXPECT_NEAR(glare.backbone.back().y, 0.0, 0.002);
  EXPECT_NEAR(glare.length, 0.3, 0.006);
  SceneEffects floor;
  floor.occluders = {cv::Rect2d(0.14, -0.03, 0.04, 0.06)};  // the head's last 10 mm
  const TrackedFrame cut = after_a_clear_frame(floor);
  EXPECT_FALSE(cut.valid) << "valid, " << cut.length << " m long, head at "
                          << cut.backbone.back().x;
  EXPECT_NE(cut.detail.find("the marker"), std::string::npos) << cut.detail;
}

// The same in the tracking benchmark (seed 3, everything on but the pole): the head's pale tip
// in the glare's bright rim (frames 100 to 105) or at a low contrast where the tether leaves it
// (788 to 792) was lost, and the marker said so. Those frames are valid now, on the body (frame
// 99, valid before with its head end 18 mm off in the tether, is refused by the run-back rule).
TEST(TrackerUnder, AHeadTipLostAtTheGlaresRimOrTheTetherIsCarriedOn) {
  const SceneEffects e = the_benchmark_with_glare();
  EXPECT_GE(valid_frames_of_the_benchmark(98, 106, e, 0.024, 3), 5) << "of 9 (4 before)";
  EXPECT_GE(valid_frames_of_the_benchmark(786, 793, e, 0.024, 3), 7) << "of 8 (4 before)";
}

// A tether that leaves the body a few millimetres short of an end (at the head where the glare
// washes the marker out, or where it crosses the tail) can take the end's place: the midline
// runs into its stub and hooks back, inside the length tolerance and, at the tips, outside the
// smoothed curvature the bend check reads. Seed 5's frame 1412 was valid 25 mm off the body
// so, seed 2's frame 2524 14 mm off. A backbone whose end runs back on itself is refused.
TEST(TrackerUnder, ABackboneThatHooksBackAtAnEndIsRefused) {
  const SceneEffects e = the_benchmark_with_glare();
  EXPECT_GE(valid_frames_of_the_benchmark(1405, 1415, e, 0.024, 5), 10) << "of 11";
  EXPECT_GE(valid_frames_of_the_benchmark(2518, 2528, e, 0.012, 2), 9) << "of 11";
}

}  // namespace
}  // namespace swimbench::vision
