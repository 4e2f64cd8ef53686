// Planar-curve geometry against closed forms: arcs of known radius, straight lines, round trips.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "swimbench/vision/body_curve.hpp"
#include "swimbench/vision/cycle_analysis.hpp"
#include "swimbench/vision/synthetic_swimmer.hpp"

namespace swimbench::vision {
namespace {

std::vector<cv::Point2d> arc(double radius, double angle, int n) {
  std::vector<cv::Point2d> p;
  for (int i = 0; i < n; ++i) {
    const double a = angle * i / (n - 1) - M_PI / 2;
    p.emplace_back(radius * std::cos(a), radius + radius * std::sin(a));
  }
  return p;
}

TEST(BodyCurve, CurvatureOfAnArcIsOneOverItsRadius) {
  const auto p = resample_by_arclength(arc(0.05, 2.0, 400), 50);
  const auto k = signed_curvature(p, 1.5);
  for (double v : k) EXPECT_NEAR(v, 20.0, 0.02);  // turning left: positive
  std::vector<cv::Point2d> mirrored = p;
  for (auto& q : mirrored) q.y = -q.y;
  for (double v : signed_curvature(mirrored, 1.5)) EXPECT_NEAR(v, -20.0, 0.02);
  EXPECT_NEAR(curve_length(p), 0.1, 1e-4);
}

TEST(BodyCurve, ResamplingIsEvenInArclength) {
  std::vector<cv::Point2d> uneven = {{0, 0}, {0.01, 0}, {0.1, 0}, {0.1, 0.05}};
  const auto p = resample_by_arclength(uneven, 16);
  ASSERT_EQ(p.size(), 16U);
  for (std::size_t i = 1; i < p.size(); ++i) EXPECT_NEAR(cv::norm(p[i] - p[i - 1]), 0.01, 1e-12);
  EXPECT_EQ(p.front(), uneven.front());
  EXPECT_NEAR(cv::norm(p.back() - uneven.back()), 0.0, 1e-12);
}

TEST(BodyCurve, BackboneFromCurvatureHasTheAskedFrameLengthAndCurvature) {
  std::vector<double> kappa(201, 10.0);  // an arc of radius 0.1 m
  const BodyFrame want{{0.2, -0.1}, 0.7};
  const auto p = backbone_from_curvature(kappa, 0.3, want);
  EXPECT_NEAR(curve_length(p), 0.3, 1e-9);
  const BodyFrame got = body_frame(p);
  EXPECT_NEAR(got.centre.x, 0.2, 1e-12);
  EXPECT_NEAR(got.centre.y, -0.1, 1e-12);
  EXPECT_NEAR(got.heading, 0.7, 1e-9);
  // Chord of an arc: 2 R sin(L / 2R).
  EXPECT_NEAR(cv::norm(p.back() - p.front()), 2 * 0.1 * std::sin(1.5), 1e-5);
}

// Frames 0..last at 60 fps of a swimmer on a circle (0.04 m/s, turning 0.3 rad/s), all valid.
std::vector<TrackedFrame> circling_frames(int last) {
  SyntheticSwimmer s;
  s.speed = 0.04;
  s.turn_rate = 0.3;
  std::vector<TrackedFrame> frames;
  for (int f = 0; f <= last; ++f) {
    TrackedFrame tf;
    tf.valid = true;
    tf.t = f / 60.0;
    tf.body = s.frame(tf.t);
    frames.push_back(tf);
  }
  return frames;
}

TEST(CycleAnalysis, DisplacementPerCycleOfAPrescribedSwimmer) {
  SyntheticSwimmer s;
  s.speed = 0.04;
  s.turn_rate = 0.3;
  std::vector<TrackedFrame> frames;
  for (int f = 0; f <= 300; ++f) {
    TrackedFrame tf;
    tf.valid = f % 7 != 3;  // some frames lost: interpolation bridges them
    tf.t = f / 60.0;
    tf.body = s.frame(tf.t);
    frames.push_back(tf);
  }
  const CycleDisplacement d = displacement_per_cycle(frames, 1.0, 0.0, 2.5 / 60);
  ASSERT_TRUE(d.valid) << d.reason;
  EXPECT_EQ(d.cycles, 5);
  // On a circle of radius R = v / w, one period turns w T: chord 2 R sin(wT/2) at half that angle.
  const double r = 0.04 / 0.3, a = 0.3;
  EXPECT_NEAR(d.theta, a, 1e-9);
  EXPECT_NEAR(d.x, r * std::sin(a), 1e-6);
  EXPECT_NEAR(d.y, r * (1 - std::cos(a)), 1e-6);
  const CycleDisplacement none = displacement_per_cycle({}, 1.0, 0.0, 0.1);
  EXPECT_FALSE(none.valid);
  EXPECT_FALSE(none.reason.empty());
}

TEST(CycleAnalysis, EachCycleOnItsOwnIsTheChordAndAGapSpoilsOnlyItsCycle) {
  std::vector<TrackedFrame> frames = circling_frames(5 * 60 + 6);
  // 0.2 s missing about the third cycle's end, the fourth's start: neither has a start (within
  // its first tenth) with both poses. A gap within a cycle would not matter, only its ends do.
  frames.erase(std::remove_if(frames.begin(), frames.end(),
                              [](const TrackedFrame& f) { return f.t >= 2.95 && f.t <= 3.15; }),
               frames.end());
  std::swap(frames[10], frames[200]);  // the order of the frames does not matter
  const double r = 0.04 / 0.3, a = 0.3;
  const auto each = displacement_of_each_cycle(frames, 1.0, 0.0, 2.5 / 60);
  ASSERT_EQ(each.size(), 5U);  // the frames end 0.1 s into a sixth cycle
  for (std::size_t k = 0; k < each.size(); ++k) {
    if (k == 2 || k == 3) {
      EXPECT_FALSE(each[k].valid);
      EXPECT_FALSE(each[k].reason.empty());
      continue;
    }
    ASSERT_TRUE(each[k].valid) << k << ": " << each[k].reason;
    EXPECT_NEAR(each[k].x, r * std::sin(a), 1e-6) << k;  // every cycle is the same chord
    EXPECT_NEAR(each[k].y, r * (1 - std::cos(a)), 1e-6) << k;
    EXPECT_NEAR(each[k].theta, a, 1e-9) << k;
  }
  EXPECT_EQ(displacement_of_each_cycle(frames, 1.0, 0.0, 2.5 / 60, 2).size(), 2U);
  EXPECT_TRUE(displacement_of_each_cycle({}, 1.0, 0.0, 0.1).empty());
}

TEST(CycleAnalysis, AveragingOverStartPhasesDilutesOneMisTrackedFrame) {
  std::vector<TrackedFrame> frames = circling_frames(3 * 60 + 6);
  const double r = 0.04 / 0.3, a = 0.3, x = r * std::sin(a);
  const CycleDisplacement clean = displacement_per_cycle_over_phases(frames, 1.0, 0.0, 2.5 / 60);
  ASSERT_TRUE(clean.valid) << clean.reason;
  EXPECT_EQ(clean.cycles, 3);
  EXPECT_NEAR(clean.x, x, 1e-6);  // a uniform swimmer: every start phase gives the same
  EXPECT_NEAR(clean.theta, a, 1e-9);
  // One frame 5 mm off, at the last cycle boundary of the first start (an interior boundary's
  // error would cancel between the two cycles it ends and starts).
  frames[180].body.centre.x += 0.005;
  const CycleDisplacement one = displacement_per_cycle(frames, 1.0, 0.0, 2.5 / 60);
  const CycleDisplacement all = displacement_per_cycle_over_phases(frames, 1.0, 0.0, 2.5 / 60);
  ASSERT_TRUE(all.valid);
  EXPECT_GT(std::abs(one.x - x), 1e-3);  // a boundary frame's error, over three cycles
  EXPECT_LT(std::abs(all.x - x), 0.05 * std::abs(one.x - x));
  EXPECT_FALSE(displacement_per_cycle_over_phases({}, 1.0, 0.0, 0.1).valid);
}

TEST(CycleAnalysis, PhaseAveragedCurvatureRecoversTheTravellingWave) {
  SyntheticSwimmer s;
  s.samples = 21;
  std::vector<TrackedFrame> frames;
  for (int f = 0; f < 600; ++f) {
    TrackedFrame tf;
    tf.valid = true;
    tf.t = (f + 0.5) / 60.0;  // off the bin edges
    tf.curvature = s.curvature(tf.t);
    frames.push_back(tf);
  }
  const MeasuredCurvatureField field = phase_averaged_curvature(frames, 1.0, 0.0, 10);
  ASSERT_EQ(field.s_points, 21);
  for (int b = 0; b < 10; ++b) {
    EXPECT_EQ(field.frames[b], 60);
    // Bin b holds the frames at phases (6b + j + 0.5)/60, j = 0..5, of every cycle: the mean of
    // A cos(2 pi (s - phase)) over them is A cos(2 pi (s - (6b + 3)/60)) sin(pi/10) / (6
    // sin(pi/60)).
    const double s7 = 7.0 / 20.0;
    const double expect = s.amplitude * std::cos(2 * M_PI * (s7 - (6 * b + 3) / 60.0)) *
                          std::sin(M_PI / 10) / (6 * std::sin(M_PI / 60));
    EXPECT_NEAR(field.at(b, 7), expect, 1e-9);
  }
}

}  // namespace
}  // namespace swimbench::vision
