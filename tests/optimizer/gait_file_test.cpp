#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::optimizer {
namespace {
namespace fs = std::filesystem;

struct Malformed {
  std::string file, field;
};

std::vector<Malformed> malformed_files() {
  std::ifstream in(std::string(SWIMBENCH_TEST_DATA) + "/malformed/expected_fields.txt");
  std::vector<Malformed> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    Malformed m;
    ls >> m.file >> m.field;
    out.push_back(m);
  }
  return out;
}

TEST(GaitFile, EveryMalformedFileNamesItsField) {
  const auto cases = malformed_files();
  ASSERT_GE(cases.size(), 15u);
  for (const auto& c : cases) {
    const std::string path = std::string(SWIMBENCH_TEST_DATA) + "/malformed/" + c.file;
    try {
      read_gait_file(path);
      ADD_FAILURE() << c.file << " was accepted";
    } catch (const GaitFileError& e) {
      EXPECT_EQ(e.field(), c.field) << c.file << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(c.file), std::string::npos) << e.what();
      EXPECT_FALSE(e.expected().empty());
    }
  }
}

TEST(GaitFile, MissingFileIsAClearError) {
  try {
    read_gait_file("/nonexistent/dir/gait.json");
    FAIL();
  } catch (const GaitFileError& e) {
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos);
  }
}

TEST(GaitFile, RoundTripsThroughJson) {
  const auto f =
      read_gait_file(std::string(SWIMBENCH_EXAMPLES_DIR) + "/two_mode_formats_example.json");
  const auto again = parse_gait_json(to_json(f), "round trip");
  ASSERT_EQ(again.modes.size(), f.modes.size());
  EXPECT_EQ(again.modes[0].control_points(), f.modes[0].control_points());
  EXPECT_EQ(again.modes[1].type(), ModeType::Fourier);
  EXPECT_EQ(again.gait, f.gait);
  EXPECT_EQ(again.fluid.drag_ratio, 2.0);
}

TEST(GaitFile, DefaultsFollowTheConventions) {
  const auto f = parse_gait_json(nlohmann::json::parse(R"({"format": "swimbench.gait/1",
      "swimmer": {"re": "high"}, "modes": [{"type": "joint", "s": 0.5}], "gait": [[1, 0, -1, 0]]})"),
                                 "inline");
  EXPECT_EQ(f.fluid.re, Regime::High);
  EXPECT_EQ(f.fluid.slenderness, 100.0);
}

TEST(GaitFile, WritingIsAtomic) {
  const fs::path dir = fs::temp_directory_path() / ("swimbench-gait-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path target = dir / "out.json";
  const auto doc =
      to_json(read_gait_file(std::string(SWIMBENCH_EXAMPLES_DIR) + "/three_link_low_re.json"));
  write_json_file(target, doc);
  EXPECT_EQ(read_gait_file(target).modes.size(), 2u);
  EXPECT_THROW(write_json_file(dir / "missing" / "out.json", doc), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "missing"));
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);  // no temporary left behind
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swimbench::optimizer
