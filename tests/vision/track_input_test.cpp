// The track file read back: what `swimbench track` writes comes back as the same frames, and
// every kind of bad line is refused with its line number and field while the others are kept.
#include <gtest/gtest.h>

#include <sstream>

#include "swimbench/vision/track_input.hpp"
#include "swimbench/vision/track_output.hpp"

namespace swimbench::vision {
namespace {

TrackedFrame valid_frame(int n) {
  TrackedFrame f;
  f.frame = n;
  f.t = n / 60.0;
  f.valid = true;
  f.failure = TrackFailure::kNone;
  f.body.centre = {0.4 + 0.001 * n, -0.2};
  f.body.heading = 1.25;
  for (int i = 0; i < 5; ++i) {
    f.backbone.emplace_back(0.3 + 0.05 * i, -0.2 + 0.001 * i * i);
    f.curvature.push_back(3.0 * i - 4.5);
  }
  f.residual_px = 0.7;
  f.head_from_marker = true;
  return f;
}

TEST(TrackInput, WhatTheTrackerWritesReadsBackAsTheSameFrame) {
  const TrackedFrame f = valid_frame(12);
  const TrackedFrame g = parse_track_line(track_json_line(f));
  EXPECT_EQ(g.frame, 12);
  EXPECT_DOUBLE_EQ(g.t, f.t);
  EXPECT_TRUE(g.valid);
  EXPECT_DOUBLE_EQ(g.body.centre.x, f.body.centre.x);
  EXPECT_DOUBLE_EQ(g.body.centre.y, f.body.centre.y);
  EXPECT_DOUBLE_EQ(g.body.heading, f.body.heading);
  ASSERT_EQ(g.backbone.size(), 5U);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(g.backbone[i].x, f.backbone[i].x);
    EXPECT_DOUBLE_EQ(g.backbone[i].y, f.backbone[i].y);
    EXPECT_DOUBLE_EQ(g.curvature[i], f.curvature[i]);
  }
  EXPECT_DOUBLE_EQ(g.residual_px, 0.7);
  EXPECT_TRUE(g.head_from_marker);
  EXPECT_NEAR(g.length, curve_length(f.backbone), 1e-12);

  TrackedFrame lost;
  lost.frame = 13;
  lost.t = 13 / 60.0;
  lost.failure = TrackFailure::kFlip;
  lost.detail = "marker at the tail";
  const TrackedFrame h = parse_track_line(track_json_line(lost));
  EXPECT_FALSE(h.valid);
  EXPECT_EQ(h.failure, TrackFailure::kFlip);
  EXPECT_EQ(h.detail, "marker at the tail");
}

// A track file written before the head-unknown reason was reworded still reads as that reason.
TEST(TrackInput, AnEarlierWordingOfAReasonReadsAsThatReason) {
  TrackedFrame lost;
  lost.failure = TrackFailure::kHeadUnknown;
  std::string line = track_json_line(lost);
  const std::string now = std::string("\"") + describe(TrackFailure::kHeadUnknown) + "\"";
  const std::size_t at = line.find(now);
  ASSERT_NE(at, std::string::npos) << line;
  line.replace(at, now.size(), "\"head end unknown (no marker, no earlier frame)\"");
  EXPECT_EQ(parse_track_line(line).failure, TrackFailure::kHeadUnknown) << line;
}

TEST(TrackInput, EveryBadLineIsRefusedWithItsNumberAndTheRestRead) {
  const std::string good = track_json_line(valid_frame(0));
  const auto with = [&](const std::string& key, const std::string& value) {
    std::string line = good;
    const auto at = line.find("\"" + key + "\":");
    const auto from = at + key.size() + 3;
    auto to = from;
    int depth = 0;
    for (; to < line.size(); ++to) {
      const char c = line[to];
      if (c == '[' || c == '{') ++depth;
      if (c == ']' || c == '}') --depth;
      if (depth < 0 || (depth == 0 && c == ',')) break;
    }
    return line.substr(0, from) + value + line.substr(to);
  };
  // {line, the field its refusal must name}
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"not json", "not JSON"},
      {"[1, 2]", "not a JSON object"},
      {with("frame", "-3"), "frame"},
      {with("frame", "\"7\""), "frame"},
      {with("t", "1e300"), "t:"},
      {with("valid", "1"), "valid"},
      {with("centroid", "[0.1, 0.2, 0.3]"), "centroid"},
      {with("centroid", "[1e9, 0.2]"), "centroid"},
      {with("heading", "null"), "heading"},
      {with("backbone", "[[0.1, 0.2]]"), "backbone"},
      {with("curvature", "[1, 2, 3]"), "curvature"},
      {with("curvature", "[1, 2, 3, 4, 1e300]"), "curvature"},
      {R"({"frame": 50, "t": 0.9, "valid": true})", "centroid: missing"},
  };
  std::ostringstream file;
  file << track_json_line(valid_frame(1)) << "\n\n";  // a blank line is no line
  for (const auto& [line, field] : bad) file << line << "\n";
  file << track_json_line(valid_frame(2)) << "\n";
  file << track_json_line(valid_frame(2)) << "\n";  // the same frame again
  TrackedFrame back = valid_frame(3);
  back.t = 0.0;  // earlier than frame 2
  file << track_json_line(back) << "\n";
  TrackedFrame fewer = valid_frame(4);
  fewer.backbone.pop_back();
  fewer.curvature.pop_back();
  file << track_json_line(fewer) << "\n" << track_json_line(valid_frame(5)) << "\n";
  std::istringstream in(file.str());
  const TrackFile t = read_track_lines(in);
  ASSERT_EQ(t.frames.size(), 3U);
  EXPECT_EQ(t.frames[0].frame, 1);
  EXPECT_EQ(t.frames[1].frame, 2);
  EXPECT_EQ(t.frames[2].frame, 5);
  EXPECT_EQ(t.lines, static_cast<long>(bad.size()) + 6);
  EXPECT_EQ(t.refused, static_cast<long>(bad.size()) + 3);
  ASSERT_EQ(t.refusals.size(), bad.size() + 3);
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const std::string& why = t.refusals[i];
    EXPECT_EQ(why.rfind("line " + std::to_string(i + 3) + ": ", 0), 0U) << why;
    EXPECT_NE(why.find(bad[i].second), std::string::npos) << why << " (" << bad[i].first << ")";
  }
  EXPECT_NE(t.refusals[bad.size()].find("frame: 2 after frame 2"), std::string::npos);
  EXPECT_NE(t.refusals[bad.size() + 1].find("t: earlier"), std::string::npos);
  EXPECT_NE(t.refusals[bad.size() + 2].find("4 points where the first valid frame had 5"),
            std::string::npos);
}

}  // namespace
}  // namespace swimbench::vision
