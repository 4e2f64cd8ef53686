// `swimbench render | track | calibrate` as an operator runs them: the JSON Lines contract of
// formats.md, agreement with the rendered truth, and bad input refused with the reason.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace {

using swimbench::test::run;
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("sb-vision-cli-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(p);
  return p;
}

std::vector<nlohmann::json> read_lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<nlohmann::json> out;
  std::string line;
  while (std::getline(in, line)) out.push_back(nlohmann::json::parse(line));
  return out;
}

TEST(VisionCli, RenderedFramesTrackToTheirTruth) {
  const fs::path dir = scratch("render");
  auto r = run("render --out " + dir.string() + " --frames 40");
  ASSERT_EQ(r.status, 0) << r.err;
  // One unreadable file among the frames: a lost frame, reported, not a crash.
  std::ofstream(dir / "frames" / "frame_00020.png") << "not a png";
  r = run("track " + (dir / "frames").string() + " --calib " + (dir / "calibration.yaml").string() +
          " --background " + (dir / "background.png").string() + " --out " +
          (dir / "track.jsonl").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("40 frames"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("39 valid"), std::string::npos) << r.err;
  const auto tracked = read_lines(dir / "track.jsonl");
  const auto truth = read_lines(dir / "truth.jsonl");
  ASSERT_EQ(tracked.size(), 40U);
  for (std::size_t i = 0; i < tracked.size(); ++i) {
    const auto& j = tracked[i];
    EXPECT_EQ(j["frame"], static_cast<int>(i));
    EXPECT_NEAR(j["t"].get<double>(), static_cast<double>(i) / 60.0, 1e-9);
    if (i == 20) {
      EXPECT_FALSE(j["valid"].get<bool>());
      EXPECT_EQ(j["reason"], "bad frame");
      continue;
    }
    ASSERT_TRUE(j["valid"].get<bool>()) << j.dump();
    ASSERT_EQ(j["backbone"].size(), 50U);
    ASSERT_EQ(j["curvature"].size(), 50U);
    EXPECT_TRUE(j["heading"].is_number());
    EXPECT_TRUE(j["quality"]["residual_px"].is_number());
    const double dx = j["centroid"][0].get<double>() - truth[i]["centroid"][0].get<double>();
    const double dy = j["centroid"][1].get<double>() - truth[i]["centroid"][1].get<double>();
    EXPECT_LT(std::hypot(dx, dy), 0.002) << "frame " << i;  // 0.7 % of the 0.3 m body
    // Tail first, head last.
    const double hx =
        j["backbone"][49][0].get<double>() - truth[i]["backbone"][49][0].get<double>();
    const double hy =
        j["backbone"][49][1].get<double>() - truth[i]["backbone"][49][1].get<double>();
    EXPECT_LT(std::hypot(hx, hy), 0.01) << "frame " << i;
  }
  fs::remove_all(dir);
}

// A rendered swimmer tracked, its track file measured again: `render` moves the body at 0.03 m/s
// while it turns at 0.2 rad/s, gait period 1 s, so a cycle is the chord of a circle of radius
// 0.15 m over 0.2 rad, seen from the heading at its start: R sin(0.2) ahead, R (1 - cos 0.2) left.
TEST(VisionCli, ATrackFileMeasuresItsSwimmersChordPerCycle) {
  const fs::path dir = scratch("measure");
  auto r = run("render --out " + dir.string() + " --frames 300");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string track = (dir / "track.jsonl").string();
  r = run("track " + (dir / "frames").string() + " --calib " + (dir / "calibration.yaml").string() +
          " --background " + (dir / "background.png").string() + " --out " + track);
  ASSERT_EQ(r.status, 0) << r.err;
  r = run("measure " + track + " --period 1 --body-length 0.3");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto m = nlohmann::json::parse(r.out);
  EXPECT_EQ(m["frames"], 300);
  EXPECT_EQ(m["refused_lines"], 0);
  const auto& d = m["displacement_per_cycle"];
  ASSERT_TRUE(d["valid"].get<bool>()) << r.out;
  const double radius = 0.03 / 0.2, x = radius * std::sin(0.2), y = radius * (1 - std::cos(0.2));
  EXPECT_NEAR(d["x_m"].get<double>(), x, 0.005 * x);
  EXPECT_NEAR(d["y_m"].get<double>(), y, 0.05 * y);
  EXPECT_NEAR(d["theta_rad"].get<double>(), 0.2, 0.002);
  EXPECT_NEAR(d["body_lengths"].get<double>(), d["x_m"].get<double>() / 0.3, 1e-12);
  EXPECT_EQ(d["cycle_x_m"].size(), 4U);  // 300 frames at 60 /s: four whole cycles
  // The rendered wave's curvature amplitude (synthetic_swimmer.hpp: 21.7 /m) mid-body.
  EXPECT_NEAR(m["curvature_amplitude"][25].get<double>(), 21.7, 0.05 * 21.7);

  // A corrupt line among them: refused with its number, the rest still measured, exit 2.
  std::ifstream in(track);
  std::ofstream damaged(dir / "damaged.jsonl");
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    damaged << (n == 3 ? line.substr(0, 40) : line) << "\n";
  damaged.close();
  r = run("measure " + (dir / "damaged.jsonl").string() + " --period 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("line 3: not JSON"), std::string::npos) << r.err;
  const auto md = nlohmann::json::parse(r.out);
  EXPECT_EQ(md["refused_lines"], 1);
  EXPECT_EQ(md["frames"], 299);
  EXPECT_NEAR(md["displacement_per_cycle"]["x_m"].get<double>(), x, 0.005 * x);

  // A period the frames cannot resolve, and a file that is not there: exit 2, nothing on stdout.
  r = run("measure " + track + " --period 0.05");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("shorter than four frame intervals"), std::string::npos) << r.err;
  r = run("measure " + (dir / "nowhere.jsonl").string() + " --period 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("cannot be read"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

TEST(VisionCli, CalibrateTankFromPointPairsThenTrackWithIt) {
  const fs::path dir = scratch("tank");
  fs::create_directories(dir);
  std::ofstream(dir / "points.json") << R"({"points": [
    {"pixel": [0, 0], "tank": [-0.32, 0.24]}, {"pixel": [640, 0], "tank": [0.32, 0.24]},
    {"pixel": [640, 480], "tank": [0.32, -0.24]}, {"pixel": [0, 480], "tank": [-0.32, -0.24]}]})";
  ASSERT_EQ(run("render --out " + dir.string() + " --frames 3").status, 0);
  auto r = run("calibrate tank " + (dir / "background.png").string() + " --points " +
               (dir / "points.json").string() + " --out " + (dir / "tank.yaml").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("points 4"), std::string::npos) << r.out;
  r = run("track " + (dir / "frames").string() + " --calib " + (dir / "tank.yaml").string() +
          " --max-frames 3");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("3 valid"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

TEST(VisionCli, BadInputIsRefusedWithTheReason) {
  const fs::path dir = scratch("bad");
  fs::create_directories(dir);
  std::ofstream(dir / "calib.yaml") << "%YAML:1.0\nimage_width: 640\nimage_height: 480\n";
  auto r = run("track " + dir.string() + " --calib " + (dir / "calib.yaml").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("tank_homography: expected a matrix"), std::string::npos) << r.err;
  ASSERT_EQ(run("render --out " + (dir / "r").string() + " --frames 1").status, 0);
  r = run("track " + (dir / "nowhere").string() + " --calib " +
          (dir / "r" / "calibration.yaml").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no such file, folder or camera"), std::string::npos) << r.err;
  r = run("track " + dir.string() + " --calib " + (dir / "r" / "calibration.yaml").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no images"), std::string::npos) << r.err;
  r = run("calibrate intrinsics " + (dir / "r" / "background.png").string() +
          " --board chessboard:9x6:0.025 --out " + (dir / "k.yaml").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("needs at least 3 views"), std::string::npos) << r.err;
  r = run("calibrate intrinsics " + (dir / "r" / "background.png").string() +
          " --board hexagons --out " + (dir / "k.yaml").string());
  EXPECT_EQ(r.status, 2);
  r = run("calibrate tank " + (dir / "r" / "background.png").string() + " --out " +
          (dir / "t.yaml").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--markers FILE"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "k.yaml"));
  fs::remove_all(dir);
}

}  // namespace
