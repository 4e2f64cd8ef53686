// `swimbench launch`: prefixed output, restarts with a growing backoff, a node that may finish,
// and shutdown in reverse order with SIGTERM.
#include <gtest/gtest.h>

#include <fstream>

#include "run_cli.hpp"

namespace {

using swimbench::test::run;
namespace fs = std::filesystem;

TEST(Launch, RestartsCrashedNodesAndStopsInReverseOrder) {
  const fs::path file =
      fs::temp_directory_path() / ("sb-launch-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << R"(nodes:
  - name: first
    command: [sh, -c, "echo up; trap 'echo got TERM; exit 0' TERM; while true; do sleep 0.05; done"]
  - name: crashy
    command: [sh, -c, "echo crashing; exit 3"]
  - name: once
    command: [sh, -c, "echo done"]
    restart: false
  - name: late
    command: [sh, -c, "echo late up"]
    restart: false
    delay: 0.8
  - name: last
    command: [sh, -c, "trap 'echo last got TERM; exit 0' TERM; while true; do sleep 0.05; done"]
)";
  const auto r = run("launch " + file.string() + " --seconds 2.2");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string& o = r.out;
  EXPECT_NE(o.find("[first] up"), std::string::npos) << o;
  EXPECT_NE(o.find("[once] done"), std::string::npos);
  EXPECT_NE(o.find("[launch] once exited with status 0; not restarted"), std::string::npos);
  EXPECT_NE(o.find("crashy exited with status 3; restarting in 0.5 s"), std::string::npos);
  EXPECT_NE(o.find("crashy exited with status 3; restarting in 1 s"), std::string::npos);
  // `late` waits its delay (0.8 s): crashy says "restarting in 1 s" about 0.55 s in and
  // "restarting in 2 s" about 1.6 s in; late starts between the two.
  const auto late = o.find("[launch] started late");
  ASSERT_NE(late, std::string::npos) << o;
  EXPECT_NE(o.find("[late] late up"), std::string::npos);
  EXPECT_GT(late, o.find("restarting in 1 s")) << o;
  EXPECT_LT(late, o.find("restarting in 2 s")) << o;
  // Reverse order: `last` stops before `first`.
  const auto last = o.find("[launch] stopped last"), first = o.find("[launch] stopped first");
  ASSERT_NE(last, std::string::npos);
  ASSERT_NE(first, std::string::npos);
  EXPECT_LT(last, first);
  EXPECT_NE(o.find("[last] last got TERM"), std::string::npos);
  std::ofstream(file) << "nodes: []\n";
  const auto bad = run("launch " + file.string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("nodes: expected a non-empty list"), std::string::npos);
  fs::remove(file);
}

// A launch file of the wrong shape is bad input: exit 2, the file and the entry named, nothing
// started (found by tests/bench/fuzz: a top-level list and an entry that is no mapping escaped
// as yaml-cpp's own exceptions).
TEST(Launch, FilesOfTheWrongShapeExitWithStatusTwoNamingTheEntry) {
  const fs::path file =
      fs::temp_directory_path() / ("sb-launch-bad-" + std::to_string(::getpid()) + ".yaml");
  struct Case {
    const char* text;
    const char* names;
  };
  for (const Case& c :
       {Case{"- a\n- b\n", ": nodes:"}, Case{"nodes:\n  - just-a-name\n", "nodes[0]"},
        Case{"nodes:\n  - {name: a, command: [true]}\n  - {name: b, command: [[x]]}\n",
             "nodes[1].command"},
        Case{"nodes: [{name: a, command: [true], restart: maybe}]\n", "nodes[0]"}}) {
    std::ofstream(file) << c.text;
    const auto r = run("launch " + file.string() + " --seconds 1");
    EXPECT_EQ(r.status, 2) << c.text << r.err;
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.text << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  fs::remove(file);
}

}  // namespace
