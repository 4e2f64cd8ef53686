// The robot-side controller: it takes setpoints only after the host heartbeat and an explicit
// enable, refuses stale, repeated and corrupt commands, and vents within its watchdog timeout.
#include <gtest/gtest.h>

#include "swimbench/drivers/node_controller.hpp"

namespace swimbench::drivers {
namespace {

struct Bench {
  Bench() : node(config()), host(config().protocol) { node.boot(t); }
  static NodeControllerConfig config() {
    NodeControllerConfig c;
    c.protocol = {1, 127, 4, false};
    return c;
  }
  void heartbeat() { node.on_frame(host.encode_host_heartbeat(), t); }
  void enable() { node.on_frame(ActuatorProtocol::encode_nmt(NmtCommand::kStart, 1), t); }
  void command(std::int16_t v, std::uint8_t counter) {
    std::array<std::int16_t, kMaxChannels> raw{};
    raw.fill(v);
    for (unsigned g = 0; g < frames_per_tick(host.config()); ++g) {
      node.on_frame(host.encode_command(g, counter, raw), t);
    }
  }
  void advance(std::uint64_t us) {
    t += us;
    node.tick(t);
  }
  std::vector<CanFrame> drain() {
    std::vector<CanFrame> out;
    CanFrame f;
    while (node.pop_outbox(f)) out.push_back(f);
    return out;
  }
  std::uint64_t t = 1'000'000;
  NodeController node;
  ActuatorProtocol host;
};

TEST(NodeController, BootsIntoPreOperationalWithABootUpMessage) {
  Bench b;
  const auto frames = b.drain();
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames[0].id, 0x701U);
  EXPECT_EQ(frames[0].len, 1);
  EXPECT_EQ(frames[0].data[0], 0x00);
  EXPECT_EQ(b.node.state(), NodeState::kPreOperational);
}

TEST(NodeController, NeedsHostHeartbeatAndEnableBeforeSetpoints) {
  Bench b;
  b.command(5000, 1);
  EXPECT_EQ(b.node.setpoint_raw(0), 0);
  EXPECT_GT(b.node.counters().rejected_not_operational, 0U);
  b.enable();  // no host heartbeat yet
  EXPECT_EQ(b.node.state(), NodeState::kPreOperational);
  EXPECT_EQ(b.node.counters().enable_refused, 1U);
  b.heartbeat();
  b.command(5000, 2);
  EXPECT_EQ(b.node.setpoint_raw(0), 0) << "heartbeat alone is not an enable";
  b.enable();
  EXPECT_EQ(b.node.state(), NodeState::kOperational);
  b.command(5000, 3);
  EXPECT_EQ(b.node.setpoint_raw(0), 5000);
  EXPECT_EQ(b.node.setpoint_raw(3), 5000);
}

TEST(NodeController, VentsWithinTheWatchdogWhenCommandsStop) {
  Bench b;
  b.heartbeat();
  b.enable();
  b.command(4000, 1);
  const std::uint64_t last_command = b.t;
  bool emcy = false;
  for (int i = 0; i < 300; ++i) {
    b.advance(1000);
    b.heartbeat();  // the host is alive, only its commands stopped
    for (const CanFrame& f : b.drain()) {
      if (f.id == 0x81 && f.data[0] == 0x50 && f.data[1] == 0x82) emcy = true;
    }
  }
  EXPECT_EQ(b.node.state(), NodeState::kStopped);
  EXPECT_EQ(b.node.vent_reason(), VentReason::kCommandTimeout);
  EXPECT_EQ(b.node.setpoint_raw(0), 0);
  EXPECT_GT(b.node.vented_at_us() - last_command, 150000U);
  EXPECT_LE(b.node.vented_at_us() - last_command, 151000U);
  EXPECT_TRUE(emcy) << "EMCY 0x8250 (command timeout) expected";
}

TEST(NodeController, VentsWhenTheHostHeartbeatStops) {
  Bench b;
  b.heartbeat();
  b.enable();
  std::uint8_t counter = 1;
  const std::uint64_t last_heartbeat = b.t;
  for (int i = 0; i < 300 && b.node.state() == NodeState::kOperational; ++i) {
    b.advance(1000);
    b.command(3000, counter);
    counter = static_cast<std::uint8_t>((counter + 1) & 0xF);
  }
  EXPECT_EQ(b.node.vent_reason(), VentReason::kHostHeartbeatLost);
  EXPECT_LE(b.node.vented_at_us() - last_heartbeat, 151000U);
  EXPECT_EQ(b.node.setpoint_raw(1), 0);
}

TEST(NodeController, RefusesRepeatedAndOutOfSequenceCommands) {
  Bench b;
  b.heartbeat();
  b.enable();
  b.command(1000, 4);
  b.command(2000, 4);  // same counter: a stale copy
  EXPECT_EQ(b.node.setpoint_raw(0), 1000);
  EXPECT_EQ(b.node.counters().rejected_repeated, 2U);  // both groups
  b.command(3000, 6);                                  // one tick lost: accepted, loss counted
  EXPECT_EQ(b.node.setpoint_raw(0), 3000);
  EXPECT_EQ(b.node.counters().lost, 2U);
  b.command(4000, 15);  // jump of 9: out of sequence
  EXPECT_EQ(b.node.setpoint_raw(0), 3000);
  EXPECT_EQ(b.node.counters().rejected_sequence, 2U);
  b.command(5000, 0);  // resynchronised on the refused one
  EXPECT_EQ(b.node.setpoint_raw(0), 5000);
}

TEST(NodeController, ClampsToItsOwnLimitAndReportsSaturation) {
  Bench b;
  b.heartbeat();
  b.enable();
  b.command(20000, 1);
  EXPECT_EQ(b.node.setpoint_raw(2), 10000);
  EXPECT_EQ(b.node.counters().clamped, 4U);
  b.drain();
  b.advance(20000);
  bool saturated = false;
  for (const CanFrame& f : b.drain()) {
    const DecodedFrame d = b.host.decode(f);
    if (d.kind == FrameKind::kStatus && d.block.state[0] == ChannelState::kSaturated) {
      saturated = true;
    }
  }
  EXPECT_TRUE(saturated);
}

TEST(NodeController, CrcBurstAndEstopFaultUntilReset) {
  Bench b;
  b.heartbeat();
  b.enable();
  std::array<std::int16_t, kMaxChannels> raw{};
  raw.fill(1234);
  CanFrame bad = b.host.encode_command(0, 1, raw);
  bad.data[7] ^= 0x01;
  for (int i = 0; i < 5; ++i) b.node.on_frame(bad, b.t);
  EXPECT_EQ(b.node.state(), NodeState::kStopped);
  EXPECT_EQ(b.node.vent_reason(), VentReason::kCommandIntegrity);
  EXPECT_EQ(b.node.counters().rejected_checksum, 5U);
  b.enable();
  EXPECT_EQ(b.node.state(), NodeState::kStopped) << "a fault needs a reset, not just an enable";
  b.node.on_frame(ActuatorProtocol::encode_nmt(NmtCommand::kResetNode, 1), b.t);
  EXPECT_EQ(b.node.state(), NodeState::kPreOperational);
  b.enable();
  b.command(2500, 2);
  EXPECT_EQ(b.node.setpoint_raw(0), 2500);
  b.node.on_frame(ActuatorProtocol::encode_estop(0, 0), b.t);  // broadcast e-stop
  EXPECT_EQ(b.node.state(), NodeState::kStopped);
  EXPECT_EQ(b.node.vent_reason(), VentReason::kEstop);
  EXPECT_EQ(b.node.setpoint_raw(0), 0);
  b.command(2500, 3);
  EXPECT_EQ(b.node.setpoint_raw(0), 0);
}

TEST(NodeController, OutboxKeepsTheNewestFramesWhenNobodyDrainsIt) {
  Bench b;
  b.heartbeat();
  b.enable();
  for (int i = 0; i < 100; ++i) b.advance(10000);
  EXPECT_EQ(b.node.outbox_size(), NodeController::kOutboxSize);
  EXPECT_GT(b.node.counters().outbox_overflow, 0U);
}

}  // namespace
}  // namespace swimbench::drivers
