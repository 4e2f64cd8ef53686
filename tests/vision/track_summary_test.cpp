// A track's measure against hand-derived numbers: a body on a circle swims a known chord per
// cycle, and a travelling wave sampled at the phase bins' centres has a known half range.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "swimbench/vision/synthetic_swimmer.hpp"
#include "swimbench/vision/track_summary.hpp"

namespace swimbench::vision {
namespace {

constexpr int kBins = 20, kPoints = 41;
constexpr double kAmplitude = 18.0;  // 1/m

// `cycles` periods of 1 s, one frame at each phase bin's centre: phase (b + 0.5) / kBins.
std::vector<TrackedFrame> circling_wave(int cycles) {
  SyntheticSwimmer s;
  s.speed = 0.04;
  s.turn_rate = 0.3;
  std::vector<TrackedFrame> frames;
  for (int f = 0; f < cycles * kBins + 1; ++f) {
    TrackedFrame tf;
    tf.frame = f;
    tf.valid = true;
    tf.t = (f + 0.5) / kBins;
    tf.body = s.frame(tf.t);
    for (int i = 0; i < kPoints; ++i) {
      const double u = static_cast<double>(i) / (kPoints - 1);
      tf.curvature.push_back(kAmplitude * std::cos(2 * M_PI * (u - tf.t)));
    }
    frames.push_back(tf);
  }
  return frames;
}

TEST(TrackSummary, ACirclingWaveGivesItsChordAndItsAmplitude) {
  TrackSummaryOptions o;
  o.period = 1.0;
  o.start = 0.0;
  o.phase_bins = kBins;
  const TrackSummary s = summarise_track(circling_wave(6), o);
  EXPECT_EQ(s.frames, 6 * kBins + 1);
  EXPECT_NEAR(s.frame_interval, 1.0 / kBins, 1e-12);
  ASSERT_TRUE(s.per_cycle.valid) << s.per_cycle.reason;
  // On a circle of radius R = v / w a period turns w T: the chord 2 R sin(wT / 2), seen from the
  // start's heading, is R sin(wT) ahead and R (1 - cos(wT)) to the left.
  const double r = 0.04 / 0.3, a = 0.3;
  EXPECT_NEAR(s.per_cycle.x, r * std::sin(a), 1e-6);
  EXPECT_NEAR(s.per_cycle.y, r * (1 - std::cos(a)), 1e-6);
  EXPECT_NEAR(s.per_cycle.theta, a, 1e-9);
  ASSERT_EQ(s.cycle_x.size(), 6U);
  for (double x : s.cycle_x) EXPECT_NEAR(x, r * std::sin(a), 1e-6);
  // At u = (2j + 1) / 40 a bin centre meets the crest and another the trough: the full A; at
  // u = j / 20 the nearest bin centres sit 1/40 of a wave off both: A cos(pi / 20).
  ASSERT_EQ(s.curvature_amplitude.size(), static_cast<std::size_t>(kPoints));
  for (int i = 0; i < kPoints; ++i) {
    const double expect = i % 2 == 1 ? kAmplitude : kAmplitude * std::cos(M_PI / kBins);
    EXPECT_NEAR(s.curvature_amplitude[static_cast<std::size_t>(i)], expect, 1e-9) << i;
  }
}

TEST(TrackSummary, FramesInAnyOrderMeasureTheSame) {
  std::vector<TrackedFrame> frames = circling_wave(4);
  TrackSummaryOptions o;
  o.period = 1.0;
  o.start = 0.0;
  const TrackSummary ordered = summarise_track(frames, o);
  std::mt19937 rng(3);
  std::shuffle(frames.begin(), frames.end(), rng);
  const TrackSummary shuffled = summarise_track(frames, o);
  ASSERT_TRUE(shuffled.per_cycle.valid);
  EXPECT_DOUBLE_EQ(shuffled.per_cycle.x, ordered.per_cycle.x);
  EXPECT_EQ(shuffled.cycle_x, ordered.cycle_x);
  EXPECT_EQ(shuffled.curvature_amplitude, ordered.curvature_amplitude);
}

TEST(TrackSummary, APhaseWithoutFramesOrAnUnresolvedPeriodIsSaidSo) {
  std::vector<TrackedFrame> frames = circling_wave(3);
  for (auto& f : frames)
    if (static_cast<int>(std::floor(f.t * kBins)) % kBins == 7) f.valid = false;
  TrackSummaryOptions o;
  o.period = 1.0;
  o.start = 0.0;
  o.phase_bins = kBins;
  const TrackSummary s = summarise_track(frames, o);
  EXPECT_TRUE(s.curvature_amplitude.empty());
  EXPECT_EQ(s.curvature_reason, "phase bin 8 of 20 has no valid frame");
  EXPECT_TRUE(s.per_cycle.valid);  // a pose is interpolated across one missing frame

  o.period = 3.0 / kBins;  // three frames a cycle: not resolved
  EXPECT_THROW(summarise_track(frames, o), std::invalid_argument);
  o.period = std::nan("");
  EXPECT_THROW(summarise_track(frames, o), std::invalid_argument);
  o.period = 1.0;
  o.start = -1e12;  // more cycles than frames
  EXPECT_THROW(summarise_track(frames, o), std::invalid_argument);
  const TrackSummary none = summarise_track({}, TrackSummaryOptions{1.0, {}, 0, 20});
  EXPECT_FALSE(none.per_cycle.valid);
  EXPECT_EQ(none.per_cycle.reason, "no valid frame");
}

}  // namespace
}  // namespace swimbench::vision
