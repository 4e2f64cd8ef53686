// Node logs that line up: the wall-clock stamp against dates computed by hand (Python's
// calendar.timegm), one stamped line per line with its level, the level threshold, and the
// timeline that merges node, lcm-logger and candump -l logs in time order.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "swimbench/bench/nodes/log_timeline.hpp"
#include "swimbench/bench/nodes/node_log.hpp"

namespace {

namespace fs = std::filesystem;
namespace node = swimbench::bench::node;
using swimbench::bench::merge_logs;
using swimbench::bench::parse_time_argument;
using swimbench::bench::TimelineError;
using swimbench::bench::TimelineOptions;

std::chrono::system_clock::time_point at_us(std::int64_t us) {
  return std::chrono::system_clock::time_point(std::chrono::microseconds(us));
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sb-node-log-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

TEST(NodeLog, StampsAgreeWithDatesComputedByHand) {
  EXPECT_EQ(node::wall_clock_stamp(at_us(0)), "1970-01-01T00:00:00.000000Z");
  EXPECT_EQ(node::wall_clock_stamp(at_us(951914096789012)), "2000-03-01T12:34:56.789012Z");
  EXPECT_EQ(node::wall_clock_stamp(at_us(1709251199000001)), "2024-02-29T23:59:59.000001Z");
  EXPECT_EQ(node::parse_wall_clock_stamp("2026-12-19T17:40:01.250000Z INFO x"),
            std::int64_t{1797702001250000});
  for (std::int64_t t : {std::int64_t{0}, std::int64_t{951914096789012},
                         std::int64_t{1709251199999999}, std::int64_t{1797702001000000}})
    EXPECT_EQ(node::parse_wall_clock_stamp(node::wall_clock_stamp(at_us(t))), t);
}

TEST(NodeLog, RefusesWhatIsNotAStamp) {
  for (const char* s :
       {"", "2026-12-19", "2026-12-19 17:40:01.000000Z", "2026-13-19T17:40:01.000000Z",
        "2026-12-19T24:00:00.000000Z", "2026-12-19T17:40:01.00000Z", "2026-12-19T17:40:01.0000000",
        "(1797702001.000000) can0 123#00", "swimbench plant: stopped"})
    EXPECT_FALSE(node::parse_wall_clock_stamp(s)) << s;
  EXPECT_FALSE(node::parse_log_level("warning"));
  EXPECT_EQ(node::parse_log_level("warn"), node::LogLevel::warn);
}

TEST(NodeLog, EachLineStampedWithItsLevelAndBelowTheThresholdDropped) {
  const fs::path file = scratch("node.log");
  fs::remove(file);
  node::open_log_file(file.string());
  const auto before = std::chrono::system_clock::now();
  node::warn() << "swimbench plant: first\nsecond " << 42 << "\n";
  node::set_log_level(node::LogLevel::warn);
  node::info() << "dropped";
  node::error() << "kept";
  node::set_log_level(node::LogLevel::info);
  node::info() << "shown again";
  const auto after = std::chrono::system_clock::now();
  const auto lines = lines_of(file);
  ASSERT_EQ(lines.size(), 4u);
  const char* expected[] = {" WARN swimbench plant: first", " WARN second 42", " ERROR kept",
                            " INFO shown again"};
  const auto us = [](auto t) {
    return std::chrono::duration_cast<std::chrono::microseconds>(t.time_since_epoch()).count();
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto t = node::parse_wall_clock_stamp(lines[i]);
    ASSERT_TRUE(t) << lines[i];
    EXPECT_GE(*t, us(before));
    EXPECT_LE(*t, us(after));
    EXPECT_EQ(lines[i].substr(27), expected[i]);
  }
  EXPECT_THROW(node::open_log_file("/nonexistent-folder/x.log"), std::runtime_error);
}

// One event of lcm-logger's format: sync word, event number, time, lengths (big-endian).
void put_event(std::ofstream& out, std::int64_t n, std::int64_t utime, const std::string& channel,
               const std::string& data) {
  const auto be = [&out](std::uint64_t v, int bytes) {
    for (int i = bytes - 1; i >= 0; --i) out.put(static_cast<char>((v >> (8 * i)) & 0xff));
  };
  be(0xEDA1DA01, 4);
  be(static_cast<std::uint64_t>(n), 8);
  be(static_cast<std::uint64_t>(utime), 8);
  be(channel.size(), 4);
  be(data.size(), 4);
  out << channel << data;
}

TEST(Timeline, MergesNodeLcmAndCandumpLogsInTimeOrder) {
  const std::int64_t t0 = 1797702001000000;  // 2026-12-19T17:40:01Z
  const fs::path nodes = scratch("actuate.log"), lcm = scratch("session.lcm"),
                 can = scratch("can0.log");
  std::ofstream(nodes) << node::wall_clock_stamp(at_us(t0 + 30000))
                       << " WARN swimbench actuate: e-stop; actuators vented\n"
                       << "a line the node printed without a stamp\n"
                       << node::wall_clock_stamp(at_us(t0 + 500000)) << " INFO later\n";
  {
    std::ofstream out(lcm, std::ios::binary);
    put_event(out, 0, t0 - 100000, "GAIT_PLAN", "abcd");
    out << "damage";  // bytes that are not an event: skipped, the rest still read
    put_event(out, 1, t0 + 20000, "ESTOP", "xy");
    put_event(out, 2, t0 + 40000, "CAMERA", std::string(100, 'c'));
  }
  std::ofstream(can) << "(1797702001.035000) can0 000#8000\n"
                     << "not a candump line\n"
                     << "(1797702000.990000) can0 181#0102\n";
  const auto t = merge_logs({nodes.string(), lcm.string(), can.string()}, TimelineOptions{});
  std::vector<std::string> order;
  for (const auto& e : t.entries) order.push_back(e.text);
  const std::vector<std::string> expected = {"GAIT_PLAN (4 bytes)",
                                             "can0 181#0102",
                                             "ESTOP (2 bytes)",
                                             "WARN swimbench actuate: e-stop; actuators vented",
                                             "a line the node printed without a stamp",
                                             "can0 000#8000",
                                             "CAMERA (100 bytes)",
                                             "INFO later"};
  EXPECT_EQ(order, expected);
  ASSERT_EQ(t.notes.size(), 3u);
  EXPECT_NE(t.notes[1].find("damaged bytes skipped"), std::string::npos) << t.notes[1];
  EXPECT_NE(t.notes[2].find("1 lines not in candump -l syntax skipped"), std::string::npos);

  TimelineOptions window;
  window.from_utime = t0;
  window.to_utime = t0 + 100000;
  window.channels = {"ESTOP"};
  const auto w = merge_logs({nodes.string(), lcm.string(), can.string()}, window);
  order.clear();
  for (const auto& e : w.entries) order.push_back(e.text);
  EXPECT_EQ(order, (std::vector<std::string>{
                       "ESTOP (2 bytes)", "WARN swimbench actuate: e-stop; actuators vented",
                       "a line the node printed without a stamp", "can0 000#8000"}));

  const fs::path other = scratch("notes.txt");
  std::ofstream(other) << "nothing stamped here\n";
  try {
    merge_logs({nodes.string(), other.string()}, TimelineOptions{});
    ADD_FAILURE() << "a file of no known kind was merged";
  } catch (const TimelineError& e) {
    EXPECT_NE(std::string(e.what()).find("notes.txt"), std::string::npos) << e.what();
  }
  fs::remove_all(nodes.parent_path());
}

TEST(Timeline, TimeArgumentsAsStampsOrEpochSeconds) {
  EXPECT_EQ(parse_time_argument("2026-12-19T17:40:01.000000Z"), std::int64_t{1797702001000000});
  EXPECT_EQ(parse_time_argument("1797702001.5"), std::int64_t{1797702001500000});
  EXPECT_EQ(parse_time_argument("2026-12-19T17:40:01Z"), std::int64_t{1797702001000000});
  EXPECT_EQ(parse_time_argument("2026-12-19T17:40:01.25Z"), std::int64_t{1797702001250000});
  for (const char* s :
       {"", "now", "1797702001.5s", "-3", "nan", "inf", "2026-12-19T17:40:01.000000Z junk",
        "2026-12-19T17:40:01.Z", "2026-12-19T17:40:01.1234567Z", "2026-12-19T17:40:01.12a4Z",
        "2026-12-19T17:40Z"})
    EXPECT_FALSE(parse_time_argument(s)) << s;
}

}  // namespace
