// `swimbench can dump|send` as a lab engineer uses them, over the UDP transport on loopback.
#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <thread>

#include "run_cli.hpp"

namespace {

using swimbench::test::run;

std::string port(int offset) {
  return std::to_string(50000 + (::getpid() % 5000) * 2 + offset);
}

TEST(CanCli, DumpPrintsCandumpLinesAndDecodesTheProtocol) {
  const std::string dump_url = "udp:127.0.0.1:" + port(1) + "@" + port(0);
  const std::string send_url = "udp:127.0.0.1:" + port(0) + "@" + port(1);
  const auto log = swimbench::test::fs::temp_directory_path() / ("can-cli-" + port(0) + ".log");
  swimbench::test::fs::remove(log);
  auto dumped = std::async(std::launch::async, [&] {
    return run("can dump " + dump_url + " --count 4 --seconds 10 --decode --log " + log.string());
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  const auto sent = run("can send " + send_url + " 701#7F 000#0101 000#8001 12345678#DEADBEEF");
  ASSERT_EQ(sent.status, 0) << sent.err;
  const auto r = dumped.get();
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(" udp 701#7F  -- heartbeat node 1 pre-operational"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(" udp 000#0101  -- NMT start -> node 1"), std::string::npos);
  EXPECT_NE(r.out.find(" udp 000#8001  -- NMT enter pre-operational -> node 1"), std::string::npos);
  EXPECT_NE(r.out.find(" udp 12345678#DEADBEEF  -- not this node's protocol"), std::string::npos);
  // The log holds the same frames in plain candump -l syntax (no decoding).
  std::ifstream in(log);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    ++lines;
    EXPECT_EQ(line.find("--"), std::string::npos) << line;
    EXPECT_EQ(line.front(), '(');
  }
  EXPECT_EQ(lines, 4);
  swimbench::test::fs::remove(log);
}

TEST(CanCli, EstopSendsAFrameTheControllerAccepts) {
  const std::string dump_url = "udp:127.0.0.1:" + port(5) + "@" + port(4);
  auto dumped = std::async(std::launch::async, [&] {
    return run("can dump " + dump_url + " --count 1 --seconds 10 --decode --node 3");
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  const auto sent = run("can estop udp:127.0.0.1:" + port(4) + "@" + port(5) + " --node 3");
  ASSERT_EQ(sent.status, 0) << sent.err;
  EXPECT_NE(sent.out.find("e-stop sent to node 3: 001#E50300"), std::string::npos) << sent.out;
  const auto r = dumped.get();
  EXPECT_NE(r.out.find("-- E-STOP -> node 3 counter 0"), std::string::npos) << r.out;
}

TEST(CanCli, BadInputIsRefusedWithTheReason) {
  auto r = run("can send udp:127.0.0.1:" + port(2) + "@" + port(3) + " 12#00");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("'12#00': identifier must have 3 (standard) or 8 (extended) hex digits"),
            std::string::npos)
      << r.err;
  r = run("can send udp:127.0.0.1:" + port(2) + "@" + port(3) + " 123##1AABBCCDDEEFF001122");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("CAN FD length 9"), std::string::npos) << r.err;
  // Raw setpoints would bypass the safety envelope: refused for every node, classic and FD.
  for (const char* frame : {"201#10E803D007B80BAA", "27F#00", "301##1AABB"}) {
    r = run("can send udp:127.0.0.1:" + port(2) + "@" + port(3) + " " + frame);
    EXPECT_EQ(r.status, 2) << frame;
    EXPECT_NE(r.err.find("actuator command frame"), std::string::npos) << r.err;
  }
  r = run("can dump tcp:localhost:1 --count 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown CAN transport URL"), std::string::npos);
  r = run("can dump udp:127.0.0.1:70000@1 --count 1");
  EXPECT_EQ(r.status, 2);
  // A kernel without CAN (this machine) or an interface that does not exist: a clear failure.
  r = run("can dump socketcan:swimbench-none0 --count 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("socketcan:swimbench-none0"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
