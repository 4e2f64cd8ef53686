// The tracker on rendered frames with known truth: accuracy through perspective and lens
// distortion, and every failure case the tank produces, each flagged with its reason.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <filesystem>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "swimbench/vision/body_tracker.hpp"
#include "swimbench/vision/frame_renderer.hpp"
#include "swimbench/vision/frame_source.hpp"
#include "swimbench/vision/synthetic_swimmer.hpp"
#include "test_camera.hpp"

namespace swimbench::vision {
namespace {

CameraCalibration camera() {
  return test::distorted_camera();
}

struct Scene {
  CameraCalibration cal = camera();
  SyntheticSwimmer swimmer;
  BodyAppearance body;
  SceneEffects effects;
  TrackerOptions options;
  std::mt19937 rng{3};
  BodyTracker tracker{cal, options};
  Scene() {
    swimmer.start = {{0.0, 0.0}, 0.4};
    tracker.set_background(render_background(cal, body, effects));
  }
  TrackedFrame frame(double t, long index = 0) {
    return tracker.track(render_frame(cal, swimmer.backbone(t), body, effects, rng), index, t);
  }
};

TEST(BodyTracker, FollowsASwimmingBodyThroughALensAndPerspective) {
  Scene s;
  double worst_centre = 0, worst_kappa = 0;
  for (int f = 0; f < 60; ++f) {
    const double t = f / 60.0;
    const TrackedFrame out = s.frame(t, f);
    ASSERT_TRUE(out.valid) << f << ": " << describe(out.failure) << " " << out.detail;
    const auto truth = resample_by_arclength(s.swimmer.backbone(t), 50);
    const auto tk = s.swimmer.curvature(t, 50);
    const BodyFrame g = body_frame(truth);
    worst_centre = std::max(worst_centre, cv::norm(g.centre - out.body.centre) / 0.3);
    EXPECT_NEAR(out.body.heading, g.heading, 0.03);
    EXPECT_LT(cv::norm(out.backbone.back() - truth.back()), 0.01) << "head end, frame " << f;
    double se = 0;
    for (int i = 3; i <= 46; ++i) se += std::pow(out.curvature[i] - tk[i], 2);
    worst_kappa = std::max(worst_kappa, std::sqrt(se / 44) / 21.7);
    EXPECT_NEAR(out.length, 0.3, 0.015);
  }
  EXPECT_LT(worst_centre, 0.004);  // 0.4 % of L in the worst of 60 frames
  EXPECT_LT(worst_kappa, 0.10);    // 10 % of peak in the worst frame (medians: bench_track)
}

// A coarse camera (400 px/m: the body 10 px wide, as the high-Re plant's camera sees it) and a
// gait that bends the tapered tail hard. The tether-cutting opening takes a longer piece of each
// tip there, and the tail's tip turns with the body: both must come back as the body's own, or
// the curve is short (a regression that made 1 trial in 7 invalid at high Re).
TEST(BodyTracker, ACoarseCameraKeepsTheTipsOfABodyThatBendsHard) {
  const CameraCalibration cal = ideal_camera(640, 480, 400, {320, 240});
  SyntheticSwimmer swimmer;
  swimmer.amplitude = 8.0 / 0.3;  // 8 / L: more than the high-Re optimum's tail bends
  swimmer.waves = 0.8;
  swimmer.start = {{0.0, 0.0}, 0.4};
  const BodyAppearance body;
  const SceneEffects effects;
  std::mt19937 rng{5};
  BodyTracker tracker(cal, TrackerOptions{});
  tracker.set_background(render_background(cal, body, effects));
  int valid = 0;
  const int frames = 120;
  for (int f = 0; f < frames; ++f) {
    const double t = f / 60.0;
    const auto truth = resample_by_arclength(swimmer.backbone(t), 50);
    const TrackedFrame out = tracker.track(render_frame(cal, truth, body, effects, rng), f, t);
    if (!out.valid) {
      ADD_FAILURE() << "frame " << f << ": " << describe(out.failure) << " " << out.detail;
      continue;
    }
    ++valid;
    EXPECT_NEAR(out.length, 0.3, 0.015) << f;
    EXPECT_LT(cv::norm(out.backbone.back() - truth.back()), 0.01) << "head end, frame " << f;
    EXPECT_LT(cv::norm(out.backbone.front() - truth.front()), 0.015) << "tail end, frame " << f;
  }
  EXPECT_EQ(valid, frames);
}

TEST(BodyTracker, ReadsAVideoFileThroughTheFrameSource) {
  Scene s;
  namespace fs = std::filesystem;
  const fs::path video =
      fs::temp_directory_path() / ("sb-track-" + std::to_string(::getpid()) + ".avi");
  {
    cv::VideoWriter w(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 60,
                      cv::Size(640, 480), false);
    ASSERT_TRUE(w.isOpened());
    for (int f = 0; f < 20; ++f)
      w.write(render_frame(s.cal, s.swimmer.backbone(f / 60.0), s.body, s.effects, s.rng));
  }
  auto source = open_frame_source(video.string(), {}, 60);
  int frames = 0, valid = 0;
  while (auto f = source->next()) {
    const TrackedFrame out = s.tracker.track(f->image, f->index, f->t);
    ++frames;
    if (!out.valid) continue;
    ++valid;
    EXPECT_LT(cv::norm(out.body.centre -
                       body_frame(s.swimmer.backbone(static_cast<double>(f->index) / 60.0)).centre),
              0.003);
  }
  EXPECT_EQ(frames, 20);
  EXPECT_EQ(valid, 20);
  fs::remove(video);
  EXPECT_THROW(open_frame_source("/nonexistent/video.mp4", {}, 60), FrameSourceError);
}

TEST(BodyTracker, BrightBodyOnDarkBackgroundWithTheOtherPolarity) {
  Scene s;
  s.body.dark_body = false;
  s.body.body_level = 60;  // background level for a bright body: swapped in the renderer
  s.options.dark_body = false;
  BodyTracker tracker(s.cal, s.options);
  tracker.set_background(render_background(s.cal, s.body, s.effects));
  const auto img = render_frame(s.cal, s.swimmer.backbone(0.2), s.body, s.effects, s.rng);
  const TrackedFrame out = tracker.track(img, 0, 0.2);
  ASSERT_TRUE(out.valid) << describe(out.failure) << " " << out.detail;
  EXPECT_LT(cv::norm(out.body.centre - body_frame(s.swimmer.backbone(0.2)).centre), 0.002);
}

TEST(BodyTracker, WorksWithoutALearnedBackground) {
  Scene s;
  BodyTracker tracker(s.cal, s.options);  // background estimated in every frame
  const auto img = render_frame(s.cal, s.swimmer.backbone(0.5), s.body, s.effects, s.rng);
  const TrackedFrame out = tracker.track(img, 0, 0.5);
  ASSERT_TRUE(out.valid) << describe(out.failure) << " " << out.detail;
  EXPECT_LT(cv::norm(out.body.centre - body_frame(s.swimmer.backbone(0.5)).centre), 0.003);
}

TEST(BodyTracker, FrameWithoutTheBodyOrBrokenFramesAreInvalid) {
  Scene s;
  std::mt19937 rng(5);
  const cv::Mat empty_tank = render_frame(s.cal, {}, s.body, s.effects, rng);
  TrackedFrame out = s.tracker.track(empty_tank, 0, 0);
  EXPECT_FALSE(out.valid);
  EXPECT_EQ(out.failure, TrackFailure::kNoBody);
  out = s.tracker.track(cv::Mat(), 1, 0);
  EXPECT_EQ(out.failure, TrackFailure::kBadFrame);
  out = s.tracker.track(cv::Mat(100, 100, CV_8U, cv::Scalar(128)), 2, 0);
  EXPECT_EQ(out.failure, TrackFailure::kBadFrame);
  out = s.tracker.track(cv::Mat(480, 640, CV_32F, cv::Scalar(0.5)), 3, 0);
  EXPECT_EQ(out.failure, TrackFailure::kBadFrame);
  // A colour frame is fine.
  cv::Mat colour;
  cv::cvtColor(render_frame(s.cal, s.swimmer.backbone(0), s.body, s.effects, rng), colour,
               cv::COLOR_GRAY2BGR);
  EXPECT_TRUE(s.tracker.track(colour, 4, 0).valid);
}

TEST(BodyTracker, AReflectionIsNeverTheBody) {
  Scene s;
  const BodyFrame g = body_frame(s.swimmer.backbone(0.3));
  // One reflection close beside the body (not on it), one far away.
  s.effects.bright_spots = {
      g.centre + cv::Point2d(-std::sin(g.heading), std::cos(g.heading)) * 0.075, {0.2, -0.15}};
  s.effects.bright_spot_radius = 0.015;
  const TrackedFrame out = s.frame(0.3);
  ASSERT_TRUE(out.valid) << describe(out.failure) << " " << out.detail;
  EXPECT_LT(cv::norm(out.body.centre - g.centre), 0.002);
  // Only the reflection in view: no body.
  std::mt19937 rng(1);
  const TrackedFrame alone = s.tracker.track(render_frame(s.cal, {}, s.body, s.effects, rng), 1, 0);
  EXPECT_EQ(alone.failure, TrackFailure::kNoBody);
}

TEST(BodyTracker, PartialOcclusionIsFlaggedNotMeasured) {
  Scene s;
  const BodyFrame g = body_frame(s.swimmer.backbone(0.3));
  s.effects.occluders = {cv::Rect2d(g.centre.x - 0.03, g.centre.y - 0.2, 0.06, 0.4)};
  const TrackedFrame out = s.frame(0.3);
  EXPECT_FALSE(out.valid);
  EXPECT_TRUE(out.failure == TrackFailure::kNoBody || out.failure == TrackFailure::kLength ||
              out.failure == TrackFailure::kSeveralBodies)
      << describe(out.failure);
}

TEST(BodyTracker, CoiledBodyIsFlagged) {
  Scene s;
  s.swimmer.amplitude = 60;  // curls into a loop that touches itself
  const TrackedFrame out = s.frame(0.1);
  EXPECT_FALSE(out.valid);
  EXPECT_TRUE(out.failure == TrackFailure::kCoiled || out.failure == TrackFailure::kLength)
      << describe(out.failure) << " " << out.detail;
}

TEST(BodyTracker, TwoBodiesAreTwoCandidates) {
  Scene s;
  SyntheticSwimmer other = s.swimmer;
  other.start = {{-0.15, -0.15}, -1.0};
  s.effects.other_bodies = {other.backbone(0)};
  const TrackedFrame out = s.frame(0.0);
  EXPECT_EQ(out.failure, TrackFailure::kSeveralBodies) << describe(out.failure);
}

TEST(BodyTracker, MissingMarkerIsBridgedByContinuityButNotAtTheStart) {
  Scene s;
  s.effects.show_marker = false;
  EXPECT_EQ(s.frame(0.0).failure, TrackFailure::kHeadUnknown);
  s.effects.show_marker = true;
  ASSERT_TRUE(s.frame(0.0).valid);
  s.effects.show_marker = false;
  for (int f = 1; f <= 10; ++f) {
    const double t = f / 60.0;
    const TrackedFrame out = s.frame(t, f);
    ASSERT_TRUE(out.valid) << describe(out.failure);
    EXPECT_FALSE(out.head_from_marker);
    const auto truth = s.swimmer.backbone(t);
    EXPECT_LT(cv::norm(out.backbone.back() - truth.back()), 0.01) << "head kept, frame " << f;
  }
}

// A live tracker that fell behind, or started late, skips frames; the frames it does track must
// come out as they would from a tracker that saw them all, including across the robot being
// moved by hand (a jump larger than the search margin, so the window around the old position
// cuts the body). Checked with a learned background and with one estimated per frame.
TEST(BodyTracker, SkippedFramesDoNotChangeTheFramesTracked) {
  for (const bool learned : {true, false}) {
    Scene s;
    std::vector<cv::Mat> frames;
    for (int f = 0; f < 90; ++f) {
      auto backbone = s.swimmer.backbone(f / 60.0);
      if (f >= 45)
        for (auto& p : backbone) p += cv::Point2d(0.10, -0.04);
      frames.push_back(render_frame(s.cal, backbone, s.body, s.effects, s.rng));
    }
    BodyTracker all(s.cal, s.options), some(s.cal, s.options);
    if (learned) {
      all.set_background(render_background(s.cal, s.body, s.effects));
      some.set_background(render_background(s.cal, s.body, s.effects));
    }
    int compared = 0, valid = 0;
    for (int f = 0; f < 90; ++f) {
      const TrackedFrame a = all.track(frames[f], f, f / 60.0);
      if (f < 7 || f % 5 == 0 || f % 7 == 3 || f == 44) continue;
      const TrackedFrame b = some.track(frames[f], f, f / 60.0);
      ++compared;
      valid += a.valid;
      ASSERT_EQ(a.valid, b.valid) << "frame " << f << ": " << a.detail << " / " << b.detail;
      ASSERT_EQ(a.backbone, b.backbone) << "frame " << f;
      ASSERT_EQ(a.curvature, b.curvature) << "frame " << f;
    }
    EXPECT_GT(compared, 50);
    EXPECT_EQ(valid, compared) << "learned background: " << learned;
  }
}

TEST(BodyTracker, ASuddenHeadTailFlipIsFlagged) {
  Scene s;
  ASSERT_TRUE(s.frame(0.0).valid);
  // The marker now shows at the tail end (say a reflection on the tail, the real marker hidden).
  auto reversed = s.swimmer.backbone(1.0 / 60);
  std::reverse(reversed.begin(), reversed.end());
  const TrackedFrame out =
      s.tracker.track(render_frame(s.cal, reversed, s.body, s.effects, s.rng), 1, 1.0 / 60);
  EXPECT_FALSE(out.valid);
  EXPECT_EQ(out.failure, TrackFailure::kFlip);
}

TEST(BodyTracker, AMarkerThatKeepsDisagreeingWinsOnTheThirdFrame) {
  // The robot turned round by hand: the marker is now, and stays, at the old tail end.
  Scene s;
  ASSERT_TRUE(s.frame(0.0).valid);
  for (int f = 1; f <= 4; ++f) {
    auto reversed = s.swimmer.backbone(f / 60.0);
    std::reverse(reversed.begin(), reversed.end());
    const TrackedFrame out =
        s.tracker.track(render_frame(s.cal, reversed, s.body, s.effects, s.rng), f, f / 60.0);
    if (f < 3) {
      EXPECT_FALSE(out.valid) << "frame " << f;
      EXPECT_EQ(out.failure, TrackFailure::kFlip);
    } else {
      ASSERT_TRUE(out.valid) << "frame " << f << ": " << describe(out.failure);
      EXPECT_TRUE(out.head_from_marker);
      EXPECT_LT(cv::norm(out.backbone.back() - reversed.back()), 0.01) << "frame " << f;
    }
  }
}

}  // namespace
}  // namespace swimbench::vision
