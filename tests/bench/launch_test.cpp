// `swimbench launch`: prefixed output, restarts with a growing backoff, a node that may finish,
// and shutdown in reverse order with SIGTERM.
#include <gtest/gtest.h>

#include <fstream>

#include "run_cli.hpp"
#include "swimbench/bench/nodes/launch_file.hpp"
#include "swimbench/bench/nodes/node_log.hpp"

namespace {

using swimbench::test::run;
namespace fs = std::filesystem;

// Every shipped launch file reads, and each swimbench command in it is one swimbench has.
TEST(Launch, TheShippedLaunchFilesReadAndNameRealCommands) {
  const std::string commands = run("--help").out;
  int files = 0;
  for (const auto& e : fs::directory_iterator(SWIMBENCH_EXAMPLES_DIR)) {
    const std::string name = e.path().filename().string();
    if (name.size() < 12 || name.substr(name.size() - 12) != ".launch.yaml") continue;
    ++files;
    const auto launch = swimbench::bench::read_launch_file(e.path().string());
    EXPECT_FALSE(launch.nodes.empty()) << name;
    for (const auto& node : launch.nodes) {
      ASSERT_GE(node.command.size(), 2u) << name << ": " << node.name;
      if (node.command[0] != "swimbench") continue;
      EXPECT_NE(commands.find("\n  " + node.command[1] + " "), std::string::npos)
          << name << ": " << node.name << " runs swimbench " << node.command[1];
    }
  }
  EXPECT_GE(files, 2) << "sim.launch.yaml and tank.launch.yaml";
}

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

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

// With a log folder each node's lines are kept in NAME.log, every line time-stamped: a node's own
// log lines as they came, anything else it printed stamped on arrival as RAW; the launcher's own
// lines in launch.log. A node's name cannot put its log outside the folder.
TEST(Launch, KeepsEveryNodesLogTimeStampedInTheLogFolder) {
  const fs::path base =
      fs::temp_directory_path() / ("sb-launch-logs-" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base);
  const fs::path file = base / "set.yaml", logs = base / "logs";
  std::ofstream(file) << "log_dir: " << (base / "from-file").string() << R"(
nodes:
  - name: replay
    command: [swimbench, replay, )"
                      << file.string() << R"(, --speed, "0"]
    restart: false
  - name: ../escape
    command: [sh, -c, "echo raw line; printf 'unfinished'"]
    restart: false
)";
  const auto r = run("launch " + file.string() + " --seconds 1 --log-dir " + logs.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("[../escape] raw line"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(base / "from-file")) << "--log-dir did not override log_dir:";
  EXPECT_FALSE(fs::exists(base / "escape.log"));
  const auto replay = lines_of(logs / "replay.log");
  ASSERT_FALSE(replay.empty());
  bool own_line = false;
  for (const auto& l : replay) {
    ASSERT_TRUE(swimbench::bench::node::parse_wall_clock_stamp(l)) << l;
    own_line = own_line ||
               (l.find(" swimbench replay: ") != std::string::npos && l.substr(27, 5) != " RAW ");
  }
  EXPECT_TRUE(own_line) << replay.front();
  const auto raw = lines_of(logs / "_._escape.log");
  ASSERT_EQ(raw.size(), 2u);
  EXPECT_EQ(raw[0].substr(27), " RAW raw line");
  EXPECT_EQ(raw[1].substr(27), " RAW unfinished");
  EXPECT_TRUE(swimbench::bench::node::parse_wall_clock_stamp(raw[0]));
  const auto own = lines_of(logs / "launch.log");
  ASSERT_FALSE(own.empty());
  EXPECT_NE(own.front().find(" INFO [launch] started replay (pid "), std::string::npos)
      << own.front();

  // Without --log-dir, the file's log_dir: is used.
  ASSERT_EQ(run("launch " + file.string() + " --seconds 0.5").status, 0);
  EXPECT_TRUE(fs::exists(base / "from-file" / "launch.log"));
  fs::remove_all(base);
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
