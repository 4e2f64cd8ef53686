// The host client against the robot-side controller on a simulated bus: streaming, the envelope,
// node supervision, e-stop and bus-fault recovery that never sends a setpoint from before a fault.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_bus.hpp"

namespace swimbench::drivers {
namespace {

using test::SimBus;

ActuatorClientConfig client_config(RecoveryPolicy policy = RecoveryPolicy::kRestart) {
  ActuatorClientConfig c;
  c.protocol = {1, 127, 4, false};
  c.rate_hz = 1000;
  c.recovery = policy;
  c.envelope = ActuatorEnvelope(4, {-0.8, 0.8, 0.02});
  return c;
}
NodeControllerConfig node_config() {
  NodeControllerConfig n;
  n.protocol = {1, 127, 4, false};
  return n;
}

void set_all(SimBus& bus, double v) {
  const double t[4] = {v, v, v, v};
  ASSERT_TRUE(bus.client.set_targets(t, 4, bus.now));
}

// The largest |setpoint| in command frames the host sent after time `since`.
double max_sent_after(const SimBus& bus, std::uint64_t since) {
  double m = 0;
  for (const auto& [t, f] : bus.host_sent) {
    if (t <= since) continue;
    const DecodedFrame d = bus.client.protocol().decode(f);
    if (d.kind != FrameKind::kCommand) continue;
    for (unsigned k = 0; k < d.block.count; ++k)
      m = std::max(m, std::abs(from_raw(d.block.raw[k])));
  }
  return m;
}

TEST(ActuatorClient, EnablesTheNodeAndStreamsWithoutLoss) {
  SimBus bus(client_config(), node_config());
  bus.node.boot(bus.now);
  bus.client.enable(bus.now);
  set_all(bus, 0.5);
  bus.run(500000);
  EXPECT_EQ(bus.client.state(), ClientState::kStreaming);
  EXPECT_EQ(bus.node.state(), NodeState::kOperational);
  EXPECT_NEAR(bus.node.setpoint(0), 0.5, 1e-4);
  EXPECT_EQ(bus.node.counters().lost, 0U);
  EXPECT_EQ(bus.node.counters().rejected_repeated, 0U);
  EXPECT_EQ(bus.node.counters().rejected_sequence, 0U);
  // Every frame sent was applied; the node reports pre-operational after its first 100 ms
  // heartbeat period, so about 400 ticks of two frames stream.
  EXPECT_EQ(bus.node.counters().accepted, bus.client.counters().command_frames_sent);
  EXPECT_GT(bus.node.counters().accepted, 780U);
  EXPECT_FALSE(bus.client.health(bus.now).status_stale);
  EXPECT_FALSE(bus.client.health(bus.now).node_heartbeat_lost);
}

TEST(ActuatorClient, EnvelopeLimitsMagnitudeAndSlewAndCountsIt) {
  SimBus bus(client_config(), node_config());
  bus.node.boot(bus.now);
  bus.client.enable(bus.now);
  set_all(bus, 5.0);  // far beyond the 0.8 envelope
  double last = 0;
  double worst_step = 0;
  bus.observe = [&] {
    worst_step = std::max(worst_step, std::abs(bus.node.setpoint(0) - last));
    last = bus.node.setpoint(0);
  };
  bus.run(300000);
  EXPECT_NEAR(bus.node.setpoint(0), 0.8, 1e-4);
  EXPECT_LE(max_sent_after(bus, 0), 0.8 + 1e-9);
  EXPECT_LE(worst_step, 0.02 + 1e-4);
  EXPECT_GT(bus.client.envelope_counters().magnitude_clamps, 0U);
  EXPECT_GE(bus.client.envelope_counters().slew_clamps, 4U * 39U);  // 0.8 / 0.02 ticks x 4
  const double nan4[4] = {std::nan(""), 0, 0, 0};
  bus.client.set_targets(nan4, 4, bus.now);
  bus.run(10000);
  EXPECT_GT(bus.client.envelope_counters().rejected_not_finite, 0U);
  EXPECT_NEAR(bus.node.setpoint(0), 0.8, 1e-4);
}

TEST(ActuatorClient, BusOffDiscardsHeldTargetsAndRecoversWithTheSafeValue) {
  SimBus bus(client_config(), node_config());
  bus.node.boot(bus.now);
  bus.client.enable(bus.now);
  set_all(bus, 0.6);
  bus.run(300000);
  ASSERT_NEAR(bus.node.setpoint(0), 0.6, 1e-4);
  bus.client.on_frame(make_error_frame(kErrBusOff), bus.now);
  EXPECT_EQ(bus.client.state(), ClientState::kFault);
  bus.bus_up = false;
  bus.run(300000);  // the node hears nothing and vents on its watchdog
  EXPECT_EQ(bus.node.state(), NodeState::kStopped);
  EXPECT_EQ(bus.node.vent_reason(), VentReason::kHostHeartbeatLost);
  const std::uint64_t fault_end = bus.now;
  bus.bus_up = true;
  bus.client.on_frame(make_error_frame(kErrRestarted), bus.now);
  bus.run(600000);
  EXPECT_EQ(bus.client.state(), ClientState::kStreaming);
  EXPECT_EQ(bus.node.state(), NodeState::kOperational);
  EXPECT_EQ(bus.client.counters().recoveries, 1U);
  EXPECT_EQ(bus.client.counters().targets_discarded, 1U);
  EXPECT_EQ(max_sent_after(bus, fault_end), 0.0) << "a setpoint from before the fault was sent";
  EXPECT_EQ(bus.node.setpoint(0), 0.0);
  set_all(bus, 0.3);  // a new target after the recovery is followed
  bus.run(100000);
  EXPECT_NEAR(bus.node.setpoint(0), 0.3, 1e-4);
}

TEST(ActuatorClient, ErrorPassiveSpellUnderManualPolicyWaitsForTheOperator) {
  SimBus bus(client_config(RecoveryPolicy::kManual), node_config());
  bus.node.boot(bus.now);
  bus.client.enable(bus.now);
  set_all(bus, 0.4);
  bus.run(300000);
  bus.client.on_frame(make_error_frame(kErrController, kCtrlTxPassive), bus.now);
  const std::uint64_t fault_at = bus.now;
  bus.run(1000000);
  EXPECT_EQ(bus.client.state(), ClientState::kFault);
  EXPECT_EQ(bus.client.health(bus.now).fault, FaultCause::kErrorPassive);
  EXPECT_EQ(bus.node.state(), NodeState::kStopped);  // no commands: the watchdog vented it
  EXPECT_EQ(max_sent_after(bus, fault_at), 0.0);
  bus.client.reset(bus.now);
  bus.run(500000);
  EXPECT_EQ(bus.client.state(), ClientState::kStreaming);
  EXPECT_EQ(max_sent_after(bus, fault_at), 0.0);
}

TEST(ActuatorClient, NoticesALostNodeAfterThreeHeartbeatPeriodsAndStaleStatus) {
  SimBus bus(client_config(), node_config());
  bus.node.boot(bus.now);
  bus.client.enable(bus.now);
  bus.run(300000);
  ASSERT_EQ(bus.client.state(), ClientState::kStreaming);
  bus.node_alive = false;
  const std::uint64_t died = bus.now;
  std::uint64_t stale_at = 0, lost_at = 0;
  while (bus.now < died + 500000) {
    bus.run(1000);
    const ClientHealth h = bus.client.health(bus.now);
    if (stale_at == 0 && h.status_stale) stale_at = bus.now;
    if (lost_at == 0 && h.node_heartbeat_lost) lost_at = bus.now;
  }
  EXPECT_NEAR(static_cast<double>(stale_at - died), 100000.0, 11000.0);
  // last heartbeat <= 100 ms before death; lost 300 ms after it
  EXPECT_GE(lost_at - died, 200000U);
  EXPECT_LE(lost_at - died, 302000U);
  EXPECT_EQ(bus.client.state(), ClientState::kFault);
  EXPECT_EQ(bus.client.health(bus.now).fault, FaultCause::kNodeLost);
}

TEST(ActuatorClient, EstopGoesFirstWithZeroSetpointsAndNeedsReset) {
  SimBus bus(client_config(), node_config());
  bus.node.boot(bus.now);
  bus.client.enable(bus.now);
  set_all(bus, 0.7);
  bus.run(300000);
  test::RecordingSink sink;
  bus.client.estop(bus.now, sink);
  ASSERT_GE(sink.frames.size(), 3U);
  EXPECT_EQ(sink.frames[0].id, kEstopId);
  for (std::size_t i = 1; i < sink.frames.size(); ++i) {
    const DecodedFrame d = bus.client.protocol().decode(sink.frames[i]);
    ASSERT_EQ(d.kind, FrameKind::kCommand);
    for (unsigned k = 0; k < d.block.count; ++k) EXPECT_EQ(d.block.raw[k], 0);
  }
  for (const CanFrame& f : sink.frames) bus.node.on_frame(f, bus.now);
  EXPECT_EQ(bus.node.state(), NodeState::kStopped);
  EXPECT_EQ(bus.node.vent_reason(), VentReason::kEstop);
  bus.run(1000000);
  EXPECT_EQ(bus.client.state(), ClientState::kEstopped) << "an e-stop never clears by itself";
  bus.client.reset(bus.now);
  bus.run(400000);
  EXPECT_EQ(bus.client.state(), ClientState::kStreaming);
  EXPECT_EQ(bus.node.setpoint(0), 0.0);
}

TEST(ActuatorClient, AnEstopThatCannotBeQueuedIsRetriedEveryTick) {
  SimBus bus(client_config(), node_config());
  test::RecordingSink full;
  full.accept = false;
  bus.client.estop(bus.now, full);
  test::RecordingSink ok;
  bus.client.tick(bus.now + 1000, ok);
  ASSERT_FALSE(ok.frames.empty());
  EXPECT_EQ(ok.frames[0].id, kEstopId);
}

TEST(ActuatorEnvelope, RefusesAnEnvelopeWithoutTheSafeValue) {
  EXPECT_EQ(ActuatorEnvelope(4, {0.1, 0.8, 0.02}).validate(),
            "channel 0: range must contain the safe value 0");
  EXPECT_EQ(ActuatorEnvelope(4, {-0.8, 0.8, 0.0}).validate(),
            "channel 0: max_step must be positive");
  EXPECT_EQ(ActuatorEnvelope(4, {-5, 0.8, 0.1}).validate(),
            "channel 0: range beyond what a setpoint can encode (+-3.2767)");
  EXPECT_EQ(ActuatorEnvelope(4, {-0.8, 0.8, 0.02}).validate(), "");
}

}  // namespace
}  // namespace swimbench::drivers
